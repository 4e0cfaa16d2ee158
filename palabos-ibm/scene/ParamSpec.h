// SPDX-License-Identifier: AGPL-3.0-or-later
// One parameter a showCase reads from its scene file: its dotted path, its type and what values it takes.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace pibm {

enum class ParamType { Real, Integer, Boolean, String, Choice, Vector3 };

struct ParamSpec {
    std::string path;  // element names below the root, joined by dots: "flow.Re"
    ParamType type = ParamType::Real;
    bool isRequired = false;
    std::optional<std::string> defaultValue;  // the text used when the key is absent
    // Bounds on a Real, an Integer or each component of a Vector3.
    std::optional<double> min;
    std::optional<double> max;
    bool minExclusive = false;
    bool maxExclusive = false;
    std::vector<std::string> choices;  // the allowed words of a Choice
    std::string help;

    // What the parameter accepts, for error messages: "a real number > 0", "an integer in [1, 20]",
    // "one of D3Q19, D3Q27", "true or false", "three reals 'x y z'".
    std::string allowedText() const;

    // Builders, for declarations such as  schema.real("flow.Re").greaterThan(0).required();
    // a contradiction (a required key with a default, a bound on a string) is a std::logic_error.
    ParamSpec& required();
    ParamSpec& byDefault(std::string value);
    ParamSpec& greaterThan(double bound);
    ParamSpec& atLeast(double bound);
    ParamSpec& lessThan(double bound);
    ParamSpec& atMost(double bound);
    ParamSpec& inRange(double lowest, double highest);  // atLeast(lowest).atMost(highest)
    ParamSpec& describe(std::string text);

    bool isNumeric() const;  // Real, Integer or Vector3: the types that take bounds
};

// "a real number", "an integer", ...: the name of a type in messages.
std::string typeName(ParamType type);

}  // namespace pibm
