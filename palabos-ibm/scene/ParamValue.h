// SPDX-License-Identifier: AGPL-3.0-or-later
// A scene value parsed as its parameter's type and checked against its bounds or choices.
#pragma once

#include <array>
#include <string>
#include <variant>

#include "palabos-ibm/scene/ParamSpec.h"

namespace pibm {

// Real -> double, Integer -> long, Boolean -> bool, String and Choice -> std::string, Vector3 -> array.
using ParamValue = std::variant<double, long, bool, std::string, std::array<double, 3>>;

struct ParsedValue {
    ParamValue value;
    std::string text;  // the value as used, re-readable: "true" for "yes", a choice's own spelling
};

// Parses text as spec says; the whole text must be the value ("12abc" is not an integer). Booleans take
// true/false/1/0/yes/no/on/off, a Vector3 "x y z" or "x, y, z", a Choice one of its words (matched
// exactly, else ignoring case). Anything else is a SceneError naming origin, spec.path and text.
ParsedValue parseParamValue(const ParamSpec& spec, const std::string& text, const std::string& origin);

}  // namespace pibm
