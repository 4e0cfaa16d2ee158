// SPDX-License-Identifier: AGPL-3.0-or-later
// obstacleChannel: the demo scene of palabos-ibm. A channel with a uniform inflow, an outflow, and
// a bounce-back obstacle (cylinder, sphere or box); lengths in units of the obstacle size D, times in
// D/U. It proves the pipeline end to end: scene, units report, validation, assembled stages, progress
// line, HDF5/XDMF fields, CSV series, summary.json and the cost table.
//
//   obstacleChannel [scene.xml] [section.key=value ...] [--dry-run]
// --dry-run validates the scene and prints the units report and the assembled stages, writing nothing.
#include <mpi.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <string>

#include "palabos-ibm/core/BlowUpWatch.h"
#include "palabos-ibm/core/Checkpoint.h"
#include "palabos-ibm/core/CommandLine.h"
#include "palabos-ibm/core/RunContext.h"
#include "palabos-ibm/fluid/Fluid.h"
#include "palabos-ibm/fluid/SceneFluid.h"
#include "palabos-ibm/io/CsvSeries.h"
#include "palabos-ibm/io/FieldWriter.h"
#include "palabos-ibm/io/MainRank.h"
#include "palabos-ibm/scene/Scene.h"
#include "palabos-ibm/scene/SceneSchema.h"
#include "palabos-ibm/units/SceneUnits.h"

namespace {

using namespace pibm;

SceneSchema obstacleChannelSchema() {
    SceneSchema schema;
    declareUnits(schema, "8", "cells per obstacle size D");
    declareFluid(schema);
    declareWatch(schema);
    declareCheckpoint(schema);
    schema.vector3("domain.size").greaterThan(0).byDefault("12 4 4").describe("length, width, height in D");
    schema.choice("domain.lateral", {"noSlip", "freeSlip", "periodic", "velocity"}).byDefault("noSlip");
    schema.choice("obstacle.shape", {"cylinder", "sphere", "box"}).byDefault("cylinder");
    schema.vector3("obstacle.center").byDefault("3 2 2").describe("in D");
    schema.real("numerics.endTime").greaterThan(0).required().describe("in D/U");
    schema.string("output.dir").byDefault("results/obstacleChannel");
    schema.real("output.fieldsEvery")
        .atLeast(0)
        .byDefault("5")
        .describe("D/U between field outputs; 0: none");
    schema.real("output.diagnosticsEvery").greaterThan(0).byDefault("0.25").describe("D/U between samples");
    return schema;
}

// Inside test of the obstacle, lattice coordinates; radius 1/2 D.
InsideTest obstacleShape(const std::string& shape, const Vec3& c, double d) {
    const double r = 0.5 * d;
    if (shape == "sphere") {
        return [=](double x, double y, double z) {
            return (x - c[0]) * (x - c[0]) + (y - c[1]) * (y - c[1]) + (z - c[2]) * (z - c[2]) <= r * r;
        };
    }
    if (shape == "box") {
        return [=](double x, double y, double z) {
            return std::abs(x - c[0]) <= r && std::abs(y - c[1]) <= r && std::abs(z - c[2]) <= r;
        };
    }
    return [=](double x, double y, double) {
        return (x - c[0]) * (x - c[0]) + (y - c[1]) * (y - c[1]) <= r * r;
    };
}

long stepsFor(double time, const UnitConverter& units) {
    return std::max(1L, std::lround(time / units.dt()));
}

int run(int argc, char** argv) {
    const CommandLine commandLine = parseCommandLine(argc, argv, "obstacleChannel.xml");
    if (commandLine.helpRequested) {
        RunLog().info(usage("obstacleChannel"));
        return 0;
    }
    const bool dryRun = commandLine.dryRun;
    const SceneSchema schema = obstacleChannelSchema();
    RunContext context("obstacleChannel", Scene::load(commandLine.sceneFile, commandLine.overrides, schema));
    const Scene& scene = context.scene();

    // Everything is read and checked before the first write.
    const UnitConverter units = unitsFromScene(scene);
    const bool les = scene.boolean("fluid.les");
    const std::vector<std::string> warnings = validateUnits(scene, units, les);
    const double n = units.cellsPerLength();
    const auto size = scene.vector3("domain.size");
    const plb::plint nx = std::lround(size[0] * n), ny = std::lround(size[1] * n),
                     nz = std::lround(size[2] * n);
    for (const plb::plint cells : {nx, ny, nz}) {
        if (cells < 4) {
            throw scene.error("domain.size", "gives fewer than 4 cells along an axis at this resolution",
                              "at least 4 cells along each axis (size times numerics.resolution)");
        }
    }
    const auto centerD = scene.vector3("obstacle.center");
    const std::string shape = scene.string("obstacle.shape");
    for (int i = 0; i < 3; ++i) {
        if (shape == "cylinder" && i == 2) continue;  // spans the height
        if (centerD[i] - 0.5 < 0.0 || centerD[i] + 0.5 > size[i]) {
            throw scene.error(
                "obstacle.center",
                "puts the obstacle (size 1 D) outside the domain (domain.size = " + std::to_string(size[0]) +
                    " " + std::to_string(size[1]) + " " + std::to_string(size[2]) + ")",
                "a centre at least 0.5 D inside each face");
        }
    }
    const Vec3 center{centerD[0] * n, centerD[1] * n, centerD[2] * n};
    const FluidModel model = fluidModelFromScene(scene, units, /*forced=*/false);
    const long lastStep = stepsFor(scene.real("numerics.endTime"), units);
    const double fieldsEvery = scene.real("output.fieldsEvery");
    const long diagnosticsEvery = stepsFor(scene.real("output.diagnosticsEvery"), units);

    const std::string restart = context.restartCheckpoint();  // validated before anything is written
    if (!dryRun) context.openOutput();
    for (const std::string& w : warnings) context.log().warn(w);
    context.recordUnits(units);

    std::unique_ptr<Fluid> fluid = makeFluid(model, nx, ny, nz);
    const DomainBoundaries boundaries = DomainBoundaries::channel(
        parseFaceCondition(scene.string("domain.lateral")), units.latticeVelocity(), shape == "cylinder");
    fluid->setBoundaries(boundaries);
    int ranks = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &ranks);
    for (const std::string& w : boundaries.warnings(ranks)) context.log().warn(w);
    const InsideTest inside = obstacleShape(shape, center, n);
    fluid->addSolid(inside);
    fluid->initialize(1.0, {units.latticeVelocity(), 0.0, 0.0});
    long firstStep = 1;
    if (!restart.empty() && !dryRun) {
        fluid->load(restart + "/fluid.dat");
        firstStep = context.resume(restart, {"diagnostics.csv"});
    }
    context.summary()["domain_cells"] = Json(fluid->cellCount());
    context.summary()["obstacle_solid_nodes"] = Json(fluid->countSolidNodes(inside));

