// SPDX-License-Identifier: AGPL-3.0-or-later
// Physical or non-dimensional units at the interface, lattice units inside.
//
// Characteristic scales: length L, velocity U, kinematic viscosity nu, fluid density rho_f.
// Non-dimensional scenes use L = U = rho_f = 1 and nu = 1/Re. The lattice is set by the number of
// cells per L (N) and the lattice velocity u_LB (or equivalently the step dt* = dt U / L = u_LB / N):
//   dx = L / N,  dt = dx u_LB / U,  nu_LB = u_LB N / Re,  tau = 3 nu_LB + 1/2,  Ma = u_LB sqrt(3).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace pibm {

struct CharacteristicScales {
    double length = 1.0;     // L  [m], or 1
    double velocity = 1.0;   // U  [m/s], or 1
    double viscosity = 0.0;  // nu [m^2/s]; 1/Re when non-dimensional
    double density = 1.0;    // rho_f [kg/m^3], or 1
    bool physical = false;   // true when the scene gave SI units
};

// Factors from lattice units to the scene's units for output fields: u = velocity * u_LB,
// vorticity = vorticity * w_LB, p = pressure * c_s^2 (rho_LB - 1).
struct FieldScales {
    double velocity = 1.0;
    double vorticity = 1.0;
    double pressure = 1.0;
};

class UnitConverter {
public:
    UnitConverter(const CharacteristicScales& scales, double cellsPerLength, double latticeVelocity);
    static UnitConverter fromReynolds(double reynolds, double cellsPerLength, double latticeVelocity);

    const CharacteristicScales& scales() const { return scales_; }
    double reynolds() const { return scales_.velocity * scales_.length / scales_.viscosity; }
    double cellsPerLength() const { return cellsPerLength_; }
    double dx() const { return scales_.length / cellsPerLength_; }            // physical length of a cell
    double dt() const { return dx() * latticeVelocity_ / scales_.velocity; }  // physical time of a step
    double dtStar() const { return latticeVelocity_ / cellsPerLength_; }      // dt U / L
    double latticeVelocity() const { return latticeVelocity_; }
    double latticeViscosity() const { return scales_.viscosity * dt() / (dx() * dx()); }
    double tau() const { return 3.0 * latticeViscosity() + 0.5; }
    double omega() const { return 1.0 / tau(); }
    double mach() const;  // u_LB / c_s, c_s = 1/sqrt(3)

    // Conversions to lattice units.
    double lengthToLattice(double physicalLength) const { return physicalLength / dx(); }
    double velocityToLattice(double physicalVelocity) const { return physicalVelocity * dt() / dx(); }
    double timeToSteps(double physicalTime) const { return physicalTime / dt(); }
    double accelerationToLattice(double a) const { return a * dt() * dt() / dx(); }
    // Gravity from a Froude number Fr = g L / U^2, as a lattice acceleration.
    double froudeToLatticeGravity(double froude) const;
    // Force density [N/m^3] (or its non-dimensional rho_f U^2 / L counterpart) to lattice units, rho_LB = 1.
    double forceDensityToLattice(double f) const;

    // Output fields in the scene's units (m/s, 1/s, Pa; or U, U/L, rho_f U^2).
    FieldScales fieldScales() const;

    // The units report: (quantity, value) rows; also printed at start and written to summary.json.
    std::vector<std::pair<std::string, double>> report() const;
    std::string reportText() const;

private:
    CharacteristicScales scales_;
    double cellsPerLength_;
    double latticeVelocity_;
};

}  // namespace pibm
