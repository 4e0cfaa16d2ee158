// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/solid/EdgeConditions.h"

#include <stdexcept>

namespace pibm {

EdgeCondition parseEdgeCondition(const std::string& text) {
    if (text == "free") return EdgeCondition::Free;
    if (text == "fixed" || text == "pinned") return EdgeCondition::Fixed;
    if (text == "clamped") return EdgeCondition::Clamped;
    throw std::invalid_argument("unknown edge condition '" + text + "' (free | fixed | clamped)");
}

std::string toString(EdgeCondition condition) {
    switch (condition) {
        case EdgeCondition::Free:
            return "free";
        case EdgeCondition::Fixed:
            return "fixed";
        case EdgeCondition::Clamped:
            return "clamped";
    }
    return "?";
}

}  // namespace pibm
