// SPDX-License-Identifier: AGPL-3.0-or-later
// The absorbing layers of DomainBoundaries as a Palabos data processor, run after every collide-and-stream
// (an internal processor of the lattice): f <- f - sigma(x) (f - f_eq(1, u_far)), with
// sigma = strength (1 - d / width)^2 at d cells from a face that holds a layer of `width` cells (the
// largest sigma where layers overlap, at edges and corners). A relaxation ("sponge") layer toward the free
// stream in the manner of Israeli & Orszag (1981), as used for lattice Boltzmann far fields by Xu & Sagaut
// (2013, JCP 245): the quadratic ramp keeps the reflection from the layer itself small.
// With a memory of M steps the target is instead the node's own running mean of its populations,
// fbar <- fbar + (f - fbar) / M, then f <- f - sigma(x) (f - fbar): selective frequency damping
// (Akervik et al. 2006, Phys. Fluids 18, 068102) confined to the layers. Waves and vortices faster than
// M steps are damped as before, but a steady flow is left exactly as it is (f = fbar), stress included, so
// the layers no longer hold the far field at the free stream (which confines the flow like a narrower
// domain). Each block's clone keeps the mean of its own slab. It takes the mean afresh from the populations
// whenever `epoch` differs from the value it last saw: the fluid raises it whenever it sets the populations
// anew (initialize, load from a checkpoint).
#pragma once

#include <algorithm>
#include <array>
#include <memory>
#include <utility>
#include <vector>

#include "palabos-ibm/fluid/Palabos.h"

namespace pibm {
namespace detail {

template <template <typename U> class Descriptor>
class AbsorbingLayerFunctional final : public plb::BoxProcessingFunctional3D_L<double, Descriptor> {
public:
    using D = Descriptor<double>;
    // domain: the lattice's bounding box; widths per face (XMin, XMax, YMin, ...), in cells.
    AbsorbingLayerFunctional(const plb::Box3D& domain, const std::array<int, 6>& widths, double strength,
                             const std::array<double, 3>& farVelocity, double memorySteps,
                             std::shared_ptr<const long> epoch)
        : domain_(domain),
          widths_(widths),
          strength_(strength),
          rate_(memorySteps > 0.0 ? 1.0 / memorySteps : 0.0),
          epoch_(std::move(epoch)) {
        const plb::Array<double, 3> j(farVelocity[0], farVelocity[1], farVelocity[2]);
        const double jSqr = j[0] * j[0] + j[1] * j[1] + j[2] * j[2];
        const double rhoBar = D::rhoBar(1.0);
        for (plb::plint a = 0; a < D::q; ++a)
            equilibrium_[static_cast<std::size_t>(a)] =
                plb::dynamicsTemplates<double, Descriptor>::bgk_ma2_equilibrium(a, rhoBar, 1.0, j, jSqr);
    }
    void process(plb::Box3D box, plb::BlockLattice3D<double, Descriptor>& lattice) override {
        if (rate_ > 0.0) {
            relaxTowardMean(box, lattice);
            return;
        }
        const plb::Dot3D l = lattice.getLocation();
        for (plb::plint x = box.x0; x <= box.x1; ++x)
            for (plb::plint y = box.y0; y <= box.y1; ++y)
                for (plb::plint z = box.z0; z <= box.z1; ++z) {
                    const double sigma = strengthAt({x + l.x, y + l.y, z + l.z});
                    if (sigma <= 0.0) continue;
                    plb::Cell<double, Descriptor>& cell = lattice.get(x, y, z);
                    for (plb::plint a = 0; a < D::q; ++a)
                        cell[a] -= sigma * (cell[a] - equilibrium_[static_cast<std::size_t>(a)]);
                }
    }
    AbsorbingLayerFunctional* clone() const override { return new AbsorbingLayerFunctional(*this); }
    void getTypeOfModification(std::vector<plb::modif::ModifT>& modified) const override {
        modified[0] = plb::modif::staticVariables;
    }

private:
    void relaxTowardMean(const plb::Box3D& box, plb::BlockLattice3D<double, Descriptor>& lattice) {
        const bool fresh = !(box.x0 == meanBox_.x0 && box.x1 == meanBox_.x1 && box.y0 == meanBox_.y0 &&
                             box.y1 == meanBox_.y1 && box.z0 == meanBox_.z0 && box.z1 == meanBox_.z1) ||
                           mean_.empty() || *epoch_ != seenEpoch_;
        if (fresh) {
            meanBox_ = box;
            seenEpoch_ = *epoch_;
            mean_.assign(static_cast<std::size_t>(box.nCells() * D::q), 0.0);
        }
        const plb::Dot3D l = lattice.getLocation();
        std::size_t i = 0;
        for (plb::plint x = box.x0; x <= box.x1; ++x)
            for (plb::plint y = box.y0; y <= box.y1; ++y)
                for (plb::plint z = box.z0; z <= box.z1; ++z, i += D::q) {
                    plb::Cell<double, Descriptor>& cell = lattice.get(x, y, z);
                    double* mean = &mean_[i];
                    if (fresh) {
                        for (plb::plint a = 0; a < D::q; ++a) mean[a] = cell[a];
                        continue;
                    }
                    const double sigma = strengthAt({x + l.x, y + l.y, z + l.z});
                    for (plb::plint a = 0; a < D::q; ++a) {
                        mean[a] += rate_ * (cell[a] - mean[a]);
                        cell[a] -= sigma * (cell[a] - mean[a]);
                    }
                }
    }

    double strengthAt(const std::array<plb::plint, 3>& p) const {
        const plb::plint lo[3] = {domain_.x0, domain_.y0, domain_.z0};
        const plb::plint hi[3] = {domain_.x1, domain_.y1, domain_.z1};
        double sigma = 0.0;
        for (int axis = 0; axis < 3; ++axis)
            for (int side = 0; side < 2; ++side) {
                const int width = widths_[static_cast<std::size_t>(2 * axis + side)];
                if (width <= 0) continue;
                const auto d = static_cast<double>(side == 0 ? p[axis] - lo[axis] : hi[axis] - p[axis]);
                if (d >= width) continue;
                const double s = 1.0 - d / width;
                sigma = std::max(sigma, strength_ * s * s);
            }
        return sigma;
    }

    plb::Box3D domain_;
    std::array<int, 6> widths_;
    double strength_;
    double rate_;  // 1 / memory in steps; 0: relax toward the free stream's equilibrium
    std::array<double, D::q> equilibrium_{};
    plb::Box3D meanBox_;
    std::vector<double> mean_;  // running mean of the populations over meanBox_, D::q per node
    std::shared_ptr<const long> epoch_;
    long seenEpoch_ = -1;
};

}  // namespace detail
}  // namespace pibm
