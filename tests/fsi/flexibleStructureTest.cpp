// SPDX-License-Identifier: AGPL-3.0-or-later
// FlexibleStructure with the coupling's added-mass correction m_a (FsiCoupling.h), without a fluid: the
// correction must change how the structure steps, never the forces on it.
//
// - The weight is drho G whatever m_a. A filament pinned at its top and hanging along G under its own
//   weight, stepped to rest, stretches by the analytic delta = drho G L^2 / (4 phi): the tension
//   sigma = phi (|X_s|^2 - 1) ~ 2 phi e carries the weight below, drho G (L - s), so e(s) = drho G (L - s) /
//   (2 phi), integrated over s (e ~ 2e-4 here: the next order, 3e/2 relative, is below 1e-3). Tolerance 1 %.
//   Before the fix the solver weighed drho + m_a: 44 % more at m_a = 0.67 (the L/16 filament's).
// - Free fall normal to a free filament tends to a = G (vacuum, Newton), since the correction gives
//   m_a a_n back: (drho + m_a) a^{n+1} = drho G + m_a a^n has the fixed point a = G, reached with the ratio
//   m_a / (drho + m_a) per step. Tolerance 1e-9 after 60 steps (ratio 0.31^60 ~ 1e-30).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <array>
#include <cmath>

#include "palabos-ibm/fsi/FlexibleStructure.h"

namespace pibm {
namespace {

StructureSpec filament(std::array<double, 3> gravity) {
    StructureSpec spec;
    spec.name = "filament";
    spec.ni = 41;
    spec.spacing = 1.0 / 40.0;
    spec.e1 = {1.0, 0.0, 0.0};
    spec.density = 1.5;  // Huang, Shin & Sung 2007's rho*
    spec.tension = 1000.0;
    spec.gravity = gravity;
    spec.theta = 1.0;  // backward Euler: damps every mode, so that the filament comes to rest
    return spec;
}

class AddedMass : public ::testing::TestWithParam<double> {};

TEST_P(AddedMass, KeepsTheWeightOfAHangingFilament) {
    const double g = 0.5;  // Fr = 0.5, along the filament (gravity along the flow in the showCase)
    StructureSpec spec = filament({g, 0.0, 0.0});
    spec.edges.iMin = EdgeCondition::Fixed;
    FlexibleStructure structure(spec, GetParam());
    const Eigen::Matrix3Xd noFluid = Eigen::Matrix3Xd::Zero(3, structure.pointCount());
    for (int n = 0; n < 400; ++n) structure.step(0.25, noFluid);
    ASSERT_LT(structure.maxSpeed(), 1e-8) << "not at rest";
    const double extension = structure.positions()(0, spec.ni - 1) - 1.0;
    const double analytic = spec.density * g / (4.0 * spec.tension);
    EXPECT_NEAR(extension / analytic, 1.0, 0.01) << "extension " << extension << ", analytic " << analytic;
}

TEST_P(AddedMass, LetsAFreeFilamentFallAtGNormalToIt) {
    const double g = 0.5, dt = 0.002;
    const StructureSpec spec = filament({0.0, -g, 0.0});  // normal to the filament; no held point
    FlexibleStructure structure(spec, GetParam());
    const Eigen::Matrix3Xd noFluid = Eigen::Matrix3Xd::Zero(3, structure.pointCount());
    for (int n = 0; n < 60; ++n) structure.step(dt, noFluid);
    const Eigen::Matrix3Xd before = structure.velocities();
    structure.step(dt, noFluid);
    for (int k = 0; k < structure.pointCount(); ++k) {
        EXPECT_NEAR((structure.velocities()(1, k) - before(1, k)) / dt, -g, 1e-9 * g) << "point " << k;
        EXPECT_NEAR(structure.velocities()(0, k), 0.0, 1e-12) << "point " << k;
    }
}

// The diagnostics the blow-up watch reads, on the hanging filament at rest: the top edge carries the weight
// of everything below its midpoint, drho G (L - ds/2) = phi (T - 1), so maxStrain = drho G (L - ds/2) / phi
// and maxEdgeLength = ds sqrt(1 + maxStrain). Tolerance 1 % of the strain (the discrete tension at rest).
TEST(FlexibleStructure, StrainAndSpacingOfAHangingFilament) {
    const double g = 0.5;
    StructureSpec spec = filament({g, 0.0, 0.0});
    spec.edges.iMin = EdgeCondition::Fixed;
    FlexibleStructure structure(spec, 0.0);
    EXPECT_EQ(structure.maxStrain(), 0.0);
    EXPECT_NEAR(structure.maxEdgeLength(), spec.spacing, 1e-15);
    const Eigen::Matrix3Xd noFluid = Eigen::Matrix3Xd::Zero(3, structure.pointCount());
    for (int n = 0; n < 400; ++n) structure.step(0.25, noFluid);
    const double strain = spec.density * g * (1.0 - 0.5 * spec.spacing) / spec.tension;
    EXPECT_NEAR(structure.maxStrain() / strain, 1.0, 0.01) << structure.maxStrain() << " against " << strain;
    EXPECT_NEAR(structure.maxEdgeLength() / spec.spacing, std::sqrt(1.0 + structure.maxStrain()), 1e-12);
    EXPECT_GT(structure.maxEdgeLength(), spec.spacing * (1.0 + 0.49 * strain));
}

// 0: the plain staggered scheme; 0.67: the L/16 filament's m_a (4 dx / S per unit area, S = 3/8).
INSTANTIATE_TEST_SUITE_P(FlexibleStructure, AddedMass, ::testing::Values(0.0, 4.0 / (16.0 * 0.375)));

}  // namespace
}  // namespace pibm
