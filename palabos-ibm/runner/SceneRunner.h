// SPDX-License-Identifier: AGPL-3.0-or-later
// The scene runner: one object builds a whole run from a scene file (RunnerSchema.h has its keys) and owns
// the command line, the scene, the units, the fluid, the parts and the stage pipeline. A showCase is a
// ShowCase (its name, defaults, checks, extra probes and analysis) handed to runScene().
//
// A run: the scene is read and checked (every part built, every placement checked) before the first
// write; then the output opens, the fluid (if any) is built with its faces or vessel and its bounce-back
// parts, the immersed boundary takes the markers of every immersed rigid part and every present flexible
// structure in one multi-direct-forcing solve, and only the stages the scene calls for are assembled:
//   collide-and-stream   the fluid (absent without one)
//   blow-up-watch        NaN, Mach, density band, strain of the structures
//   rigid-motion         markers of the rotating parts at t (only with one)
//   solid-core           nodes inside fixed parts held at rest (only where asked)
//   ibm-forcing          one multi-direct-forcing solve for every marker (only with markers)
//   gravity              the weight drho G of the structures (only at Fr > 0, with a structure that weighs)
//   contact              contact of the structures with the rigid parts, each other and themselves (only
//                        with contact.enabled and parts that can touch: SceneContact.h)
//   solid-update         the flexible structures (only with one)
//   probes               the series (per rigid part, per structure, the showCase's)
//   far-field            the Oseen far field on the velocity faces (only with domain.farField = oseen)
//   fields               HDF5 + XDMF fields and the parts' surfaces (only with output.fieldsEvery > 0)
// Outputs: <part>.csv per immersed rigid part (t, F, T in scene units, contact reactions included) and per
// structure (centroid, tracked points, extent, strain, energies, fluid force, folding), fluid.csv (mean
// energy, density), contact.csv (with a contact stage: gaps, penetrations, crossings), fields.xmf with
// every part's surface in it, summary.json, the showCase's own series.
#pragma once

#include <Eigen/Core>

#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "palabos-ibm/core/BlowUpWatch.h"
#include "palabos-ibm/core/RunContext.h"
#include "palabos-ibm/fluid/DomainBoundaries.h"
#include "palabos-ibm/fluid/Fluid.h"
#include "palabos-ibm/fluid/VesselGeometry.h"
#include "palabos-ibm/fsi/FlexibleStructure.h"
#include "palabos-ibm/ibm/ImmersedBoundary.h"
#include "palabos-ibm/io/XdmfSeries.h"
#include "palabos-ibm/runner/FlexiblePart.h"
#include "palabos-ibm/runner/Probes.h"
#include "palabos-ibm/runner/RigidPart.h"
#include "palabos-ibm/runner/SceneFrame.h"
#include "palabos-ibm/runner/StateRegistry.h"
#include "palabos-ibm/units/UnitConverter.h"

namespace pibm {

class FsiCoupling;
class SceneContact;
class SolidCore;
class SceneSchema;
class FieldWriter;
class SceneRun;

// What a showCase adds to the generic runner. Every hook is optional.
struct ShowCase {
    std::string
        program;  // "flappingFlag": the executable, its default scene <program>.xml, results/<program>
    std::string description;  // one line for --help
    // Defaults of generic keys (e.g. {"numerics.resolution", "25"}) and keys of the showCase's own.
    std::vector<std::pair<std::string, std::string>> defaults;
    std::function<void(SceneSchema&)> declare;
    // Before anything is written: checks of the showCase's own (a SceneError naming the key).
    std::function<void(const SceneRun&)> check;
    // After the fluid and the parts are built, before a restart is restored: its own probes, initial state.
    std::function<void(SceneRun&)> prepare;
    // After the time loop: summary entries, files.
    std::function<void(SceneRun&)> analyse;
    // A key of the showCase's own (declared in `declare`, default < 0: unused) that gives every flexible part
    // without an insertTime of its own its insertion time, e.g. "rags.insertTime".
    std::string structuresInsertTimeKey;
};

// The whole program, for runShowCase: parses the command line (--help lists every key), runs, writes.
int runScene(int argc, char** argv, const ShowCase& showCase);

// Rigid loads of the last probe sample, lattice units.
struct PartLoad {
    Vec3 force{0.0, 0.0, 0.0};   // on the part, by the fluid (markers, solid core) and by contact
    Vec3 torque{0.0, 0.0, 0.0};  // about its centre
};

class SceneRun {
public:
    SceneRun(const ShowCase& showCase, Scene scene, bool dryRun);
    ~SceneRun();
    SceneRun(const SceneRun&) = delete;
    SceneRun& operator=(const SceneRun&) = delete;

    const ShowCase& showCase() const { return showCase_; }
    const Scene& scene() const { return context_.scene(); }
    RunContext& context() { return context_; }
    Json& summary() { return context_.summary(); }
    RunLog& log() { return context_.log(); }
    bool dryRun() const { return dryRun_; }

