// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/core/Stage.h"

#include <chrono>
#include <stdexcept>

namespace pibm {

Stage::Stage(std::string name, std::string description, Action action, long every)
    : name_(std::move(name)),
      description_(std::move(description)),
      action_(std::move(action)),
      every_(every) {
    if (every_ < 1) throw std::invalid_argument("stage '" + name_ + "': 'every' must be >= 1");
    if (!action_) throw std::invalid_argument("stage '" + name_ + "' has no action");
}

void Stage::run(long step) {
    const auto start = std::chrono::steady_clock::now();
    action_(step);
    seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ++calls_;
}

}  // namespace pibm
