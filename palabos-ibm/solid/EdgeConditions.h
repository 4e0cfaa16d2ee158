// SPDX-License-Identifier: AGPL-3.0-or-later
// What holds each edge of a Lagrangian grid (a filament has the two ends iMin and iMax).
//   Fixed   (pinned): X given, X_ss = 0 (no moment: the edge may turn freely).
//   Free:             X_ss = X_sss = 0, sigma = gamma = 0.
//   Clamped:          X and X_s given (X_s as in the reference shape).
#pragma once

#include <string>

namespace pibm {

enum class EdgeCondition { Free, Fixed, Clamped };

struct EdgeConditions {
    EdgeCondition iMin = EdgeCondition::Free;
    EdgeCondition iMax = EdgeCondition::Free;
    EdgeCondition jMin = EdgeCondition::Free;  // unused by a filament
    EdgeCondition jMax = EdgeCondition::Free;  // unused by a filament
};

// "free" | "fixed" (also "pinned") | "clamped"; std::invalid_argument otherwise.
EdgeCondition parseEdgeCondition(const std::string& text);
std::string toString(EdgeCondition condition);

}  // namespace pibm
