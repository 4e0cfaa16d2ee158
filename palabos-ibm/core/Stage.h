// SPDX-License-Identifier: AGPL-3.0-or-later
// One named, timed stage of a time step (collide-and-stream, IBM forcing, solid update, output...).
#pragma once

#include <functional>
#include <string>

namespace pibm {

class Stage {
public:
    using Action = std::function<void(long step)>;

    // `every`: the stage runs on steps that are multiples of it (1: every step).
    Stage(std::string name, std::string description, Action action, long every = 1);

    const std::string& name() const { return name_; }
    const std::string& description() const { return description_; }
    long every() const { return every_; }
    bool isDue(long step) const { return step % every_ == 0; }

    void run(long step);  // runs the action and adds its wall time to the stage's account
    double seconds() const { return seconds_; }
    long calls() const { return calls_; }

private:
    std::string name_;
    std::string description_;
    Action action_;
    long every_;
    double seconds_ = 0.0;
    long calls_ = 0;
};

}  // namespace pibm
