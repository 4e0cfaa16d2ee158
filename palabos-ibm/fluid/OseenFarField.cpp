// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/fluid/OseenFarField.h"

#include <cmath>

namespace pibm {

std::array<double, 3> OseenFarField::velocity(double x, double y, double z) const {
    constexpr double pi = 3.14159265358979323846;
    const std::array<double, 3> r{x - centre[0], y - centre[1], planar ? 0.0 : z - centre[2]};
    const double r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
    if (r2 == 0.0) return freeStream;
    const double scale = planar ? flux / (2.0 * pi * r2) : flux / (4.0 * pi * r2 * std::sqrt(r2));
    return {freeStream[0] + scale * r[0], freeStream[1] + scale * r[1], freeStream[2] + scale * r[2]};
}

}  // namespace pibm
