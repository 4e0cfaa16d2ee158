// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/fsi/FlexibleStructure.h"

#include "palabos-ibm/io/StateArchive.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

#include "palabos-ibm/solid/SolidSolver.h"

namespace pibm {

namespace {

Eigen::Vector3d toEigen(const std::array<double, 3>& a) {
    return Eigen::Vector3d(a[0], a[1], a[2]);
}

std::unique_ptr<SolidSolver> makeSolver(const StructureSpec& spec, double addedMass) {
    if (addedMass < 0.0) throw std::invalid_argument("FlexibleStructure: negative added mass");
    const LagrangianGrid grid =
        spec.nj == 1 ? LagrangianGrid::filament(spec.ni, spec.spacing, toEigen(spec.origin),
                                                toEigen(spec.e1).normalized())
                     : LagrangianGrid::flatSheet(spec.ni, spec.nj, spec.spacing, toEigen(spec.origin),
                                                 toEigen(spec.e1), toEigen(spec.e2));
    SolidParameters parameters;
    parameters.density = spec.density + addedMass;
    parameters.elastic.stretch1 = spec.tension;
    parameters.elastic.stretch2 = spec.nj > 1 ? spec.tension : 0.0;
    parameters.elastic.shear = spec.nj > 1 ? spec.shear : 0.0;
    parameters.elastic.bend1 = spec.bending;
    parameters.elastic.bend2 = spec.nj > 1 ? spec.bending : 0.0;
    parameters.elastic.twist = spec.nj > 1 ? spec.twist : 0.0;
    // The solver multiplies G by its inertia drho + m_a; the weight is drho G (the paper's eq. (7)), so
    // G is scaled by drho / (drho + m_a). Unscaled, m_a = O(dx) added weight to the structure: 44 % more
    // at the L/16 filament (rho* = 1.5, m_a = 0.67), which stretched it and cut its flapping amplitude.
    const double inertia = spec.density + addedMass;
    parameters.gravity = toEigen(spec.gravity) * (inertia > 0.0 ? spec.density / inertia : 0.0);
    parameters.edges = spec.edges;
    TimeIntegration integration;
    integration.scheme = spec.explicitScheme ? TimeScheme::Explicit : TimeScheme::Implicit;
    integration.theta = spec.theta;
    integration.newtonTolerance = spec.newtonTolerance;
    integration.maxNewtonIterations = spec.maxNewtonIterations;
    return std::make_unique<SolidSolver>(grid, parameters, integration);
}

}  // namespace

FlexibleStructure::FlexibleStructure(const StructureSpec& spec, double addedMass)
    : spec_(spec), addedMass_(addedMass), solver_(makeSolver(spec, addedMass)) {}

FlexibleStructure::~FlexibleStructure() = default;
FlexibleStructure::FlexibleStructure(FlexibleStructure&&) noexcept = default;
FlexibleStructure& FlexibleStructure::operator=(FlexibleStructure&&) noexcept = default;

const Eigen::Matrix3Xd& FlexibleStructure::positions() const {
    return solver_->positions();
}

const Eigen::Matrix3Xd& FlexibleStructure::velocities() const {
    return solver_->velocities();
}

double FlexibleStructure::returnedAddedMass() const {
    return std::min(addedMass_, spec_.density);
}

double FlexibleStructure::pointArea(int k) const {
    return solver_->grid().pointWeight(k);
}

double FlexibleStructure::time() const {
    return solver_->time();
}

void FlexibleStructure::setExtraForce(const Eigen::Matrix3Xd& forcePerArea) {
    if (forcePerArea.cols() != pointCount())
        throw std::invalid_argument("FlexibleStructure " + spec_.name + ": extra force for " +
                                    std::to_string(forcePerArea.cols()) + " points, expected " +
                                    std::to_string(pointCount()));
    extraForce_ = forcePerArea;
}

void FlexibleStructure::step(double dt, const Eigen::Matrix3Xd& fluidForcePerArea) {
    step(dt, fluidForcePerArea, Eigen::Matrix3Xd());
}

void FlexibleStructure::step(double dt, const Eigen::Matrix3Xd& fluidForce,
                             const Eigen::Matrix3Xd& otherForcePerArea) {
    lastFluidForce_.setZero();
    for (int k = 0; k < pointCount(); ++k) lastFluidForce_ += fluidForce.col(k) * pointArea(k);
    // The fluid's force and the others (weight, contact: given here, or set with setExtraForce) act together.
    Eigen::Matrix3Xd total = fluidForce;
    if (otherForcePerArea.cols() > 0) total += otherForcePerArea;
    if (extraForce_.cols() > 0) total += extraForce_;
    const Eigen::Matrix3Xd* force = &total;
    if (addedMass_ > 0.0) {
        // (drho + m_a) a^{n+1} = E + f^n + m_a a_n^n: the added mass moved to the left-hand side is given
        // back on the right with the normal part a_n of the last acceleration, so that smooth motion keeps
        // the inertia drho (the fluid's own added mass is in f^n) and only the coupling's step-to-step mode
        // sees drho + m_a. Normal only: a thin structure's added mass acts on its normal motion.
        if (previousVelocities_.cols() != pointCount()) previousVelocities_ = solver_->velocities();
        const Eigen::Matrix3Xd acceleration =
            normalComponents((solver_->velocities() - previousVelocities_) / dt);
        solver_->setExternalForce(*force + returnedAddedMass() * acceleration);
        previousVelocities_ = solver_->velocities();
    } else {
        solver_->setExternalForce(*force);
    }
    solver_->step(dt);
}

void FlexibleStructure::releaseEdges() {
    StructureSpec spec = spec_;
    spec.edges = EdgeConditions{};  // all free
    std::unique_ptr<SolidSolver> solver = makeSolver(spec, addedMass_);
    solver->setPositions(solver_->positions());
    solver->setVelocities(solver_->velocities());
    spec_ = spec;
    solver_ = std::move(solver);
}

void FlexibleStructure::save(StateWriter& out, const std::string& prefix) const {
    solver_->save(out, prefix + ".solid");
    out.put(prefix + ".lastFluidForce", lastFluidForce_.data(), 3);
    out.putInteger(prefix + ".previousVelocities", previousVelocities_.cols());
    out.put(prefix + ".previousVelocities", previousVelocities_.data(),
            static_cast<std::size_t>(previousVelocities_.size()));
}

void FlexibleStructure::load(StateReader& in, const std::string& prefix) {
    solver_->load(in, prefix + ".solid");
    in.get(prefix + ".lastFluidForce", lastFluidForce_.data(), 3);
    const long columns = in.getInteger(prefix + ".previousVelocities");
    if (columns != 0 && columns != pointCount())
        throw std::runtime_error("state archive " + in.path() + ": " + prefix + " has " +
                                 std::to_string(columns) + " points, expected " +
                                 std::to_string(pointCount()));
    previousVelocities_.resize(3, columns);
    in.get(prefix + ".previousVelocities", previousVelocities_.data(),
           static_cast<std::size_t>(previousVelocities_.size()));
}

template <class EdgeVisitor>
void FlexibleStructure::forEachEdge(EdgeVisitor&& visit) const {
    for (int j = 0; j < spec_.nj; ++j)
        for (int i = 0; i + 1 < spec_.ni; ++i) visit(index(i, j), index(i + 1, j));
    for (int j = 0; j + 1 < spec_.nj; ++j)
        for (int i = 0; i < spec_.ni; ++i) visit(index(i, j), index(i, j + 1));
}

std::pair<double, double> FlexibleStructure::strainRange() const {
    const Points& x = solver_->positions();
    const Points& x0 = solver_->grid().reference();
    double lo = 0.0, hi = 0.0;
    forEachEdge([&](int a, int b) {
        const double t0 = (x0.col(b) - x0.col(a)).squaredNorm();
        const double strain = ((x.col(b) - x.col(a)).squaredNorm() - t0) / t0;
        lo = std::min(lo, strain);
        hi = std::max(hi, strain);
    });
    return {lo, hi};
}

double FlexibleStructure::maxEdgeLength() const {
    const Points& x = solver_->positions();
    double longest = 0.0;
    forEachEdge([&](int a, int b) { longest = std::max(longest, (x.col(b) - x.col(a)).squaredNorm()); });
    return std::sqrt(longest);
}

double FlexibleStructure::maxStrain() const {
    const auto [lo, hi] = strainRange();
    return std::max(-lo, hi);
}

Eigen::Matrix3Xd FlexibleStructure::normalComponents(const Eigen::Matrix3Xd& vectors) const {
    const Points& x = solver_->positions();
    Eigen::Matrix3Xd out(3, pointCount());
    // Central differences along i and j (one-sided on the edges).
    const auto along = [&](int i, int j, bool first) -> Eigen::Vector3d {
        if (first)
            return x.col(index(std::min(i + 1, spec_.ni - 1), j)) - x.col(index(std::max(i - 1, 0), j));
        return x.col(index(i, std::min(j + 1, spec_.nj - 1))) - x.col(index(i, std::max(j - 1, 0)));
    };
    for (int j = 0; j < spec_.nj; ++j)
        for (int i = 0; i < spec_.ni; ++i) {
            const int k = index(i, j);
            const Eigen::Vector3d t1 = along(i, j, true).normalized();
            if (spec_.nj > 1) {  // a sheet: along its normal
                const Eigen::Vector3d n = t1.cross(along(i, j, false)).normalized();
                out.col(k) = n * n.dot(vectors.col(k));
            } else {  // a filament: the plane normal to its tangent
                out.col(k) = vectors.col(k) - t1 * t1.dot(vectors.col(k));
            }
        }
    return out;
}

double FlexibleStructure::maxSpeed() const {
    const Points& v = solver_->velocities();
    return v.cols() == 0 ? 0.0 : v.colwise().norm().maxCoeff();
}

double FlexibleStructure::kineticEnergy() const {
    const Points& v = solver_->velocities();
    double e = 0.0;
    for (int k = 0; k < pointCount(); ++k) e += 0.5 * spec_.density * pointArea(k) * v.col(k).squaredNorm();
    return e;
}

double FlexibleStructure::elasticEnergy() const {
    return solver_->elasticEnergy();
}

long FlexibleStructure::newtonIterations() const {
    return solver_->totalNewtonIterations();
}

int FlexibleStructure::lastNewtonIterations() const {
    return solver_->lastNewtonIterations();
}

Eigen::Vector3d FlexibleStructure::fluidForce() const {
    return lastFluidForce_;
}

}  // namespace pibm
