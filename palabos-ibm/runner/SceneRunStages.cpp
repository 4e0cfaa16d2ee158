// SPDX-License-Identifier: AGPL-3.0-or-later
// SceneRun: the stages a scene calls for, its checkpointed state, the time loop and the summary.
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "palabos-ibm/core/BlowUpWatch.h"
#include "palabos-ibm/core/Checkpoint.h"
#include "palabos-ibm/fluid/OseenFarField.h"
#include "palabos-ibm/fsi/FlexibleStructure.h"
#include "palabos-ibm/fsi/FsiCoupling.h"
#include "palabos-ibm/io/AtomicFile.h"
#include "palabos-ibm/io/CsvSeries.h"
#include "palabos-ibm/io/FieldWriter.h"
#include "palabos-ibm/io/MainRank.h"
#include "palabos-ibm/io/StateArchive.h"
#include "palabos-ibm/rigid/SolidCore.h"
#include "palabos-ibm/runner/PartOutput.h"
#include "palabos-ibm/runner/SceneContact.h"
#include "palabos-ibm/runner/SceneRunner.h"
#include "palabos-ibm/scene/Scene.h"

namespace pibm {
namespace {

using vec3::cross;

std::string number(double v, int precision = 4) {
    std::ostringstream out;
    out.precision(precision);
    out << v;
    return out.str();
}

}  // namespace

double SceneRun::slip() {
    if (!ib_ || ib_->markers().empty()) return 0.0;
    return ib_->measureSlip(frame_.latticeVelocity);
}

void SceneRun::placeMarkers(long step) {
    // Fixed rigid parts alone: their markers, placed once, keep their forces (and the spread field).
    const bool moving = coupling_ || std::any_of(rigid_.begin(), rigid_.end(),
                                                 [](const RigidPart& p) { return p.immersed && p.rotating; });
    if (!moving && markersPlaced_) return;
    markersPlaced_ = true;
    const double t = time(step);
    std::vector<Marker> all = rigidMarkers_;
    if (coupling_) {
        for (std::size_t s = 0; s < flexible_.size(); ++s) {
            const FlexiblePart& f = flexible_[s];
            coupling_->setPresent(static_cast<int>(s), present(f, t));
            coupling_->setHeld(static_cast<int>(s), t <= f.holdUntil + 1e-12);
        }
        const std::vector<Marker> flexible =
            coupling_->markers(static_cast<long>(rigidMarkers_.size()), static_cast<int>(rigid_.size()));
        all.insert(all.end(), flexible.begin(), flexible.end());
    }
    try {
        ib_->setMarkers(std::move(all));
    } catch (const std::invalid_argument& e) {  // a marker's kernel support left the domain
        // Name the most strained structure: a marker leaves the domain when its structure blows up.
        double strain = 0.0;
        std::string name;
        if (coupling_)
            for (std::size_t s = 0; s < flexible_.size(); ++s) {
                const double own = coupling_->structures()[s].maxStrain();
                if (name.empty() || own > strain) {
                    strain = own;
                    name = flexible_[s].name;
                }
            }
        if (name.empty())
            throw Divergence("marker position", 0.0, step, std::string("a rigid part: ") + e.what(),
                             "every marker's kernel support inside the domain");
        throw Divergence(name + " strain |T - T0| / T0", strain, step, "the " + name + ": " + e.what(),
                         "the structure inside the domain, watch.maxStrain = " + number(watch_.maxStrain, 3) +
                             ", watch.maxSpacing = " + number(watch_.maxSpacing, 3) + " dx");
    }
}

void SceneRun::computeLoads(long step) {
    if (!ib_ || loadsStep_ == step) return;
    loadsStep_ = step;
    if (forcesStep_ != step) {
        forces_ = ib_->field().gatherForces();  // collective
        forcesStep_ = step;
    }
    const double t = static_cast<double>(step);
    for (std::size_t i = 0; i < rigid_.size(); ++i) loads_[i] = PartLoad{};
    for (std::size_t k = 0; k < rigidMarkers_.size() && k < forces_.size(); ++k) {
        const Marker& m = rigidMarkers_[k];
        const auto b = static_cast<std::size_t>(m.body);
        const Vec3 c = rigid_[b].body.center(t);
        const Vec3 f{-forces_[k][0] * m.weight, -forces_[k][1] * m.weight, -forces_[k][2] * m.weight};
        const Vec3 r{m.position[0] - c[0], m.position[1] - c[1], m.position[2] - c[2]};
        const Vec3 torque = cross(r, f);
        for (int a = 0; a < 3; ++a) {
            loads_[b].force[a] += f[a];
            loads_[b].torque[a] += torque[a];
        }
    }
    for (std::size_t i = 0; i < rigid_.size(); ++i)
        for (int a = 0; a < 3; ++a) loads_[i].force[a] += coreForces_[i][a];
    if (contact_)  // the structures' contact reactions of this step
        for (std::size_t i = 0; i < rigid_.size(); ++i)
            for (int a = 0; a < 3; ++a) {
                loads_[i].force[a] += contact_->loads()[i].force[a];
                loads_[i].torque[a] += contact_->loads()[i].torque[a];
            }
}

void SceneRun::assemble() {
    assembleStages();
    registerState();
    const bool continuing = !restartDir_.empty() && !dryRun_;
    std::vector<bool> restored(probes_.series().size(), false);
    if (continuing) {
        firstStep_ = context_.resume(restartDir_, {});
        const double t = time(firstStep_ - 1);
        registry_.load(restartDir_, t);
        restored = lastRestored_;
    }
    if (!dryRun_) probes_.open(context_.outputDir(), restored);
    context_.onDivergence([this](long step) {
        if (fluid_) writeFields(step);  // the last output for diagnosis, also without periodic fields
    });
    context_.enableCheckpoints(checkpointFromScene(context_.scene()), [this](const std::string& dir) {
        registry_.save(dir, time(context_.lastStep()));
    });
}

void SceneRun::assembleStages() {
    StagePipeline& pipeline = context_.pipeline();
    const WatchLimits watch = watch_;
    if (fluid_) {
        std::string layers;
        int absorbing = 0;
        for (int a : boundaries_.absorbing) absorbing = std::max(absorbing, a);
        if (absorbing > 0)
            layers = ", absorbing layers " + std::to_string(absorbing) + " cells" +
                     (boundaries_.absorbingMemory > 0.0
                          ? " (toward a " + std::to_string(std::lround(boundaries_.absorbingMemory)) +
                                "-step mean)"
                          : "");
        const std::string vessel = vessel_ ? ", " + vessel_->describe() : "";
        pipeline.add("collide-and-stream", model_.describe() + layers + vessel,
                     [this](long) { fluid_->collideAndStream(); });
    }
    if (fluid_)
        pipeline.add(
            "blow-up-watch",
            std::string(fluid_ ? "NaN, Mach <= " + number(watch.maxMach, 3) + ", density band" : "NaN") +
                (flexible_.empty() ? ""
                                   : ", strain <= " + number(watch.maxStrain, 3) +
                                         ", point spacing <= " + number(watch.maxSpacing, 3) + " dx"),
            [this, watch](long step) {
                if (fluid_) checkFluidHealth(fluid_->health(), step, watch);
                const double cellsPerL = frame_.cellsPerUnit * frame_.lengthUnit;
                for (std::size_t s = 0; s < flexible_.size(); ++s) {
                    if (!present(flexible_[s], time(step))) continue;
                    const FlexibleStructure& st = structure(flexible_[s].name);
                    const double strain = st.maxStrain();
                    if (!(strain <= watch.maxStrain))
                        throw Divergence(flexible_[s].name + " strain |T - T0| / T0", strain, step,
                                         "the " + flexible_[s].name,
                                         "watch.maxStrain = " + number(watch.maxStrain));
                    // The method's limit, whatever the material: markers further apart than about a
                    // lattice spacing let the fluid through the sheet.
                    const double spacing = st.maxEdgeLength() * cellsPerL;
                    if (!(spacing <= watch.maxSpacing))
                        throw Divergence(flexible_[s].name + " point spacing (lattice spacings)", spacing,
                                         step, "the " + flexible_[s].name,
                                         "watch.maxSpacing = " + number(watch.maxSpacing) +
                                             " (more points: " + flexible_[s].name + ".pointsPerCell)");
                }
            },
            watch.every);
    const bool rotating = std::any_of(rigid_.begin(), rigid_.end(),
                                      [](const RigidPart& p) { return p.immersed && p.rotating; });
    if (rotating) {
        std::string names;
        for (const RigidPart& p : rigid_)
            if (p.immersed && p.rotating) names += (names.empty() ? "" : ", ") + p.name;
        pipeline.add("rigid-motion", "markers of " + names + " at t",
                     [this](long step) { rigidMarkers_ = rigidMarkers(rigid_, static_cast<double>(step)); });
    }
    const bool cores = std::any_of(cores_.begin(), cores_.end(), [](const auto& c) { return c != nullptr; });
    if (cores) {
        long nodes = 0;
        for (const auto& c : cores_)
            if (c) nodes += static_cast<long>(c->nodeCount());
        pipeline.add("solid-core", std::to_string(nodes) + " nodes reset to rest", [this](long) {
            for (std::size_t i = 0; i < cores_.size(); ++i)
                if (cores_[i]) coreForces_[i] = cores_[i]->apply();
        });
    }
    if (ib_) {
        const long flexibleMarkers = coupling_ ? coupling_->markerCount() : 0;
        std::string what = ibmParameters_.describe();
        const bool immersedRigid = !rigidMarkers_.empty();
        if (warmStartAuto_ && immersedRigid && !flexible_.empty()) {
            const auto cold = what.find(", cold start");
            if (cold != std::string::npos) what.erase(cold);
            what += ", warm start on rigid parts, cold on structures";
        }
        what += ", " + std::to_string(rigidMarkers_.size() + static_cast<std::size_t>(flexibleMarkers)) +
                " markers";
        std::string on;
        for (const RigidPart& p : rigid_)
            if (p.immersed) on += (on.empty() ? "" : ", ") + p.name;
        for (const FlexiblePart& f : flexible_) on += (on.empty() ? "" : ", ") + f.name;
        pipeline.add("ibm-forcing", what + " on " + on, [this](long step) {
            placeMarkers(step);
            ib_->applyForcing();
            if (coupling_ && coupling_->presentMarkerCount() > 0) {
                forces_ = ib_->field().gatherForces();
                forcesStep_ = step;
            }
        });
    }
    std::vector<std::size_t> weighing;
    for (std::size_t s = 0; s < flexible_.size(); ++s) {
        const Vec3& w = flexible_[s].weight;
        if (w[0] != 0.0 || w[1] != 0.0 || w[2] != 0.0) weighing.push_back(s);
    }
    if (!weighing.empty()) {
        std::string names;
        for (std::size_t s : weighing) names += (names.empty() ? "" : ", ") + flexible_[s].name;
        pipeline.add("gravity", "weight drho G of " + names, [this, weighing](long) {
            for (std::size_t s : weighing) {
                const int n = flexible_[s].spec.ni * flexible_[s].spec.nj;
                const Vec3& w = flexible_[s].weight;
                Eigen::Matrix3Xd& f = otherForces_[s];
                f.resize(3, n);
                f.row(0).setConstant(w[0]);
                f.row(1).setConstant(w[1]);
                f.row(2).setConstant(w[2]);
            }
        });
    }
    addContactStage();
    if (!flexible_.empty()) {
        std::string what =
            coupling_ ? coupling_->describe() : "structures alone, dt = " + number(solidTimeStep_);
        pipeline.add("solid-update", what, [this](long step) {
            const double t = time(step);
            for (std::size_t s = 0; s < flexible_.size(); ++s) {
                const FlexiblePart& f = flexible_[s];
                if (f.releaseTime && t >= *f.releaseTime - 1e-12 && !released_[s]) {
                    (coupling_ ? coupling_->structures().at(s) : solids_.at(s)).releaseEdges();
                    released_[s] = true;
                    log().info(f.name + ": edges released at t = " + number(t, 6));
                }
            }
            try {
                if (coupling_) {
                    coupling_->updateStructures(forces_, rigidMarkers_.size(), otherForces_);
                } else {
                    for (std::size_t s = 0; s < solids_.size(); ++s) {
                        const Eigen::Matrix3Xd zero = Eigen::Matrix3Xd::Zero(3, solids_[s].pointCount());
                        solids_[s].step(solidTimeStep_, zero, otherForces_[s]);
                    }
                }
            } catch (const std::runtime_error& e) {  // Newton failed, or the state left the reals
                throw Divergence("solid update", NAN, step, "a structure", e.what());
            }
        });
    }
    released_.assign(flexible_.size(), false);
    if (!probes_.empty())
        pipeline.add(
            "probes", probes_.describe(), [this](long step) { probes_.sample(step, time(step)); },
            probes_.every());
    if (fluid_ && context_.scene().string("domain.farField") == "oseen") {
        const double weight =
            std::min(1.0, static_cast<double>(probeEvery_) * frame_.timePerStep / frame_.lengthUnit *
                              frame_.velocityUnit);  // a running mean over 1 L/U
        pipeline.add(
            "far-field", "Oseen source of " + rigid_.front().name + "'s running drag on the velocity faces",
            [this, weight](long step) {
                computeLoads(step);
                farFieldMean_ += weight * (loads_.front().force[0] - farFieldMean_);
                imposeFarField();
            },
            probeEvery_);
    }
    const std::string axis = context_.scene().string("output.sliceAxis");
    std::vector<long> sliceSteps;
    {
        std::istringstream words(context_.scene().string("output.sliceTimes"));
        for (std::string w; words >> w;) {
            try {
                sliceSteps.push_back(frame_.steps(std::stod(w)));
            } catch (const std::exception&) {
                throw context_.scene().error("output.sliceTimes", "holds '" + w + "', which is not a time",
                                             "times, e.g. '5 6 8'");
            }
        }
    }
    if (fluid_ && axis != "none" && !sliceSteps.empty()) {
        const int a = axis[0] - 'x';
        const long extent[3] = {layout_.nx, layout_.ny, layout_.nz};
        const long k = std::lround((context_.scene().real("output.slicePosition") - frame_.lower[a]) *
                                   frame_.cellsPerUnit);
        if (k < 0 || k >= extent[a])
            throw context_.scene().error("output.slicePosition", "lies outside the domain",
                                         "a position inside it");
        pipeline.add("slices",
                     "the plane " + axis + " = " + number(context_.scene().real("output.slicePosition")) +
                         " -> slice_<step>.csv, parts_<step>.csv at " +
                         context_.scene().string("output.sliceTimes"),
                     [this, a, k, sliceSteps](long step) {
                         if (std::find(sliceSteps.begin(), sliceSteps.end(), step) != sliceSteps.end())
                             writeSlice(step, a, k);
                     });
    }
    if (fluid_ && fieldsEvery_ > 0) {
        std::string parts;
        for (const RigidPart& p : rigid_) parts += " " + p.name;
        for (const FlexiblePart& f : flexible_) parts += " " + f.name;
        pipeline.add(
            "fields",
            context_.scene().string("output.fields") + " -> fields.xmf;" +
                (parts.empty() ? "" : " with" + parts),
            [this](long step) { writeFields(step); }, fieldsEvery_);
    }
}

void SceneRun::imposeFarField() {
    // The stream plus the source of the first rigid part's running drag (OseenFarField.h), per cell of span
    // in a 2D flow.
    OseenFarField farField;
    farField.freeStream = {boundaries_.inflowVelocity[0], boundaries_.inflowVelocity[1],
                           boundaries_.inflowVelocity[2]};
    farField.centre = rigid_.front().centre();
    farField.planar = layout_.span > 0;
    const double span = layout_.span > 0 ? static_cast<double>(layout_.span) : 1.0;
    farField.flux = OseenFarField::sourceFlux(farFieldMean_ / span, 1.0, frame_.latticeVelocity);
    fluid_->imposeVelocity([&farField](plb::plint x, plb::plint y, plb::plint z) {
        return farField.velocity(static_cast<double>(x), static_cast<double>(y), static_cast<double>(z));
    });
}

void SceneRun::registerState() {
    if (fluid_)
        registry_.add(
            "fluid", [this](const std::string& dir) { fluid_->save(dir + "/fluid.dat"); },
            [this](const std::string& dir) { fluid_->load(dir + "/fluid.dat"); });
    for (std::size_t s = 0; s < flexible_.size(); ++s) {
        const std::string name = flexible_[s].name;
        auto target = [this, s]() -> FlexibleStructure& {
            return coupling_ ? coupling_->structures().at(s) : solids_.at(s);
        };
        registry_.add(
            "structure " + name,
            [target, name](const std::string& dir) {
                onMainRankThenShare([&] {
                    StateWriter out;
                    target().save(out, "structure");
                    out.save(dir + "/structure_" + name + ".bin");
                });
            },
            [this, s, target, name](const std::string& dir) {
                const FlexiblePart& f = flexible_[s];
                const double t = time(CheckpointStore::savedStep(dir));
                if (f.releaseTime && t >= *f.releaseTime - 1e-12) {
                    target().releaseEdges();
                    released_[s] = true;
                }
                StateReader in(dir + "/structure_" + name + ".bin");
                target().load(in, "structure");
                in.finish();
                // The coupling's clock (the runner schedules by the step's time, not by it).
                if (coupling_)
                    coupling_->restoreTime(static_cast<double>(CheckpointStore::savedStep(dir)) *
                                           frame_.latticeVelocity / units_->cellsPerLength());
            },
            [this, s](double t) { return present(flexible_[s], t); });
    }
    if (ib_) {
        registry_.add(
            "markers",
            [this](const std::string& dir) {
                const std::vector<Vec3> g = ib_->field().gatherForces();  // collective
                onMainRankThenShare([&] {
                    StateWriter out;
                    out.putInteger("markers", static_cast<long>(g.size()));
                    out.put("forces", g.empty() ? nullptr : g.front().data(), 3 * g.size());
                    out.save(dir + "/markers.bin");
                });
            },
            [this](const std::string& dir) {
                const long step = CheckpointStore::savedStep(dir);
                if (std::any_of(rigid_.begin(), rigid_.end(),
                                [](const RigidPart& p) { return p.immersed && p.rotating; }))
                    rigidMarkers_ = rigidMarkers(rigid_, static_cast<double>(step));
                placeMarkers(step);  // the markers the saved step placed (structures restored before this)
                std::vector<Marker> markers = ib_->markers();
                StateReader in(dir + "/markers.bin");
                const long saved = in.getInteger("markers");
                if (saved != static_cast<long>(markers.size()))
                    throw std::runtime_error("checkpoint " + dir + ": " + std::to_string(saved) +
                                             " markers, the scene places " + std::to_string(markers.size()) +
                                             " at that step");
                std::vector<Vec3> g(markers.size());
                in.get("forces", g.empty() ? nullptr : g.front().data(), 3 * g.size());
                in.finish();
                for (std::size_t k = 0; k < markers.size(); ++k) markers[k].force = g[k];
                ib_->restoreMarkers(std::move(markers));
            });
    }
    registerContactState();
    registry_.add(
        "probes",
        [this](const std::string& dir) {
            onMainRankThenShare([&] { probes_.save(dir, context_.outputDir()); });
        },
        [this](const std::string& dir) {
            // A series of a structure that the saved run did not have yet may be new.
            lastRestored_ = probes_.load(dir, context_.outputDir(), [this, &dir](const ProbeSeries& series) {
                const double t = time(CheckpointStore::savedStep(dir));
                for (const FlexiblePart& f : flexible_)
                    if (series.file() == f.name + ".csv") return !present(f, t);
                if (series.file() == "contact.csv")  // a spin-up without structures had no contact stage
                    return !anyStructurePresent(t);
                return series.file() == "fluid.csv";  // output.fluidEvery may change on a restart
            });
        });
    if (fluid_)  // also without field output: output.fieldsEvery may change on a restart
        registry_.add(
            "fields",
            [this](const std::string& dir) {
                onMainRankThenShare([&] {
                    writeFileAtomically(
                        dir + "/fields.json",
                        xdmfStepsToJson(fields_ ? fields_->steps() : restoredFieldSteps_).dump(1) + "\n");
                });
            },
            [this](const std::string& dir) {
                restoredFieldSteps_ = xdmfStepsFromJson(CheckpointStore::readJson(dir, "fields.json"));
            });
    if (fluid_ && context_.scene().string("domain.farField") == "oseen")
        registry_.add(
            "far field",
            [this](const std::string& dir) {
                onMainRankThenShare([&] {
                    StateWriter out;
                    out.put("mean", farFieldMean_);
                    out.save(dir + "/farfield.bin");
                });
            },
            [this](const std::string& dir) {
                StateReader in(dir + "/farfield.bin");
                farFieldMean_ = in.getValue("mean");
                in.finish();
                imposeFarField();  // the faces' velocities live in their dynamics, not in the saved cells
            });
}

void SceneRun::writeFields(long step) {
    const Scene& scene = context_.scene();
    if (!fields_) {
        fields_ = std::make_unique<FieldWriter>(
            context_.outputDir(), "fields", frame_.dx(),
            std::array<double, 3>{frame_.lower[0], frame_.lower[1], frame_.lower[2]});
        fields_->restoreSteps(restoredFieldSteps_);
    }
    const double t = time(step);
    FluidFields f = fluid_->computeFields(units_->fieldScales());
    fields_->beginStep(step, t);
    std::istringstream names(scene.string("output.fields"));
    for (std::string name; names >> name;) {
        if (name == "velocity")
            fields_->addVector("velocity", *f.velocity);
        else if (name == "vorticity")
            fields_->addVector("vorticity", *f.vorticity);
        else if (name == "Q")
            fields_->addScalar("Q", *f.qCriterion);
        else if (name == "pressure")
            fields_->addScalar("pressure", *f.pressure);
    }
    // Every part present at t beside the fluid, named by the part (PartOutput.h).
    std::vector<Marker> noMarkers;
    const std::vector<Marker>& markers = ib_ ? ib_->markers() : noMarkers;
    if (ib_ && forcesStep_ != step) {
        forces_ = ib_->field().gatherForces();  // collective
        forcesStep_ = step;
    }
    for (std::size_t i = 0; i < rigid_.size(); ++i)
        fields_->addPart(rigidOutput(rigid_[i], static_cast<int>(i), step, markers, forces_, frame_));
    for (std::size_t s = 0; s < flexible_.size(); ++s) {
        if (!present(flexible_[s], t)) continue;
        fields_->addPart(structureOutput(flexible_[s].name, structure(flexible_[s].name),
                                         static_cast<int>(rigid_.size() + s), markers, forces_, frame_));
    }
    fields_->endStep();
}

void SceneRun::writeSlice(long step, int axis, long index) {
    plb::Box3D box = fluid_->domain();
    if (axis == 0) box.x0 = box.x1 = index;
    if (axis == 1) box.y0 = box.y1 = index;
    if (axis == 2) box.z0 = box.z1 = index;
    const std::vector<Vec3> v = fluid_->velocities(box);  // collective, x fastest
    if (!isMainRank()) return;
    const int a = axis == 0 ? 1 : 0, b = axis == 2 ? 1 : 2;  // the in-plane axes
    const char names[3] = {'x', 'y', 'z'};
    const double toScene = frame_.velocityUnit / frame_.latticeVelocity;
    CsvSeries slice(context_.outputPath("slice_" + std::to_string(step) + ".csv"),
                    {std::string(1, names[a]), std::string(1, names[b]), "u_x", "u_y", "u_z", "speed"},
                    CsvSeries::Mode::Create);
    std::size_t m = 0;
    for (plb::plint z = box.z0; z <= box.z1; ++z)
        for (plb::plint y = box.y0; y <= box.y1; ++y)
            for (plb::plint x = box.x0; x <= box.x1; ++x, ++m) {
                const Vec3 p =
                    frame_.toScene({static_cast<double>(x), static_cast<double>(y), static_cast<double>(z)});
                const Vec3& u = v[m];
                const double speed = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]) * toScene;
                slice.append({p[a], p[b], u[0] * toScene, u[1] * toScene, u[2] * toScene, speed});
            }
    CsvSeries parts(context_.outputPath("parts_" + std::to_string(step) + ".csv"),
                    {"part", "point", "x", "y", "z"}, CsvSeries::Mode::Create);
    for (std::size_t s = 0; s < flexible_.size(); ++s) {
        if (!present(flexible_[s], time(step))) continue;
        const Eigen::Matrix3Xd& x = structure(flexible_[s].name).positions();
        for (int k = 0; k < x.cols(); ++k)
            parts.append({static_cast<double>(rigid_.size() + s), static_cast<double>(k),
                          frame_.lengthUnit * x(0, k), frame_.lengthUnit * x(1, k),
                          frame_.lengthUnit * x(2, k)});
    }
    for (std::size_t k = 0; k < rigidMarkers_.size(); ++k) {
        const Vec3 p = frame_.toScene(rigidMarkers_[k].position);
        parts.append({static_cast<double>(rigidMarkers_[k].body), static_cast<double>(k), p[0], p[1], p[2]});
    }
}

