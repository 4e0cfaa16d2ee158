// SPDX-License-Identifier: AGPL-3.0-or-later
// Non-dimensional solid parameters -> dimensional coefficients in units where L = U = rho_f = 1.
//
// Paper (and Huang 2007) scaling, by the structure's own inertia:
//   rho* = drho / (rho_f L),  phi* = phi / (drho U^2),  zeta* = zeta / (drho U^2 L^2),  Fr = g L / U^2
//   -> drho = rho*, phi = phi* rho*, zeta = zeta* rho*, g = Fr.
// It degenerates at rho* = 0 (every coefficient vanishes). Fluid scaling, usable at rho* = 0 and equal
// to the paper's at rho* = 1 (Huang & Sung 2010 write the bending rigidity as EI / (rho_f U^2 L^3)):
//   phi+ = phi / (rho_f U^2 L),  zeta+ = zeta / (rho_f U^2 L^3)  -> phi = phi+, zeta = zeta+.
#pragma once

#include <string>

namespace pibm {

enum class SolidScaling { Structure, Fluid };

SolidScaling parseSolidScaling(const std::string& text);  // "structure" | "fluid"

struct DimensionalSolid {
    double density;  // drho, mass per unit area (length)
    double tension;  // phi
    double bending;  // zeta
    double gravity;  // g (magnitude)
};

// Throws std::invalid_argument for rho* < 0, or rho* = 0 under the structure scaling.
DimensionalSolid dimensionalSolid(SolidScaling scaling, double densityRatio, double tension, double bending,
                                  double froude);

}  // namespace pibm
