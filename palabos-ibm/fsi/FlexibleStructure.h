// SPDX-License-Identifier: AGPL-3.0-or-later
// One flexible structure of a fluid-structure scene: a SolidSolver (equation (7) of the paper) on its
// Lagrangian grid, seen through Eigen types only, so that it can sit next to the fluid and the immersed
// boundary (pibm::Vec3, a std::array; the solid's points are Eigen columns). Solid units L = U = rho_f = 1.
//
// The solver integrates with the inertia drho + m_a, m_a >= 0 the added-mass correction of the coupling
// (FsiCoupling.h: m_a = 0 is the plain staggered scheme), and gets m_a a_n^n back as a force, a_n^n the
// normal part of its last acceleration: (drho + m_a) a^{n+1} = E + f^n + m_a a_n^n. Smooth normal motion
// keeps the physical inertia drho; the physical drho enters the energies.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <utility>

#include "palabos-ibm/fsi/StructureSpec.h"

namespace pibm {

class SolidSolver;
class StateReader;
class StateWriter;

class FlexibleStructure {
public:
    // Throws std::invalid_argument for an inconsistent spec (see SolidSolver), or drho + m_a = 0 with
    // the explicit scheme.
    explicit FlexibleStructure(const StructureSpec& spec, double addedMass = 0.0);
    ~FlexibleStructure();
    FlexibleStructure(FlexibleStructure&&) noexcept;
    FlexibleStructure& operator=(FlexibleStructure&&) noexcept;

    const StructureSpec& spec() const { return spec_; }
    double addedMass() const { return addedMass_; }
    // The part of m_a given back with the last acceleration: min(m_a, drho). All of it once drho >= m_a (m_a
    // is O(dx): fine grids); for lighter structures only drho, since an explicit acceleration feedback of
    // more than about a third of the inertia amplifies the solid's modes near omega dt ~ 1 (docs/method.md),
    // so a light structure keeps an excess inertia m_a - drho = O(dx).
    double returnedAddedMass() const;
    int ni() const { return spec_.ni; }
    int nj() const { return spec_.nj; }
    int pointCount() const { return spec_.ni * spec_.nj; }
    int index(int i, int j = 0) const { return i + spec_.ni * j; }

    const Eigen::Matrix3Xd& positions() const;   // in L
    const Eigen::Matrix3Xd& velocities() const;  // in U
    double pointArea(int k) const;               // trapezoidal weight, in L^2 (L for a filament)
    double time() const;                         // in L / U

    // Advances by dt (L / U) under the fluid's force per unit area (rho_f U^2), 3 x N, held over the step.
    void step(double dt, const Eigen::Matrix3Xd& fluidForcePerArea);
    // The same with other forces per unit area besides the fluid's (weight, contact), 3 x N; fluidForce()
    // reports the fluid's alone.
    void step(double dt, const Eigen::Matrix3Xd& fluidForcePerArea,
              const Eigen::Matrix3Xd& otherForcePerArea);
    // A force per unit area (rho_f U^2, 3 x N) that step() adds to the fluid's until changed or cleared:
    // the contact force (contact/ContactModel.h), set before each step. Not in fluidForce(), not in
    // checkpoints (contact is recomputed from the state before every step).
    void setExtraForce(const Eigen::Matrix3Xd& forcePerArea);  // std::invalid_argument unless 3 x N
    void clearExtraForce() { extraForce_.resize(3, 0); }
    const Eigen::Matrix3Xd& extraForce() const { return extraForce_; }  // 3 x 0 when none

    // Diagnostics. maxStrain: max over the grid edges along i and j of |T - T0| / T0, T = |d X / ds|^2.
    double maxStrain() const;
    // The signed extremes of (T - T0) / T0 over the same edges: first < 0 is compression, second > 0 stretch.
    std::pair<double, double> strainRange() const;
    // The longest distance between neighbouring points (along i or j), in L: what the immersed boundary needs
    // below about one lattice spacing, or the fluid passes between the markers.
    double maxEdgeLength() const;
    double maxSpeed() const;       // max |V|, in U
    double kineticEnergy() const;  // 1/2 sum drho |V|^2 area (physical drho), in rho_f U^2 L^3
    double elasticEnergy() const;
    long newtonIterations() const;       // in total
    int lastNewtonIterations() const;    // of the last step
    Eigen::Vector3d fluidForce() const;  // sum of the last step's fluid force per area x area

    // The part of one vector per point that is normal to the structure there: along a sheet's normal, or
    // in the plane normal to a filament's tangent (central differences of the positions).
    Eigen::Matrix3Xd normalComponents(const Eigen::Matrix3Xd& vectors) const;

    // Lets go of every pinned and clamped edge (a release): the structure keeps its positions and velocities
    // and continues with free edges. Its solver starts afresh (time() restarts at 0).
    void releaseEdges();

    // Checkpoints: the solver's whole state and the coupling's memory (last force, V^{n-1}), under
    // sections named `prefix`.*; a restored structure continues bit for bit.
    void save(StateWriter& out, const std::string& prefix) const;
    void load(StateReader& in, const std::string& prefix);

private:
    // visit(a, b) for every grid edge along i, then along j (point indices).
    template <class EdgeVisitor>
    void forEachEdge(EdgeVisitor&& visit) const;

    StructureSpec spec_;
    double addedMass_;
    std::unique_ptr<SolidSolver> solver_;
    Eigen::Vector3d lastFluidForce_ = Eigen::Vector3d::Zero();
    Eigen::Matrix3Xd previousVelocities_;  // V^{n-1}, for the added-mass correction's a^n
    Eigen::Matrix3Xd extraForce_;          // 3 x 0: none
};

}  // namespace pibm
