// SPDX-License-Identifier: AGPL-3.0-or-later
// The far field of a body with drag in a uniform stream, for the values a finite domain's faces impose.
// Far from a body with drag F in a stream U along x, outside its wake, the flow is the stream plus a source
// at the body: the wake carries a volume-flux deficit F / (rho U) downstream (Oseen; Batchelor 1967,
// "An Introduction to Fluid Dynamics", section 4.12), and the outer flow makes it up. A cylinder across a
// span (planar; F per unit span) gives u' = Q / (2 pi) r / |r|^2 in the x-y plane, a body in 3D
// u' = Q / (4 pi) r / |r|^3, with Q = F / (rho U). Faces that hold the bare stream instead confine the flow:
// they add the drag of a blockage that falls off only as 1 / L with their distance L.
#pragma once

#include <array>

namespace pibm {

struct OseenFarField {
    std::array<double, 3> freeStream{0.0, 0.0, 0.0};  // U, lattice units
    std::array<double, 3> centre{0.0, 0.0, 0.0};      // the source, lattice coordinates
    bool planar = true;                               // a 2D source in the x-y plane (per unit span in z)
    double flux = 0.0;                                // Q, volume per step (per cell of span when planar)

    // The source's flux for a drag (force along the stream, per cell of span when planar).
    static double sourceFlux(double drag, double density, double speed) { return drag / (density * speed); }
    // U + u' at a point; at the source itself, U.
    std::array<double, 3> velocity(double x, double y, double z) const;
};

}  // namespace pibm
