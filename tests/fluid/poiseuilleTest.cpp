// SPDX-License-Identifier: AGPL-3.0-or-later
// Body-force-driven Poiseuille flow between half-way bounce-back walls, BGK with Guo forcing.
// Reference: for BGK, half-way bounce-back places the wall exactly half-way between nodes when
// tau = 1/2 + sqrt(3/16) ~ 0.933 (He, Zou, Luo & Dembo 1997; Ginzburg & d'Humieres 2003), so the
// steady profile equals the analytic parabola to round-off: u(y) = F/(2 nu) (y - y0)(y1 - y).
// Tolerance: max |u - u_exact| / u_max < 1e-6 (the bound; the residual is the decay of the
// start-up transient after 8000 steps, about 1e-9).
#include <gtest/gtest.h>

#include "PoiseuilleChannel.h"

namespace pibm {
namespace {

double poiseuilleError(LatticeKind lattice) {
    const PoiseuilleChannel channel;
    auto fluid = makeFluid(channel.model(lattice), channel.nx, channel.ny, channel.nz);
    fluid->setBoundaries(PoiseuilleChannel::walls());
    fluid->initialize(1.0, {0.0, 0.0, 0.0});
    for (int step = 0; step < 8000; ++step) fluid->collideAndStream();
    return channel.error(*fluid);
}

TEST(Poiseuille, HalfwayBounceBackIsExactD3Q19) {
    EXPECT_LT(poiseuilleError(LatticeKind::D3Q19), 1e-6);
}
TEST(Poiseuille, HalfwayBounceBackIsExactD3Q27) {
    EXPECT_LT(poiseuilleError(LatticeKind::D3Q27), 1e-6);
}

}  // namespace
}  // namespace pibm
