// SPDX-License-Identifier: AGPL-3.0-or-later
// The vessel's geometry and the cylinder wall shape: inside tests, where links cross the surface (checked
// against the quadratic solved by hand), the wall's velocity, the baffles' voxelisation and the refusals of
// VesselGeometry::problem.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "palabos-ibm/fluid/Fluid.h"
#include "palabos-ibm/fluid/VesselGeometry.h"
#include "palabos-ibm/fluid/WallShape.h"

namespace pibm {
namespace {

constexpr double pi = 3.14159265358979323846;

TEST(CylinderWall, SidesAndLinkFractions) {
    const CylinderWall vessel = CylinderWall::outer(0.0, 0.0, 1.0);
    EXPECT_FALSE(vessel.solid({0.5, 0.0, 7.0}));
    EXPECT_TRUE(vessel.solid({1.0, 0.0, 0.0}));  // on the surface: solid
    EXPECT_TRUE(vessel.solid({0.8, 0.8, -3.0}));
    // From (0.5, 0) along (1, 0): the wall at x = 1, half the link.
    EXPECT_NEAR(vessel.linkFraction({0.5, 0.0, 0.0}, {1.0, 0.0, 0.0}), 0.5, 1e-14);
    // Along (1, 1, 1): (0.5 + t)^2 + t^2 = 1, t = (-1 + sqrt 7) / 4; z does not enter.
    EXPECT_NEAR(vessel.linkFraction({0.5, 0.0, 0.0}, {1.0, 1.0, 1.0}), (-1.0 + std::sqrt(7.0)) / 4.0, 1e-14);

    const CylinderWall shaft = CylinderWall::inner(2.0, 3.0, 0.4, 0.1);
    EXPECT_TRUE(shaft.solid({2.0, 3.0, 0.0}));
    EXPECT_FALSE(shaft.solid({3.0, 3.0, 0.0}));
    // From (3, 3) along (-1, 0): enters at x = 2.4, after 0.6 of the link.
    EXPECT_NEAR(shaft.linkFraction({3.0, 3.0, 0.0}, {-1.0, 0.0, 0.0}), 0.6, 1e-14);
    // From (3, 4) along (-1, -1): enters where |(1 - t, 1 - t)| = 0.4, t = 1 - 0.4 / sqrt 2.
    EXPECT_NEAR(shaft.linkFraction({3.0, 4.0, 0.0}, {-1.0, -1.0, 0.0}), 1.0 - 0.4 / std::sqrt(2.0), 1e-14);
    // Rigid rotation about the axis: u = omega e_z x (x - axis).
    const Vec3 u = shaft.velocity({2.0, 3.4, 5.0});
    EXPECT_NEAR(u[0], -0.04, 1e-15);
    EXPECT_NEAR(u[1], 0.0, 1e-15);
    EXPECT_TRUE(shaft.moves());
    EXPECT_FALSE(vessel.moves());
    EXPECT_THROW(CylinderWall::outer(0.0, 0.0, 0.0), std::invalid_argument);
}

// A shaft that ends at z = 2 (and runs up through the box): the links that meet its flat end.
TEST(CylinderWall, ShaftEnd) {
    const CylinderWall shaft = CylinderWall::inner(0.0, 0.0, 1.0, 0.1, 2.0);
    EXPECT_FALSE(shaft.solid({0.0, 0.0, 1.9}));
    EXPECT_TRUE(shaft.solid({0.0, 0.0, 2.0}));
    EXPECT_TRUE(shaft.solid({0.9, 0.0, 50.0}));
    // Straight up onto the end, and diagonally up onto it: (0.5 + t, 0, 1.6 + t) meets z = 2 at t = 0.4,
    // at r = 0.9 < R.
    EXPECT_NEAR(shaft.linkFraction({0.0, 0.0, 1.5}, {0.0, 0.0, 1.0}), 0.5, 1e-14);
    EXPECT_NEAR(shaft.linkFraction({0.5, 0.0, 1.6}, {1.0, 0.0, 1.0}), 0.4, 1e-14);
    // Sideways onto the lateral surface above the end.
    EXPECT_NEAR(shaft.linkFraction({1.5, 0.0, 2.5}, {-1.0, 0.0, 0.0}), 0.5, 1e-14);
    // Up and inward past the end's rim: (1.8 - t, 0, 1.5 + t) is below the end until t = 0.5 (r = 1.3, not
    // on the end) and reaches the lateral surface at t = 0.8 (z = 2.3).
    EXPECT_NEAR(shaft.linkFraction({1.8, 0.0, 1.5}, {-1.0, 0.0, 1.0}), 0.8, 1e-14);
    EXPECT_THROW(CylinderWall::inner(0.0, 0.0, 1.0, 0.0, 3.0, 2.0), std::invalid_argument);
}

TEST(WallMethod, NamesAndBadInput) {
    EXPECT_EQ(parseWallMethod("curved"), WallMethod::Curved);
    EXPECT_EQ(parseWallMethod("bounceBack"), WallMethod::BounceBack);
    EXPECT_EQ(toString(WallMethod::Curved), "curved");
    try {
        parseWallMethod("bouzidi");
        FAIL() << "accepted an unknown wall method";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("allowed: bounceBack, curved"), std::string::npos) << e.what();
    }
}

TEST(VesselGeometry, CentredBoxAndFaces) {
    const VesselGeometry v = VesselGeometry::centred(10.0);
    EXPECT_EQ(VesselGeometry::boxSide(10.0),
              23);  // 20 across the fluid, one solid layer and a node each side
    EXPECT_DOUBLE_EQ(v.centerX, 11.0);
    EXPECT_TRUE(v.problem(23, 23, 8).empty()) << v.problem(23, 23, 8);
    const DomainBoundaries b = v.boundaries();
    EXPECT_EQ(b[Face::XMin], FaceCondition::NoSlip);
    EXPECT_EQ(b[Face::ZMax], FaceCondition::NoSlip);
    VesselGeometry freeSurface = v;
    freeSurface.lid = FaceCondition::FreeSlip;
    EXPECT_EQ(freeSurface.boundaries()[Face::ZMax], FaceCondition::FreeSlip);
    EXPECT_TRUE(v.solid(11.0 + 10.0, 11.0, 0.0));
    EXPECT_FALSE(v.solid(11.0 + 9.9, 11.0, 0.0));
}

TEST(VesselGeometry, ADiameterARoundingErrorAboveWholeCellsFitsItsBox) {
    // The stirred tank at 36 cells per D: T = 0.34 m over dx = 0.144 / 36 m is 85 cells, computed as
    // 85.00000000000001; its box of boxSide nodes must hold it (it was refused as not fitting).
    const double radius = 0.5 * 0.34 * (36.0 / 0.144);
    const VesselGeometry v = VesselGeometry::centred(radius);
    const long side = VesselGeometry::boxSide(radius);
    EXPECT_TRUE(v.problem(side, side, 8).empty()) << v.problem(side, side, 8);
    const VesselGeometry above = VesselGeometry::centred(42.5 + 4e-10);
    EXPECT_TRUE(above.problem(88, 88, 8).empty()) << above.problem(88, 88, 8);
    EXPECT_FALSE(above.problem(87, 87, 8).empty());
}

TEST(VesselGeometry, StandardBafflesAreGridAlignedPlates) {
    // Axis on a node: a plate 1 cell thick covers the one node layer on its mid-plane.
    VesselGeometry v = VesselGeometry::centred(10.0);  // centre (11, 11)
    v.baffles = VesselBaffles::standard(10.0);
    EXPECT_EQ(v.baffles.count, 4);
    EXPECT_DOUBLE_EQ(v.baffles.width, 2.0);               // T / 10
    EXPECT_TRUE(v.insideBaffle(11.0 + 8.0, 11.0, 0.0));   // r = R - width, on the plate at 0 degrees
    EXPECT_FALSE(v.insideBaffle(11.0 + 7.0, 11.0, 0.0));  // nearer the axis than the plate
    EXPECT_FALSE(v.insideBaffle(11.0 + 9.0, 12.0, 0.0));  // beside it
    EXPECT_TRUE(v.insideBaffle(11.0, 11.0 + 9.0, 0.0));   // 90 degrees
    EXPECT_TRUE(v.insideBaffle(11.0 - 9.0, 11.0, 0.0));   // 180 degrees
    EXPECT_TRUE(v.insideBaffle(11.0, 11.0 - 9.0, 0.0));   // 270 degrees
    // Axis half-way between nodes: the plate covers the two layers at +-0.5 from its mid-plane.
    v.centerY = 11.5;
    EXPECT_TRUE(v.insideBaffle(20.0, 11.0, 0.0));
    EXPECT_TRUE(v.insideBaffle(20.0, 12.0, 0.0));
    EXPECT_TRUE(v.problem(24, 24, 8).empty()) << v.problem(24, 24, 8);
}

std::string problemOf(const VesselGeometry& v) {
    return v.problem(23, 23, 8);
}

TEST(VesselGeometry, RefusesWhatItCannotBuild) {
    const VesselGeometry ok = VesselGeometry::centred(10.0);
    auto expectProblem = [](const VesselGeometry& v, const std::string& words) {
        const std::string p = problemOf(v);
        EXPECT_NE(p.find(words), std::string::npos) << "problem: '" << p << "', expected '" << words << "'";
    };
    VesselGeometry v = ok;
    v.radius = 0.0;
    expectProblem(v, "radius must be positive");
    v = ok;
    v.radius = 10.6;  // leaves no solid layer inside 23 nodes
    expectProblem(v, "does not fit in the box of 23 x 23 nodes");
    v = ok;
    v.baffles = VesselBaffles::standard(10.0);
    v.baffles.width = 10.0;
    expectProblem(v, "baffle width 10 is outside (0, R = 10)");
    v = ok;
    v.baffles = VesselBaffles::standard(10.0, 0.5);
    expectProblem(v, "thickness 0.5 cells is below 1");
    v = ok;
    v.baffles = VesselBaffles::standard(10.0, 1.0, pi / 4.0);  // staircase plates at 45 degrees
    expectProblem(v, "at 45 degrees: thickness 1 cells is below 1.41421");
    v.baffles.thickness = 1.5;
    EXPECT_TRUE(problemOf(v).empty()) << problemOf(v);
    v = ok;
    v.lid = FaceCondition::Outflow;
    expectProblem(v, "must be noSlip, freeSlip or (a periodic span) periodic, not outflow");
    v = ok;
    v.bottom = FaceCondition::Periodic;
    expectProblem(v, "both be periodic or neither");
}

TEST(VesselGeometry, FluidRefusesAVesselThatDoesNotFit) {
    FluidModel model;
    auto fluid = makeFluid(model, 20, 20, 4);
    VesselGeometry v = VesselGeometry::centred(10.0);  // needs 23 nodes across
    fluid->setBoundaries(v.boundaries());
    try {
        fluid->addVessel(v);
        FAIL() << "a vessel larger than the box was accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("does not fit in the box of 20 x 20 nodes"), std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace pibm
