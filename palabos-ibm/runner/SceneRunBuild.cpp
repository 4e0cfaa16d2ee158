// SPDX-License-Identifier: AGPL-3.0-or-later
// SceneRun: the output, the fluid, the immersed boundary with its parts, and the parts' probes.
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross(); Palabos 2.x's headers do not bring it in
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>

#include "palabos-ibm/core/Checkpoint.h"
#include "palabos-ibm/fsi/FlexibleStructure.h"
#include "palabos-ibm/fsi/FsiCoupling.h"
#include "palabos-ibm/io/FieldWriter.h"
#include "palabos-ibm/rigid/SolidCore.h"
#include "palabos-ibm/runner/SceneRunner.h"
#include "palabos-ibm/scene/Scene.h"

namespace pibm {
namespace {

constexpr double pi = 3.14159265358979323846;

// The sheet's vector area over its area: 1 flat, toward 0 as it folds onto itself. A filament's
// end-to-end distance over its length.
double flatness(const FlexibleStructure& s) {
    const Eigen::Matrix3Xd& x = s.positions();
    const int ni = s.ni(), nj = s.nj();
    if (nj == 1) {
        double length = 0.0;
        for (int i = 0; i + 1 < ni; ++i) length += (x.col(i + 1) - x.col(i)).norm();
        return length > 0.0 ? (x.col(ni - 1) - x.col(0)).norm() / length : 1.0;
    }
    Eigen::Vector3d total = Eigen::Vector3d::Zero();
    double area = 0.0;
    for (int j = 0; j + 1 < nj; ++j)
        for (int i = 0; i + 1 < ni; ++i) {
            const Eigen::Vector3d d1 = x.col(s.index(i + 1, j + 1)) - x.col(s.index(i, j));
            const Eigen::Vector3d d2 = x.col(s.index(i, j + 1)) - x.col(s.index(i + 1, j));
            const Eigen::Vector3d a = 0.5 * d1.cross(d2);
            total += a;
            area += a.norm();
        }
    return area > 0.0 ? total.norm() / area : 1.0;
}

// A structure's insertion time in a saved run: the showCase's one key for its structures (groupKey) where the
// structure's own key is not set here and the saved run has the group's, else the structure's own.
std::optional<std::string> savedInsertTime(const std::string& name, const std::string& groupKey,
                                           bool ownKeySet, const RunContext::SavedValue& saved) {
    if (!groupKey.empty() && !ownKeySet)
        if (std::optional<std::string> group = saved(groupKey)) return group;
    return saved(name + ".insertTime");
}

}  // namespace

void SceneRun::resolveRestart() {
    // A structure that was not present at the checkpoint's time may be added, removed or changed, if it is
    // not present at that time in this scene either: a fluid-only spin-up continued with structures.
    // The showCase's one insertion time for its structures (stirredTank's rags.insertTime) counts for every
    // structure without its own, in the saved run as here.
    const Scene& current = context_.scene();
    const std::string& groupKey = showCase_.structuresInsertTimeKey;
    restartDir_ = context_.restartCheckpoint(
        [&](const std::string& key, long savedStep, const RunContext::SavedValue& savedValue) {
            const double t = frame_.time(savedStep);
            const auto wasAbsent = [&](const FlexiblePart& f) {
                const std::optional<std::string> insert =
                    savedInsertTime(f.name, groupKey, current.isSet(f.name + ".insertTime"), savedValue);
                return !savedValue(f.name + ".kind") || (insert && std::stod(*insert) > t + 1e-12);
            };
            if (!groupKey.empty() && key == groupKey) {  // free if it moves no structure across t
                for (const FlexiblePart& f : flexible_)
                    if (!current.isSet(f.name + ".insertTime") && (!wasAbsent(f) || present(f, t)))
                        return false;
                return true;
            }
            for (const FlexiblePart& f : flexible_) {
                if (key.rfind(f.name + ".", 0) != 0) continue;
                return wasAbsent(f) && !present(f, t);
            }
            return false;
        });
    if (restartDir_.empty()) return;
    // The structures present at the checkpoint's time must be the saved run's, and the saved run's must be
    // here.
    const Scene& scene = context_.scene();
    const double t = frame_.time(CheckpointStore::savedStep(restartDir_));
    const std::map<std::string, std::string> saved = CheckpointStore::savedParameters(restartDir_);
    auto savedPresent = [&](const std::string& name) {
        const auto kind = saved.find(name + ".kind");
        if (kind == saved.end() || (kind->second != "sheet" && kind->second != "filament")) return false;
        const std::optional<std::string> insert =
            savedInsertTime(name, groupKey, scene.isSet(name + ".insertTime"), [&](const std::string& key) {
                const auto it = saved.find(key);
                return it == saved.end() ? std::nullopt : std::optional<std::string>(it->second);
            });
        return !insert || std::stod(*insert) <= t + 1e-12;
    };
    for (const FlexiblePart& f : flexible_)
        if (present(f, t) && !savedPresent(f.name))
            throw scene.error(f.name + ".insertTime",
                              "puts " + f.name +
                                  " into the flow before the checkpoint's time t = " + std::to_string(t) +
                                  ", where the checkpointed run had no such structure (" + restartDir_ + ")",
                              "an insertion after the checkpoint's time");
    for (const auto& [key, value] : saved) {
        if (key.size() < 5 || key.compare(key.size() - 5, 5, ".kind") != 0) continue;
        const std::string name = key.substr(0, key.size() - 5);
        if (!savedPresent(name)) continue;
        const bool here = std::any_of(flexible_.begin(), flexible_.end(),
                                      [&](const FlexiblePart& f) { return f.name == name; });
        if (!here)
            throw scene.error("checkpoint.restart",
                              "continues a run whose structure " + name + " is in the flow at t = " +
                                  std::to_string(t) + ", and this scene has no " + name,
                              "the checkpointed scene's structures");
    }
}

const FlexibleStructure& SceneRun::structure(const std::string& name) const {
    for (std::size_t s = 0; s < flexible_.size(); ++s)
        if (flexible_[s].name == name) {
            if (coupling_) return coupling_->structures().at(s);
            return solids_.at(s);
        }
    throw std::out_of_range("the scene has no flexible part " + name);
}

void SceneRun::build() {
    const Scene& scene = context_.scene();
    if (!dryRun_) context_.openOutput();
    for (const std::string& w : warnings_) log().warn(w);
    for (const std::string& n : notes_) log().info(n);
    if (units_) context_.recordUnits(*units_);
    if (hasFluid_) {
        buildFluid();
        buildImmersedBoundary();
    } else {
        for (const FlexiblePart& f : flexible_) solids_.emplace_back(f.spec, 0.0);
    }
    otherForces_.assign(flexible_.size(), Eigen::Matrix3Xd());
    Json parts = Json::object();
    for (std::size_t i = 0; i < rigid_.size(); ++i) {
        const RigidPart& p = rigid_[i];
        Json entry = Json::object();
        entry["kind"] = p.kind;
        entry["method"] = p.immersed ? "immersed" : "bounceBack";
        entry["markers"] = static_cast<long>(p.immersed ? p.body.markerCount() : 0);
        entry["retraction_dx"] = p.retraction;
        entry["solid_core_nodes"] =
            static_cast<long>(cores_.size() > i && cores_[i] ? cores_[i]->nodeCount() : 0);
        entry["rotating"] = p.rotating;
        parts[p.name] = std::move(entry);
    }
    for (std::size_t s = 0; s < flexible_.size(); ++s) {
        const FlexiblePart& f = flexible_[s];
        Json entry = Json::object();
        entry["kind"] = f.kind;
        entry["points"] = static_cast<long>(f.spec.ni * f.spec.nj);
        entry["grid"] = std::to_string(f.spec.ni) + " x " + std::to_string(f.spec.nj);
        entry["material"] = f.material;
        entry["insert_time"] = f.insertTime;
        if (coupling_) entry["added_mass"] = coupling_->structures().at(s).addedMass();
        parts[f.name] = std::move(entry);
        log().info("structure " + f.name + " (" + f.kind + ", " + std::to_string(f.spec.ni) + " x " +
                   std::to_string(f.spec.nj) + " points): " + f.material);
    }
    // parts_<step>.csv numbers the parts: rigid ones first, then the structures, in the scene's order.
    Json order = Json::array();
    for (const RigidPart& p : rigid_) order.push_back(p.name);
    for (const FlexiblePart& f : flexible_) order.push_back(f.name);
    summary()["part_order"] = std::move(order);
    summary()["parts"] = std::move(parts);
    if (fluid_) {
        summary()["domain_cells"] = Json(fluid_->cellCount());
        summary()["blocks"] = fluid_->describeBlocks();
    }
    if (ib_) summary()["ibm"] = Json(ibmParameters_.describe());
    if (coupling_) summary()["coupling"] = Json(coupling_->describe());
    addPartProbes();
    (void)scene;
}

void SceneRun::buildFluid() {
    const Scene& scene = context_.scene();
    fluid_ = makeFluid(model_, layout_.nx, layout_.ny, layout_.nz);
    fluid_->setBoundaries(boundaries_);
    if (vessel_) fluid_->addVessel(*vessel_);
    for (const RigidPart& p : rigid_)
        if (!p.immersed) fluid_->addSolid(p.inside);
    // At rest, or the free stream where faces impose one; a transverse kick behind fixed parts, if asked.
    bool stream = false;
    for (FaceCondition c : boundaries_.faces) stream = stream || c == FaceCondition::Velocity;
    const Vec3 u0 = stream ? Vec3{boundaries_.inflowVelocity[0], boundaries_.inflowVelocity[1],
                                  boundaries_.inflowVelocity[2]}
                           : Vec3{0.0, 0.0, 0.0};
    const double kick = scene.real("flow.perturbation") * frame_.latticeVelocity;
    std::vector<std::pair<Vec3, double>> behind;  // centre and length scale of each fixed part
    if (kick > 0.0)
        for (const RigidPart& p : rigid_)
            if (!p.rotating)
                behind.emplace_back(p.centre(), p.diameter > 0.0 ? p.diameter : 2.0 * p.halfExtent[1]);
    fluid_->initialize([&](plb::plint x, plb::plint y, plb::plint, double& rho, Vec3& u) {
        rho = 1.0;
        u = u0;
        for (const auto& [c, d] : behind) {
            const double dx = (static_cast<double>(x) - c[0]) / d, dy = (static_cast<double>(y) - c[1]) / d;
            if (dx > 0.5 && dx < 4.0 && std::abs(dy) < 1.0) u[1] = kick;
        }
    });
}

void SceneRun::buildImmersedBoundary() {
    const Scene& scene = context_.scene();
    const bool anyImmersed =
        std::any_of(rigid_.begin(), rigid_.end(), [](const RigidPart& p) { return p.immersed; });
    if (!anyImmersed && flexible_.empty()) return;
    ib_ = makeImmersedBoundary(*fluid_, ibmParameters_);
    if (warmStartAuto_) {
        // Rigid parts (bodies 0 .. their count - 1) start warm, flexible ones cold (SceneIbm.h has why).
        std::vector<bool> warm(rigid_.size() + flexible_.size(), false);
        for (std::size_t i = 0; i < rigid_.size(); ++i) warm[i] = true;
        ib_->setWarmStartByBody(std::move(warm));
    }
    rigidMarkers_ = rigidMarkers(rigid_, 0.0);
    loads_.assign(rigid_.size(), PartLoad{});
    coreForces_.assign(rigid_.size(), Vec3{0.0, 0.0, 0.0});
    cores_.resize(rigid_.size());
    for (std::size_t i = 0; i < rigid_.size(); ++i) {
        const RigidPart& p = rigid_[i];
        if (!p.solidCore) continue;
        const Vec3 c = p.centre();
        plb::plint lo[3], hi[3];
        const long extent[3] = {layout_.nx, layout_.ny, layout_.nz};
        for (int a = 0; a < 3; ++a) {
            const double h = a == 2 && layout_.span > 0 ? 1e9 : std::ceil(p.halfExtent[a]) + 1.0;
            lo[a] = std::max<plb::plint>(0, static_cast<plb::plint>(std::floor(c[a] - h)));
            hi[a] = std::min<plb::plint>(extent[a] - 1, static_cast<plb::plint>(std::ceil(c[a] + h)));
        }
        const plb::Box3D around(lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]);
        const NodeIndex periodic{layout_.periodic[0] ? layout_.nx : 0, layout_.periodic[1] ? layout_.ny : 0,
                                 layout_.periodic[2] ? layout_.nz : 0};
        cores_[i] = makeSolidCore(
            *fluid_,
            solidCoreNodes(p.inside, rigidMarkers_, ibmParameters_.kernel.halfWidth(), around, periodic));
    }
    if (!flexible_.empty()) {
        LatticeFrame lattice;
        lattice.origin = structureOrigin_;
        lattice.cellsPerLength = units_->cellsPerLength();
        lattice.latticeVelocity = units_->latticeVelocity();
        CouplingParameters parameters;
        parameters.scheme = parseCouplingScheme(scene.string("coupling.scheme"));
        parameters.addedMassFactor = scene.real("coupling.addedMassFactor");
        coupling_ = std::make_unique<FsiCoupling>(*ib_, lattice, parameters);
        for (std::size_t s = 0; s < flexible_.size(); ++s) {
            coupling_->add(flexible_[s].spec);
            coupling_->setPresent(static_cast<int>(s), present(flexible_[s], 0.0));
        }
    }
    long markers = static_cast<long>(rigidMarkers_.size());
    if (coupling_) markers += coupling_->markerCount();
    summary()["markers"] = Json(markers);
}

