// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/core/BlowUpWatch.h"

#include <cmath>
#include <cstdio>

#include "palabos-ibm/fluid/Fluid.h"
#include "palabos-ibm/scene/Scene.h"
#include "palabos-ibm/scene/SceneSchema.h"

namespace pibm {
namespace {

std::string number(double v) {
    char text[64];
    std::snprintf(text, sizeof text, "%.6g", v);
    return text;
}

}  // namespace

Divergence::Divergence(std::string quantity, double value, long step, std::string where, std::string limit)
    : std::runtime_error("the run diverged at step " + std::to_string(step) + ": " + quantity + " = " +
                         number(value) + " at " + where + " (limit: " + limit + ")"),
      quantity_(std::move(quantity)),
      value_(value),
      step_(step),
      where_(std::move(where)),
      limit_(std::move(limit)) {}

std::string nodeText(const std::array<long, 3>& node) {
    return "cell (" + std::to_string(node[0]) + ", " + std::to_string(node[1]) + ", " +
           std::to_string(node[2]) + ")";
}

void declareWatch(SceneSchema& schema) {
    schema.integer("watch.every").atLeast(1).byDefault("50").describe("steps between blow-up checks");
    schema.real("watch.maxMach")
        .greaterThan(0)
        .byDefault("0.5")
        .describe("largest lattice Mach before stopping");
    schema.real("watch.densityBand")
        .inRange(0.0, 1.0)
        .byDefault("0.3")
        .describe("allowed |rho - 1|, lattice");
    schema.real("watch.maxStrain")
        .greaterThan(0)
        .byDefault("3")
        .describe(
            "largest strain |T - T0| / T0 of a sheet or filament before stopping (T = |dX/ds|^2; 3: "
            "its length doubled)");
    schema.real("watch.maxSpacing")
        .greaterThan(0)
        .byDefault("1")
        .describe(
            "largest distance between neighbouring points of a structure, lattice spacings, before "
            "stopping (beyond one the fluid leaks between the markers)");
}

WatchLimits watchFromScene(const Scene& scene) {
    WatchLimits limits;
    limits.every = scene.integer("watch.every");
    limits.maxMach = scene.real("watch.maxMach");
    limits.densityBand = scene.real("watch.densityBand");
    limits.maxStrain = scene.real("watch.maxStrain");
    limits.maxSpacing = scene.real("watch.maxSpacing");
    return limits;
}

void checkFluidHealth(const FluidHealth& health, long step, const WatchLimits& limits) {
    if (!health.finite) {
        throw Divergence("fluid density or velocity", NAN, step, nodeText(health.nonFiniteAt),
                         "finite values");
    }
    const double mach = health.maxSpeed * std::sqrt(3.0);
    if (mach > limits.maxMach) {
        throw Divergence("lattice Mach", mach, step, nodeText(health.maxSpeedAt),
                         "watch.maxMach = " + number(limits.maxMach));
    }
    if (health.minDensity < 1.0 - limits.densityBand) {
        throw Divergence("lattice density", health.minDensity, step, nodeText(health.minDensityAt),
                         ">= 1 - watch.densityBand = " + number(1.0 - limits.densityBand));
    }
    if (health.maxDensity > 1.0 + limits.densityBand) {
        throw Divergence("lattice density", health.maxDensity, step, nodeText(health.maxDensityAt),
                         "<= 1 + watch.densityBand = " + number(1.0 + limits.densityBand));
    }
}

}  // namespace pibm
