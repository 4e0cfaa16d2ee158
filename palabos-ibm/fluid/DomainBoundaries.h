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
    Outflow,   // zero-gradient velocity, reference density (Palabos' Neumann condition)
    NoSlip,    // half-way bounce-back wall on the outermost layer of cells
    FreeSlip,  // specular reflection on the outermost layer (wall half-way, like NoSlip): no normal
               // velocity, no tangential stress
};

FaceCondition parseFaceCondition(const std::string& name);  // periodic|velocity|outflow|noSlip|freeSlip
std::string toString(FaceCondition condition);
std::string toString(Face face);

struct DomainBoundaries {
    std::array<FaceCondition, 6> faces{FaceCondition::Periodic, FaceCondition::Periodic,
                                       FaceCondition::Periodic, FaceCondition::Periodic,
                                       FaceCondition::Periodic, FaceCondition::Periodic};
    std::array<double, 3> inflowVelocity{0.0, 0.0, 0.0};  // lattice units, for FaceCondition::Velocity

    // A stream along +x: imposed inflow (speed, lattice units) on xMin, outflow on xMax, `lateral` on the
    // y and z faces; z periodic instead when periodicSpan (a quasi-2D body across a thin span).
    static DomainBoundaries channel(FaceCondition lateral, double inflowSpeed, bool periodicSpan);

    FaceCondition operator[](Face face) const { return faces[static_cast<int>(face)]; }
    FaceCondition& operator[](Face face) { return faces[static_cast<int>(face)]; }
    // A face pair is periodic only if both faces say so; returns a message when only one does.
    std::string inconsistency() const;
    // Known limitations of a combination, for the run's log: free-slip faces next to velocity or outflow
    // faces give rank-dependent results in this version (DEVELOPERS.md, quirk 4).
    std::vector<std::string> warnings(int mpiRanks) const;
};

}  // namespace pibm
