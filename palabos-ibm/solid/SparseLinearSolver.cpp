// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/solid/SparseLinearSolver.h"

#include <Eigen/CholmodSupport>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <stdexcept>

namespace pibm {

struct SparseLinearSolver::Impl {
    Impl() {
        // Nested dissection (METIS) orders a sheet's grid with less fill than AMD, CHOLMOD's first choice
        // by default: at 2601 points 1.06 against 1.26 million non-zeros in L and 0.69 of the flops
        // (docs/solid.md). Both are tried on each new pattern, and the one with less fill is kept.
        cholmod_common& common = cholmod.cholmod();
        common.nmethods = 2;
        common.method[0].ordering = CHOLMOD_METIS;
        common.method[1].ordering = CHOLMOD_AMD;
    }
    Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>> cholmod;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
    Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu;
    Eigen::BiCGSTAB<Eigen::SparseMatrix<double>, Eigen::IncompleteLUT<double>> bicgstab;
    bool analysed = false;
    Eigen::Index rows = -1, nonZeros = -1;
};

LinearSolverKind parseLinearSolverKind(const std::string& text) {
    if (text == "cholmod") return LinearSolverKind::Cholmod;
    if (text == "ldlt") return LinearSolverKind::Ldlt;
    if (text == "lu") return LinearSolverKind::Lu;
    if (text == "bicgstab") return LinearSolverKind::BiCgStab;
    throw std::invalid_argument("unknown linear solver '" + text + "' (cholmod | ldlt | lu | bicgstab)");
}

std::string toString(LinearSolverKind kind) {
    switch (kind) {
        case LinearSolverKind::Cholmod:
            return "cholmod";
        case LinearSolverKind::Ldlt:
            return "ldlt";
        case LinearSolverKind::Lu:
            return "lu";
        case LinearSolverKind::BiCgStab:
            return "bicgstab";
    }
    return "?";
}

SparseLinearSolver::SparseLinearSolver(LinearSolverKind kind) : kind_(kind), impl_(std::make_unique<Impl>()) {
    impl_->bicgstab.setTolerance(1e-13);
}
SparseLinearSolver::~SparseLinearSolver() = default;
SparseLinearSolver::SparseLinearSolver(SparseLinearSolver&&) noexcept = default;
SparseLinearSolver& SparseLinearSolver::operator=(SparseLinearSolver&&) noexcept = default;

void SparseLinearSolver::factorize(const Eigen::SparseMatrix<double>& a) {
    Impl& s = *impl_;
    const bool samePattern = s.analysed && s.rows == a.rows() && s.nonZeros == a.nonZeros();
    switch (kind_) {
        case LinearSolverKind::Cholmod:
            if (!samePattern) s.cholmod.analyzePattern(a);
            s.cholmod.factorize(a);
            if (s.cholmod.info() != Eigen::Success)
                throw std::runtime_error("solid: the system is not positive definite (CHOLMOD)");
            break;
        case LinearSolverKind::Ldlt:
            if (!samePattern) s.ldlt.analyzePattern(a);
            s.ldlt.factorize(a);
            if (s.ldlt.info() != Eigen::Success) throw std::runtime_error("solid: singular system (LDLT)");
            break;
        case LinearSolverKind::Lu:
            if (!samePattern) s.lu.analyzePattern(a);
            s.lu.factorize(a);
            if (s.lu.info() != Eigen::Success) throw std::runtime_error("solid: singular system (LU)");
            break;
        case LinearSolverKind::BiCgStab:
            s.bicgstab.compute(a);
            if (s.bicgstab.info() != Eigen::Success)
                throw std::runtime_error("solid: BiCGSTAB preconditioner failed");
            break;
    }
    s.analysed = true;
    s.rows = a.rows();
    s.nonZeros = a.nonZeros();
}

Eigen::VectorXd SparseLinearSolver::solve(const Eigen::VectorXd& b) const {
    switch (kind_) {
        case LinearSolverKind::Cholmod:
            return impl_->cholmod.solve(b);
        case LinearSolverKind::Ldlt:
            return impl_->ldlt.solve(b);
        case LinearSolverKind::Lu:
            return impl_->lu.solve(b);
        case LinearSolverKind::BiCgStab: {
            Eigen::VectorXd x = impl_->bicgstab.solve(b);
            if (impl_->bicgstab.info() != Eigen::Success)
                throw std::runtime_error("solid: BiCGSTAB did not converge");
            return x;
        }
    }
    return {};
}

}  // namespace pibm
