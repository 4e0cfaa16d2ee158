// SPDX-License-Identifier: AGPL-3.0-or-later
// Properties of the time schemes on undamped free vibrations (no fluid, no physical damping):
//  - implicit midpoint (theta = 1/2): symplectic, |amplification| = 1 for a linear oscillator, so the
//    energy of a free vibration does not drift (tolerance 1 % over 10 periods, the brief) and
//    successive peaks keep their height;
//  - theta = 1 (backward Euler): amplification A = 1 / (1 - i w), w = omega dt, so the amplitude
//    decays by (1 + w^2)^(-P/2) per numerical period of P = 2 pi / atan(w) steps (the stated
//    numerical damping, SolidSolver.h): measured within 1 %.
#include <gtest/gtest.h>

#include <cmath>

#include "SolidTestSupport.h"

namespace {

using namespace pibm;
using namespace pibm::test;

constexpr double kOmega1 = kBeta1 * kBeta1;  // EI = m = L = 1: Euler-Bernoulli first mode, 3.5160

std::vector<double> positivePeaks(const std::vector<double>& y) {
    std::vector<double> peaks;
    for (std::size_t k = 1; k + 1 < y.size(); ++k)
        if (y[k] > 0.0 && y[k] >= y[k - 1] && y[k] > y[k + 1]) peaks.push_back(y[k]);
    return peaks;
}

TEST(TimeScheme, MidpointConservesEnergyOverTenPeriods) {
    SolidSolver s = makeCantilever(51, 1, 1.0, 1.0, 1000.0);
    setCantileverMode(s, 0.1);  // 10 % of L: geometrically nonlinear (stretching couples in)
    const double e0 = s.totalEnergy();
    ASSERT_GT(e0, 0.0);
    const double dt = 0.002, tEnd = 10.0 * 2.0 * M_PI / kOmega1;
    double worst = 0.0;
    while (s.time() < tEnd) {
        s.step(dt);
        worst = std::max(worst, std::abs(s.totalEnergy() - e0) / e0);
    }
    EXPECT_LT(worst, 0.01);
}

TEST(TimeScheme, MidpointHasNoNumericalDamping) {
    SolidSolver s = makeCantilever(51, 1, 1.0, 1.0, 1000.0);
    setCantileverMode(s, 0.01);
    std::vector<double> tip;
    const double dt = 0.05 / kOmega1;  // w = 0.05
    runTip(s, dt, 3.5 * 2.0 * M_PI / kOmega1, &tip);
    const std::vector<double> peaks = positivePeaks(tip);
    ASSERT_GE(peaks.size(), 3u);
    EXPECT_NEAR(peaks[2] / peaks[0], 1.0, 1e-3);
}

TEST(TimeScheme, BackwardEulerDampingMatchesItsAmplificationFactor) {
    TimeIntegration backwardEuler;
    backwardEuler.theta = 1.0;
    SolidSolver s = makeCantilever(51, 1, 1.0, 1.0, 1000.0, backwardEuler);
    setCantileverMode(s, 0.01);
    std::vector<double> tip;
    const double w = 0.05, dt = w / kOmega1;
    runTip(s, dt, 3.5 * 2.0 * M_PI / kOmega1, &tip);
    const std::vector<double> peaks = positivePeaks(tip);
    ASSERT_GE(peaks.size(), 3u);
    const double stepsPerPeriod = 2.0 * M_PI / std::atan(w);
    const double expected = std::pow(1.0 + w * w, -0.5 * stepsPerPeriod);  // 0.8545 per period
    EXPECT_NEAR(peaks[2] / peaks[1], expected, 0.01 * expected);
}

}  // namespace
