// SPDX-License-Identifier: AGPL-3.0-or-later
// Conditions on the six faces of the box-shaped fluid domain.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace pibm {

enum class Face { XMin = 0, XMax, YMin, YMax, ZMin, ZMax };

enum class FaceCondition {
    Periodic,  // paired with the opposite face
    Velocity,  // imposed velocity (inflow), Palabos' local regularized condition
    Outflow,   // zero-gradient velocity (Palabos' Neumann condition); the density floats, so the mean
               // density of a long run can drift
    Pressure,  // fixed reference density rho = 1, zero-gradient tangential velocity (Palabos' regularized
               // pressure condition, boundary::density): an outlet that anchors the mean density
    NoSlip,    // half-way bounce-back wall on the outermost layer of cells
    FreeSlip,  // specular reflection on the outermost layer (wall half-way, like NoSlip): no normal
               // velocity, no tangential stress
};

FaceCondition parseFaceCondition(
    const std::string& name);  // periodic|velocity|outflow|pressure|noSlip|freeSlip
std::string toString(FaceCondition condition);
std::string toString(Face face);

struct DomainBoundaries {
    std::array<FaceCondition, 6> faces{FaceCondition::Periodic, FaceCondition::Periodic,
                                       FaceCondition::Periodic, FaceCondition::Periodic,
                                       FaceCondition::Periodic, FaceCondition::Periodic};
    std::array<double, 3> inflowVelocity{0.0, 0.0, 0.0};  // lattice units, for FaceCondition::Velocity
    // Viscosity sponge layers, in cells per face (0: none): the relaxation time rises from the bulk's to
    // tau = 1 at the face along a cosine ramp (Palabos' ViscositySpongeZone), so that vortices decay before
    // they reach an outflow face, where the zero-gradient condition would reflect them and go unstable.
    std::array<int, 6> sponge{0, 0, 0, 0, 0, 0};
    // Absorbing layers, in cells per face (0: none): after every step the populations there are relaxed
    // toward the equilibrium of the free stream (density 1, velocity inflowVelocity),
    // f <- f - sigma (f - f_eq), sigma rising as (1 - d / width)^2 from 0 to absorbingStrength at the
    // face (d: cells from the face; on a periodic face the layer straddles the seam from this side). Unlike
    // the viscosity sponge, which damps vortices but barely touches long pressure waves, this absorbs the
    // pressure waves that the faces would reflect, so that they do not build up standing waves across the
    // domain (a wake's lift radiates them).
    std::array<int, 6> absorbing{0, 0, 0, 0, 0, 0};
    double absorbingStrength = 0.1;
    // With absorbingMemory > 0 (steps) the layers relax instead toward each node's running mean of its
    // populations over about that many steps: they damp what changes faster than that (waves, vortices)
    // and leave a steady flow untouched, so that they do not hold the far field at the free stream.
    double absorbingMemory = 0.0;

    // A stream along +x: imposed inflow (speed, lattice units) on xMin, `outlet` on xMax with a sponge of
    // outletSponge cells before it, `lateral` on the y and z faces; z periodic instead when periodicSpan (a
    // quasi-2D body across a thin span).
    static DomainBoundaries channel(FaceCondition lateral, double inflowSpeed, bool periodicSpan,
                                    FaceCondition outlet = FaceCondition::Outflow, int outletSponge = 0);

    FaceCondition operator[](Face face) const { return faces[static_cast<int>(face)]; }
    FaceCondition& operator[](Face face) { return faces[static_cast<int>(face)]; }
    int& spongeCells(Face face) { return sponge[static_cast<int>(face)]; }
    int& absorbingCells(Face face) { return absorbing[static_cast<int>(face)]; }
    // A face pair is periodic only if both faces say so; returns a message when only one does (also for a
    // sponge on a periodic face, or a negative width).
    std::string inconsistency() const;
    // Known limitations of a combination, for the run's log: free-slip faces next to velocity or outflow
    // faces give rank-dependent results in this version (DEVELOPERS.md, quirk 4).
    std::vector<std::string> warnings(int mpiRanks) const;
};

}  // namespace pibm
