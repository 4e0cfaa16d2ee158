// SPDX-License-Identifier: AGPL-3.0-or-later
// The signed distance contact uses for each rigid part kind (RigidPart::distance) describes the same surface
// as the part's markers: every marker of the part at rest lies on the distance's zero level set (to the
// thickness contact gives a zero-thickness plate or blade, 1e-3 dx), except markers hidden inside another
// piece of a union (an impeller's hub under its shaft), which lie inside. A wrong axis rotation, blade
// azimuth or pitch convention puts most markers a lattice spacing or more off the surface.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "palabos-ibm/contact/SignedDistance.h"
#include "palabos-ibm/runner/RigidPart.h"
#include "palabos-ibm/runner/RunnerSchema.h"
#include "palabos-ibm/scene/Scene.h"
#include "palabos-ibm/scene/SceneSchema.h"

namespace {

using namespace pibm;

struct Fit {
    long markers = 0, onSurface = 0, outside = 0;
    double worst = 0.0;  // largest |distance| of the markers on the surface side, lattice spacings
};

// The rigid parts of a scene holding `part` in a box of 41^3 nodes, 20 per unit length.
std::vector<RigidPart> partsOf(const std::string& part, bool periodicZ = false) {
    const SceneSchema schema = runnerSchema("contactShapesTest");
    const std::string xml =
        "<scene><flow><Re>10</Re></flow><numerics><endTime>1</endTime><resolution>20</resolution></numerics>"
        "<domain><lower>-1 -1 -1</lower><upper>1 1 1</upper></domain>" +
        part + "</scene>";
    const Scene scene = Scene::fromText(xml, "shapes.xml", {}, schema);
    SceneFrame frame;
    frame.cellsPerUnit = 20.0;
    frame.lower = {-1.0, -1.0, -1.0};
    LatticeLayout layout;
    layout.nx = layout.ny = layout.nz = 41;
    layout.periodic[2] = periodicZ;
    return rigidPartsFromScene(scene, frame, layout, 2.0);
}

Fit fitOf(const std::string& part, bool periodicZ = false) {
    const std::vector<RigidPart> parts = partsOf(part, periodicZ);
    EXPECT_EQ(parts.size(), 1u);
    const RigidPart& p = parts.front();
    EXPECT_TRUE(static_cast<bool>(p.distance));
    const auto shape = p.distance(1.0);  // lattice units, the markers' body frame
    Fit fit;
    for (const SurfacePoint& q : p.body.surface()) {
        const Eigen::Vector3d x(q.position[0], q.position[1], q.position[2]);
        const double d = shape->query(x).distance;
        ++fit.markers;
        if (d > 1e-6) ++fit.outside;
        if (std::abs(d) <= 1.001e-3) ++fit.onSurface;
        if (d > -0.5) fit.worst = std::max(fit.worst, std::abs(d));
    }
    return fit;
}

void expectOnSurface(const Fit& fit, double share) {
    EXPECT_GT(fit.markers, 10);
    EXPECT_EQ(fit.outside, 0) << "markers outside the contact shape";
    EXPECT_GE(static_cast<double>(fit.onSurface), share * static_cast<double>(fit.markers))
        << fit.onSurface << " of " << fit.markers << " markers on the surface";
    EXPECT_LE(fit.worst, 1.001e-3);
}

TEST(ContactShapes, TiltedCylinderMatchesItsMarkers) {
    expectOnSurface(
        fitOf("<c><kind>cylinder</kind><diameter>0.3</diameter><length>0.6</length><axis>1 1 0.5</axis></c>"),
        1.0);
}

TEST(ContactShapes, CylinderAcrossThePeriodicSpanMatchesItsMarkers) {
    expectOnSurface(fitOf("<c><kind>cylinder</kind><diameter>0.3</diameter><length>0</length></c>", true),
                    1.0);
}

TEST(ContactShapes, SphereMatchesItsMarkers) {
    expectOnSurface(fitOf("<s><kind>sphere</kind><diameter>0.4</diameter></s>"), 1.0);
}

TEST(ContactShapes, ThickAndThinPlatesMatchTheirMarkers) {
    expectOnSurface(
        fitOf("<p><kind>plate</kind><width>0.4</width><height>0.3</height><thickness>0.1</thickness>"
              "<e1>1 0 1</e1><e2>0 1 0</e2></p>"),
        1.0);
    expectOnSurface(
        fitOf("<p><kind>plate</kind><width>0.4</width><height>0.3</height><e1>1 0 1</e1><e2>0 1 0</e2></p>"),
        1.0);
}

TEST(ContactShapes, FlatImpellerWithHubAndShaftOnATiltedAxisMatchesItsMarkers) {
    // The hub's top disc under the shaft is inside the shaft: a few markers lie inside the union.
    expectOnSurface(
        fitOf("<i><kind>flatImpeller</kind><diameter>0.8</diameter><blades>4</blades><bladeHeight>0.2</"
              "bladeHeight>"
              "<hubDiameter>0.2</hubDiameter><hubHeight>0.1</hubHeight><shaftDiameter>0.1</shaftDiameter>"
              "<shaftLength>0.5</shaftLength><axis>0 1 1</axis></i>"),
        0.95);
}

TEST(ContactShapes, PitchedImpellersMatchTheirMarkers) {
    // A thick blade (a box) at 30 degrees about -z, and a thin one at 45 degrees about z.
    expectOnSurface(fitOf("<i><kind>pitchedImpeller</kind><diameter>0.8</diameter><blades>3</"
                          "blades><bladeWidth>0.15</bladeWidth>"
                          "<pitch>30</pitch><bladeThickness>0.05</bladeThickness><axis>0 0 -1</axis></i>"),
                    1.0);
    expectOnSurface(fitOf("<i><kind>pitchedImpeller</kind><diameter>0.8</diameter><blades>4</"
                          "blades><bladeWidth>0.15</bladeWidth>"
                          "<pitch>45</pitch><hubDiameter>0.1</hubDiameter></i>"),
                    1.0);
}

TEST(ContactShapes, RetractedBladesKeepTheirMarkersInsideTheGeometricOutline) {
    // impeller.retraction draws the markers' outline in from the blades' tips and edges (the diffuse wall's
    // widening) while contact keeps the geometric blade: every marker stays on the blade's sheet, at least
    // the retraction inside its tip (radius 8 dx) and its edges (width 3 dx), and the outermost ones within a
    // marker spacing (1 dx) of the retracted outline.
    const double retraction = 0.4, tip = 8.0, halfWidth = 1.5, pitch = 0.25 * 3.14159265358979323846;
    const std::vector<RigidPart> parts = partsOf(
        "<i><kind>pitchedImpeller</kind><diameter>0.8</diameter><blades>4</blades><bladeWidth>0.15</"
        "bladeWidth><pitch>45</pitch><hubDiameter>0.1</hubDiameter><retraction>0.4</retraction></i>");
    ASSERT_EQ(parts.size(), 1u);
    EXPECT_DOUBLE_EQ(parts.front().retraction, retraction);
    const auto shape = parts.front().distance(1.0);
    double outermost = 0.0, widest = 0.0;
    for (const SurfacePoint& q : parts.front().body.surface()) {
        const Eigen::Vector3d x(q.position[0], q.position[1], q.position[2]);
        EXPECT_LE(std::abs(shape->query(x).distance), 1.001e-3) << "a marker off the blade's sheet";
        // The blade this marker is on: the one whose radial direction it lies along (blades at 0, 90, 180,
        // 270).
        double radial = -1e9, along = 0.0;
        for (int b = 0; b < 4; ++b) {
            const double t = 0.5 * 3.14159265358979323846 * b;
            const double r = x[0] * std::cos(t) + x[1] * std::sin(t);
            if (r > radial) {
                radial = r;
                along = std::cos(pitch) * (-x[0] * std::sin(t) + x[1] * std::cos(t)) + std::sin(pitch) * x[2];
            }
        }
        EXPECT_LE(radial, tip - retraction + 1e-9);
        EXPECT_LE(std::abs(along), halfWidth - retraction + 1e-9);
        outermost = std::max(outermost, radial);
        widest = std::max(widest, std::abs(along));
    }
    EXPECT_GT(outermost, tip - retraction - 1.0);
    EXPECT_GT(widest, halfWidth - retraction - 1.0);
    // Contact sees the geometric tip: on the sheet just inside it, half a spacing outside beyond it.
    EXPECT_NEAR(shape->query(Eigen::Vector3d(tip - 0.01, 0.0, 0.0)).distance, 0.0, 1.001e-3);
    EXPECT_NEAR(shape->query(Eigen::Vector3d(tip + 0.5, 0.0, 0.0)).distance, 0.5, 1e-2);
}

}  // namespace
