// SPDX-License-Identifier: AGPL-3.0-or-later
// swingingFilament: the solid solver alone (no fluid). Huang, Shin & Sung 2007 section 4.1: a filament
// of length L pinned at its top, under gravity (Fr = g L / U^2), released from rest at an angle from
// the vertical. Lengths in L, times in L/U. Linear theory (hanging chain, first mode) gives the period
// T = 4 pi / (j01 sqrt(Fr)), j01 = 2.404826: 1.6525 at Fr = 10; finite amplitude adds about 0.5 %.
//
//   swingingFilament [scene.xml] [section.key=value ...] [--dry-run]
// --dry-run validates the scene and prints the assembled stages, writing nothing.
// Output: free_end.csv (t, x, y of the free end), summary.json (period, free_end_amplitude, ...).
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "palabos-ibm/core/CommandLine.h"
#include "palabos-ibm/core/RunContext.h"
#include "palabos-ibm/io/CsvSeries.h"
#include "palabos-ibm/scene/Scene.h"
#include "palabos-ibm/scene/SceneSchema.h"
#include "palabos-ibm/solid/PeriodEstimate.h"
#include "palabos-ibm/solid/SolidScaling.h"
#include "palabos-ibm/solid/SolidSolver.h"

namespace {

using namespace pibm;

constexpr double kBesselJ0FirstZero = 2.404826;

SceneSchema swingingFilamentSchema() {
    SceneSchema schema;
    schema.real("solid.Fr").greaterThan(0).byDefault("10").describe("Froude number g L / U^2");
    schema.real("solid.bending").atLeast(0).byDefault("0").describe("zeta*, bending rigidity");
    schema.real("solid.tension").greaterThan(0).byDefault("1000").describe("phi*, stretching coefficient");
    schema.real("solid.density").greaterThan(0).byDefault("1").describe("rho* = drho / (rho_f L)");
    schema.choice("solid.scaling", {"structure", "fluid"})
        .byDefault("structure")
        .describe("phi*, zeta* by drho U^2 (L^2) (the paper's) or by rho_f U^2 L (L^3)");
    schema.integer("solid.points").atLeast(3).byDefault("51").describe("Lagrangian points along L");
    schema.real("solid.angle").inRange(-0.5, 0.5).byDefault("0.1").describe("release angle, in units of pi");
    schema.real("numerics.endTime").greaterThan(0).required().describe("in L/U");
    schema.real("numerics.timeStep").greaterThan(0).byDefault("0.002").describe("in L/U");
    schema.choice("numerics.scheme", {"implicit", "explicit"}).byDefault("implicit");
    schema.real("numerics.theta").inRange(0.5, 1.0).byDefault("0.5").describe("implicit: 1/2 midpoint, 1 BE");
    schema.choice("numerics.linearSolver", {"ldlt", "lu", "bicgstab"}).byDefault("ldlt");
    schema.string("output.dir").byDefault("results/swingingFilament");
    schema.real("output.probeEvery").greaterThan(0).byDefault("0.01").describe("L/U between samples");
    return schema;
}

int run(int argc, char** argv) {
    const CommandLine commandLine = parseCommandLine(argc, argv, "swingingFilament.xml");
    if (commandLine.helpRequested) {
        RunLog().info(usage("swingingFilament"));
        return 0;
    }
    const bool dryRun = commandLine.dryRun;
    const SceneSchema schema = swingingFilamentSchema();
    RunContext context("swingingFilament", Scene::load(commandLine.sceneFile, commandLine.overrides, schema));
    const Scene& scene = context.scene();

    // Everything is read and checked before the first write. Units: L = U = rho_f = 1.
    const double froude = scene.real("solid.Fr");
    const DimensionalSolid coefficients =
        dimensionalSolid(parseSolidScaling(scene.string("solid.scaling")), scene.real("solid.density"),
                         scene.real("solid.tension"), scene.real("solid.bending"), froude);
    const int points = static_cast<int>(scene.integer("solid.points"));
    const double angle = M_PI * scene.real("solid.angle");
    const double dt = scene.real("numerics.timeStep");
    SolidParameters parameters;
    parameters.density = coefficients.density;
    parameters.elastic.stretch1 = coefficients.tension;
    parameters.elastic.bend1 = coefficients.bending;
    parameters.gravity = Vec3(0.0, -coefficients.gravity, 0.0);
    parameters.edges.iMin = EdgeCondition::Fixed;  // pinned top, free bottom end
    TimeIntegration integration;
    integration.scheme =
        scene.string("numerics.scheme") == "explicit" ? TimeScheme::Explicit : TimeScheme::Implicit;
    integration.theta = scene.real("numerics.theta");
    integration.linearSolver = parseLinearSolverKind(scene.string("numerics.linearSolver"));
    SolidSolver solid(LagrangianGrid::filament(points, 1.0 / (points - 1), Vec3::Zero(),
                                               Vec3(std::sin(angle), -std::cos(angle), 0.0)),
                      parameters, integration);
    if (integration.scheme == TimeScheme::Explicit && dt > solid.explicitTimeStepLimit()) {
        throw scene.error("numerics.timeStep", "exceeds the explicit scheme's stability limit",
                          "at most " + std::to_string(solid.explicitTimeStepLimit()) +
                              " (ds sqrt(drho / 2 phi)), or numerics.scheme = implicit");
    }
    const long lastStep = std::max(1L, std::lround(scene.real("numerics.endTime") / dt));
    const long probeEvery = std::max(1L, std::lround(scene.real("output.probeEvery") / dt));

    if (!dryRun) context.openOutput();
    const double linearPeriod = 4.0 * M_PI / (kBesselJ0FirstZero * std::sqrt(froude));
    context.log().info("hanging chain, linear theory: period " + std::to_string(linearPeriod) + " L/U");

    StagePipeline& pipeline = context.pipeline();
    const std::string schemeText =
        integration.scheme == TimeScheme::Explicit
            ? std::string("explicit first order (symplectic Euler)")
            : "implicit theta = " + std::to_string(integration.theta).substr(0, 4) + ", Newton + " +
                  toString(integration.linearSolver);
    pipeline.add("solid-update", schemeText + ", " + std::to_string(points) + " points",
                 [&](long) { solid.step(dt); });
    std::unique_ptr<CsvSeries> series;
    if (!dryRun)
        series = std::make_unique<CsvSeries>(context.outputPath("free_end.csv"),
                                             std::vector<std::string>{"t", "x", "y"});
    std::vector<double> times, xs;
    double worstStretch = 0.0;
    pipeline.add(
        "probes", "free end -> free_end.csv, length",
        [&](long) {
            const Points& x = solid.positions();
            const Vec3 end = x.col(points - 1);
            times.push_back(solid.time());
            xs.push_back(end[0]);
            double length = 0.0;
            for (int k = 0; k + 1 < points; ++k) length += (x.col(k + 1) - x.col(k)).norm();
            worstStretch = std::max(worstStretch, std::abs(length - 1.0));
            if (series) series->append({solid.time(), end[0], end[1]});
        },
        probeEvery);
    if (dryRun) {
        context.log().info(pipeline.listing());
        return 0;
    }

    context.runLoop(1, lastStep, dt, static_cast<double>(points));
    const OscillationEstimate e = estimateOscillation(times, xs, 0.0);  // about the pivot's vertical
    context.summary()["period"] = e.period;
    context.summary()["free_end_amplitude"] = e.amplitude;
    context.summary()["period_linear_theory"] = linearPeriod;
    context.summary()["period_crossings"] = e.upCrossings + e.downCrossings;
    context.summary()["max_length_change"] = worstStretch;
    context.summary()["newton_iterations"] = solid.totalNewtonIterations();
    context.summary()["factorizations"] = solid.factorizations();
    context.log().info("period " + std::to_string(e.period) + " L/U (linear theory " +
                       std::to_string(linearPeriod) + "), free-end amplitude " + std::to_string(e.amplitude) +
                       " L");
    context.finish();
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    return pibm::runShowCase(argc, argv, run);
}
