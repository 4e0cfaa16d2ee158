// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/scene/ParamValue.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <string_view>
#include <system_error>
#include <vector>

#include "palabos-ibm/scene/EditDistance.h"
#include "palabos-ibm/scene/SceneError.h"
#include "palabos-ibm/scene/TextUtil.h"

namespace pibm {

namespace {

using scene_detail::condensed;
using scene_detail::isXmlSpace;
using scene_detail::joined;
using scene_detail::trimmed;

// The outcome of reading one number: the value, or why not.
template <typename T>
struct Number {
    std::optional<T> value;
    std::string problem;
};

// std::from_chars reads neither a leading '+' nor surrounding space: allow the first, never the second.
std::string_view withoutPlus(std::string_view text) {
    if (text.size() > 1 && text[0] == '+' && text[1] != '-' && text[1] != '+') {
        return text.substr(1);
    }
    return text;
}

Number<double> readReal(std::string_view text) {
    const std::string_view digits = withoutPlus(text);
    double value = 0.0;
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (error == std::errc::result_out_of_range) {
        return {std::nullopt, "out of the range of a double"};
    }
    if (error != std::errc() || end != digits.data() + digits.size()) {
        return {std::nullopt, "not a real number"};
    }
    if (!std::isfinite(value)) {
        return {std::nullopt, "not a finite number"};
    }
    return {value, ""};
}

Number<long> readInteger(std::string_view text) {
    const std::string_view digits = withoutPlus(text);
    long value = 0;
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (error == std::errc::result_out_of_range) {
        return {std::nullopt, "too large for an integer"};
    }
    if (error != std::errc() || end != digits.data() + digits.size()) {
        return {std::nullopt, "not an integer"};
    }
    return {value, ""};
}

// "" when value is within spec's bounds, else "too small" or "too large".
std::string rangeProblem(const ParamSpec& spec, double value) {
    if (spec.min && (spec.minExclusive ? value <= *spec.min : value < *spec.min)) {
        return "too small";
    }
    if (spec.max && (spec.maxExclusive ? value >= *spec.max : value > *spec.max)) {
        return "too large";
    }
    return "";
}

std::optional<bool> readBoolean(const std::string& text) {
    std::string word = text;
    std::transform(word.begin(), word.end(), word.begin(),
                   [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; });
    if (word == "true" || word == "1" || word == "yes" || word == "on") {
        return true;
    }
    if (word == "false" || word == "0" || word == "no" || word == "off") {
        return false;
    }
    return std::nullopt;
}

bool equalIgnoringCase(std::string_view a, std::string_view b) {
    const auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; };
    return a.size() == b.size() &&
           std::equal(a.begin(), a.end(), b.begin(), [&](char x, char y) { return lower(x) == lower(y); });
}

// "x y z" or "x, y, z": the parts, each trimmed; an empty part (",,") stays, to be rejected.
std::vector<std::string> vectorParts(const std::string& text) {
    std::vector<std::string> parts;
    if (text.find(',') != std::string::npos) {
        std::size_t begin = 0;
        while (true) {
            const auto comma = text.find(',', begin);
            parts.push_back(trimmed(std::string_view(text).substr(begin, comma - begin)));
            if (comma == std::string::npos) {
                break;
            }
            begin = comma + 1;
        }
        return parts;
    }
    std::size_t i = 0;
    while (i < text.size()) {
        while (i < text.size() && isXmlSpace(text[i])) {
            ++i;
        }
        const std::size_t begin = i;
        while (i < text.size() && !isXmlSpace(text[i])) {
            ++i;
        }
        if (i > begin) {
            parts.push_back(text.substr(begin, i - begin));
        }
    }
    return parts;
}

}  // namespace

ParsedValue parseParamValue(const ParamSpec& spec, const std::string& rawText, const std::string& origin) {
    const std::string text = spec.type == ParamType::String ? condensed(rawText) : trimmed(rawText);
    const auto fail = [&](const std::string& problem) {
        return SceneError(origin, spec.path, text, problem, spec.allowedText());
    };
    if (text.empty() && spec.type != ParamType::String) {
        throw fail("empty value");
    }
    switch (spec.type) {
        case ParamType::Real: {
            const Number<double> number = readReal(text);
            if (!number.value) {
                throw fail(number.problem);
            }
            if (const std::string problem = rangeProblem(spec, *number.value); !problem.empty()) {
                throw fail(problem);
            }
            return {*number.value, text};
        }
        case ParamType::Integer: {
            const Number<long> number = readInteger(text);
            if (!number.value) {
                throw fail(number.problem);
            }
            if (const std::string problem = rangeProblem(spec, static_cast<double>(*number.value));
                !problem.empty()) {
                throw fail(problem);
            }
            return {*number.value, text};
        }
        case ParamType::Boolean: {
            const std::optional<bool> value = readBoolean(text);
            if (!value) {
                throw fail("not a boolean (true/false, yes/no, on/off, 1/0)");
            }
            return {*value, *value ? "true" : "false"};
        }
        case ParamType::String:
            return {text, text};
        case ParamType::Choice: {
            for (const auto& choice : spec.choices) {
                if (choice == text) {
                    return {choice, choice};
                }
            }
            for (const auto& choice : spec.choices) {
                if (equalIgnoringCase(choice, text)) {
                    return {choice, choice};
                }
            }
            const std::vector<std::string> close = closestWords(text, spec.choices, 1);
            throw fail(close.empty() ? "not one of the choices"
                                     : "not one of the choices; did you mean " + close.front() + "?");
        }
        case ParamType::Vector3: {
            const std::vector<std::string> parts = vectorParts(text);
            if (parts.size() != 3) {
                throw fail("not three numbers (found " + std::to_string(parts.size()) + " parts)");
            }
            std::array<double, 3> value{};
            static const char* const names[] = {"x", "y", "z"};
            for (std::size_t i = 0; i < 3; ++i) {
                const Number<double> number = readReal(parts[i]);
                if (!number.value) {
                    throw fail(std::string(names[i]) + " is " +
                               (parts[i].empty() ? std::string("empty") : number.problem));
                }
                if (const std::string problem = rangeProblem(spec, *number.value); !problem.empty()) {
                    throw fail(std::string(names[i]) + " is " + problem);
                }
                value[i] = *number.value;
            }
            return {value, joined(parts, " ")};
        }
    }
    throw fail("unknown parameter type");
}

}  // namespace pibm
