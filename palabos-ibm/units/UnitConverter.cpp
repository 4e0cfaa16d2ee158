// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/units/UnitConverter.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace pibm {

UnitConverter::UnitConverter(const CharacteristicScales& scales, double cellsPerLength,
                             double latticeVelocity)
    : scales_(scales), cellsPerLength_(cellsPerLength), latticeVelocity_(latticeVelocity) {
    if (!(scales.length > 0) || !(scales.velocity > 0) || !(scales.viscosity > 0) || !(scales.density > 0)) {
        throw std::invalid_argument("characteristic length, velocity, viscosity and density must be > 0");
    }
    if (!(cellsPerLength > 0) || !(latticeVelocity > 0)) {
        throw std::invalid_argument("cells per length and lattice velocity must be > 0");
    }
}

UnitConverter UnitConverter::fromReynolds(double reynolds, double cellsPerLength, double latticeVelocity) {
    if (!(reynolds > 0)) throw std::invalid_argument("Reynolds number must be > 0");
    CharacteristicScales scales;
    scales.viscosity = 1.0 / reynolds;
    return UnitConverter(scales, cellsPerLength, latticeVelocity);
}

double UnitConverter::mach() const {
    return latticeVelocity_ * std::sqrt(3.0);
}

double UnitConverter::froudeToLatticeGravity(double froude) const {
    // g = Fr U^2 / L; in lattice units g dt^2 / dx = Fr u_LB^2 / N.
    return froude * latticeVelocity_ * latticeVelocity_ / cellsPerLength_;
}

double UnitConverter::forceDensityToLattice(double f) const {
    // f [rho_f L / T^2] -> f dt^2 / (rho_f dx)
    return f * dt() * dt() / (scales_.density * dx());
}

FieldScales UnitConverter::fieldScales() const {
    const double speed = dx() / dt();
    return {speed, 1.0 / dt(), scales_.density * speed * speed};
}

std::vector<std::pair<std::string, double>> UnitConverter::report() const {
    return {{"reynolds", reynolds()},
            {"length_m_or_L", scales_.length},
            {"velocity_m_per_s_or_U", scales_.velocity},
            {"viscosity_m2_per_s_or_1_over_Re", scales_.viscosity},
            {"density_kg_per_m3_or_rho_f", scales_.density},
            {"cells_per_length", cellsPerLength_},
            {"dx", dx()},
            {"dt", dt()},
            {"dt_star", dtStar()},
            {"lattice_velocity", latticeVelocity_},
            {"lattice_viscosity", latticeViscosity()},
            {"tau", tau()},
            {"omega", omega()},
            {"mach", mach()}};
}

std::string UnitConverter::reportText() const {
    std::ostringstream out;
    const char* unitL = scales_.physical ? " m" : " L";
    const char* unitT = scales_.physical ? " s" : " L/U";
    char line[160];
    out << "units report (" << (scales_.physical ? "physical input" : "non-dimensional input") << ")\n";
    std::snprintf(line, sizeof line, "  Re = %.6g   L = %.6g%s   U = %.6g%s   nu = %.6g   rho_f = %.6g\n",
                  reynolds(), scales_.length, unitL, scales_.velocity, scales_.physical ? " m/s" : " U",
                  scales_.viscosity, scales_.density);
    out << line;
    std::snprintf(line, sizeof line, "  dx = %.6g%s (L/%.6g)   dt = %.6g%s (dt* = %.6g)\n", dx(), unitL,
                  cellsPerLength_, dt(), unitT, dtStar());
    out << line;
    std::snprintf(line, sizeof line,
                  "  lattice: u = %.6g   nu = %.6g   tau = %.6g   omega = %.6g   Mach = %.4g\n",
                  latticeVelocity_, latticeViscosity(), tau(), omega(), mach());
    out << line;
    return out.str();
}

}  // namespace pibm
