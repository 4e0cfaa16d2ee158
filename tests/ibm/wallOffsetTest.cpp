// SPDX-License-Identifier: AGPL-3.0-or-later
// Where the diffuse immersed boundary puts the wall: plane Couette flow between two marker walls.
// A periodic box; two walls of markers at y = y0 and y0 + h move at -U and +U along x. In the steady state
// the fluid between them shears linearly, u(y) = U (y - yc) / (h_eff / 2), and h_eff = h - 2 delta says how
// far (delta, in dx) the effective wall sits from the markers into the fluid: the "effective body is larger
// than the marker surface" of the diffuse-interface literature. The same flow outside the walls (periodic in
// y) keeps the problem symmetric.
//  - A single sheet of markers on a node row, Peskin 4-point kernel (weights 1/4, 1/2, 1/4 on the rows
//    y0 - 1, y0, y0 + 1): the discrete Stokes balance nu (u_{i+1} - 2 u_i + u_{i-1}) + f_i = 0 with that
//    force distribution, symmetric about y0, gives a slope s/2 between y0 and y0 + 1 for a bulk slope s, and
//    the no-slip condition on the interpolated velocity u_0 / 2 + u_1 / 2 = U_wall then puts the bulk's
//    straight line through U_wall at y0 + 3/4: delta = 0.75 dx. The lattice Boltzmann steady state adds a
//    tau-dependent term of the forcing; the tolerance, 0.1 dx, covers it (measured 0.81 dx at tau = 1).
//  - A thick wall (4 marker planes 1 dx apart, the fluid behind the surface carried along, as inside a solid
//    body): the offset that obstacle.retraction should undo. With the markers retracted by the offset
//    measured for one sub-cell position of the wall, the effective wall must fall on the nominal surface at
//    another position (half a cell away) within 0.1 dx, an eighth of the offset it removes. What remains
//    depends on where the surface falls within a cell: -0.07 dx measured here (tau 0.74), so a retraction is
//    good to about a tenth of a lattice spacing.
//  - The bulk profile is exactly linear (a fit residual at round-off), so the offset is the boundary's alone.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "RestingPeriodicFluid.h"
#include "palabos-ibm/fluid/Fluid.h"
#include "palabos-ibm/ibm/ImmersedBoundary.h"

namespace pibm {
namespace {

constexpr double U = 0.02;

struct CouetteResult {
    double offset = 0.0;    // delta, dx, from the nominal surface (the markers + retraction)
    double residual = 0.0;  // max |u - fit| / U over the fitted nodes
};

// layers: marker planes per wall, 1 dx apart, extending away from the gap (1: a sheet with fluid sheared on
// both sides; 4: a thick wall, the fluid behind it carried along: the one-sided profile of a solid body).
// retraction: the markers sit this far behind the nominal surfaces y0 and y0 + h (away from the gap).
CouetteResult couette(DeltaKernel kernel, double tau, double y0, double h, int iterations, int layers,
                      double retraction = 0.0) {
    const plb::plint nx = 8, nz = 8;
    const auto ny = static_cast<plb::plint>(std::lround(2.0 * h));
    auto fluid = restingPeriodicFluid(tau, nx, ny, nz);
    IbmParameters p;
    p.kernel = kernel;
    p.iterations = iterations;
    auto ib = makeImmersedBoundary(*fluid, p);
    std::vector<Marker> markers;
    long id = 0;
    for (int plane = 0; plane < 2; ++plane)
        for (int layer = 0; layer < layers; ++layer)
            for (plb::plint i = 0; i < nx; ++i)
                for (plb::plint k = 0; k < nz; ++k) {
                    Marker m;
                    const double behind = static_cast<double>(layer) + retraction;
                    m.position = {static_cast<double>(i) + 0.5,
                                  y0 + plane * h + (plane == 0 ? -behind : behind),
                                  static_cast<double>(k) + 0.5};
                    m.velocity = {plane == 0 ? -U : U, 0.0, 0.0};
                    m.weight = 1.0;
                    m.body = plane;
                    m.id = id++;
                    markers.push_back(m);
                }
    ib->setMarkers(markers);
    const double nu = (tau - 0.5) / 3.0;
    const long steps = std::lround(h * h / nu);  // the slowest mode decays as exp(-pi^2 nu t / h^2)
    for (long s = 0; s < steps; ++s) {
        fluid->collideAndStream();
        ib->applyForcing();
    }
    // Fit u = a (y - yc) over the nodes more than 3 dx from either plane, between them.
    const std::vector<Vec3> u = fluid->velocities(plb::Box3D(0, 0, 0, ny - 1, 0, 0));
    const double yc = y0 + 0.5 * h;
    const auto inGap = [&](double yy) { return yy >= y0 + 3.0 && yy <= y0 + h - 3.0; };
    double sxy = 0.0, sxx = 0.0;
    for (plb::plint y = 0; y < ny; ++y) {
        const double yy = static_cast<double>(y);
        if (!inGap(yy)) continue;
        sxy += (yy - yc) * u[static_cast<std::size_t>(y)][0];
        sxx += (yy - yc) * (yy - yc);
    }
    const double slope = sxy / sxx;
    CouetteResult r;
    const double hEffective = 2.0 * U / slope;
    r.offset = 0.5 * (h - hEffective);
    for (plb::plint y = 0; y < ny; ++y) {
        const double yy = static_cast<double>(y);
        if (!inGap(yy)) continue;
        r.residual =
            std::max(r.residual, std::abs(u[static_cast<std::size_t>(y)][0] - slope * (yy - yc)) / U);
    }
    return r;
}

TEST(WallOffset, SheetMatchesTheDiscreteStokesOffset) {
    const CouetteResult r = couette(DeltaKernel(KernelKind::Peskin4), 1.0, 8.0, 16.0, 5, 1);
    if (plb::global::mpi().isMainProcessor())
        std::printf(
            "[ offset ] peskin4 sheet, tau 1: delta %.3f dx (discrete Stokes 0.75; fit residual %.1e U)\n",
            r.offset, r.residual);
    EXPECT_LT(r.residual, 1e-8);
    EXPECT_NEAR(r.offset, 0.75, 0.1);
}

TEST(WallOffset, RetractionPutsTheWallOnTheSurface) {
    const DeltaKernel kernel(KernelKind::Peskin4);
    const double tau = 0.74;
    const CouetteResult plain = couette(kernel, tau, 8.0, 16.0, 5, 4);
    const CouetteResult retracted = couette(kernel, tau, 8.5, 16.0, 5, 4, plain.offset);
    if (plb::global::mpi().isMainProcessor())
        std::printf("[ offset ] peskin4 thick wall, tau %.2f: delta %.3f dx; retracted by it, %.3f dx\n", tau,
                    plain.offset, retracted.offset);
    EXPECT_GT(plain.offset, 0.25);  // the surface is thickened (literature: 0.2-0.3 dx and more)
    EXPECT_NEAR(retracted.offset, 0.0, 0.1);
}

}  // namespace
}  // namespace pibm
