// SPDX-License-Identifier: AGPL-3.0-or-later
// The internal (elastic) forces of equation (7) of the paper, as the exact gradient of a discrete
// deformation energy on a LagrangianGrid (so that the discrete forces conserve energy and momentum):
//
//   E = sum_ij  phi_ij / 4 (T_ij - T0_ij)^2  +  1/2 zeta_ij |d2_ij X|^2      (integrated over the grid)
//   T_ij = d_i X . d_j X,  sigma_ij = phi_ij (T_ij - T0_ij)   (Huang & Sung 2010)
//   -dE/dX = sum_ij d_i(sigma_ij d_j X) - d2_ij(zeta_ij d2_ij X)
//
// Stretching (phi_11, phi_22) sits on the grid edges, shearing (phi_12 = phi_21) on the four corners
// of every cell, bending (zeta_11, zeta_22) on three-point stencils and twisting (zeta_12 = zeta_21) on
// the four-point mixed difference of every cell; all second-order central differences, trapezoidal
// quadrature. The bending reference is flat (B0 = 0), so the bending force is linear in X.
// Edge conditions enter as: fixed/clamped points (held by the solver), no bending stencil centred on a
// free or pinned edge (the natural conditions X_ss = 0, X_sss = 0, sigma = 0), and for a clamped edge
// a stencil centred on the edge with the ghost point X_-1 = X_1 - 2 ds t (t: reference tangent).
#pragma once

#include <Eigen/Sparse>
#include <vector>

#include "palabos-ibm/solid/EdgeConditions.h"
#include "palabos-ibm/solid/LagrangianGrid.h"

namespace pibm {

struct ElasticCoefficients {
    double stretch1 = 0.0;  // phi_11: along i   [force / length for a sheet, force for a filament]
    double stretch2 = 0.0;  // phi_22: along j (sheet)
    double shear = 0.0;     // phi_12 = phi_21 (sheet)
    double bend1 = 0.0;     // zeta_11: bending about i  [force x length^2 / length, i.e. EI per width]
    double bend2 = 0.0;     // zeta_22 (sheet)
    double twist = 0.0;     // zeta_12 = zeta_21 (sheet)
};

class ElasticModel {
public:
    using Triplets = std::vector<Eigen::Triplet<double>>;

    ElasticModel(const LagrangianGrid& grid, const ElasticCoefficients& coefficients,
                 const EdgeConditions& edges);

    double energy(const Points& x) const;
    // -dE/dX at every point: a force per point (divide by grid.pointWeight(k) for a force per area).
    Points nodalForce(const Points& x) const;
    // Appends scale * H (3N x 3N, DOF 3k + c), H the Gauss-Newton Hessian of E: exact for bending and
    // twisting, and for stretching with the compressive geometric stiffness (sigma < 0) dropped, so
    // that H is positive semi-definite. Always the same sparsity pattern.
    void addHessian(const Points& x, double scale, Triplets& out) const;

    // Points held by an edge condition (fixed or clamped).
    const std::vector<bool>& heldPoints() const { return held_; }
    const ElasticCoefficients& coefficients() const { return coefficients_; }

private:
    struct StretchTerm {  // E = w phi / 4 (T - T0)^2, T = |(X_b - X_a) / ds|^2
        int a, b;
        double weight, phi, t0;
    };
    struct ShearTerm {  // E = w phi / 2 (T - T0)^2, T = (X_b1 - X_a1).(X_b2 - X_a2) / ds^2
        int a1, b1, a2, b2;
        double weight, phi, t0;
    };

    double ds_;
    ElasticCoefficients coefficients_;
    std::vector<StretchTerm> stretch_;
    std::vector<ShearTerm> shear_;
    Eigen::SparseMatrix<double> bending_;  // N x N, E_b = 1/2 x K x^T + f.x + const per component
    Points bendingOffset_;                 // 3 x N: f (from the clamped ghosts)
    double bendingConstant_ = 0.0;         // the constant, so that E = 0 in the reference shape
    std::vector<bool> held_;
};

}  // namespace pibm
