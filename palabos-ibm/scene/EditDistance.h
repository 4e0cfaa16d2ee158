// SPDX-License-Identifier: AGPL-3.0-or-later
// Levenshtein distance and the "did you mean" suggestions built on it.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace pibm {

// Insertions, deletions and substitutions that turn a into b.
std::size_t editDistance(std::string_view a, std::string_view b);

// The candidates reasonably close to word, best first (ties in the candidates' order), at most n.
std::vector<std::string> closestWords(const std::string& word, const std::vector<std::string>& candidates,
                                      std::size_t n);

// Same for dotted paths: a candidate is close when the whole path is, or when its last component is
// close to the last component of path (a key put in the wrong group: "fluid.Re" for "flow.Re").
std::vector<std::string> closestPaths(const std::string& path, const std::vector<std::string>& candidates,
                                      std::size_t n);

}  // namespace pibm
