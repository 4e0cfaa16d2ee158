// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/solid/SolidSolver.h"

#include "palabos-ibm/io/StateArchive.h"

#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace pibm {

SolidSolver::SolidSolver(LagrangianGrid grid, SolidParameters parameters, TimeIntegration integration)
    : grid_(std::move(grid)),
      parameters_(parameters),
      integration_(integration),
      model_(grid_, parameters_.elastic, parameters_.edges),
      weight_(grid_.size()),
      x_(grid_.reference()),
      v_(Points::Zero(3, grid_.size())),
      externalForce_(Points::Zero(3, grid_.size())),
      dof_(static_cast<std::size_t>(3 * grid_.size()), -1),
      linearSolver_(integration.linearSolver) {
    if (!(parameters_.density >= 0.0)) throw std::invalid_argument("solid: the density must be >= 0");
    if (integration_.theta < 0.5 || integration_.theta > 1.0)
        throw std::invalid_argument("solid: theta must lie in [1/2, 1]");
    if (integration_.scheme == TimeScheme::Explicit && parameters_.density == 0.0)
        throw std::invalid_argument("solid: the explicit scheme needs a density > 0 (massless: implicit)");
    for (int k = 0; k < grid_.size(); ++k) {
        weight_[k] = grid_.pointWeight(k);
        if (heldPoints()[static_cast<std::size_t>(k)]) continue;
        for (int c = 0; c < 3; ++c) dof_[static_cast<std::size_t>(3 * k + c)] = unknowns_++;
    }
}

void SolidSolver::setPositions(const Points& x) {
    if (x.cols() != x_.cols()) throw std::invalid_argument("solid: setPositions with the wrong point count");
    for (int k = 0; k < grid_.size(); ++k)
        if (!heldPoints()[static_cast<std::size_t>(k)]) x_.col(k) = x.col(k);
    previousSteps_.clear();  // a state set from outside: nothing to extrapolate from
}

void SolidSolver::setVelocities(const Points& v) {
    if (v.cols() != v_.cols()) throw std::invalid_argument("solid: setVelocities with the wrong point count");
    for (int k = 0; k < grid_.size(); ++k)
        if (!heldPoints()[static_cast<std::size_t>(k)]) v_.col(k) = v.col(k);
    previousSteps_.clear();
}

void SolidSolver::setExternalForce(const Points& forcePerArea) {
    if (forcePerArea.cols() != x_.cols())
        throw std::invalid_argument("solid: setExternalForce with the wrong point count");
    externalForce_ = forcePerArea;
}

void SolidSolver::clearExternalForce() {
    externalForce_.setZero();
}

Points SolidSolver::elasticForce(const Points& x) const {
    Points f = model_.nodalForce(x);
    for (int k = 0; k < grid_.size(); ++k) f.col(k) /= weight_[k];
    return f;
}

Points SolidSolver::totalNodalForce(const Points& x) const {
    Points f = model_.nodalForce(x);
    for (int k = 0; k < grid_.size(); ++k)
        f.col(k) += weight_[k] * (parameters_.density * parameters_.gravity + externalForce_.col(k));
    return f;
}

double SolidSolver::kineticEnergy() const {
    double e = 0.0;
    for (int k = 0; k < grid_.size(); ++k)
        e += 0.5 * parameters_.density * weight_[k] * v_.col(k).squaredNorm();
    return e;
}

double SolidSolver::gravitationalEnergy() const {
    double e = 0.0;
    for (int k = 0; k < grid_.size(); ++k)
        e -= parameters_.density * weight_[k] * parameters_.gravity.dot(x_.col(k));
    return e;
}

double SolidSolver::explicitTimeStepLimit() const {
    const ElasticCoefficients& c = parameters_.elastic;
    const double rho = parameters_.density, h = grid_.spacing();
    double limit = std::numeric_limits<double>::infinity();
    const double phi = std::max({c.stretch1, c.stretch2, c.shear});
    if (phi > 0.0) limit = std::min(limit, h * std::sqrt(rho / (2.0 * phi)));
    const double zeta = std::max({c.bend1, c.bend2, c.twist});
    if (zeta > 0.0) limit = std::min(limit, h * h / (2.0 * std::sqrt(zeta / rho)));
    return limit;
}

