// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/fluid/VesselGeometry.h"

#include <cmath>
#include <sstream>

namespace pibm {
namespace {

constexpr double pi = 3.14159265358979323846;

// The thickness below which a staircase plate at angle a lets D3Q19/D3Q27 links through: a link changes
// the signed distance to the plate's mid-plane by at most |c . n| <= |cos a| + |sin a| (c in {-1, 0, 1}^3).
double leakFreeThickness(double angle) {
    const double s = std::abs(std::cos(angle)) + std::abs(std::sin(angle));
    return s < 1.0 + 1e-9 ? 1.0 : s;  // grid-aligned: one layer
}

}  // namespace

double VesselBaffles::angle(int k) const {
    return offset + 2.0 * pi * static_cast<double>(k) / static_cast<double>(count);
}

VesselBaffles VesselBaffles::standard(double radius, double thickness, double offset) {
    VesselBaffles b;
    b.count = 4;
    b.width = 0.1 * 2.0 * radius;
    b.thickness = thickness;
    b.offset = offset;
    return b;
}

long VesselGeometry::boxSide(double radius) {
    return static_cast<long>(std::ceil(2.0 * radius - 1e-9)) + 3;
}

VesselGeometry VesselGeometry::centred(double radius) {
    VesselGeometry v;
    v.radius = radius;
    v.centerX = v.centerY = 0.5 * static_cast<double>(boxSide(radius) - 1);
    return v;
}

DomainBoundaries VesselGeometry::boundaries() const {
    DomainBoundaries b;
    for (Face f : {Face::XMin, Face::XMax, Face::YMin, Face::YMax}) b[f] = FaceCondition::NoSlip;
    b[Face::ZMin] = bottom;
    b[Face::ZMax] = lid;
    return b;
}

CylinderWall VesselGeometry::wallShape() const {
    return CylinderWall::outer(centerX, centerY, radius);
}

bool VesselGeometry::insideBaffle(double x, double y, double) const {
    const double dx = x - centerX, dy = y - centerY;
    for (int k = 0; k < baffles.count; ++k) {
        const double a = baffles.angle(k);
        const double along = dx * std::cos(a) + dy * std::sin(a);    // along the baffle, from the axis
        const double across = -dx * std::sin(a) + dy * std::cos(a);  // from its mid-plane
        if (along >= radius - baffles.width && std::abs(across) <= 0.5 * baffles.thickness) return true;
    }
    return false;
}

bool VesselGeometry::solid(double x, double y, double z) const {
    const double dx = x - centerX, dy = y - centerY;
    return dx * dx + dy * dy >= radius * radius || insideBaffle(x, y, z);
}

std::string VesselGeometry::problem(long nx, long ny, long nz) const {
    std::ostringstream text;
    if (!(radius > 0.0) || !std::isfinite(radius)) {
        text << "the vessel's radius must be positive (got " << radius << ")";
        return text.str();
    }
    // One solid layer inside the box's x and y faces: every fluid node's neighbours lie in the box. The
    // slack is boxSide's: a diameter a rounding error above a whole number of cells fits its box.
    constexpr double slack = 1e-9;
    if (centerX - radius < 1.0 - slack || centerX + radius > static_cast<double>(nx - 2) + slack ||
        centerY - radius < 1.0 - slack || centerY + radius > static_cast<double>(ny - 2) + slack) {
        text << "the vessel (radius " << radius << " about (" << centerX << ", " << centerY
             << ")) does not fit in the box of " << nx << " x " << ny
             << " nodes with one solid layer around it (at least " << boxSide(radius) << " nodes across)";
        return text.str();
    }
    if (nz < 1) return "the box has no nodes along the axis";
    if (baffles.count < 0) {
        text << "baffle count " << baffles.count << " is negative";
        return text.str();
    }
    if (baffles.count > 0) {
        if (!(baffles.width > 0.0) || !(baffles.width < radius)) {
            text << "baffle width " << baffles.width << " is outside (0, R = " << radius << ")";
            return text.str();
        }
        for (int k = 0; k < baffles.count; ++k) {
            const double a = baffles.angle(k), need = leakFreeThickness(a);
            if (!(baffles.thickness >= need - 1e-9)) {
                text << "baffle " << k << " at " << a * 180.0 / pi << " degrees: thickness "
                     << baffles.thickness << " cells is below " << need
                     << (need > 1.0
                             ? " (|cos a| + |sin a|: thinner staircase plates let diagonal links through)"
                             : " (one node layer)");
                return text.str();
            }
        }
    }
    for (FaceCondition c : {bottom, lid}) {
        if (c == FaceCondition::Velocity || c == FaceCondition::Outflow || c == FaceCondition::Pressure) {
            text << "a closed vessel's bottom and lid must be noSlip, freeSlip or (a periodic span) "
                    "periodic, not "
                 << toString(c);
            return text.str();
        }
    }
    if ((bottom == FaceCondition::Periodic) != (lid == FaceCondition::Periodic))
        return "the vessel's bottom and lid must both be periodic or neither";
    return {};
}

std::string VesselGeometry::describe() const {
    std::ostringstream text;
    text << "vessel R " << radius << " about (" << centerX << ", " << centerY << "), " << toString(wall)
         << " wall, bottom " << toString(bottom) << ", lid " << toString(lid);
    if (baffles.count > 0)
        text << ", " << baffles.count << " baffles " << baffles.width << " wide, " << baffles.thickness
             << " thick";
    return text.str();
}

}  // namespace pibm
