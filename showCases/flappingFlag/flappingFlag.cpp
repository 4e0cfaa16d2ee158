// SPDX-License-Identifier: AGPL-3.0-or-later
// flappingFlag: the paper's Case 1 (Huang & Sung 2010): a square flag of side L, leading edge pinned,
// inclined 0.1 pi from the streamwise (x, z) plane, in a uniform stream along x; two-way coupled by the
// immersed boundary (FsiCoupling.h). Lengths in L, times in L/U, the leading edge's midpoint at the origin.
// Domain "paper": [-L, 4L] x [-2L, 2L] x [-L, L]; "large": [-2L, 8L] x [-4L, 4L] x [-2L, 2L]. Inflow at
// x_min, outflow at x_max, the four lateral faces far-field velocity U.
//
//   flappingFlag [scene.xml] [section.key=value ...] [--dry-run]
// Output: trailing_edge.csv (t, x, y, z of the trailing-edge midpoint), forces.csv (t, C_D, C_L, C_Z),
// fields.xmf + fields_*.h5 (velocity, vorticity in U and U/L) with flag_*.vtk (the flag surface, same
// times, legacy VTK), summary.json: strouhal, amplitude (peak-to-peak / L), drag_mean, lift_amplitude,
// cycles_measured (null with fewer than two settled cycles), max_strain, stable.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "palabos-ibm/core/BlowUpWatch.h"
#include "palabos-ibm/core/CommandLine.h"
#include "palabos-ibm/core/RunContext.h"
#include "palabos-ibm/fluid/Fluid.h"
#include "palabos-ibm/fluid/SceneFluid.h"
#include "palabos-ibm/fsi/FlappingCycles.h"
#include "palabos-ibm/fsi/FsiCoupling.h"
#include "palabos-ibm/fsi/SurfaceVtk.h"
#include "palabos-ibm/ibm/ImmersedBoundary.h"
#include "palabos-ibm/ibm/SceneIbm.h"
#include "palabos-ibm/io/CsvSeries.h"
#include "palabos-ibm/io/FieldWriter.h"
#include "palabos-ibm/io/MainRank.h"
#include "palabos-ibm/scene/Scene.h"
#include "palabos-ibm/scene/SceneSchema.h"
#include "palabos-ibm/solid/SolidScaling.h"
#include "palabos-ibm/units/SceneUnits.h"

