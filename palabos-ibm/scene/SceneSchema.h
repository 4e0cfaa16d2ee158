// SPDX-License-Identifier: AGPL-3.0-or-later
// The parameters a showCase reads from its scene file, in declaration order.
#pragma once

#include <cstddef>
#include <deque>
#include <string>
#include <vector>

#include "palabos-ibm/scene/ParamSpec.h"

namespace pibm {

class SceneSchema {
public:
    // Declare a parameter; the returned reference stays valid for the schema's lifetime, for the builders:
    //     schema.real("flow.Re").greaterThan(0).required().describe("Reynolds number");
    // A malformed path ("flow..Re"), a path declared twice, or a path that is both a key and a group of
    // keys ("flow" next to "flow.Re") is a std::logic_error.
    ParamSpec& real(std::string path);
    ParamSpec& integer(std::string path);
    ParamSpec& boolean(std::string path);
    ParamSpec& string(std::string path);
    ParamSpec& choice(std::string path, std::vector<std::string> choices);
    ParamSpec& vector3(std::string path);

    const ParamSpec* find(const std::string& path) const;  // nullptr when not declared
    // Whether path is a group of declared keys: "flow" when "flow.Re" is declared.
    bool isGroup(const std::string& path) const;
    std::vector<std::string> paths() const;  // declaration order
    const std::deque<ParamSpec>& specs() const { return specs_; }
    // The declared paths closest to path (a typo), best first; empty when none is reasonably close.
    std::vector<std::string> closest(const std::string& path, std::size_t n = 3) const;

private:
    ParamSpec& declare(std::string path, ParamType type);

    std::deque<ParamSpec> specs_;  // a deque: push_back keeps the references handed out valid
};

// Whether text is a dotted path of element names: "flow.Re", "body_1.x-offset".
bool isValidScenePath(const std::string& text);

}  // namespace pibm
