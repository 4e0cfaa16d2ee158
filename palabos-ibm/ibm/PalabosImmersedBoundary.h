// SPDX-License-Identifier: AGPL-3.0-or-later
// The lattice side of the immersed boundary for one Palabos descriptor: two data processors that use
// NodeAccess, one to fill u' and rho, one to apply G. Implemented in PalabosImmersedBoundary.hh and
// instantiated one descriptor per translation unit (ImmersedBoundaryD3Q19.cpp, ...).
#pragma once

#include "palabos-ibm/fluid/PalabosFluid.h"
#include "palabos-ibm/ibm/ImmersedBoundary.h"

namespace pibm {

template <template <typename U> class Descriptor>
class PalabosImmersedBoundary final : public ImmersedBoundary {
public:
    PalabosImmersedBoundary(PalabosFluid<Descriptor>& fluid, const IbmParameters& parameters);

private:
    void computeFluidVelocity() override;
    void applyEulerianForce() override;

    PalabosFluid<Descriptor>& fluid_;
};

}  // namespace pibm
