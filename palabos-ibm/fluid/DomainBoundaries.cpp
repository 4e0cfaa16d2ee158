// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/fluid/DomainBoundaries.h"

#include <stdexcept>

namespace pibm {

FaceCondition parseFaceCondition(const std::string& name) {
    if (name == "periodic") return FaceCondition::Periodic;
    if (name == "velocity") return FaceCondition::Velocity;
    if (name == "outflow") return FaceCondition::Outflow;
    if (name == "pressure") return FaceCondition::Pressure;
    if (name == "noSlip") return FaceCondition::NoSlip;
    if (name == "freeSlip") return FaceCondition::FreeSlip;
    throw std::invalid_argument("unknown face condition '" + name +
                                "' (allowed: periodic, velocity, outflow, pressure, noSlip, freeSlip)");
}

std::string toString(FaceCondition condition) {
    switch (condition) {
        case FaceCondition::Periodic:
            return "periodic";
        case FaceCondition::Velocity:
            return "velocity";
        case FaceCondition::Outflow:
            return "outflow";
        case FaceCondition::Pressure:
            return "pressure";
        case FaceCondition::NoSlip:
            return "noSlip";
        case FaceCondition::FreeSlip:
            return "freeSlip";
    }
    return "?";
}

std::string toString(Face face) {
    static const char* const names[] = {"xMin", "xMax", "yMin", "yMax", "zMin", "zMax"};
    return names[static_cast<int>(face)];
}

DomainBoundaries DomainBoundaries::channel(FaceCondition lateral, double inflowSpeed, bool periodicSpan,
                                           FaceCondition outlet, int outletSponge) {
    DomainBoundaries b;
    b[Face::XMin] = FaceCondition::Velocity;
    b[Face::XMax] = outlet;
    b.spongeCells(Face::XMax) = outletSponge;
    for (Face f : {Face::YMin, Face::YMax, Face::ZMin, Face::ZMax}) b[f] = lateral;
    if (periodicSpan) b[Face::ZMin] = b[Face::ZMax] = FaceCondition::Periodic;
    b.inflowVelocity = {inflowSpeed, 0.0, 0.0};
    return b;
}

std::string DomainBoundaries::inconsistency() const {
    for (int axis = 0; axis < 3; ++axis) {
        const bool low = faces[2 * axis] == FaceCondition::Periodic;
        const bool high = faces[2 * axis + 1] == FaceCondition::Periodic;
        if (low != high) {
            return "faces " + toString(static_cast<Face>(2 * axis)) + " and " +
                   toString(static_cast<Face>(2 * axis + 1)) + " must both be periodic or neither";
        }
    }
    if (absorbingMemory < 0.0) return "negative absorbing memory";
    for (int f = 0; f < 6; ++f) {
        if (sponge[f] < 0) return "face " + toString(static_cast<Face>(f)) + ": negative sponge width";
        if (absorbing[f] < 0) return "face " + toString(static_cast<Face>(f)) + ": negative absorbing width";
        if (sponge[f] > 0 && faces[f] == FaceCondition::Periodic)
            return "face " + toString(static_cast<Face>(f)) + " is periodic and cannot hold a sponge layer";
    }
    return {};
}

std::vector<std::string> DomainBoundaries::warnings(int mpiRanks) const {
    std::vector<std::string> result;
    bool freeSlip = false, open = false;
    for (FaceCondition c : faces) {
        freeSlip = freeSlip || c == FaceCondition::FreeSlip;
        open = open || c == FaceCondition::Velocity || c == FaceCondition::Outflow ||
               c == FaceCondition::Pressure;
    }
    if (freeSlip && open && mpiRanks > 1) {
        result.push_back(
            "free-slip faces next to velocity/outflow faces give results that depend on the number of "
            "MPI ranks (about 1e-4 relative; DEVELOPERS.md, quirk 4): use noSlip or velocity lateral "
            "faces for rank-independent results");
    }
    return result;
}

}  // namespace pibm
