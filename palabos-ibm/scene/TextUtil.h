// SPDX-License-Identifier: AGPL-3.0-or-later
// Small text helpers shared by the scene sources (internal: namespace scene_detail).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace pibm::scene_detail {

bool isXmlSpace(char c);  // space, tab, newline, carriage return
std::string trimmed(std::string_view text);
// Trimmed, with each inner run of white space made one space: how TinyXML reads element text.
std::string condensed(std::string_view text);
std::string joined(const std::vector<std::string>& words, std::string_view separator);

}  // namespace pibm::scene_detail
