// SPDX-License-Identifier: AGPL-3.0-or-later
// The descriptor-free data processors of the immersed boundary (see MarkerField.h). Each takes the
// marker container first; its `domain` is the part of a block's bulk inside the box it is applied to.
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include "palabos-ibm/base/Palabos.h"
#include "palabos-ibm/ibm/DeltaKernel.h"
#include "palabos-ibm/ibm/Marker.h"
#include "palabos-ibm/ibm/MarkerField.h"

namespace pibm {

// Nodes of a marker's support along one axis: [lo, hi].
inline void supportRange(double x, double halfWidth, plb::plint& lo, plb::plint& hi) {
    lo = static_cast<plb::plint>(std::ceil(x - halfWidth));
    hi = static_cast<plb::plint>(std::floor(x + halfWidth));
}

// Where the markers live, for the selection.
struct MarkerGeometry {
    const std::vector<Marker>* markers = nullptr;
    std::vector<Vec3> wrapped;  // positions moved into the domain along periodic axes
    std::array<bool, 3> periodic{};
    std::array<long, 3> extent{};
};

// blocks: container. Rebuilds each block's held markers.
class SelectMarkers final : public plb::BoxProcessingFunctional3D {
public:
    SelectMarkers(const MarkerGeometry* geometry, DeltaKernel kernel)
        : geometry_(geometry), kernel_(kernel) {}
    void processGenericBlocks(plb::Box3D domain, std::vector<plb::AtomicBlock3D*> blocks) override;
    SelectMarkers* clone() const override { return new SelectMarkers(*this); }
    void getTypeOfModification(std::vector<plb::modif::ModifT>& modified) const override;

private:
    const MarkerGeometry* geometry_;
    DeltaKernel kernel_;
};

// blocks: container, G. G = sum_k g_k delta dV_k on the domain (cleared first).
class SpreadForces final : public plb::BoxProcessingFunctional3D {
public:
    SpreadForces(const std::vector<Marker>* markers, DeltaKernel kernel)
        : markers_(markers), kernel_(kernel) {}
    void processGenericBlocks(plb::Box3D domain, std::vector<plb::AtomicBlock3D*> blocks) override;
    SpreadForces* clone() const override { return new SpreadForces(*this); }
    void getTypeOfModification(std::vector<plb::modif::ModifT>& modified) const override;

private:
    const std::vector<Marker>* markers_;
    DeltaKernel kernel_;
};

// blocks: container, u', rho, G. u(X_k) = I[u'] + I[gain G / rho], then the force update. I[u'] and I[rho]
// are read from the fields (FluidSamples::Read) or taken from the last interpolation (Reuse: u' and rho
// unchanged since, and the markers not moved).
class InterpolateVelocity final : public plb::BoxProcessingFunctional3D {
public:
    InterpolateVelocity(const std::vector<Marker>* markers, DeltaKernel kernel, double gain,
                        ForceUpdate update, FluidSamples fluid)
        : markers_(markers), kernel_(kernel), gain_(gain), update_(update), fluid_(fluid) {}
    void processGenericBlocks(plb::Box3D domain, std::vector<plb::AtomicBlock3D*> blocks) override;
    InterpolateVelocity* clone() const override { return new InterpolateVelocity(*this); }
    void getTypeOfModification(std::vector<plb::modif::ModifT>& modified) const override;

private:
    const std::vector<Marker>* markers_;
    DeltaKernel kernel_;
    double gain_;
    ForceUpdate update_;
    FluidSamples fluid_;
};

}  // namespace pibm