    // The stages this scene calls for, in order.
    StagePipeline& pipeline = context.pipeline();
    pipeline.add("collide-and-stream", model.describe(), [&](long) { fluid->collideAndStream(); });
    const WatchLimits watch = watchFromScene(scene);
    pipeline.add(
        "blow-up-watch", "NaN, Mach <= " + std::to_string(watch.maxMach).substr(0, 4) + ", density band",
        [&](long step) { checkFluidHealth(fluid->health(), step, watch); }, watch.every);
    std::unique_ptr<CsvSeries> series;
    if (!dryRun) {
        series = std::make_unique<CsvSeries>(
            context.outputPath("diagnostics.csv"), std::vector<std::string>{"t", "energy", "density"},
            restart.empty() ? CsvSeries::Mode::Create : CsvSeries::Mode::Continue);
    }
    double lastEnergy = 0.0;
    pipeline.add(
        "diagnostics", "mean energy and density -> diagnostics.csv",
        [&](long step) {
            lastEnergy = fluid->averageEnergy();
            if (series)
                series->append({static_cast<double>(step) * units.dt(), lastEnergy, fluid->averageDensity()});
        },
        diagnosticsEvery);
    std::unique_ptr<FieldWriter> fields;
    auto writeFields = [&](long step) {
        if (!fields) {
            fields = std::make_unique<FieldWriter>(context.outputDir(), "fields", units.dx(),
                                                   std::array<double, 3>{0.0, 0.0, 0.0});
        }
        FluidFields f = fluid->computeFields(units.fieldScales());
        fields->beginStep(step, static_cast<double>(step) * units.dt());
        fields->addVector("velocity", *f.velocity);
        fields->addScalar("pressure", *f.pressure);
        fields->addVector("vorticity", *f.vorticity);
        fields->endStep();
    };
    if (fieldsEvery > 0) {
        pipeline.add("fields-output", "HDF5 + XDMF: velocity, pressure, vorticity", writeFields,
                     stepsFor(fieldsEvery, units));
    }
    context.onDivergence(writeFields);
    context.enableCheckpoints(checkpointFromScene(scene), [&](const std::string& dir) {
        fluid->save(dir + "/fluid.dat");
        if (series) series->flush();
        onMainRankThenShare([&] { context.keepSeries(dir, {"diagnostics.csv"}); });
    });
    if (dryRun) {
        context.log().info(pipeline.listing());
        return 0;
    }

    context.runLoop(firstStep, lastStep, units.dt(), static_cast<double>(fluid->cellCount()));
    context.summary()["final_mean_energy"] = lastEnergy;
    context.finish();
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    return pibm::runShowCase(argc, argv, run);
}
