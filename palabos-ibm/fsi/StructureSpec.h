// SPDX-License-Identifier: AGPL-3.0-or-later
// What defines one flexible structure of a fluid-structure scene: its Lagrangian grid, its material
// and its edges, in the solid's units L = U = rho_f = 1 (SolidScaling.h turns the non-dimensional
// groups into these coefficients). Plain data, so that fluid-side translation units can use it.
#pragma once

#include <array>
#include <string>

#include "palabos-ibm/solid/EdgeConditions.h"

namespace pibm {

struct StructureSpec {
    std::string name = "structure";
    int ni = 2;                                   // Lagrangian points along e1
    int nj = 1;                                   // along e2 (1: a filament)
    double spacing = 1.0;                         // ds, material spacing of the points, in L
    std::array<double, 3> origin{0.0, 0.0, 0.0};  // point (0, 0), in L in the coupling's solid frame
    std::array<double, 3> e1{1.0, 0.0, 0.0};      // orthonormalised by the grid
    std::array<double, 3> e2{0.0, 1.0, 0.0};
    double density = 1.0;  // drho: excess mass per unit area (length), in rho_f L; 0: massless
    double tension = 0.0;  // phi_11 = phi_22, in rho_f U^2 L
    double shear = 0.0;    // phi_12
    double bending = 0.0;  // zeta_11 = zeta_22, in rho_f U^2 L^3
    double twist = 0.0;    // zeta_12
    std::array<double, 3> gravity{0.0, 0.0, 0.0};  // G, in U^2 / L
    EdgeConditions edges;
    double thickness = 1.0;  // of the markers, in lattice spacings: marker weight = area x thickness
    // A filament (nj = 1) in a 2D flow: > 0 extrudes its markers across this many lattice layers of a
    // periodic z span (z = frame origin + 0 .. spanLayers - 1). It is then a sheet uniform in z: forces per
    // unit length and span (rho_f U^2), its drho per unit area. 0: a filament in 3D flow, or a sheet.
    int spanLayers = 0;
    bool explicitScheme = false;    // the paper's explicit solid scheme instead of the implicit midpoint
    double theta = 0.5;             // implicit only
    double newtonTolerance = 1e-7;  // implicit: on max |dX| / ds
    int maxNewtonIterations = 100;  // implicit (the chord Newton may need many near buckling)
};

}  // namespace pibm
