// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/scene/EditDistance.h"

#include <algorithm>
#include <numeric>

namespace pibm {

std::size_t editDistance(std::string_view a, std::string_view b) {
    // One row of the dynamic-programming table at a time.
    std::vector<std::size_t> row(b.size() + 1);
    std::iota(row.begin(), row.end(), std::size_t{0});
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t above = row[j];
            const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
            row[j] = std::min({above + 1, row[j - 1] + 1, substitution});
            diagonal = above;
        }
    }
    return row[b.size()];
}

namespace {

// A distance is a plausible typo of a word when it changes at most about two letters in five (one edit
// always counts), and not the whole word.
bool isCloseWord(std::size_t distance, std::size_t length) {
    return distance < length && distance <= std::max<std::size_t>(1, 2 * length / 5);
}

// A whole dotted path is close with about one edit in four letters: the group names it shares with a
// candidate must not make any two keys of one group look alike.
bool isClosePath(std::size_t distance, std::size_t length) {
    return distance < length && distance <= std::max<std::size_t>(1, length / 4);
}

std::string_view lastComponent(std::string_view path) {
    const auto dot = path.rfind('.');
    return dot == std::string_view::npos ? path : path.substr(dot + 1);
}

struct Scored {
    std::size_t score;
    std::size_t order;
};

std::vector<std::string> best(std::vector<Scored> scored, const std::vector<std::string>& candidates,
                              std::size_t n) {
    std::stable_sort(scored.begin(), scored.end(),
                     [](const Scored& x, const Scored& y) { return x.score < y.score; });
    std::vector<std::string> result;
    for (const auto& entry : scored) {
        if (result.size() == n) {
            break;
        }
        result.push_back(candidates[entry.order]);
    }
    return result;
}

}  // namespace

std::vector<std::string> closestWords(const std::string& word, const std::vector<std::string>& candidates,
                                      std::size_t n) {
    std::vector<Scored> scored;
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        const std::size_t distance = editDistance(word, candidates[i]);
        if (isCloseWord(distance, std::max(word.size(), candidates[i].size()))) {
            scored.push_back({distance, i});
        }
    }
    return best(std::move(scored), candidates, n);
}

std::vector<std::string> closestPaths(const std::string& path, const std::vector<std::string>& candidates,
                                      std::size_t n) {
    const std::string_view last = lastComponent(path);
    std::vector<Scored> scored;
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        // Ranked by the distance of the whole paths, so that a typo within the right group comes first.
        const std::size_t whole = editDistance(path, candidates[i]);
        const std::string_view candidateLast = lastComponent(candidates[i]);
        if (isClosePath(whole, std::max(path.size(), candidates[i].size())) ||
            isCloseWord(editDistance(last, candidateLast), std::max(last.size(), candidateLast.size()))) {
            scored.push_back({whole, i});
        }
    }
    return best(std::move(scored), candidates, n);
}

}  // namespace pibm
