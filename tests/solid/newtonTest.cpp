// SPDX-License-Identifier: AGPL-3.0-or-later
// The implicit step's nonlinear solve (docs/solid.md, "Newton"): the extrapolated first guess and the
// Anderson-accelerated chord Newton on a kept factorisation must reach the same state as a Newton that
// refactorises at every step, within what the tolerance allows, and with fewer factorisations; CHOLMOD and
// Eigen's LDLT must agree; a checkpoint taken mid-run must continue bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "palabos-ibm/io/StateArchive.h"
#include "palabos-ibm/solid/SolidSolver.h"

namespace pibm {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The flag's sheet (Huang & Sung 2010's phi* = 1000, zeta* = 1e-4, rho* = 1, theta = 0.6, leading edge
// pinned) at 17 x 17 points, under a drag and a lift wave travelling down the chord (period 4 L/U).
SolidSolver flagSheet(TimeIntegration integration) {
    SolidParameters p;
    p.density = 1.25;
    p.elastic = {1000.0, 1000.0, 1000.0, 1e-4, 1e-4, 1e-4};
    p.edges.iMin = EdgeCondition::Fixed;
    integration.theta = 0.6;
    integration.newtonTolerance = 1e-9;
    return SolidSolver(LagrangianGrid::flatSheet(17, 17, 1.0 / 16, Eigen::Vector3d::Zero(),
                                                 Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ()),
                       p, integration);
}

// Returns the largest |lift| of the trailing edge's middle point on the way.
double advance(SolidSolver& s, int steps, double dt) {
    double tip = 0.0;
    Points load = Points::Zero(3, s.pointCount());
    for (int n = 0; n < steps; ++n) {
        const double t = s.time();
        for (int k = 0; k < s.pointCount(); ++k) {
            const double x = s.grid().reference()(0, k);
            load(0, k) = 0.3 * std::min(1.0, t);
            load(1, k) = 0.5 * std::min(1.0, t) * x * std::sin(2.0 * kPi * (t / 4.0 - x));
        }
        s.setExternalForce(load);
        s.step(dt);
        tip = std::max(tip, std::abs(s.positions()(1, s.grid().index(16, 8))));
    }
    return tip;
}

double maxDifference(const SolidSolver& a, const SolidSolver& b) {
    return (a.positions() - b.positions()).cwiseAbs().maxCoeff();
}

constexpr double kDt = 0.01;
constexpr int kSteps = 300;  // 3 L/U: the sheet turns by tens of degrees

TEST(SolidNewton, AcceleratedChordMatchesAFreshNewtonEveryStep) {
    TimeIntegration fresh;
    fresh.andersonDepth = 0;
    fresh.refreshAfter = 1;  // a new matrix at (nearly) every step: Newton's own convergence
    SolidSolver reference = flagSheet(fresh);
    SolidSolver accelerated = flagSheet(TimeIntegration{});
    advance(reference, kSteps, kDt);
    const double tipLift = advance(accelerated, kSteps, kDt);
    // Both stop each step at max |dX| <= 1e-9 ds: over 300 steps the states may drift apart by at most the
    // steps' tolerances added up, 3e-7 ds (measured 4.6e-8 ds).
    EXPECT_LT(maxDifference(reference, accelerated), 3e-7 * reference.grid().spacing());
    std::printf("max tip lift %.4f L; factorisations %ld / %ld, iterations %ld / %ld; difference %.3g ds\n",
                tipLift, accelerated.factorizations(), reference.factorizations(),
                accelerated.totalNewtonIterations(), reference.totalNewtonIterations(),
                maxDifference(reference, accelerated) / reference.grid().spacing());
    EXPECT_GT(tipLift, 0.05);  // the sheet moved: the comparison is not of two resting sheets
    // Measured: 31 factorisations and 2056 iterations in 300 steps, against 488 and 793 with a fresh matrix.
    EXPECT_LT(accelerated.factorizations(), reference.factorizations() / 5);
    EXPECT_LT(accelerated.totalNewtonIterations(), 2400L);
}

TEST(SolidNewton, CholmodAndLdltAgree) {
    TimeIntegration ldlt;
    ldlt.linearSolver = LinearSolverKind::Ldlt;
    SolidSolver a = flagSheet(TimeIntegration{});
    SolidSolver b = flagSheet(ldlt);
    advance(a, 100, kDt);
    advance(b, 100, kDt);
    EXPECT_LT(maxDifference(a, b), 1e-8 * a.grid().spacing());
}

TEST(SolidNewton, CheckpointContinuesBitForBit) {
    SolidSolver a = flagSheet(TimeIntegration{});
    advance(a, 120, kDt);
    const std::string path = ::testing::TempDir() + "solidNewtonCheckpoint.bin";
    StateWriter out;
    a.save(out, "sheet");
    out.save(path);
    SolidSolver b = flagSheet(TimeIntegration{});
    StateReader in(path);
    b.load(in, "sheet");
    in.finish();
    std::remove(path.c_str());
    advance(a, 60, kDt);
    advance(b, 60, kDt);
    EXPECT_EQ(maxDifference(a, b), 0.0);
    EXPECT_EQ(a.totalNewtonIterations(), b.totalNewtonIterations());
    EXPECT_EQ(a.factorizations(), b.factorizations());
}

}  // namespace
}  // namespace pibm
