// SPDX-License-Identifier: AGPL-3.0-or-later
// A scene value given on the command line: "flow.Re=100".
#pragma once

#include <string>

namespace pibm {

struct Override {
    std::string path;
    std::string value;
};

// Splits "flow.Re=100" at its first '='; spaces around the key and the value are dropped. A missing key,
// '=' or value, or a key that is not a dotted path of element names ("flow..Re") is a SceneError whose
// file is "command line".
Override parseOverride(const std::string& arg);

// Whether arg is meant as an override rather than a file name: it has an '=' with a key before it (text
// without a path separator).
bool looksLikeOverride(const std::string& arg);

}  // namespace pibm