void SolidSolver::step(double dt) {
    if (!(dt > 0.0)) throw std::invalid_argument("solid: the time step must be positive");
    if (integration_.scheme == TimeScheme::Explicit)
        stepExplicit(dt);
    else
        stepImplicit(dt);
    time_ += dt;
    checkFinite();
}

void SolidSolver::stepExplicit(double dt) {
    const Points f = totalNodalForce(x_);
    for (int k = 0; k < grid_.size(); ++k) {
        if (heldPoints()[static_cast<std::size_t>(k)]) continue;
        v_.col(k) += (dt / (parameters_.density * weight_[k])) * f.col(k);
        x_.col(k) += dt * v_.col(k);
    }
}

Eigen::VectorXd SolidSolver::unknownsOf(const Points& p) const {
    Eigen::VectorXd u(unknowns_);
    for (std::size_t e = 0; e < dof_.size(); ++e)
        if (dof_[e] >= 0) u[dof_[e]] = p.data()[e];
    return u;
}

void SolidSolver::setUnknowns(const Eigen::VectorXd& u, Points& p) const {
    for (std::size_t e = 0; e < dof_.size(); ++e)
        if (dof_[e] >= 0) p.data()[e] = u[dof_[e]];
}

Points SolidSolver::firstGuess(const Points& inertialTarget) const {
    if (previousSteps_.size() < 3) return inertialTarget;
    Points y = 3.0 * (previousSteps_[2] - previousSteps_[1]) + previousSteps_[0];
    for (int k = 0; k < grid_.size(); ++k)
        if (heldPoints()[static_cast<std::size_t>(k)]) y.col(k) = x_.col(k);
    return y;
}

void SolidSolver::computeResidual(const Points& y, const Points& inertialTarget, double c,
                                  Eigen::VectorXd& r) const {
    const Points f = totalNodalForce(y);
    for (int k = 0; k < grid_.size(); ++k) {
        const double m = parameters_.density * weight_[k];
        for (int d = 0; d < 3; ++d) {
            const int u = dof_[static_cast<std::size_t>(3 * k + d)];
            if (u >= 0) r[u] = m * (y(d, k) - inertialTarget(d, k)) - c * f(d, k);
        }
    }
}

void SolidSolver::refactorize(const Points& y, double c) {
    assembleJacobian(y, c);
    factorizationPoint_ = y;
    linearSolver_.factorize(jacobian_);
    factorized_ = true;
    factorizedScale_ = c;
    ++factorizations_;
}