namespace {

using namespace pibm;
constexpr double pi = 3.14159265358979323846;

SceneSchema flappingFlagSchema() {
    SceneSchema schema;
    declareUnits(schema, "10", "cells per flag side L (the paper: 25)");
    declareFluid(schema, "D3Q27");
    declareIbm(schema);
    schema.real("flow.Fr").atLeast(0).byDefault("0").describe("Froude number g L / U^2 (gravity along -z)");
    schema.real("flag.massRatio").atLeast(0).byDefault("1").describe("rho* = drho / (rho_f L); 0: massless");
    schema.real("flag.tension").greaterThan(0).byDefault("1000").describe("phi* (the paper ran 100)");
    schema.real("flag.bending").atLeast(0).byDefault("1e-4").describe("zeta*");
    schema.real("flag.shear").atLeast(0).describe("phi*_12 (default: flag.tension)");
    schema.choice("flag.scaling", {"structure", "fluid"})
        .byDefault("structure")
        .describe("phi*, zeta* by drho U^2 (the paper's) or by rho_f U^2 L (needed at rho* = 0)");
    schema.real("flag.angle")
        .inRange(-0.5, 0.5)
        .byDefault("0.1")
        .describe("initial inclination, in units of pi");
    schema.real("flag.pointsPerCell")
        .greaterThan(0)
        .byDefault("2")
        .describe("Lagrangian points per dx (2: L/50 at L/25)");
    schema.real("flag.thickness").greaterThan(0).byDefault("1").describe("marker thickness, in dx");
    schema.choice("flag.scheme", {"implicit", "explicit"})
        .byDefault("implicit")
        .describe("solid time scheme");
    schema.choice("coupling.scheme", {"addedMass", "staggered"}).byDefault("addedMass");
    schema.real("coupling.addedMassFactor")
        .atLeast(0)
        .byDefault("4")
        .describe("multiplies m_a (FsiCoupling.h)");
    schema.real("coupling.releaseTime")
        .atLeast(0)
        .byDefault("1")
        .describe("L/U the flag is held while the flow develops");
    schema.choice("domain.size", {"paper", "large"}).byDefault("paper");
    schema.real("numerics.endTime").greaterThan(0).required().describe("in L/U");
    schema.real("numerics.settledFrom")
        .atLeast(0)
        .byDefault("0.4")
        .describe("cycles counted for t > settledFrom x endTime");
    schema.string("output.dir").byDefault("results/flappingFlag");
    schema.real("output.probeEvery").greaterThan(0).byDefault("0.02").describe("L/U between samples");
    schema.real("output.fieldsEvery")
        .atLeast(0)
        .byDefault("2")
        .describe("L/U between field outputs (0: none)");
    return schema;
}

long stepsFor(double time, const UnitConverter& units) {
    return std::max(1L, std::lround(time / units.dtStar()));
}

int run(int argc, char** argv) {
    const CommandLine commandLine = parseCommandLine(argc, argv, "flappingFlag.xml");
    if (commandLine.helpRequested) {
        RunLog().info(usage("flappingFlag"));
        return 0;
    }
    const bool dryRun = commandLine.dryRun;
    RunContext context("flappingFlag",
                       Scene::load(commandLine.sceneFile, commandLine.overrides, flappingFlagSchema()));
    const Scene& scene = context.scene();

    // Everything is read and checked before the first write.
    const UnitConverter units = unitsFromScene(scene);
    const std::vector<std::string> warnings = validateUnits(scene, units, scene.boolean("fluid.les"));
    const IbmParameters ibmParameters = ibmParametersFromScene(scene);
    const double n = units.cellsPerLength(), u = units.latticeVelocity();
    const bool large = scene.string("domain.size") == "large";
    const double back = large ? 2.0 : 1.0, front = large ? 8.0 : 4.0, side = large ? 4.0 : 2.0,
                 span = large ? 2.0 : 1.0;
    const auto nx = static_cast<plb::plint>(std::lround((back + front) * n)) + 1;
    const auto ny = static_cast<plb::plint>(std::lround(2.0 * side * n)) + 1;
    const auto nz = static_cast<plb::plint>(std::lround(2.0 * span * n)) + 1;
    if (n * back < ibmParameters.kernel.halfWidth() + 2.0)
        throw scene.error("numerics.resolution", "puts the leading edge's kernel support on the inflow",
                          "at least 4");
    const double massRatio = scene.real("flag.massRatio");
    const SolidScaling scaling = parseSolidScaling(scene.string("flag.scaling"));
    if (massRatio == 0.0 && scaling == SolidScaling::Structure)
        throw scene.error("flag.scaling", "the structure scaling degenerates at flag.massRatio = 0", "fluid");
    if (massRatio == 0.0 && scene.string("flag.scheme") == "explicit")
        throw scene.error("flag.scheme", "the explicit solid scheme needs flag.massRatio > 0", "implicit");
    const DimensionalSolid solid = dimensionalSolid(scaling, massRatio, scene.real("flag.tension"),
                                                    scene.real("flag.bending"), scene.real("flow.Fr"));
    const double shearStar = scene.has("flag.shear") ? scene.real("flag.shear") : scene.real("flag.tension");
    const double shear = scaling == SolidScaling::Structure ? shearStar * massRatio : shearStar;
    const double angle = pi * scene.real("flag.angle");
    const int points =
        std::max(3, static_cast<int>(std::lround(scene.real("flag.pointsPerCell") * n)) + 1) | 1;
    StructureSpec spec;
    spec.name = "flag";
    spec.ni = spec.nj = points;  // odd: a point at the trailing edge's midpoint
    spec.spacing = 1.0 / (points - 1);
    spec.origin = {0.0, 0.0, -0.5};
    spec.e1 = {std::cos(angle), std::sin(angle), 0.0};
    spec.e2 = {0.0, 0.0, 1.0};
    spec.density = solid.density;
    spec.tension = solid.tension;
    spec.shear = shear;
    spec.bending = solid.bending;
    spec.gravity = {0.0, 0.0, -solid.gravity};
    spec.edges.iMin = EdgeCondition::Fixed;  // pinned leading edge, the rest free
    spec.thickness = scene.real("flag.thickness");
    spec.explicitScheme = scene.string("flag.scheme") == "explicit";
    CouplingParameters couplingParameters;
    couplingParameters.scheme = parseCouplingScheme(scene.string("coupling.scheme"));
    couplingParameters.addedMassFactor = scene.real("coupling.addedMassFactor");
    couplingParameters.releaseTime = scene.real("coupling.releaseTime");
    const long lastStep = stepsFor(scene.real("numerics.endTime"), units);
    const double settledFrom = scene.real("numerics.settledFrom") * scene.real("numerics.endTime");
    const long probeEvery = stepsFor(scene.real("output.probeEvery"), units);
    const double fieldsEveryTime = scene.real("output.fieldsEvery");
    const long fieldsEvery = fieldsEveryTime > 0.0 ? stepsFor(fieldsEveryTime, units) : 0;
    FluidModel model = fluidModelFromScene(scene, units, ibmParameters.scheme == ForcingScheme::Guo);

    if (!dryRun) context.openOutput();
    for (const std::string& w : warnings) context.log().warn(w);
    context.recordUnits(units);

    std::unique_ptr<Fluid> fluid = makeFluid(model, nx, ny, nz);
    DomainBoundaries boundaries;
    boundaries[Face::XMin] = FaceCondition::Velocity;
    boundaries[Face::XMax] = FaceCondition::Outflow;
    for (Face f : {Face::YMin, Face::YMax, Face::ZMin, Face::ZMax}) boundaries[f] = FaceCondition::Velocity;
    boundaries.inflowVelocity = {u, 0.0, 0.0};
    fluid->setBoundaries(boundaries);
    fluid->initialize(1.0, {u, 0.0, 0.0});
    std::unique_ptr<ImmersedBoundary> ib = makeImmersedBoundary(*fluid, ibmParameters);
    LatticeFrame frame;
    frame.origin = {back * n, side * n, span * n};
    frame.cellsPerLength = n;
    frame.latticeVelocity = u;
    FsiCoupling coupling(*ib, frame, couplingParameters);
    FlexibleStructure& flag = coupling.add(spec);
    const int trailing = flag.index(points - 1, points / 2);
    const double dtStar = units.dtStar();

    context.summary()["domain_cells"] = Json(fluid->cellCount());
    context.summary()["markers"] = Json(coupling.markerCount());
    context.summary()["ibm"] = Json(ibmParameters.describe());
    context.summary()["coupling"] = Json(coupling.describe());
    context.summary()["added_mass"] = coupling.addedMass();
    context.summary()["flag_points"] = Json(static_cast<long>(points));

    StagePipeline& pipeline = context.pipeline();
    pipeline.add("collide-and-stream", model.describe(), [&](long) { fluid->collideAndStream(); });
    pipeline.add(
        "ibm-forcing",
        ibmParameters.describe() + ", " + std::to_string(coupling.markerCount()) + " markers at the flag",
        [&](long) {
            coupling.placeMarkers();
            ib->applyForcing();
        });
    pipeline.add(
        "solid-update",
        std::string(spec.explicitScheme ? "explicit" : "implicit midpoint") + " solid, " +
            coupling.describe(),
        [&](long step) {
            try {
                coupling.updateStructures();
            } catch (const std::runtime_error& e) {  // the solid's Newton failed, or it left the reals
                throw Divergence("solid update", NAN, step, "the flag", e.what());
            }
        });
    std::unique_ptr<CsvSeries> edgeSeries, forceSeries;
    if (!dryRun) {
        edgeSeries = std::make_unique<CsvSeries>(context.outputPath("trailing_edge.csv"),
                                                 std::vector<std::string>{"t", "x", "y", "z"});
        forceSeries = std::make_unique<CsvSeries>(context.outputPath("forces.csv"),
                                                  std::vector<std::string>{"t", "C_D", "C_L", "C_Z"});
    }
    std::vector<double> times, edgeY, settledDrag, settledT, settledLift;
    double maxStrain = 0.0;
    pipeline.add(
        "probes", "trailing edge, C_D, C_L -> trailing_edge.csv, forces.csv",
        [&](long step) {
            const double t = static_cast<double>(step) * dtStar;
            const Eigen::Vector3d x = flag.positions().col(trailing);
            const Eigen::Vector3d f = 2.0 * flag.fluidForce();  // on the flag, over rho U^2 L^2 / 2
            if (!x.allFinite() || !f.allFinite())
                throw std::runtime_error("the flag diverged at step " + std::to_string(step));
            maxStrain = std::max(maxStrain, flag.maxStrain());
            if (edgeSeries) edgeSeries->append({t, x[0], x[1], x[2]});
            if (forceSeries) forceSeries->append({t, f[0], f[1], f[2]});
            times.push_back(t);
            edgeY.push_back(x[1]);
            if (t >= settledFrom) {
                settledT.push_back(t);
                settledDrag.push_back(f[0]);
                settledLift.push_back(f[1]);
            }
        },
        probeEvery);
    std::unique_ptr<FieldWriter> fields;
    if (fieldsEvery > 0) {
        pipeline.add(
            "fields", "velocity, vorticity -> fields.xmf; flag -> flag_*.vtk",
            [&](long step) {
                if (!fields)
                    fields = std::make_unique<FieldWriter>(context.outputDir(), "fields", units.dx(),
                                                           std::array<double, 3>{-back, -side, -span});
                FluidFields f = fluid->computeFields(units.fieldScales());
                fields->beginStep(step, static_cast<double>(step) * dtStar);
                fields->addVector("velocity", *f.velocity);
                fields->addVector("vorticity", *f.vorticity);
                fields->endStep();
                if (isMainRank())
                    writeSurfaceVtk(context.outputPath("flag_" + std::to_string(step) + ".vtk"),
                                    flag.positions(), flag.ni(), flag.nj(),
                                    static_cast<double>(step) * dtStar);
            },
            fieldsEvery);
    }
    if (dryRun) {
        context.log().info(pipeline.listing());
        return 0;
    }
    context.runLoop(1, lastStep, units.dt(), static_cast<double>(fluid->cellCount()));

    const FlappingCycles cycles = lastFullCycles(times, edgeY, settledFrom);
    auto mean = [](const std::vector<double>& v) {
        double s = 0.0;
        for (double x : v) s += x;
        return v.empty() ? 0.0 : s / static_cast<double>(v.size());
    };
    double liftLo = 0.0, liftHi = 0.0;
    if (!settledLift.empty()) {
        liftLo = *std::min_element(settledLift.begin(), settledLift.end());
        liftHi = *std::max_element(settledLift.begin(), settledLift.end());
    }
    const bool enough = cycles.cycles >= 2;
    context.summary()["cycles_measured"] = enough ? Json(static_cast<long>(cycles.cycles)) : Json();
    context.summary()["strouhal"] = enough ? Json(1.0 / cycles.period) : Json();
    context.summary()["amplitude"] = enough ? Json(cycles.peakToPeak) : Json();
    context.summary()["drag_mean"] = settledDrag.empty() ? Json() : Json(mean(settledDrag));
    context.summary()["lift_amplitude"] = settledLift.empty() ? Json() : Json(0.5 * (liftHi - liftLo));
    context.summary()["max_strain"] = maxStrain;
    context.summary()["newton_iterations"] = flag.newtonIterations();
    const double energy = fluid->averageEnergy() / (u * u);
    context.summary()["mean_kinetic_energy"] = energy;
    context.summary()["stable"] = Json(std::isfinite(energy) && energy < 10.0 && maxStrain < 0.05);
    context.summary()["reference"] =
        Json("Huang & Sung 2010 (phi* = 1000, L/40): St 0.264, A/L 0.74, C_D 0.55 (reference.md sec. 2)");
    context.log().info("St " + (enough ? std::to_string(1.0 / cycles.period) : std::string("-")) + ", A/L " +
                       (enough ? std::to_string(cycles.peakToPeak) : std::string("-")) + " over " +
                       std::to_string(cycles.cycles) + " cycles; C_D " + std::to_string(mean(settledDrag)));
    context.finish();
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    return pibm::runShowCase(argc, argv, run);
}
