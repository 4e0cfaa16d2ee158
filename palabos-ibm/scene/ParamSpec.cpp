// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/scene/ParamSpec.h"

#include <sstream>
#include <stdexcept>
#include <utility>

#include "palabos-ibm/scene/TextUtil.h"

namespace pibm {

namespace {

std::string formatBound(double value) {
    std::ostringstream out;
    out.precision(12);
    out << value;
    return out.str();
}

}  // namespace

std::string typeName(ParamType type) {
    switch (type) {
        case ParamType::Real:
            return "a real number";
        case ParamType::Integer:
            return "an integer";
        case ParamType::Boolean:
            return "true or false";
        case ParamType::String:
            return "any text";
        case ParamType::Choice:
            return "one of a list of words";
        case ParamType::Vector3:
            return "three reals 'x y z'";
    }
    return "a value";
}

bool ParamSpec::isNumeric() const {
    return type == ParamType::Real || type == ParamType::Integer || type == ParamType::Vector3;
}

std::string ParamSpec::allowedText() const {
    if (type == ParamType::Choice) {
        return "one of " + scene_detail::joined(choices, ", ");
    }
    std::string text = typeName(type);
    if (!isNumeric() || (!min && !max)) {
        return text;
    }
    text += type == ParamType::Vector3 ? ", each " : " ";
    if (min && max) {
        text += std::string("in ") + (minExclusive ? "(" : "[") + formatBound(*min) + ", " +
                formatBound(*max) + (maxExclusive ? ")" : "]");
    } else if (min) {
        text += std::string(minExclusive ? "> " : ">= ") + formatBound(*min);
    } else {
        text += std::string(maxExclusive ? "< " : "<= ") + formatBound(*max);
    }
    return text;
}

ParamSpec& ParamSpec::required() {
    if (defaultValue) {
        throw std::logic_error("scene parameter " + path + ": a required key cannot have a default");
    }
    isRequired = true;
    return *this;
}

ParamSpec& ParamSpec::byDefault(std::string value) {
    if (isRequired) {
        throw std::logic_error("scene parameter " + path + ": a required key cannot have a default");
    }
    defaultValue = std::move(value);
    return *this;
}

namespace {

void checkBound(const ParamSpec& spec, double bound) {
    if (!spec.isNumeric()) {
        throw std::logic_error("scene parameter " + spec.path + ": only numbers take bounds");
    }
    if (bound != bound) {
        throw std::logic_error("scene parameter " + spec.path + ": a bound cannot be NaN");
    }
}

}  // namespace

ParamSpec& ParamSpec::greaterThan(double bound) {
    checkBound(*this, bound);
    min = bound;
    minExclusive = true;
    return *this;
}

ParamSpec& ParamSpec::atLeast(double bound) {
    checkBound(*this, bound);
    min = bound;
    minExclusive = false;
    return *this;
}

ParamSpec& ParamSpec::lessThan(double bound) {
    checkBound(*this, bound);
    max = bound;
    maxExclusive = true;
    return *this;
}

ParamSpec& ParamSpec::atMost(double bound) {
    checkBound(*this, bound);
    max = bound;
    maxExclusive = false;
    return *this;
}

ParamSpec& ParamSpec::inRange(double lowest, double highest) {
    if (lowest > highest) {
        throw std::logic_error("scene parameter " + path + ": empty range");
    }
    return atLeast(lowest).atMost(highest);
}

ParamSpec& ParamSpec::describe(std::string text) {
    help = std::move(text);
    return *this;
}

}  // namespace pibm