void SolidSolver::stepImplicit(double dt) {
    // Unknown Y = X^{n+theta}:  M (Y - X^n - theta dt V^n) - theta^2 dt^2 F(Y) = 0,
    // Jacobian M + theta^2 dt^2 H(Y). Massless: theta = 1, i.e. the equilibrium F(X^{n+1}) = 0.
    const double theta = parameters_.density > 0.0 ? integration_.theta : 1.0;
    const double c = theta * theta * dt * dt;
    const int n = grid_.size();
    Points inertialTarget = x_ + (theta * dt) * v_;  // X^n + theta dt V^n
    for (int k = 0; k < n; ++k)
        if (heldPoints()[static_cast<std::size_t>(k)]) inertialTarget.col(k) = x_.col(k);
    if (c != previousScale_) previousSteps_.clear();
    Points y = firstGuess(inertialTarget);

    // Chord Newton on one kept factorisation, Anderson-accelerated: with f_k the chord update at Y_k and
    // the differences dF, dY of the last m updates and iterates, Y_k+1 = Y_k + f_k - (dY + dF) gamma,
    // gamma = argmin |f_k - dF gamma|.
    const int depth = std::max(0, integration_.andersonDepth);
    const int refreshAfter = std::max(1, integration_.refreshAfter);
    const double tolerance = integration_.newtonTolerance * grid_.spacing();
    bool refresh = !factorized_ || c != factorizedScale_ || lastNewtonIterations_ > refreshAfter;
    Eigen::VectorXd residual(unknowns_), yu = unknownsOf(y), previousUpdate, previousIterate;
    Eigen::MatrixXd updateDifferences(unknowns_, depth), iterateDifferences(unknowns_, depth);
    int stored = 0, onThisMatrix = 0, iteration = 0;
    double previousSize = 0.0;
    for (;; ++iteration) {
        if (iteration == integration_.maxNewtonIterations)
            throw std::runtime_error("solid: Newton did not converge in " + std::to_string(iteration) +
                                     " iterations at t = " + std::to_string(time_));
        computeResidual(y, inertialTarget, c, residual);
        if (refresh) {
            refactorize(y, c);
            refresh = false;
            stored = onThisMatrix = 0;
            previousUpdate.resize(0);
        }
        const Eigen::VectorXd update = linearSolver_.solve(-residual);
        if (!update.allFinite()) throw std::runtime_error("solid: non-finite Newton update");
        const double size = update.lpNorm<Eigen::Infinity>();
        if (size <= tolerance) {
            yu += update;
            setUnknowns(yu, y);
            break;
        }
        // A new matrix after 2 refreshAfter iterations on this one, or at once when the iteration diverges.
        if (++onThisMatrix >= 2 * refreshAfter || (onThisMatrix > 1 && size > 2.0 * previousSize))
            refresh = true;
        previousSize = size;
        Eigen::VectorXd next = yu + update;
        if (depth > 0 && previousUpdate.size() > 0) {
            // The newest difference replaces the oldest (a ring of `depth` columns).
            const int slot = stored < depth ? stored++ : (onThisMatrix - 2) % depth;
            updateDifferences.col(slot) = update - previousUpdate;
            iterateDifferences.col(slot) = yu - previousIterate;
            const Eigen::VectorXd gamma =
                updateDifferences.leftCols(stored).colPivHouseholderQr().solve(update);
            next -= (iterateDifferences.leftCols(stored) + updateDifferences.leftCols(stored)) * gamma;
        }
        previousUpdate = update;
        previousIterate = yu;
        yu = next;
        setUnknowns(yu, y);
    }
    lastNewtonIterations_ = iteration + 1;
    totalNewtonIterations_ += lastNewtonIterations_;
    previousSteps_.push_back(y);
    if (previousSteps_.size() > 3) previousSteps_.erase(previousSteps_.begin());
    previousScale_ = c;

    // X^{n+1} = X^n + (Y - X^n) / theta;  V^{n+1} = (V^theta - (1 - theta) V^n) / theta.
    const Points vTheta = (y - x_) / (theta * dt);
    v_ = (vTheta - (1.0 - theta) * v_) / theta;
    x_ += (y - x_) / theta;
    for (int k = 0; k < n; ++k)
        if (heldPoints()[static_cast<std::size_t>(k)]) v_.col(k).setZero();
}

void SolidSolver::buildJacobianPattern() {
    ElasticModel::Triplets pattern;
    pattern.reserve(hessian_.size() + static_cast<std::size_t>(unknowns_));
    for (const auto& t : hessian_) {
        const int r = dof_[static_cast<std::size_t>(t.row())], q = dof_[static_cast<std::size_t>(t.col())];
        if (r >= 0 && q >= 0) pattern.emplace_back(r, q, 1.0);
    }
    for (int u = 0; u < unknowns_; ++u) pattern.emplace_back(u, u, 1.0);
    jacobian_.resize(unknowns_, unknowns_);
    jacobian_.setFromTriplets(pattern.begin(), pattern.end());
    jacobian_.makeCompressed();
    const auto locate = [this](int r, int q) {
        const int* rows = jacobian_.innerIndexPtr();
        const int* first = rows + jacobian_.outerIndexPtr()[q];
        const int* last = rows + jacobian_.outerIndexPtr()[q + 1];
        return static_cast<int>(std::lower_bound(first, last, r) - rows);
    };
    hessianSlot_.assign(hessian_.size(), -1);
    for (std::size_t e = 0; e < hessian_.size(); ++e) {
        const int r = dof_[static_cast<std::size_t>(hessian_[e].row())];
        const int q = dof_[static_cast<std::size_t>(hessian_[e].col())];
        if (r >= 0 && q >= 0) hessianSlot_[e] = locate(r, q);
    }
    massSlot_.resize(static_cast<std::size_t>(unknowns_));
    for (int u = 0; u < unknowns_; ++u) massSlot_[static_cast<std::size_t>(u)] = locate(u, u);
}

