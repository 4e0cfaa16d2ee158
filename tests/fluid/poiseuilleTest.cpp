// SPDX-License-Identifier: AGPL-3.0-or-later
// Body-force-driven Poiseuille flow between half-way bounce-back walls, BGK with Guo forcing.
// Reference: for BGK, half-way bounce-back places the wall exactly half-way between nodes when
// tau = 1/2 + sqrt(3/16) ~ 0.933 (He, Zou, Luo & Dembo 1997; Ginzburg & d'Humieres 2003), so the
// steady profile equals the analytic parabola to round-off: u(y) = F/(2 nu) (y - y0)(y1 - y).
// Tolerance: max |u - u_exact| / u_max < 1e-6 (the bound; the residual is the decay of the
// start-up transient after 8000 steps, about 1e-9).
#include <gtest/gtest.h>

#include <cmath>

#include "palabos-ibm/fluid/Fluid.h"

namespace pibm {
namespace {

double poiseuilleError(LatticeKind lattice) {
    const double tau = 0.5 + std::sqrt(3.0 / 16.0);
    const double nu = (tau - 0.5) / 3.0;
    const plb::plint nx = 4, ny = 18, nz = 4;  // walls: bounce-back nodes at y = 0 and y = ny - 1
    const double y0 = 0.5, y1 = static_cast<double>(ny) - 1.5, height = y1 - y0;
    const double uMax = 0.01;
    const double force = 8.0 * nu * uMax / (height * height);

    FluidModel model;
    model.lattice = lattice;
    model.omega = 1.0 / tau;
    model.forced = true;
    model.bodyForce = {force, 0.0, 0.0};
    auto fluid = makeFluid(model, nx, ny, nz);
    DomainBoundaries walls;  // periodic in x and z
    walls[Face::YMin] = walls[Face::YMax] = FaceCondition::NoSlip;
    fluid->setBoundaries(walls);
    fluid->initialize(1.0, {0.0, 0.0, 0.0});
    for (int step = 0; step < 8000; ++step) fluid->collideAndStream();

    const plb::Box3D line(1, 1, 1, ny - 2, 1, 1);
    const std::vector<Vec3> u = fluid->velocities(line);
    double error = 0.0;
    for (plb::plint y = 1; y <= ny - 2; ++y) {
        const double yy = static_cast<double>(y);
        const double exact = force / (2.0 * nu) * (yy - y0) * (y1 - yy);
        const Vec3& v = u[static_cast<std::size_t>(y - 1)];
        error = std::max(error, std::abs(v[0] - exact) / uMax);
        error = std::max(error, std::max(std::abs(v[1]), std::abs(v[2])) / uMax);
    }
    return error;
}

TEST(Poiseuille, HalfwayBounceBackIsExactD3Q19) {
    EXPECT_LT(poiseuilleError(LatticeKind::D3Q19), 1e-6);
}
TEST(Poiseuille, HalfwayBounceBackIsExactD3Q27) {
    EXPECT_LT(poiseuilleError(LatticeKind::D3Q27), 1e-6);
}

}  // namespace
}  // namespace pibm
