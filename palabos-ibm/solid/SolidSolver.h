// SPDX-License-Identifier: AGPL-3.0-or-later
// The thin-solid solver of equation (7) of the paper, alone (no fluid):
//
//   drho X_tt = sum_ij d_i(sigma_ij d_j X) - d2_ij(zeta_ij d2_ij X) + drho G + F_ext
//
// on a LagrangianGrid (filament or sheet), forces from ElasticModel, lumped trapezoidal mass.
// Units are the caller's, consistently (SolidScaling.h converts the non-dimensional groups).
//
// Use from the immersed boundary (per fluid step dt):
//
//   SolidSolver solid(grid, parameters);            // parameters.density = drho, may be 0
//   solid.setExternalForce(f);                      // 3 x N, force per unit area (length): -eps rho_f g
//   solid.step(dt);                                 // advances positions() and velocities()
//   const Points& X = solid.positions();            // where to interpolate / spread
//   const Points& U = solid.velocities();           // the velocity the fluid must match at X
//
// drho = 0 (massless): step() solves the quasi-static equilibrium  elastic + F_ext = 0  (Newton) and
// velocities() = (X^{n+1} - X^n) / dt. For a Peskin-style massless coupling, where markers move with
// the fluid, call elasticForce(X) (force per unit area, at any X) and setPositions(X) instead of step().
//
// Time schemes (TimeIntegration):
//   Implicit, theta = 1/2 (default): the implicit midpoint rule, second order, symplectic; no
//     numerical damping (|amplification| = 1 for a linear oscillator) and a period lengthened by
//     (omega dt)^2 / 12. Stable for any dt (A-stable), solved by a chord Newton with the Gauss-Newton Hessian
//     (below).
//   Implicit, theta in (1/2, 1]: X^{n+theta} = (1-theta) X^n + theta X^{n+1} carries the forces; for a
//     linear oscillator the amplification is (1 + i (1-theta) w) / (1 - i theta w), w = omega dt, i.e.
//     |A|^2 = (1 + (1-theta)^2 w^2) / (1 + theta^2 w^2) per step (theta = 1: backward Euler). First order.
//   Explicit: the paper's first-order scheme (symplectic Euler: V += dt a(X); X += dt V). Stable only for
//     dt <= ds sqrt(drho / E_s) with E_s = 2 phi (stretching) and dt <= ds^2 / (2 sqrt(zeta / drho))
//     (bending): explicitTimeStepLimit(). Needs drho > 0.
//
// The implicit step's nonlinear solve (docs/solid.md, "Newton"): the first guess extrapolates the last three
// steps' X^{n+theta} (quadratically; X^n + theta dt V^n until there are three); the iteration is a chord
// Newton, one factorisation of M + theta^2 dt^2 H kept over many steps, accelerated by Anderson mixing of its
// last `andersonDepth` updates (type II, Walker & Ni 2011), which restores the convergence the kept matrix
// loses as the sheet turns. The matrix is refactorised at the next step's first guess when a step needed
// more than `refreshAfter` iterations, and within a step after 2 refreshAfter iterations on one matrix or
// when the updates grow.
#pragma once

#include <string>
#include <vector>

#include "palabos-ibm/solid/EdgeConditions.h"
#include "palabos-ibm/solid/ElasticModel.h"
#include "palabos-ibm/solid/LagrangianGrid.h"
#include "palabos-ibm/solid/SparseLinearSolver.h"

namespace pibm {

class StateReader;
class StateWriter;

struct SolidParameters {
    double density = 1.0;  // drho: mass per unit area (length) in excess of the fluid; 0: massless
    ElasticCoefficients elastic;
    Eigen::Vector3d gravity = Eigen::Vector3d::Zero();  // G
    EdgeConditions edges;
};

enum class TimeScheme { Explicit, Implicit };

struct TimeIntegration {
    TimeScheme scheme = TimeScheme::Implicit;
    double theta = 0.5;  // implicit only, in [1/2, 1]
    LinearSolverKind linearSolver = LinearSolverKind::Cholmod;
    double newtonTolerance = 1e-10;  // on max |dX| / ds
    int maxNewtonIterations = 100;
    int andersonDepth = 3;  // updates mixed by the Anderson acceleration; 0: the plain chord iteration
    int refreshAfter = 10;  // Newton iterations of one step beyond which the matrix is refactorised
};

class SolidSolver {
public:
    // Starts at rest in the grid's reference shape. Throws std::invalid_argument for a negative
    // density, theta outside [1/2, 1], or the explicit scheme with density 0.
    SolidSolver(LagrangianGrid grid, SolidParameters parameters, TimeIntegration integration = {});