void SceneRun::loop() {
    const double cells = fluid_ ? static_cast<double>(fluid_->cellCount()) : 0.0;
    context_.runLoop(firstStep_, lastStep_, frame_.timePerStep, cells);
}

void SceneRun::finish() {
    Json& sum = summary();
    sum["end_time"] = endTime_;
    sum["settled_from_time"] = settledTime();
    if (ib_) sum["slip_residual"] = slip();
    if (fluid_) {
        const double u = frame_.latticeVelocity;
        const double energy = fluid_->averageEnergy() / (u * u);
        sum["mean_kinetic_energy"] = energy;
        sum["stable"] = Json(std::isfinite(energy) && energy < 10.0);
    }
    // Per part: the settled means of its series.
    const double from = settledTime();
    Json& parts = sum["parts"];
    for (const RigidPart& p : rigid_) {
        if (!p.immersed || !probes_.contains(p.name + ".csv")) continue;
        const ProbeSeries& series = probes_.at(p.name + ".csv");
        for (const char* c : {"force_x", "force_y", "force_z", "torque_x", "torque_y", "torque_z"})
            parts[p.name][std::string(c) + "_mean"] = series.statistics(c, from).mean;
    }
    for (const FlexiblePart& f : flexible_) {
        const FlexibleStructure& st = structure(f.name);
        Json& entry = parts[f.name];
        const Eigen::Matrix3Xd& x = st.positions();
        Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
        double area = 0.0;
        for (int k = 0; k < st.pointCount(); ++k) {
            centroid += st.pointArea(k) * x.col(k);
            area += st.pointArea(k);
        }
        centroid *= frame_.lengthUnit / area;
        Json c = Json::array();
        for (int a = 0; a < 3; ++a) c.push_back(centroid[a]);
        entry["final_centroid"] = std::move(c);
        if (vessel_) entry["height_above_bottom"] = centroid[2];  // a vessel's bottom is at z = 0
        if (probes_.contains(f.name + ".csv") && !probes_.at(f.name + ".csv").column("flatness").empty())
            entry["final_flatness"] =
                probes_.at(f.name + ".csv").column("flatness").back();  // 1 flat, -> 0 folded
        entry["max_strain"] = probes_.contains(f.name + ".csv")
                                  ? std::max(-probes_.at(f.name + ".csv").statistics("strain_min", 0.0).min,
                                             probes_.at(f.name + ".csv").statistics("strain_max", 0.0).max)
                                  : st.maxStrain();
        entry["newton_iterations"] = st.newtonIterations();
    }
    if (contact_) sum["contact"] = contact_->summary();
    context_.finish();
}

}  // namespace pibm
