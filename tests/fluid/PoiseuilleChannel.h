// SPDX-License-Identifier: AGPL-3.0-or-later
// Body-force-driven Poiseuille flow between half-way bounce-back walls (nodes y = 0 and y = ny - 1),
// periodic in x and z, BGK with Guo forcing, for the fluid tests. At tau = 1/2 + sqrt(3/16) half-way
// bounce-back places the wall exactly half-way between nodes (He, Zou, Luo & Dembo 1997; Ginzburg &
// d'Humieres 2003), so the steady profile equals the parabola u(y) = F/(2 nu) (y - y0)(y1 - y) to round-off.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "palabos-ibm/fluid/Fluid.h"

namespace pibm {

struct PoiseuilleChannel {
    static constexpr plb::plint nx = 4, ny = 18, nz = 4;
    static constexpr double uMax = 0.01;
    const double tau = 0.5 + std::sqrt(3.0 / 16.0);
    const double nu = (tau - 0.5) / 3.0;
    const double y0 = 0.5, y1 = static_cast<double>(ny) - 1.5;  // the walls
    const double force = 8.0 * nu * uMax / ((y1 - y0) * (y1 - y0));

    FluidModel model(LatticeKind lattice) const {
        FluidModel m;
        m.lattice = lattice;
        m.omega = 1.0 / tau;
        m.forced = true;
        m.bodyForce = {force, 0.0, 0.0};
        return m;
    }
    static DomainBoundaries walls() {
        DomainBoundaries b;  // periodic in x and z
        b[Face::YMin] = b[Face::YMax] = FaceCondition::NoSlip;
        return b;
    }
    double exact(plb::plint y) const {
        const double yy = static_cast<double>(y);
        return force / (2.0 * nu) * (yy - y0) * (y1 - yy);
    }
    // max over the fluid nodes of the line x = z = 1 of |u_x - exact| and |u_y|, |u_z|, relative to uMax.
    double error(Fluid& fluid) const {
        const std::vector<Vec3> u = fluid.velocities(plb::Box3D(1, 1, 1, ny - 2, 1, 1));
        double e = 0.0;
        for (plb::plint y = 1; y <= ny - 2; ++y) {
            const Vec3& v = u[static_cast<std::size_t>(y - 1)];
            e = std::max({e, std::abs(v[0] - exact(y)) / uMax, std::abs(v[1]) / uMax, std::abs(v[2]) / uMax});
        }
        return e;
    }
};

}  // namespace pibm
