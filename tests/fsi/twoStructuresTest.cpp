// SPDX-License-Identifier: AGPL-3.0-or-later
// Several structures in one coupled scene, each with its own spec: two flags in a uniform
// stream, mirror images of each other about the plane y = y_c (leading edges pinned at y_c +- L/2, inclined
// +-0.1 pi). The fluid, the boundaries and the kernel are mirror-symmetric, so an exact two-structure
// coupling (one force partition per structure, its own markers, its own solver) must give mirror-image
// motion: y_A - y_c = -(y_B - y_c) and x_A = x_B for every point, up to round-off (summation order in the
// mirrored cells) and the solids' Newton tolerance (1e-12 ds here), asserted to 1e-9 L after 4 L/U of
// flapping. A mixed-up partition (one structure getting the other's forces, or both the sum) breaks the
// symmetry at O(1).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "SheetInFlow.h"
#include "palabos-ibm/fluid/Fluid.h"
#include "palabos-ibm/fsi/FsiCoupling.h"
#include "palabos-ibm/ibm/ImmersedBoundary.h"
#include "palabos-ibm/solid/SolidScaling.h"

namespace pibm {
namespace {

TEST(SeveralStructures, MirrorPairMovesAsMirrorImages) {
    const double n = 8.0, u = 0.05;
    const UnitConverter units = UnitConverter::fromReynolds(40.0, n, u);
    FluidModel model;
    model.omega = units.omega();
    model.forced = true;
    const auto nx = static_cast<plb::plint>(4 * n), ny = static_cast<plb::plint>(4 * n) + 1,
               nz = static_cast<plb::plint>(2 * n) + 1;
    auto fluid = makeFluid(model, nx, ny, nz);
    fluid->setBoundaries(DomainBoundaries::channel(FaceCondition::Velocity, u, false, FaceCondition::Pressure,
                                                   static_cast<int>(std::lround(0.5 * n))));
    fluid->initialize(1.0, {u, 0.0, 0.0});
    IbmParameters ibm;
    ibm.warmStart = false;
    auto ib = makeImmersedBoundary(*fluid, ibm);

    LatticeFrame frame;
    const double yc = 0.5 * static_cast<double>(ny - 1);
    frame.origin = {n, yc, 0.5 * static_cast<double>(nz - 1)};
    frame.cellsPerLength = n;
    frame.latticeVelocity = u;
    CouplingParameters coupling;
    coupling.releaseTime = 0.5;
    FsiCoupling fsi(*ib, frame, coupling);

    const DimensionalSolid solid = dimensionalSolid(SolidScaling::Fluid, 1.0, 1000.0, 1e-4, 0.0);
    auto flag = [&](const char* name, double side) {
        StructureSpec spec = test::pinnedSheetSpec(name, 9, side * 0.1 * M_PI, solid, 0.6);
        spec.origin = {0.0, side * 0.5, -0.5};
        // Each solid stops its Newton iterations on its own: the two differ by up to the tolerance per step,
        // which the flapping amplifies (1e-7 ds, the coupled default, leaves 4.5e-6 L after 4 L/U).
        spec.newtonTolerance = 1e-12;
        return spec;
    };
    FlexibleStructure& a = fsi.add(flag("upper", 1.0));
    FlexibleStructure& b = fsi.add(flag("lower", -1.0));
    ASSERT_EQ(fsi.markerCount(), a.pointCount() + b.pointCount());

    const long steps = std::lround(4.5 / frame.dtStar());  // 0.5 L/U held, 4 L/U free
    double moved = 0.0;
    for (long step = 1; step <= steps; ++step) {
        fluid->collideAndStream();
        fsi.placeMarkers();
        ib->applyForcing();
        fsi.updateStructures();
    }
    double worst = 0.0;
    const Eigen::Matrix3Xd& xa = a.positions();
    const Eigen::Matrix3Xd& xb = b.positions();
    for (int k = 0; k < a.pointCount(); ++k) {
        worst = std::max({worst, std::abs(xa(0, k) - xb(0, k)), std::abs(xa(1, k) + xb(1, k)),
                          std::abs(xa(2, k) - xb(2, k))});
        moved = std::max(moved, std::abs(xa(1, k) - (0.5 + (xa(0, k)) * std::tan(0.1 * M_PI))));
    }
    std::printf("mirror pair after 4 L/U: largest asymmetry %.3g L, largest deflection %.3g L\n", worst,
                moved);
    EXPECT_GT(moved, 0.01);  // the flags did move: the symmetry is not that of two resting sheets
    EXPECT_LT(worst, 1e-9);
}

}  // namespace
}  // namespace pibm
