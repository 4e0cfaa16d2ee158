// SPDX-License-Identifier: AGPL-3.0-or-later
// The one exception for bad input in a scene: a file, a key, its value, what is wrong and what would do.
#pragma once

#include <stdexcept>
#include <string>

namespace pibm {

class SceneError : public std::runtime_error {
public:
    // Any part may be empty; what() leaves out the empty ones:
    //   "<file>: <key> = '<value>': <problem> (allowed: <allowed>)"
    SceneError(std::string file, std::string key, std::string value, std::string problem,
               std::string allowed);

    const std::string& file() const { return file_; }
    const std::string& key() const { return key_; }
    const std::string& value() const { return value_; }
    const std::string& problem() const { return problem_; }
    const std::string& allowed() const { return allowed_; }

private:
    std::string file_;
    std::string key_;
    std::string value_;
    std::string problem_;
    std::string allowed_;
};

}  // namespace pibm
