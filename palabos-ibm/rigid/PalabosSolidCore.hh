// SPDX-License-Identifier: AGPL-3.0-or-later
// The solid core's lattice side for one descriptor: a data processor over the core's bounding box that
// resets the core nodes (NodeAccess::resetToEquilibrium). Included only by SolidCoreDescriptors.cpp.
#pragma once

#include <memory>
#include <vector>

#include "palabos-ibm/fluid/PalabosFluid.h"
#include "palabos-ibm/ibm/NodeAccess.h"
#include "palabos-ibm/rigid/SolidCore.h"

namespace pibm {
namespace detail {

// blocks: lattice. Each block resets the core nodes in its bulk (so every node exactly once).
template <template <typename U> class Descriptor>
class CoreResetFunctional final : public plb::BoxProcessingFunctional3D {
public:
    CoreResetFunctional(std::shared_ptr<const std::vector<NodeIndex>> nodes,
                        std::shared_ptr<std::vector<double>> removed)
        : nodes_(std::move(nodes)), removed_(std::move(removed)) {}
    void processGenericBlocks(plb::Box3D domain, std::vector<plb::AtomicBlock3D*> blocks) override {
        NodeAccess<Descriptor> access(dynamic_cast<plb::BlockLattice3D<double, Descriptor>&>(*blocks[0]));
        const plb::Dot3D l = blocks[0]->getLocation();
        const plb::Box3D bulk = domain.shift(l.x, l.y, l.z);
        for (std::size_t i = 0; i < nodes_->size(); ++i) {
            const NodeIndex& n = (*nodes_)[i];
            if (!plb::contained(n[0], n[1], n[2], bulk)) continue;
            const Vec3 m = access.resetToEquilibrium(n[0], n[1], n[2], {0.0, 0.0, 0.0});
            for (int a = 0; a < 3; ++a) (*removed_)[3 * i + static_cast<std::size_t>(a)] = m[a];
        }
    }
    CoreResetFunctional* clone() const override { return new CoreResetFunctional(*this); }
    void getTypeOfModification(std::vector<plb::modif::ModifT>& modified) const override {
        modified[0] = plb::modif::staticVariables;  // the envelopes collide too
    }

private:
    std::shared_ptr<const std::vector<NodeIndex>> nodes_;
    std::shared_ptr<std::vector<double>> removed_;
};

}  // namespace detail

template <template <typename U> class Descriptor>
class PalabosSolidCore final : public SolidCore {
public:
    PalabosSolidCore(PalabosFluid<Descriptor>& fluid, std::vector<NodeIndex> nodes)
        : SolidCore(std::move(nodes)), fluid_(fluid) {
        for (const NodeIndex& n : this->nodes()) {
            if (bounds_.x1 < bounds_.x0) {
                bounds_ = plb::Box3D(n[0], n[0], n[1], n[1], n[2], n[2]);
                continue;
            }
            bounds_ =
                plb::Box3D(std::min<plb::plint>(bounds_.x0, n[0]), std::max<plb::plint>(bounds_.x1, n[0]),
                           std::min<plb::plint>(bounds_.y0, n[1]), std::max<plb::plint>(bounds_.y1, n[1]),
                           std::min<plb::plint>(bounds_.z0, n[2]), std::max<plb::plint>(bounds_.z1, n[2]));
        }
    }

protected:
    void reset(const std::shared_ptr<std::vector<double>>& removed) override {
        if (nodeCount() == 0) return;
        plb::applyProcessingFunctional(new detail::CoreResetFunctional<Descriptor>(sharedNodes(), removed),
                                       bounds_, std::vector<plb::MultiBlock3D*>{&fluid_.lattice()});
    }

private:
    PalabosFluid<Descriptor>& fluid_;
    plb::Box3D bounds_{0, -1, 0, -1, 0, -1};
};

}  // namespace pibm
