// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/scene/SceneError.h"

#include <utility>

namespace pibm {

namespace {

std::string composeMessage(const std::string& file, const std::string& key, const std::string& value,
                           const std::string& problem, const std::string& allowed) {
    std::string message = file;
    const auto separate = [&message] {
        if (!message.empty()) {
            message += ": ";
        }
    };
    if (!key.empty()) {
        separate();
        message += key;
        if (!value.empty()) {
            message += " = '" + value + "'";
        }
    } else if (!value.empty()) {
        separate();
        message += "'" + value + "'";
    }
    if (!problem.empty()) {
        separate();
        message += problem;
    }
    if (!allowed.empty()) {
        message += message.empty() ? "allowed: " + allowed : " (allowed: " + allowed + ")";
    }
    return message.empty() ? std::string("invalid scene") : message;
}

}  // namespace

SceneError::SceneError(std::string file, std::string key, std::string value, std::string problem,
                       std::string allowed)
    : std::runtime_error(composeMessage(file, key, value, problem, allowed)),
      file_(std::move(file)),
      key_(std::move(key)),
      value_(std::move(value)),
      problem_(std::move(problem)),
      allowed_(std::move(allowed)) {}

}  // namespace pibm
