// SPDX-License-Identifier: AGPL-3.0-or-later
// The linear solve of each Newton iteration of the implicit solid step: a symmetric positive
// definite sparse system (mass + dt^2 stiffness) with a fixed sparsity pattern, so that the symbolic
// analysis of the direct solvers is done once.
#pragma once

#include <Eigen/Sparse>
#include <memory>
#include <string>

namespace pibm {

enum class LinearSolverKind {
    Cholmod,   // CHOLMOD's supernodal Cholesky (SuiteSparse) through Eigen: the default, fastest measured
               // (docs/solid.md); needs the matrix positive definite, which mass + dt^2 stiffness is
    Ldlt,      // Eigen::SimplicialLDLT (AMD ordering)
    Lu,        // Eigen::SparseLU (COLAMD)
    BiCgStab,  // Eigen::BiCGSTAB with an incomplete LU preconditioner (as in the paper)
};

LinearSolverKind parseLinearSolverKind(const std::string& text);  // "cholmod" | "ldlt" | "lu" | "bicgstab"
std::string toString(LinearSolverKind kind);

class SparseLinearSolver {
public:
    explicit SparseLinearSolver(LinearSolverKind kind);
    ~SparseLinearSolver();
    SparseLinearSolver(SparseLinearSolver&&) noexcept;
    SparseLinearSolver& operator=(SparseLinearSolver&&) noexcept;

    // Throws std::runtime_error when the matrix is singular (or BiCGSTAB does not converge).
    void factorize(const Eigen::SparseMatrix<double>& a);
    Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
    LinearSolverKind kind() const { return kind_; }

private:
    struct Impl;
    LinearSolverKind kind_;
    std::unique_ptr<Impl> impl_;
};

}  // namespace pibm
