// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/fluid/Fluid.h"

namespace pibm {

long Fluid::cellCount() const {
    return static_cast<long>(domain().nCells());
}

void Fluid::initialize(double rho, const Vec3& u) {
    initialize([rho, u](plb::plint, plb::plint, plb::plint, double& r, Vec3& v) {
        r = rho;
        v = u;
    });
}

}  // namespace pibm
