// SPDX-License-Identifier: AGPL-3.0-or-later
// The descriptor-free half of the immersed boundary: the Lagrangian markers in a MultiContainerBlock3D
// and the Eulerian fields they exchange with (u', rho, the force G), all on the lattice's block
// decomposition with an envelope as wide as the kernel support needs. Spreading and interpolation are
// Palabos data processors; the fields' envelopes are refreshed by Palabos after each processor that
// writes them. Who fills u' and rho and who applies G to the populations is the lattice side's business
// (PalabosImmersedBoundary), through NodeAccess.
//
//   spread:       G(x)   = sum_k g_k delta(x - X_k) dV_k            (on the bulk of each block)
//   interpolate:  u(X_k) = sum_x (u'(x) + c G(x) / rho(x)) delta(x - X_k)   (c: the velocity gain)
#pragma once

#include <array>
#include <memory>
#include <vector>

#include <core/geometry3D.h>

#include "palabos-ibm/ibm/DeltaKernel.h"
#include "palabos-ibm/ibm/Marker.h"

namespace plb {
class MultiBlock3D;
class MultiBlockManagement3D;
class MultiContainerBlock3D;
template <typename T>
class MultiScalarField3D;
template <typename T, int nDim>
class MultiTensorField3D;
}  // namespace plb

namespace pibm {

// What an interpolation does with its result at each marker.
enum class ForceUpdate {
    None,     // only record u(X_k) (and rho)
    Start,    // g_k  = rho (U_k - u(X_k)) / c      (eq. 6 of the paper, c = 1)
    Correct,  // g_k += rho (U_k - u(X_k)) / c      (multi-direct forcing iteration)
};

// Whether an interpolation samples u' and rho anew, or reuses its last samples I[u'], I[rho]: valid while
// neither the fields u', rho nor the markers changed (within one step's forcing iterations).
enum class FluidSamples { Read, Reuse };

class MarkerField {
public:
    // `lattice`: the multi-block whose decomposition and periodicity the fields copy (after the fluid's
    // boundaries are set, so that its periodicity is final). The fields hold only fieldBox(): the
    // lattice's blocks cropped to the markers' support and a margin, so that refreshing their envelopes
    // costs in proportion to the body rather than the domain. setMarkers moves the box when the support
    // leaves it.
    MarkerField(const plb::MultiBlock3D& lattice, DeltaKernel kernel);
    ~MarkerField();
    MarkerField(const MarkerField&) = delete;
    MarkerField& operator=(const MarkerField&) = delete;

    const DeltaKernel& kernel() const { return kernel_; }
    int envelopeWidth() const { return kernel_.envelopeWidth(); }
    plb::plint latticeEnvelopeWidth() const { return latticeEnvelope_; }

    // Collective. Replaces the markers (same list on every rank) and hands each block the ones whose
    // support touches it. Throws std::invalid_argument if a support crosses a non-periodic face.
    void setMarkers(std::vector<Marker> markers);
    const std::vector<Marker>& markers() const { return markers_; }

    // Global boxes (clipped to the domain) covering every marker's support: now, and now or before the
    // last setMarkers (where G and the lattice forces must be cleared).
    plb::Box3D supportBox() const { return support_; }
    plb::Box3D clearingBox() const { return clearing_; }
    // Where the fields below are stored: clearingBox() and at least fieldMargin() cells around it when built,
    // and always at least the lattice's envelope width around it (clipped to the domain), or the domain's
    // whole extent along an axis where a support wraps periodically.
    // A new box starts at rest (u' = 0, rho = 1, G = 0): interpolate only after applyForcing's spread.
    // Every rank computes the same box from the same marker list (setMarkers' contract), so all agree on
    // when to build one.
    plb::Box3D fieldBox() const { return fieldBox_; }
    int fieldMargin() const { return 2 * envelopeWidth() + 4; }

    plb::MultiTensorField3D<double, 3>& velocity() { return *velocity_; }  // u'
    plb::MultiScalarField3D<double>& density() { return *density_; }
    plb::MultiTensorField3D<double, 3>& force() { return *force_; }  // G
    plb::MultiContainerBlock3D& container() { return *container_; }

    // Collective data processors.
    void spread();  // G from the held forces, over clearingBox()
    void interpolate(double gain, ForceUpdate update, FluidSamples fluid = FluidSamples::Read);

    // Collective reductions over the owned copies. Per marker, in the order of markers().
    std::vector<Vec3> gatherForces() const;
    std::vector<Vec3> gatherVelocities() const;    // of the last interpolation
    Vec3 totalLagrangianForce() const;             // sum_k g_k dV_k
    Vec3 totalEulerianForce() const;               // sum_x G(x) over the bulk
    long ownedCount() const;                       // must equal markers().size()
    long heldCount() const;                        // copies over all blocks (redundancy)
    double meanSlip(double referenceSpeed) const;  // mean |U_k - u(X_k)| / referenceSpeed

    // Sets every held copy's force from markers()[k].force (tests; forces normally come from the
    // forcing iterations).
    void loadMarkerForces();

private:
    std::vector<Vec3> gather(bool forces) const;
    void allocateFields(const plb::Box3D& box);  // collective; the fields' values start at rest

    DeltaKernel kernel_;
    const plb::plint latticeEnvelope_;  // of the lattice the fields copy
    std::array<bool, 3> periodic_{};
    std::array<long, 3> extent_{};
    std::vector<Marker> markers_;
    plb::Box3D support_, clearing_, fieldBox_;
    std::unique_ptr<plb::MultiBlockManagement3D> layout_;  // the lattice's blocks, envelope of the kernel
    bool hasSupport_ = false;
    std::unique_ptr<plb::MultiTensorField3D<double, 3>> velocity_;
    std::unique_ptr<plb::MultiScalarField3D<double>> density_;
    std::unique_ptr<plb::MultiTensorField3D<double, 3>> force_;
    std::unique_ptr<plb::MultiContainerBlock3D> container_;
};

}  // namespace pibm