    bool hasFluid() const { return hasFluid_; }
    const UnitConverter& units() const;  // std::logic_error without a fluid
    const SceneFrame& frame() const { return frame_; }
    const LatticeLayout& layout() const { return layout_; }
    const DomainBoundaries& boundaries() const { return boundaries_; }
    Fluid& fluid();  // after build(); std::logic_error without one
    ImmersedBoundary* immersedBoundary() { return ib_.get(); }
    const std::vector<RigidPart>& rigidParts() const { return rigid_; }
    const RigidPart& rigidPart(const std::string& name) const;  // std::out_of_range naming it
    const std::vector<FlexiblePart>& flexibleParts() const { return flexible_; }
    const FlexibleStructure& structure(const std::string& name) const;  // after build()
    Probes& probes() { return probes_; }
    const Probes& probes() const { return probes_; }
    StateRegistry& state() { return registry_; }
    const SceneContact* contact() const { return contact_.get(); }  // null without a contact stage

    double endTime() const { return endTime_; }
    long lastStep() const { return lastStep_; }
    double settledTime() const { return settledFrom_ * endTime_; }
    long probeEvery() const { return probeEvery_; }
    double time(long step) const { return frame_.time(step); }
    // Collective: the load on a rigid part at this step (markers + solid core), lattice units; computed once
    // per step, after the forcing.
    const PartLoad& load(const std::string& part, long step);
    // Collective: the slip of the last forcing, mean |U_k - u(X_k)| / U (0 without markers).
    double slip();

    // The run's phases (runScene calls them in this order).
    void check() const;  // the showCase's checks, before anything is written
    void build();        // output, fluid, immersed boundary, structures, the parts' probes
    void assemble();     // the stages and the checkpointed state; a restart is restored here
    void loop();
    void finish();

private:
    void readScene();
    void resolveRestart();  // checkpoint.restart: the folder, and whether this scene may continue it
    void buildFluid();
    void buildImmersedBoundary();
    void assembleStages();
    void registerState();
    void addPartProbes();
    void placeMarkers(long step);
    void writeFields(long step);
    void writeSlice(long step, int axis, long index);
    void imposeFarField();
    void computeLoads(long step);
    bool present(const FlexiblePart& part, double t) const;
    bool anyStructurePresent(double t) const;
    void scheduleStructures();
    void readContact();  // SceneRunContact.cpp
    void addContactStage();
    void registerContactState();
    std::string restartDir_;

    const ShowCase& showCase_;
    RunContext context_;
    bool dryRun_;
    bool hasFluid_ = true;
    std::optional<UnitConverter> units_;
    SceneFrame frame_;
    LatticeLayout layout_;
    DomainBoundaries boundaries_;
    std::optional<VesselGeometry> vessel_;  // domain.shape = vessel: the closed cylinder in its box
    FluidModel model_;
    IbmParameters ibmParameters_;
    bool warmStartAuto_ = true;  // rigid parts warm, flexible ones cold
    WatchLimits watch_;
    std::vector<std::string> warnings_;
    std::vector<std::string> notes_;  // said at the start (structures left out of the run)
    std::vector<RigidPart> rigid_;
    std::vector<FlexiblePart> flexible_;
    Vec3 structureOrigin_{0.0, 0.0, 0.0};  // lattice position of the scene's point 0
    double endTime_ = 0.0, settledFrom_ = 0.5;
    long lastStep_ = 0, probeEvery_ = 1, fieldsEvery_ = 0;
    double solidTimeStep_ = 0.0;  // no fluid: the solid's step, scene time

    std::unique_ptr<Fluid> fluid_;
    std::unique_ptr<ImmersedBoundary> ib_;
    std::unique_ptr<FsiCoupling> coupling_;
    std::deque<FlexibleStructure> solids_;           // the structures of a scene without fluid
    std::vector<std::unique_ptr<SolidCore>> cores_;  // per rigid part (null: none)
    std::vector<Vec3> coreForces_;                   // the fluid's force on each core in the last step
    std::vector<Marker> rigidMarkers_;               // of the last placement
    std::vector<Vec3> forces_;                       // the last forcing's marker forces (gathered)
    long forcesStep_ = -1, loadsStep_ = -1;
    bool markersPlaced_ = false;
    std::vector<PartLoad> loads_;
    std::vector<Eigen::Matrix3Xd> otherForces_;  // per structure: weight (and contact) per area
    Probes probes_;
    StateRegistry registry_;
    std::unique_ptr<FieldWriter> fields_;
    std::unique_ptr<SceneContact> contact_;
    std::vector<XdmfStep> restoredFieldSteps_;
    std::vector<bool> released_;      // per structure: its edges were let go
    std::vector<bool> lastRestored_;  // per probe series: restored from the checkpoint
    double farFieldMean_ = 0.0;       // the Oseen far field's running mean of the first rigid part's C_D
    long firstStep_ = 1;
};

}  // namespace pibm
