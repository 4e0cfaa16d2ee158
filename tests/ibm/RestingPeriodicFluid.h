// SPDX-License-Identifier: AGPL-3.0-or-later
// The wall-offset tests' fluid: a periodic D3Q19 box with Guo forcing, at rest with unit density.
#pragma once

#include <memory>

#include "palabos-ibm/fluid/Fluid.h"

namespace pibm {

inline std::unique_ptr<Fluid> restingPeriodicFluid(double tau, plb::plint nx, plb::plint ny, plb::plint nz,
                                                   bool forced = true) {
    FluidModel model;
    model.lattice = LatticeKind::D3Q19;
    model.omega = 1.0 / tau;
    model.forced = forced;
    auto fluid = makeFluid(model, nx, ny, nz);
    fluid->setBoundaries(DomainBoundaries{});
    fluid->initialize(1.0, {0.0, 0.0, 0.0});
    return fluid;
}

}  // namespace pibm
