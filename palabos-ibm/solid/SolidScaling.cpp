// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/solid/SolidScaling.h"

#include <stdexcept>

namespace pibm {

SolidScaling parseSolidScaling(const std::string& text) {
    if (text == "structure") return SolidScaling::Structure;
    if (text == "fluid") return SolidScaling::Fluid;
    throw std::invalid_argument("unknown solid scaling '" + text + "' (structure | fluid)");
}

DimensionalSolid dimensionalSolid(SolidScaling scaling, double densityRatio, double tension, double bending,
                                  double froude) {
    if (!(densityRatio >= 0.0)) throw std::invalid_argument("solid: rho* must be >= 0");
    if (scaling == SolidScaling::Structure) {
        if (densityRatio == 0.0)
            throw std::invalid_argument(
                "solid: rho* = 0 makes the structure scaling degenerate (phi = phi* rho* = 0): use the fluid "
                "scaling");
        return {densityRatio, tension * densityRatio, bending * densityRatio, froude};
    }
    return {densityRatio, tension, bending, froude};
}

}  // namespace pibm