void SceneRun::addPartProbes() {
    const Scene& scene = context_.scene();
    const double L = frame_.lengthUnit, U = frame_.velocityUnit;
    const double forceScale = frame_.densityUnit * U * U * L * L;  // rho_f U^2 L^2 in scene units
    const double energyScale = forceScale * L;
    for (std::size_t i = 0; i < rigid_.size(); ++i) {
        const RigidPart& p = rigid_[i];
        if (!p.immersed) continue;
        std::vector<std::string> columns{"force_x", "force_y", "force_z", "torque_x", "torque_y", "torque_z"};
        if (p.rotating) columns.push_back("revolutions");
        probes_.add(p.name + ".csv", columns, probeEvery_, [this, i](long step) {
            computeLoads(step);
            const PartLoad& l = loads_[i];
            std::vector<double> row;
            for (int a = 0; a < 3; ++a) row.push_back(frame_.forceToScene(l.force[a]));
            for (int a = 0; a < 3; ++a) row.push_back(frame_.torqueToScene(l.torque[a]));
            const RigidPart& part = rigid_[i];
            if (part.rotating) {
                const Vec3& w = part.body.motion().angularVelocity;
                const double omega = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
                row.push_back(omega * part.body.motion().angle(static_cast<double>(step)) / (2.0 * pi));
            }
            return row;
        });
    }
    for (std::size_t s = 0; s < flexible_.size(); ++s) {
        const FlexiblePart& f = flexible_[s];
        std::vector<std::string> columns;
        for (const TrackedPoint& t : f.tracked)
            for (const char* c : {"_x", "_y", "_z"}) columns.push_back(t.label + c);
        for (const char* c : {"centroid_x", "centroid_y", "centroid_z", "extent_x", "extent_y", "extent_z",
                              "strain_min", "strain_max", "speed_max", "newton_iterations", "kinetic_energy",
                              "elastic_energy", "force_x", "force_y", "force_z", "flatness", "present"})
            columns.push_back(c);
        probes_.add(f.name + ".csv", columns, probeEvery_,
                    [this, s, L, U, forceScale, energyScale](long step) {
                        const FlexiblePart& part = flexible_[s];
                        const FlexibleStructure& st = structure(part.name);
                        const Eigen::Matrix3Xd& x = st.positions();
                        std::vector<double> row;
                        for (const TrackedPoint& t : part.tracked)
                            for (int c = 0; c < 3; ++c) row.push_back(L * x(c, t.index));
                        const Eigen::Vector3d lo = x.rowwise().minCoeff(), hi = x.rowwise().maxCoeff();
                        Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
                        double area = 0.0;
                        for (int k = 0; k < st.pointCount(); ++k) {
                            centroid += st.pointArea(k) * x.col(k);
                            area += st.pointArea(k);
                        }
                        centroid /= area;
                        for (int c = 0; c < 3; ++c) row.push_back(L * centroid[c]);
                        for (int c = 0; c < 3; ++c) row.push_back(L * (hi[c] - lo[c]));
                        const auto [strainLo, strainHi] = st.strainRange();
                        row.push_back(strainLo);
                        row.push_back(strainHi);
                        row.push_back(U * st.maxSpeed());
                        row.push_back(static_cast<double>(st.lastNewtonIterations()));
                        row.push_back(energyScale * st.kineticEnergy());
                        row.push_back(energyScale * st.elasticEnergy());
                        const Eigen::Vector3d force = st.fluidForce();
                        for (int c = 0; c < 3; ++c) row.push_back(forceScale * force[c]);
                        row.push_back(flatness(st));
                        row.push_back(present(part, time(step)) ? 1.0 : 0.0);
                        if (!x.allFinite())
                            throw Divergence("structure position", NAN, step, "the structure " + part.name,
                                             "finite positions");
                        return row;
                    });
    }
    const double fluidEvery = scene.real("output.fluidEvery");
    if (fluid_ && fluidEvery > 0.0) {
        const double u = frame_.latticeVelocity;
        probes_.add("fluid.csv", {"mean_kinetic_energy", "mean_density"}, frame_.steps(fluidEvery),
                    [this, u](long) {
                        const double e =
                            fluid_->averageEnergy() / (u * u) * frame_.velocityUnit * frame_.velocityUnit;
                        return std::vector<double>{e, fluid_->averageDensity()};
                    });
    }
}

}  // namespace pibm
