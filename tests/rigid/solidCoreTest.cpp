// SPDX-License-Identifier: AGPL-3.0-or-later
// The solid core of a rigid body at rest (palabos-ibm/rigid/SolidCore.h).
//  - Selection: a core node is inside the surface and outside every marker's kernel support, and every
//    such node is in the core. The support is taken from the kernel itself (the product of the three
//    1D weights is zero), not from the selection's own distance test; periodic images count.
//  - Momentum: in a fully periodic box collide-and-stream conserves the total momentum, so over one step
//    with the core the fluid's momentum must fall by exactly the force the core reports (to round-off:
//    1e-12 of the force), on 1 and 2 ranks. After the reset each core node is at rest (|j| < 1e-15) and
//    keeps its density (mass conserved to 1e-13).
#include <gtest/gtest.h>

#include <cmath>

#include "palabos-ibm/fluid/PalabosFluid.h"
#include "palabos-ibm/ibm/DeltaKernel.h"
#include "palabos-ibm/rigid/RigidBody.h"
#include "palabos-ibm/rigid/SolidCore.h"

namespace pibm {
namespace {

// Density, momentum and, for a node list, the largest |j| on it (Palabos reduction: any rank count).
class LatticeMoments final
    : public plb::ReductiveBoxProcessingFunctional3D_L<double, plb::descriptors::D3Q19Descriptor> {
public:
    explicit LatticeMoments(std::vector<NodeIndex> nodes = {}) : nodes_(std::move(nodes)) {
        mass_ = getStatistics().subscribeSum();
        for (auto& id : momentum_) id = getStatistics().subscribeSum();
        coreSpeed_ = getStatistics().subscribeMax();
    }
    void process(plb::Box3D domain,
                 plb::BlockLattice3D<double, plb::descriptors::D3Q19Descriptor>& lattice) override {
        const plb::Dot3D l = lattice.getLocation();
        for (plb::plint x = domain.x0; x <= domain.x1; ++x)
            for (plb::plint y = domain.y0; y <= domain.y1; ++y)
                for (plb::plint z = domain.z0; z <= domain.z1; ++z) {
                    const auto& cell = lattice.get(x, y, z);
                    double rhoBar = 0.0;
                    plb::Array<double, 3> j;
                    cell.getDynamics().computeRhoBarJ(cell, rhoBar, j);
                    getStatistics().gatherSum(mass_,
                                              plb::descriptors::D3Q19Descriptor<double>::fullRho(rhoBar));
                    for (int a = 0; a < 3; ++a) getStatistics().gatherSum(momentum_[a], j[a]);
                    for (const NodeIndex& n : nodes_)
                        if (n[0] == x + l.x && n[1] == y + l.y && n[2] == z + l.z)
                            getStatistics().gatherMax(coreSpeed_, std::sqrt(plb::normSqr(j)));
                }
    }
    LatticeMoments* clone() const override { return new LatticeMoments(*this); }
    void getTypeOfModification(std::vector<plb::modif::ModifT>& modified) const override {
        modified[0] = plb::modif::nothing;
    }
    double mass() const { return getStatistics().getSum(mass_); }
    Vec3 momentum() const {
        return {getStatistics().getSum(momentum_[0]), getStatistics().getSum(momentum_[1]),
                getStatistics().getSum(momentum_[2])};
    }
    double coreSpeed() const { return getStatistics().getMax(coreSpeed_); }

private:
    std::vector<NodeIndex> nodes_;
    plb::plint mass_ = 0, coreSpeed_ = 0;
    std::array<plb::plint, 3> momentum_{0, 0, 0};
};

LatticeMoments measure(PalabosFluid<plb::descriptors::D3Q19Descriptor>& fluid,
                       const std::vector<NodeIndex>& nodes = {}) {
    LatticeMoments moments(nodes);
    plb::applyProcessingFunctional(moments, fluid.domain(), fluid.lattice());
    return moments;
}

TEST(SolidCoreNodes, OutsideEveryKernelSupportAndComplete) {
    const DeltaKernel kernel(KernelKind::Peskin4);
    const Vec3 c{12.3, 11.7, 0.0};
    const double radius = 6.4;
    RigidBody ring("cylinder", cylinderSurface(radius, 4.0, 1.0), {c[0], c[1], 1.5}, PrescribedMotion{});
    const std::vector<Marker> markers = markersAt({ring}, 0.0);
    const InsideTest inside = [&](double x, double y, double) {
        return std::hypot(x - c[0], y - c[1]) < radius;
    };
    const plb::Box3D box(0, 24, 0, 24, 0, 3);
    const std::vector<NodeIndex> core = solidCoreNodes(inside, markers, kernel.halfWidth(), box, {0, 0, 4});
    ASSERT_GT(core.size(), 4u * 40u);  // about pi (6.4 - 2.4)^2 = 50 nodes per layer
    std::size_t expected = 0;
    for (plb::plint z = 0; z <= 3; ++z)
        for (plb::plint y = 0; y <= 24; ++y)
            for (plb::plint x = 0; x <= 24; ++x) {
                if (!inside(x, y, z)) continue;
                double weight = 0.0;  // the kernel weight of the nearest images (z periodic over 4)
                for (const Marker& m : markers)
                    for (int image = -1; image <= 1; ++image)
                        weight += kernel(x - m.position[0]) * kernel(y - m.position[1]) *
                                  kernel(z - m.position[2] + 4.0 * image);
                const bool inCore = std::find(core.begin(), core.end(), NodeIndex{x, y, z}) != core.end();
                EXPECT_EQ(inCore, weight == 0.0) << "node " << x << " " << y << " " << z;
                expected += weight == 0.0 ? 1 : 0;
            }
    EXPECT_EQ(core.size(), expected);
}

TEST(SolidCore, TakesExactlyTheMomentumItReports) {
    FluidModel model;
    model.lattice = LatticeKind::D3Q19;
    model.omega = 1.0 / 0.8;
    model.forced = false;
    const plb::plint n = 16;
    std::unique_ptr<Fluid> made = makeFluid(model, n, n, n);
    auto& fluid = dynamic_cast<PalabosFluid<plb::descriptors::D3Q19Descriptor>&>(*made);
    fluid.setBoundaries(DomainBoundaries{});
    const double twoPi = 2.0 * 3.14159265358979323846;
    fluid.initialize([&](plb::plint x, plb::plint y, plb::plint z, double& rho, Vec3& u) {
        rho = 1.0 + 0.01 * std::sin(twoPi * static_cast<double>(z) / n);
        u = {0.05 + 0.02 * std::sin(twoPi * static_cast<double>(y) / n), 0.01,
             0.01 * std::cos(twoPi * static_cast<double>(x) / n)};
    });
    const InsideTest inside = [](double x, double y, double z) {
        return std::hypot(std::hypot(x - 7.5, y - 8.0), z - 8.5) < 3.2;
    };
    std::vector<NodeIndex> nodes = solidCoreNodes(inside, {}, 2.0, fluid.domain(), {0, 0, 0});
    ASSERT_GT(nodes.size(), 100u);  // 4/3 pi 3.2^3 = 137
    const std::vector<NodeIndex> list = nodes;
    const std::unique_ptr<SolidCore> core = makeSolidCore(fluid, std::move(nodes));
    for (int step = 0; step < 20; ++step) {
        fluid.collideAndStream();
        const LatticeMoments before = measure(fluid);
        const Vec3 force = core->apply();
        const LatticeMoments after = measure(fluid, list);
        const double size = std::hypot(std::hypot(force[0], force[1]), force[2]);
        ASSERT_GT(size, 1e-4) << "step " << step;  // the core does stop a flow of 0.05
        for (int a = 0; a < 3; ++a)
            EXPECT_NEAR(before.momentum()[a] - after.momentum()[a], force[a], 1e-12 * size)
                << "step " << step;
        EXPECT_NEAR(after.mass(), before.mass(), 1e-13 * before.mass());
        EXPECT_LT(after.coreSpeed(), 1e-15);
    }
}

}  // namespace
}  // namespace pibm
