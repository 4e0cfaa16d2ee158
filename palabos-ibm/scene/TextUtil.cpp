// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/scene/TextUtil.h"

namespace pibm::scene_detail {

bool isXmlSpace(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

std::string trimmed(std::string_view text) {
    std::size_t begin = 0;
    std::size_t end = text.size();
    while (begin < end && isXmlSpace(text[begin])) {
        ++begin;
    }
    while (end > begin && isXmlSpace(text[end - 1])) {
        --end;
    }
    return std::string(text.substr(begin, end - begin));
}

std::string condensed(std::string_view text) {
    std::string result;
    bool pendingSpace = false;
    for (const char c : text) {
        if (isXmlSpace(c)) {
            pendingSpace = !result.empty();
        } else {
            if (pendingSpace) {
                result += ' ';
                pendingSpace = false;
            }
            result += c;
        }
    }
    return result;
}

std::string joined(const std::vector<std::string>& words, std::string_view separator) {
    std::string text;
    for (const auto& word : words) {
        if (!text.empty()) {
            text += separator;
        }
        text += word;
    }
    return text;
}

}  // namespace pibm::scene_detail
