// SPDX-License-Identifier: AGPL-3.0-or-later
// runScene and the reading of a scene: everything is read and checked here, before anything is written.
#include "palabos-ibm/runner/SceneRunner.h"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <stdexcept>

#include "palabos-ibm/core/BlowUpWatch.h"
#include "palabos-ibm/core/Checkpoint.h"
#include "palabos-ibm/core/CommandLine.h"
#include "palabos-ibm/fluid/SceneFluid.h"
#include "palabos-ibm/fsi/FlexibleStructure.h"
#include "palabos-ibm/fsi/FsiCoupling.h"
#include "palabos-ibm/io/FieldWriter.h"
#include "palabos-ibm/io/MainRank.h"
#include "palabos-ibm/rigid/SolidCore.h"
#include "palabos-ibm/runner/RunnerSchema.h"
#include "palabos-ibm/runner/SceneContact.h"
#include "palabos-ibm/scene/Scene.h"
#include "palabos-ibm/scene/SchemaReference.h"
#include "palabos-ibm/units/SceneUnits.h"

namespace pibm {
namespace {

const char* const kFaceKeys[6] = {"domain.xMin", "domain.xMax", "domain.yMin",
                                  "domain.yMax", "domain.zMin", "domain.zMax"};

// Output names a part may not take (its series would overwrite them).
bool reservedName(const std::string& name) {
    for (const char* r : {"fluid", "fields", "summary", "scene", "checkpoints", "entries"})
        if (name == r) return true;
    return false;
}

}  // namespace

int runScene(int argc, char** argv, const ShowCase& showCase) {
    const CommandLine commandLine = parseCommandLine(argc, argv, showCase.program + ".xml");
    SceneSchema schema = runnerSchema(showCase.program, showCase.defaults);
    if (showCase.declare) showCase.declare(schema);
    if (commandLine.helpRequested) {
        if (isMainRank())
            std::cout << usage(showCase.program) << "\n"
                      << showCase.description << "\n\n"
                      << schemaReference(schema, "Scene keys of " + showCase.program, ReferenceFormat::Text);
        return 0;
    }
    if (commandLine.keysMarkdown) {
        if (isMainRank()) std::cout << schemaReference(schema, "Scene keys", ReferenceFormat::Markdown);
        return 0;
    }
    SceneRun run(showCase, Scene::load(commandLine.sceneFile, commandLine.overrides, schema),
                 commandLine.dryRun);
    run.check();
    run.build();
    if (showCase.prepare) showCase.prepare(run);
    run.assemble();
    if (commandLine.dryRun) {
        run.log().info(run.context().pipeline().listing());
        return 0;
    }
    run.loop();
    if (showCase.analyse) showCase.analyse(run);
    run.finish();
    return 0;
}

SceneRun::SceneRun(const ShowCase& showCase, Scene scene, bool dryRun)
    : showCase_(showCase), context_(showCase.program, std::move(scene)), dryRun_(dryRun) {
    readScene();
}

SceneRun::~SceneRun() = default;

const UnitConverter& SceneRun::units() const {
    if (!units_) throw std::logic_error("the scene has no fluid, hence no lattice units");
    return *units_;
}

Fluid& SceneRun::fluid() {
    if (!fluid_) throw std::logic_error("the scene has no fluid (or it is not built yet)");
    return *fluid_;
}

const RigidPart& SceneRun::rigidPart(const std::string& name) const {
    for (const RigidPart& p : rigid_)
        if (p.name == name) return p;
    throw std::out_of_range("the scene has no rigid part " + name);
}

const PartLoad& SceneRun::load(const std::string& part, long step) {
    for (std::size_t i = 0; i < rigid_.size(); ++i)
        if (rigid_[i].name == part) {
            computeLoads(step);
            return loads_.at(i);
        }
    throw std::out_of_range("the scene has no rigid part " + part);
}

bool SceneRun::present(const FlexiblePart& part, double t) const {
    return t >= part.insertTime - 1e-9 * std::max(1.0, std::abs(part.insertTime));
}

bool SceneRun::anyStructurePresent(double t) const {
    return std::any_of(flexible_.begin(), flexible_.end(),
                       [&](const FlexiblePart& f) { return present(f, t); });
}

void SceneRun::scheduleStructures() {
    const Scene& scene = context_.scene();
    // One insertion time for all the showCase's structures (stirredTank's rags.insertTime); a part's own
    // wins.
    const std::string& key = showCase_.structuresInsertTimeKey;
    if (!key.empty() && scene.has(key) && scene.real(key) >= 0.0)
        for (FlexiblePart& f : flexible_) {
            if (scene.isSet(f.name + ".insertTime")) continue;
            f.insertTime = scene.real(key);
            if (f.releaseTime && *f.releaseTime < f.insertTime)
                throw scene.error(f.name + ".releaseTime",
                                  "is before " + key + " (" + std::to_string(f.insertTime) + ")",
                                  "a release time at or after the insertion");
        }
    // A structure that enters after the end is no part of the run: no markers, no solid stage.
    const double end = endTime_ * (1.0 + 1e-12);
    for (const FlexiblePart& f : flexible_)
        if (f.insertTime > end)
            notes_.push_back(f.name + " enters at t = " + std::to_string(f.insertTime) +
                             ", after the end: left out of this run");
    flexible_.erase(std::remove_if(flexible_.begin(), flexible_.end(),
                                   [end](const FlexiblePart& f) { return f.insertTime > end; }),
                    flexible_.end());
}

void SceneRun::readScene() {
    const Scene& scene = context_.scene();
    for (const ScenePart& part : scene.parts())
        if (reservedName(part.name))
            throw scene.error(part.name + ".kind",
                              "the part's name " + part.name + " is taken by an output file", "another name");
    const std::string shape = scene.string("domain.shape");
    hasFluid_ = shape != "none";
    watch_ = watchFromScene(scene);
    endTime_ = scene.real("numerics.endTime");
    settledFrom_ = scene.real("numerics.settledFrom");

    if (!hasFluid_) {
        // Structures alone: the solid's own step, no lattice.
        solidTimeStep_ = scene.real("numerics.timeStep");
        frame_.cellsPerUnit = scene.real("numerics.resolution");
        frame_.timePerStep = solidTimeStep_;
        frame_.latticeVelocity = solidTimeStep_ * frame_.cellsPerUnit;
        if (!scene.parts("rigid").empty())
            throw scene.error(
                scene.parts("rigid").front().name + ".kind",
                "a rigid part in a scene without fluid (domain.shape = none) has nothing to act on",
                "flexible parts only, or a fluid domain");
        if (scene.parts("flexible").empty())
            throw scene.error("domain.shape", "none, and the scene has no flexible part: nothing to simulate",
                              "box or vessel, or at least one sheet or filament");
        layout_.periodic = {true, true, true};  // no domain to leave
        flexible_ = flexiblePartsFromScene(scene, frame_, layout_, structureOrigin_, rigid_, 0.0);
        lastStep_ = frame_.steps(endTime_);
        probeEvery_ = frame_.steps(scene.real("output.probeEvery"));
        readContact();
        resolveRestart();
        return;
    }

    units_ = unitsFromScene(scene);
    const bool les = scene.boolean("fluid.les");
    warnings_ = validateUnits(scene, *units_, les);

    // The lattice: a box [lower, upper] with a node on each corner, or the vessel's box.
    Vec3 lower{0.0, 0.0, 0.0}, upper{0.0, 0.0, 0.0};
    if (shape == "box") {
        lower = scene.vector3("domain.lower");
        upper = scene.vector3("domain.upper");
        for (int a = 0; a < (scene.integer("domain.span") > 0 ? 2 : 3); ++a)
            if (!(upper[a] > lower[a]))
                throw scene.error(
                    "domain.upper",
                    "is not above domain.lower along " + std::string(1, static_cast<char>('x' + a)),
                    "an upper corner above the lower one");
    } else {
        // A closed cylinder along z, its axis through scene x = y = 0, its bottom at z = 0. The bottom and
        // lid are the box's z faces (half-way walls: the outermost node layers lie half a cell outside).
        const double cells = units_->cellsPerLength() / units_->scales().length;  // per scene length
        const double radius = 0.5 * scene.real("domain.diameter") * cells;
        const long side = VesselGeometry::boxSide(radius);
        const double centre = 0.5 * static_cast<double>(side - 1);  // lattice index of the axis
        const long layers = std::lround(scene.real("domain.height") * cells);
        if (layers < 3)
            throw scene.error("domain.height", "leaves fewer than 3 fluid layers",
                              "a taller vessel or a finer numerics.resolution");
        lower = {-centre / cells, -centre / cells, -0.5 / cells};
        upper = {centre / cells, centre / cells, (static_cast<double>(layers) + 0.5) / cells};
        VesselGeometry vessel;
        vessel.centerX = vessel.centerY = centre;
        vessel.radius = radius;
        vessel.wall = parseWallMethod(scene.string("domain.wall"));
        vessel.bottom = FaceCondition::NoSlip;
        vessel.lid = parseFaceCondition(scene.string("domain.lid"));
        if (const long count = scene.integer("domain.baffles"); count > 0) {
            const double width = scene.real("domain.baffleWidth") > 0.0
                                     ? scene.real("domain.baffleWidth") * cells
                                     : 0.2 * radius;
            const double thickness = scene.real("domain.baffleThickness") > 0.0
                                         ? scene.real("domain.baffleThickness") * cells
                                         : 1.0;
            if (width >= radius)
                throw scene.error("domain.baffleWidth", "reaches the axis",
                                  "less than domain.diameter / 2 (0: T / 10)");
            if (thickness < 1.0)
                throw scene.error("domain.baffleThickness", "is thinner than one lattice spacing",
                                  "at least one lattice spacing (0: one spacing)");
            vessel.baffles.count = static_cast<int>(count);
            vessel.baffles.width = width;
            vessel.baffles.thickness = thickness;
        }
        const long nz = layers + 2;
        if (const std::string problem = vessel.problem(side, side, nz); !problem.empty())
            throw scene.error("domain.shape", "vessel: " + problem,
                              "a valid vessel (domain.diameter, domain.baffles, ...)");
        vessel_ = vessel;
    }
    frame_ = SceneFrame::of(*units_, lower);
    layout_.span = scene.integer("domain.span");
    if (layout_.span > 0) lower[2] = upper[2] = 0.0;
    frame_.lower = lower;
    const long n[3] = {
        std::lround((upper[0] - lower[0]) * frame_.cellsPerUnit) + 1,
        std::lround((upper[1] - lower[1]) * frame_.cellsPerUnit) + 1,
        layout_.span > 0 ? layout_.span : std::lround((upper[2] - lower[2]) * frame_.cellsPerUnit) + 1};
    for (int a = 0; a < (layout_.span > 0 ? 2 : 3); ++a)
        if (n[a] < 3)
            throw scene.error(
                a == 2 && layout_.span > 0 ? "domain.span" : "domain.upper",
                "leaves fewer than 3 lattice nodes along " + std::string(1, static_cast<char>('x' + a)),
                "a larger domain or a finer numerics.resolution");
    layout_.nx = n[0];
    layout_.ny = n[1];
    layout_.nz = n[2];
    structureOrigin_ = frame_.toLattice({0.0, 0.0, 0.0});

    // Faces: the box's own, or the vessel's (walls all round, the lid as asked).
    for (int f = 0; f < 6; ++f)
        boundaries_.faces[static_cast<std::size_t>(f)] =
            vessel_ ? vessel_->boundaries().faces[static_cast<std::size_t>(f)]
                    : parseFaceCondition(scene.string(kFaceKeys[f]));
    if (layout_.span > 0) {
        boundaries_[Face::ZMin] = FaceCondition::Periodic;
        boundaries_[Face::ZMax] = FaceCondition::Periodic;
    }
    if (const std::string problem = boundaries_.inconsistency(); !problem.empty())
        throw scene.error("domain.xMin", problem, "periodic on both faces of a pair, or on neither");
    for (int a = 0; a < 3; ++a)
        layout_.periodic[static_cast<std::size_t>(a)] =
            boundaries_.faces[static_cast<std::size_t>(2 * a)] == FaceCondition::Periodic;
    const Vec3 inflow = scene.vector3("domain.inflow");
    for (int a = 0; a < 3; ++a)
        boundaries_.inflowVelocity[static_cast<std::size_t>(a)] = frame_.velocityToLattice(inflow[a]);
    const int sponge = static_cast<int>(std::lround(frame_.cells(scene.real("domain.sponge"))));
    const int absorbing = static_cast<int>(std::lround(frame_.cells(scene.real("domain.absorbing"))));
    for (int f = 0; f < 6; ++f) {
        const FaceCondition c = boundaries_.faces[static_cast<std::size_t>(f)];
        const bool open =
            c == FaceCondition::Velocity || c == FaceCondition::Outflow || c == FaceCondition::Pressure;
        if (c == FaceCondition::Outflow || c == FaceCondition::Pressure)
            boundaries_.sponge[static_cast<std::size_t>(f)] = sponge;
        // Periodic faces take layers too (they absorb the pressure waves that shedding radiates across a
        // periodic channel), except along an axis too short to hold them (a two-dimensional span).
        const long extent = f < 2 ? layout_.nx : f < 4 ? layout_.ny : layout_.nz;
        const bool periodicLong = c == FaceCondition::Periodic && extent > 4L * absorbing;
        if (open || periodicLong) boundaries_.absorbing[static_cast<std::size_t>(f)] = absorbing;
    }
    const double memory = scene.real("domain.absorbingMemory");
    if (memory > 0.0) {
        if (absorbing == 0)
            throw scene.error("domain.absorbingMemory", "has no layers to act on (domain.absorbing is 0)",
                              "0, or a positive domain.absorbing");
        boundaries_.absorbingMemory = static_cast<double>(frame_.steps(memory));
    }

    // IBM and parts.
    ibmParameters_.iterations = static_cast<int>(scene.integer("ibm.iterations"));
    ibmParameters_.kernel = DeltaKernel(parseKernelKind(scene.string("ibm.kernel")));
    ibmParameters_.scheme = parseForcingScheme(scene.string("ibm.forcing"));
    const std::string warm = scene.string("ibm.warmStart");
    ibmParameters_.warmStart = warm == "true" || (warm == "auto" && scene.parts("flexible").empty());
    warmStartAuto_ = warm == "auto";
    rigid_ = rigidPartsFromScene(scene, frame_, layout_, ibmParameters_.kernel.halfWidth());
    flexible_ = flexiblePartsFromScene(scene, frame_, layout_, structureOrigin_, rigid_,
                                       ibmParameters_.kernel.halfWidth());
    scheduleStructures();
    ibmParameters_.warmStart = warm == "true" || (warm == "auto" && flexible_.empty());
    // Absorbing layers stay clear of every immersed part's kernel support.
    for (const RigidPart& p : rigid_) {
        if (!p.immersed) continue;
        Vec3 lo, hi;
        latticeBounds(p, lo, hi);
        const double reach = ibmParameters_.kernel.halfWidth() + 1.0;
        const long extent[3] = {layout_.nx, layout_.ny, layout_.nz};
        for (int f = 0; f < 6; ++f) {
            const int layer = boundaries_.absorbing[static_cast<std::size_t>(f)];
            if (layer == 0) continue;
            const int a = f / 2;
            const double gap = f % 2 == 0 ? lo[a] - static_cast<double>(layer)
                                          : static_cast<double>(extent[a] - 1 - layer) - hi[a];
            if (gap < reach)
                throw scene.error(
                    "domain.absorbing",
                    "reaches the kernel support of " + p.name + " at the " + kFaceKeys[f] + " face",
                    "thinner layers, or a larger domain");
        }
    }
    const bool markers = !flexible_.empty() || std::any_of(rigid_.begin(), rigid_.end(),
                                                           [](const RigidPart& p) { return p.immersed; });
    if (markers && les && ibmParameters_.scheme == ForcingScheme::Guo)
        throw scene.error(
            "ibm.forcing",
            "Guo forcing with fluid.les = true: Palabos 1.5's Guo-forced Smagorinsky dynamics is "
            "inconsistent with the immersed boundary's velocity model",
            "ibm.forcing = direct with fluid.les = true");
    model_ = fluidModelFromScene(scene, *units_, markers && ibmParameters_.scheme == ForcingScheme::Guo);
    if (scene.string("domain.farField") == "oseen") {
        if (rigid_.empty() || !rigid_.front().immersed || rigid_.front().rotating)
            throw scene.error(
                "domain.farField",
                "oseen needs a fixed immersed rigid part first in the scene (its drag is the source)",
                "uniform");
    }
    lastStep_ = frame_.steps(endTime_);
    probeEvery_ = frame_.steps(scene.real("output.probeEvery"));
    const double fieldsEvery = scene.real("output.fieldsEvery");
    fieldsEvery_ = fieldsEvery > 0.0 ? frame_.steps(fieldsEvery) : 0;
    readContact();
    resolveRestart();
}

void SceneRun::check() const {
    if (showCase_.check) showCase_.check(*this);
}

}  // namespace pibm