    // Advances by dt. Throws std::runtime_error when Newton does not converge (implicit) or the
    // state stops being finite.
    void step(double dt);

    const LagrangianGrid& grid() const { return grid_; }
    const SolidParameters& parameters() const { return parameters_; }
    const TimeIntegration& integration() const { return integration_; }
    const Points& positions() const { return x_; }
    const Points& velocities() const { return v_; }
    double time() const { return time_; }
    int pointCount() const { return grid_.size(); }
    const std::vector<bool>& heldPoints() const { return model_.heldPoints(); }

    // State setters (the held points keep their reference position and zero velocity).
    void setPositions(const Points& x);
    void setVelocities(const Points& v);
    // External force per unit area (length), 3 x N; kept until changed.
    void setExternalForce(const Points& forcePerArea);
    void clearExternalForce();
    const Points& externalForce() const { return externalForce_; }

    // The elastic force per unit area (length) at x: sum_ij d_i(sigma_ij d_j X) - d2_ij(gamma_ij ...).
    Points elasticForce(const Points& x) const;
    Points elasticForce() const { return elasticForce(x_); }

    // Energies (per the caller's units): kinetic, elastic, gravitational (-drho G.X integrated).
    double kineticEnergy() const;
    double elasticEnergy() const { return model_.energy(x_); }
    double gravitationalEnergy() const;
    double totalEnergy() const { return kineticEnergy() + elasticEnergy() + gravitationalEnergy(); }

    // The explicit scheme's stability limit (infinity when neither term is present).
    double explicitTimeStepLimit() const;
    int lastNewtonIterations() const { return lastNewtonIterations_; }
    long totalNewtonIterations() const { return totalNewtonIterations_; }
    long factorizations() const { return factorizations_; }  // of the Newton matrix, so far

    // Checkpoints: the whole state (positions, velocities, external force, time, the Newton counters, the
    // steps the first guess extrapolates and the point the kept factorisation was assembled at), under
    // sections named `prefix`.*. A restored
    // solver continues bit for bit as the saved one would have. load() throws std::runtime_error when
    // the archive holds another grid.
    void save(StateWriter& out, const std::string& prefix) const;
    void load(StateReader& in, const std::string& prefix);

private:
    void stepExplicit(double dt);
    void stepImplicit(double dt);
    Points totalNodalForce(const Points& x) const;  // elastic + gravity + external, per point
    // The first guess of Y = X^{n+theta}: extrapolated from the last three steps' Y when there are three.
    Points firstGuess(const Points& inertialTarget) const;
    // r = M (Y - target) - c F(Y) on the unknowns.
    void computeResidual(const Points& y, const Points& inertialTarget, double c, Eigen::VectorXd& r) const;
    void refactorize(const Points& y, double c);
    Eigen::VectorXd unknownsOf(const Points& p) const;
    void setUnknowns(const Eigen::VectorXd& u, Points& p) const;
    // jacobian_ = M + c H(y) on the unknowns, into a sparsity pattern built on the first call.
    void assembleJacobian(const Points& y, double c);
    void buildJacobianPattern();
    void checkFinite() const;

    LagrangianGrid grid_;
    SolidParameters parameters_;
    TimeIntegration integration_;
    ElasticModel model_;
    Eigen::VectorXd weight_;  // point lengths / areas
    Points x_, v_, externalForce_;
    std::vector<int> dof_;  // DOF 3k + c -> unknown index, -1 when held
    int unknowns_ = 0;
    SparseLinearSolver linearSolver_;
    ElasticModel::Triplets hessian_;  // reused buffer, always the same entries in the same order
    std::vector<int> hessianSlot_;    // entry -> index into jacobian_'s values, -1: a held DOF
    std::vector<int> massSlot_;       // unknown -> index of its diagonal entry
    Eigen::SparseMatrix<double> jacobian_;
    double time_ = 0.0;
    int lastNewtonIterations_ = 0;
    long totalNewtonIterations_ = 0;
    Points factorizationPoint_;  // the Y the kept factorisation was assembled at
    bool factorized_ = false;
    double factorizedScale_ = 0.0;
    long factorizations_ = 0;
    std::vector<Points> previousSteps_;  // the last (up to 3) steps' Y, oldest first, at one time step
    double previousScale_ = 0.0;         // the c = theta^2 dt^2 they were taken with
};

}  // namespace pibm