void SolidSolver::assembleJacobian(const Points& y, double c) {
    hessian_.clear();
    model_.addHessian(y, c, hessian_);
    if (hessianSlot_.size() != hessian_.size()) buildJacobianPattern();
    double* values = jacobian_.valuePtr();
    std::fill(values, values + jacobian_.nonZeros(), 0.0);
    for (std::size_t e = 0; e < hessian_.size(); ++e)
        if (hessianSlot_[e] >= 0) values[hessianSlot_[e]] += hessian_[e].value();
    for (int k = 0; k < grid_.size(); ++k)
        for (int d = 0; d < 3; ++d) {
            const int u = dof_[static_cast<std::size_t>(3 * k + d)];
            if (u >= 0) values[massSlot_[static_cast<std::size_t>(u)]] += parameters_.density * weight_[k];
        }
}

void SolidSolver::save(StateWriter& out, const std::string& prefix) const {
    auto put = [&](const char* name, const Points& p) {
        out.put(prefix + "." + name, p.data(), static_cast<std::size_t>(p.size()));
    };
    put("x", x_);
    put("v", v_);
    put("externalForce", externalForce_);
    out.put(prefix + ".time", time_);
    out.putInteger(prefix + ".lastNewtonIterations", lastNewtonIterations_);
    out.putInteger(prefix + ".totalNewtonIterations", totalNewtonIterations_);
    out.putInteger(prefix + ".factorizations", factorizations_);
    out.putInteger(prefix + ".factorized", factorized_ ? 1 : 0);
    out.put(prefix + ".factorizedScale", factorizedScale_);
    if (factorized_) put("factorizationPoint", factorizationPoint_);
    out.putInteger(prefix + ".previousSteps", static_cast<long>(previousSteps_.size()));
    out.put(prefix + ".previousScale", previousScale_);
    for (const Points& p : previousSteps_) put("previousStep", p);
}

void SolidSolver::load(StateReader& in, const std::string& prefix) {
    const auto n = static_cast<std::size_t>(3 * grid_.size());
    auto get = [&](const char* name, Points& p) {
        p.resize(3, grid_.size());
        in.get(prefix + "." + name, p.data(), n);
    };
    get("x", x_);
    get("v", v_);
    get("externalForce", externalForce_);
    time_ = in.getValue(prefix + ".time");
    lastNewtonIterations_ = static_cast<int>(in.getInteger(prefix + ".lastNewtonIterations"));
    totalNewtonIterations_ = in.getInteger(prefix + ".totalNewtonIterations");
    factorizations_ = in.getInteger(prefix + ".factorizations");
    factorized_ = in.getInteger(prefix + ".factorized") != 0;
    factorizedScale_ = in.getValue(prefix + ".factorizedScale");
    if (factorized_) {
        // The same matrix from the same point: the chord-Newton iterations continue unchanged.
        get("factorizationPoint", factorizationPoint_);
        assembleJacobian(factorizationPoint_, factorizedScale_);
        linearSolver_.factorize(jacobian_);
    }
    const long steps = in.getInteger(prefix + ".previousSteps");
    if (steps < 0 || steps > 3)
        throw std::runtime_error(in.path() + ": " + prefix + ".previousSteps out of range");
    previousScale_ = in.getValue(prefix + ".previousScale");
    previousSteps_.assign(static_cast<std::size_t>(steps), Points());
    for (Points& p : previousSteps_) get("previousStep", p);
}

void SolidSolver::checkFinite() const {
    if (!x_.allFinite() || !v_.allFinite())
        throw std::runtime_error("solid: the state is no longer finite at t = " + std::to_string(time_));
}

}  // namespace pibm
