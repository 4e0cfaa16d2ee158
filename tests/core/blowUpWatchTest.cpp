// SPDX-License-Identifier: AGPL-3.0-or-later
// The blow-up watch (core/BlowUpWatch.h): checkFluidHealth stops a run with the quantity, value, step and
// cell of the first bound broken, and lets through a fluid just inside every bound; the limits read from a
// scene; the node text. The bounds are strict: a value 1e-9 (relative) beyond a bound throws, one 1e-9
// inside does not.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "CoreTestSupport.h"
#include "palabos-ibm/fluid/Fluid.h"

namespace pibm {
namespace {

constexpr double kSlack = 1e-9;  // relative distance from a bound

FluidHealth healthy() {
    FluidHealth h;
    h.maxSpeed = 0.01;
    h.maxSpeedAt = {1, 2, 3};
    h.minDensity = 0.99;
    h.minDensityAt = {4, 5, 6};
    h.maxDensity = 1.01;
    h.maxDensityAt = {7, 8, 9};
    return h;
}

// The Divergence that checkFluidHealth throws; a test failure when it throws none.
Divergence divergenceOf(const FluidHealth& h, long step, const WatchLimits& limits) {
    try {
        checkFluidHealth(h, step, limits);
    } catch (const Divergence& d) {
        return d;
    }
    ADD_FAILURE() << "no Divergence";
    return Divergence("", 0.0, 0, "", "");
}

// Checks: a non-finite node is reported first (even with the Mach and density bounds broken too), as NaN at
// that node, with the limit "finite values", and the message says all of it.
TEST(BlowUpWatch, NonFiniteNode) {
    FluidHealth h = healthy();
    h.finite = false;
    h.nonFiniteAt = {3, 14, 15};
    h.maxSpeed = 10.0;
    h.minDensity = 0.1;
    const Divergence d = divergenceOf(h, 120, WatchLimits{});
    EXPECT_EQ(d.quantity(), "fluid density or velocity");
    EXPECT_TRUE(std::isnan(d.value()));
    EXPECT_EQ(d.step(), 120);
    EXPECT_EQ(d.where(), "cell (3, 14, 15)");
    EXPECT_EQ(d.limit(), "finite values");
    EXPECT_STREQ(
        d.what(),
        "the run diverged at step 120: fluid density or velocity = nan at cell (3, 14, 15) (limit: finite "
        "values)");
}

// Checks: the lattice Mach |u| sqrt(3) against watch.maxMach, on both sides of the bound, for the default
// 0.5 and a tighter 0.2; the diagnosis names the Mach number, the fastest node and the bound.
TEST(BlowUpWatch, MachBound) {
    for (const double bound : {0.5, 0.2}) {
        WatchLimits limits;
        limits.maxMach = bound;
        FluidHealth h = healthy();
        h.maxSpeed = bound / std::sqrt(3.0) * (1.0 - kSlack);
        EXPECT_NO_THROW(checkFluidHealth(h, 50, limits)) << "Mach just below " << bound;
        h.maxSpeed = bound / std::sqrt(3.0) * (1.0 + kSlack);
        const Divergence d = divergenceOf(h, 50, limits);
        EXPECT_EQ(d.quantity(), "lattice Mach");
        EXPECT_NEAR(d.value(), bound, 1e-6 * bound);
        EXPECT_GT(d.value(), bound);
        EXPECT_EQ(d.step(), 50);
        EXPECT_EQ(d.where(), "cell (1, 2, 3)");
        EXPECT_EQ(d.limit(), "watch.maxMach = " + std::string(bound == 0.5 ? "0.5" : "0.2"));
    }
}

// Checks: the density band 1 +- watch.densityBand, below and above, on both sides of each edge, for the
// default 0.3 and a narrower 0.05; the diagnosis names the density, its node and the edge broken.
TEST(BlowUpWatch, DensityBand) {
    for (const double band : {0.3, 0.05}) {
        WatchLimits limits;
        limits.densityBand = band;
        const std::string low = band == 0.3 ? "0.7" : "0.95";
        const std::string high = band == 0.3 ? "1.3" : "1.05";
        FluidHealth h = healthy();
        h.minDensity = (1.0 - band) * (1.0 + kSlack);
        h.maxDensity = (1.0 + band) * (1.0 - kSlack);
        EXPECT_NO_THROW(checkFluidHealth(h, 7, limits)) << "density just inside 1 +- " << band;

        FluidHealth below = h;
        below.minDensity = (1.0 - band) * (1.0 - kSlack);
        const Divergence dl = divergenceOf(below, 7, limits);
        EXPECT_EQ(dl.quantity(), "lattice density");
        EXPECT_DOUBLE_EQ(dl.value(), below.minDensity);
        EXPECT_EQ(dl.step(), 7);
        EXPECT_EQ(dl.where(), "cell (4, 5, 6)");
        EXPECT_EQ(dl.limit(), ">= 1 - watch.densityBand = " + low);

        FluidHealth above = h;
        above.maxDensity = (1.0 + band) * (1.0 + kSlack);
        const Divergence dh = divergenceOf(above, 8, limits);
        EXPECT_EQ(dh.quantity(), "lattice density");
        EXPECT_DOUBLE_EQ(dh.value(), above.maxDensity);
        EXPECT_EQ(dh.step(), 8);
        EXPECT_EQ(dh.where(), "cell (7, 8, 9)");
        EXPECT_EQ(dh.limit(), "<= 1 + watch.densityBand = " + high);
    }
}

// Checks: with several bounds broken the first in the order NaN, Mach, low density, high density is
// reported.
TEST(BlowUpWatch, ReportsTheFirstBoundBroken) {
    FluidHealth h = healthy();
    h.maxSpeed = 1.0;
    h.minDensity = 0.1;
    h.maxDensity = 2.0;
    EXPECT_EQ(divergenceOf(h, 1, WatchLimits{}).quantity(), "lattice Mach");
    h.maxSpeed = 0.01;
    EXPECT_EQ(divergenceOf(h, 1, WatchLimits{}).where(), "cell (4, 5, 6)");
}

// Checks: the limits' defaults (a check every 50 steps, Mach 0.5, density band 0.3, strain 3, points at most
// one lattice spacing apart), the keys that set them, and the bounds the schema puts on them.
TEST(BlowUpWatch, LimitsFromTheScene) {
    const WatchLimits defaults = watchFromScene(test::runScene());
    EXPECT_EQ(defaults.every, 50);
    EXPECT_EQ(defaults.maxMach, 0.5);
    EXPECT_EQ(defaults.densityBand, 0.3);
    EXPECT_EQ(defaults.maxStrain, 3.0);
    EXPECT_EQ(defaults.maxSpacing, 1.0);
    const WatchLimits set = watchFromScene(test::runScene({{"watch.every", "10"},
                                                           {"watch.maxMach", "0.25"},
                                                           {"watch.densityBand", "0.05"},
                                                           {"watch.maxStrain", "0.5"},
                                                           {"watch.maxSpacing", "1.5"}}));
    EXPECT_EQ(set.every, 10);
    EXPECT_EQ(set.maxMach, 0.25);
    EXPECT_EQ(set.densityBand, 0.05);
    EXPECT_EQ(set.maxStrain, 0.5);
    EXPECT_EQ(set.maxSpacing, 1.5);
    for (const auto& [key, value] :
         std::vector<std::pair<std::string, std::string>>{{"watch.every", "0"},
                                                          {"watch.maxMach", "0"},
                                                          {"watch.densityBand", "1.5"},
                                                          {"watch.densityBand", "-0.1"},
                                                          {"watch.maxStrain", "0"},
                                                          {"watch.maxSpacing", "0"}}) {
        const SceneError error = test::sceneErrorOf([&] { test::runScene({{key, value}}); });
        EXPECT_EQ(error.key(), key) << error.what();
    }
}

// Checks: "cell (x, y, z)", also for negative and large indices.
TEST(BlowUpWatch, NodeText) {
    EXPECT_EQ(nodeText({12, 4, 7}), "cell (12, 4, 7)");
    EXPECT_EQ(nodeText({-1, 0, 1234567}), "cell (-1, 0, 1234567)");
}

}  // namespace
}  // namespace pibm
