// SPDX-License-Identifier: AGPL-3.0-or-later
// Template definitions of PalabosImmersedBoundary; included only by the per-descriptor units.
#pragma once

#include <stdexcept>

#include "palabos-ibm/ibm/NodeAccess.h"
#include "palabos-ibm/ibm/PalabosImmersedBoundary.h"

namespace pibm {
namespace detail {

// blocks: lattice, u', rho. u' and rho of the streamed populations on the domain.
template <template <typename U> class Descriptor>
class FluidVelocityFunctional final : public plb::BoxProcessingFunctional3D {
public:
    void processGenericBlocks(plb::Box3D domain, std::vector<plb::AtomicBlock3D*> blocks) override {
        NodeAccess<Descriptor> nodes(dynamic_cast<plb::BlockLattice3D<double, Descriptor>&>(*blocks[0]));
        auto& velocity = dynamic_cast<plb::TensorField3D<double, 3>&>(*blocks[1]);
        auto& density = dynamic_cast<plb::ScalarField3D<double>&>(*blocks[2]);
        const plb::Dot3D l = blocks[0]->getLocation(), ov = velocity.getLocation(),
                         od = density.getLocation();
        for (plb::plint x = domain.x0 + l.x; x <= domain.x1 + l.x; ++x)
            for (plb::plint y = domain.y0 + l.y; y <= domain.y1 + l.y; ++y)
                for (plb::plint z = domain.z0 + l.z; z <= domain.z1 + l.z; ++z) {
                    double rho = 1.0;
                    Vec3 u{};
                    nodes.densityAndVelocity(x, y, z, rho, u);
                    density.get(x - od.x, y - od.y, z - od.z) = rho;
                    auto& v = velocity.get(x - ov.x, y - ov.y, z - ov.z);
                    for (int c = 0; c < 3; ++c) v[c] = u[c];
                }
    }
    FluidVelocityFunctional* clone() const override { return new FluidVelocityFunctional(*this); }
    void getTypeOfModification(std::vector<plb::modif::ModifT>& modified) const override {
        modified[0] = plb::modif::nothing;
        modified[1] = plb::modif::staticVariables;
        modified[2] = plb::modif::staticVariables;
    }
};

// blocks: lattice, G, rho. Guo: the external force (an acceleration) becomes bodyForce + G / rho, with rho
// the density FluidVelocityFunctional stored for this step (only spread and interpolate run in between, and
// they leave the populations alone); direct: eq. (5).
//
// The envelope cells of the lattice's blocks collide too, so they need the same force (Guo) or the same
// momentum (direct) as the bulk cell they copy. Either Palabos refreshes the lattice's envelopes after this
// processor (all of them, populations and external fields: a fixed cost of the order of a collide-and-
// stream's communication), or, with `ownEnvelope`, the processor writes the envelope cells that lie in
// `clearing` (global) itself, on the same populations and with the same G and rho (read from the fields'
// envelopes, refreshed after spread and after FluidVelocityFunctional), and marks the lattice unmodified.
// Each lattice block is visited once: the fields' blocks are the lattice's, cropped (MarkerField), so each
// lattice block meets one block of theirs. The second needs a clearing box away from periodic faces (the
// envelope there wraps), and the fields' envelopes at least as wide as the lattice's.
template <template <typename U> class Descriptor>
class EulerianForceFunctional final : public plb::BoxProcessingFunctional3D {
public:
    EulerianForceFunctional(ForcingScheme scheme, const Vec3& bodyForce, bool ownEnvelope,
                            const plb::Box3D& clearing)
        : scheme_(scheme), bodyForce_(bodyForce), ownEnvelope_(ownEnvelope), clearing_(clearing) {}
    void processGenericBlocks(plb::Box3D domain, std::vector<plb::AtomicBlock3D*> blocks) override {
        NodeAccess<Descriptor> nodes(dynamic_cast<plb::BlockLattice3D<double, Descriptor>&>(*blocks[0]));
        const auto& force = dynamic_cast<const plb::TensorField3D<double, 3>&>(*blocks[1]);
        const auto& density = dynamic_cast<const plb::ScalarField3D<double>&>(*blocks[2]);
        const plb::Dot3D l = blocks[0]->getLocation(), of = force.getLocation(), od = density.getLocation();
        plb::Box3D cells = domain.shift(l.x, l.y, l.z);  // global
        if (ownEnvelope_) {
            const plb::Box3D block(l.x, l.x + blocks[0]->getNx() - 1, l.y, l.y + blocks[0]->getNy() - 1, l.z,
                                   l.z + blocks[0]->getNz() - 1);
            if (!plb::intersect(block, clearing_, cells)) return;
        }
        for (plb::plint x = cells.x0; x <= cells.x1; ++x)
            for (plb::plint y = cells.y0; y <= cells.y1; ++y)
                for (plb::plint z = cells.z0; z <= cells.z1; ++z) {
                    const auto& g = force.get(x - of.x, y - of.y, z - of.z);
                    if constexpr (NodeAccess<Descriptor>::hasExternalForce) {
                        if (scheme_ == ForcingScheme::Guo) {
                            // G is a force density; Palabos' external force is an acceleration (its Guo
                            // velocity is sum f c / rho + F / 2). F = G / rho gives the velocity
                            // u' + G / (2 rho) that the forcing iterations solved for, at every density
                            // (the same guard on rho as InterpolateVelocity). G is non-zero only inside
                            // supportBox() (the last spread rebuilt it over clearingBox()), where rho is
                            // this step's; elsewhere the stored rho may be stale and is not read. The
                            // momentum the collision adds is omega G / 2 + (1 - omega / 2) G / rho: G only
                            // at rho = 1, as Palabos' source term takes F where Guo's scheme takes the
                            // force density.
                            const bool none = g[0] == 0.0 && g[1] == 0.0 && g[2] == 0.0;
                            const double rho = none ? 1.0 : density.get(x - od.x, y - od.y, z - od.z);
                            const double invRho = none ? 0.0 : 1.0 / (rho > 0.0 ? rho : 1.0);
                            nodes.setForce(x, y, z,
                                           {bodyForce_[0] + g[0] * invRho, bodyForce_[1] + g[1] * invRho,
                                            bodyForce_[2] + g[2] * invRho});
                            continue;
                        }
                    }
                    if (g[0] != 0.0 || g[1] != 0.0 || g[2] != 0.0)
                        nodes.addMomentum(x, y, z, {g[0], g[1], g[2]});
                }
    }
    EulerianForceFunctional* clone() const override { return new EulerianForceFunctional(*this); }
    void getTypeOfModification(std::vector<plb::modif::ModifT>& modified) const override {
        modified[0] = ownEnvelope_ ? plb::modif::nothing : plb::modif::staticVariables;
        modified[1] = plb::modif::nothing;
        modified[2] = plb::modif::nothing;
    }

private:
    ForcingScheme scheme_;
    Vec3 bodyForce_;
    bool ownEnvelope_;
    plb::Box3D clearing_;
};

// Whether `box` reaches beyond the lattice along a periodic axis.
inline bool crossesPeriodicFace(const plb::MultiBlock3D& lattice, const plb::Box3D& box) {
    const plb::Box3D all = lattice.getBoundingBox();
    const plb::plint lo[3] = {box.x0, box.y0, box.z0}, hi[3] = {box.x1, box.y1, box.z1};
    const plb::plint allLo[3] = {all.x0, all.y0, all.z0}, allHi[3] = {all.x1, all.y1, all.z1};
    for (int a = 0; a < 3; ++a)
        if (lattice.periodicity().get(a) && (lo[a] < allLo[a] || hi[a] > allHi[a])) return true;
    return false;
}

}  // namespace detail

template <template <typename U> class Descriptor>
PalabosImmersedBoundary<Descriptor>::PalabosImmersedBoundary(PalabosFluid<Descriptor>& fluid,
                                                             const IbmParameters& parameters)
    : ImmersedBoundary(fluid.lattice(), parameters), fluid_(fluid) {
    if (parameters.scheme == ForcingScheme::Guo && !NodeAccess<Descriptor>::hasExternalForce) {
        throw std::invalid_argument(
            "Guo forcing of the immersed boundary needs a forced lattice (FluidModel.forced = true)");
    }
}

template <template <typename U> class Descriptor>
void PalabosImmersedBoundary<Descriptor>::computeFluidVelocity() {
    plb::applyProcessingFunctional(
        new detail::FluidVelocityFunctional<Descriptor>(), field().supportBox(),
        std::vector<plb::MultiBlock3D*>{&fluid_.lattice(), &field().velocity(), &field().density()});
}

template <template <typename U> class Descriptor>
void PalabosImmersedBoundary<Descriptor>::applyEulerianForce() {
    auto& lattice = fluid_.lattice();
    const plb::Box3D clearing = field().clearingBox();
    const plb::Box3D reach = clearing.enlarge(lattice.getMultiBlockManagement().getEnvelopeWidth());
    // The fields' envelopes must hold every lattice envelope cell the processor reads them at.
    const bool ownEnvelope = field().latticeEnvelopeWidth() <= field().envelopeWidth() &&
                             !detail::crossesPeriodicFace(lattice, reach);
    plb::Box3D domain = clearing;  // every block whose envelope meets the clearing box
    if (ownEnvelope) plb::intersect(reach, lattice.getBoundingBox(), domain);
    plb::applyProcessingFunctional(
        new detail::EulerianForceFunctional<Descriptor>(parameters().scheme, fluid_.model().bodyForce,
                                                        ownEnvelope, clearing),
        domain, std::vector<plb::MultiBlock3D*>{&lattice, &field().force(), &field().density()});
}

}  // namespace pibm
