// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/runner/RunnerSchema.h"

#include <stdexcept>

#include "palabos-ibm/core/BlowUpWatch.h"
#include "palabos-ibm/core/Checkpoint.h"
#include "palabos-ibm/fluid/SceneFluid.h"
#include "palabos-ibm/runner/SceneContact.h"
#include "palabos-ibm/scene/SceneSchema.h"
#include "palabos-ibm/units/SceneUnits.h"

namespace pibm {
namespace {

// Keys every rigid part has: where it is, how it moves, how the immersed boundary represents it.
void declareRigidCommon(SceneSchema& s, const std::string& p) {
    s.vector3(p + ".centre").byDefault("0 0 0").describe("position of the part's centre (scene lengths)");
    s.vector3(p + ".axis").byDefault("0 0 1").describe("the part's axis: of its shape and of its rotation");
    s.choice(p + ".motion", {"fixed", "rotating"}).byDefault("fixed").describe("prescribed motion");
    s.real(p + ".omega").describe("rotating: angular velocity about the axis, rad per time unit (sign: right hand)");
    s.real(p + ".frequency").describe("rotating: revolutions per time unit, instead of omega");
    s.real(p + ".rampTime")
        .atLeast(0)
        .byDefault("0")
        .describe("rotating: time over which the rate rises smoothly from rest, (1 - cos(pi t / T)) / 2 (0: at once)");
    s.choice(p + ".method", {"immersed", "bounceBack"})
        .byDefault("immersed")
        .describe("immersed: markers of the immersed boundary; bounceBack: voxelised half-way bounce-back (fixed parts)");
    s.real(p + ".markerSpacing").greaterThan(0).describe("marker spacing in lattice spacings (default: ibm.spacing)");
    s.real(p + ".markerThickness").greaterThan(0).byDefault("1").describe("marker weight = area x this, lattice spacings");
    s.real(p + ".retraction")
        .atLeast(0)
        .byDefault("0")
        .describe("markers this many lattice spacings inside the surface (cylinders, spheres; an impeller's blade tips and edges), against the diffuse wall's thickening");
    s.boolean(p + ".solidCore")
        .byDefault("false")
        .describe("hold the nodes inside the markers that no kernel reaches at rest (fixed closed shapes)");
    declarePartContact(s, p);
}

void declareImpellerCommon(SceneSchema& s, const std::string& p) {
    s.real(p + ".diameter").greaterThan(0).required().describe("tip-to-tip diameter D");
    s.integer(p + ".blades").inRange(1, 16).byDefault("4").describe("number of blades");
    s.real(p + ".hubDiameter").atLeast(0).byDefault("0").describe("where the blades start; with a hubHeight also a closed cylinder on the axis (the hub); 0: none");
    s.real(p + ".hubHeight").atLeast(0).byDefault("0").describe("hub length along the axis");
    s.real(p + ".shaftDiameter").atLeast(0).byDefault("0").describe("shaft (a closed cylinder from the hub along +axis); 0: none");
    s.real(p + ".shaftLength").atLeast(0).byDefault("0").describe("shaft length from the impeller's centre along +axis");
}

void declareCylinder(SceneSchema& s, const std::string& p) {
    s.real(p + ".diameter").greaterThan(0).required().describe("diameter");
    s.real(p + ".length")
        .atLeast(0)
        .byDefault("0")
        .describe("length along the axis, closed by end discs; 0: across the domain's periodic span (no ends)");
    declareRigidCommon(s, p);
}

void declareSphere(SceneSchema& s, const std::string& p) {
    s.real(p + ".diameter").greaterThan(0).required().describe("diameter");
    declareRigidCommon(s, p);
}

void declarePlate(SceneSchema& s, const std::string& p) {
    s.real(p + ".width").greaterThan(0).required().describe("extent along e1");
    s.real(p + ".height").greaterThan(0).required().describe("extent along e2");
    s.vector3(p + ".e1").byDefault("1 0 0").describe("first in-plane direction");
    s.vector3(p + ".e2").byDefault("0 1 0").describe("second in-plane direction (made orthogonal to e1)");
    s.real(p + ".thickness").atLeast(0).byDefault("0").describe("geometric thickness (0: a single sheet of markers)");
    declareRigidCommon(s, p);
}

void declareStl(SceneSchema& s, const std::string& p) {
    s.string(p + ".file").required().describe("STL surface, ASCII or binary: from the working directory, else beside the scene file");
    s.real(p + ".fileUnit").greaterThan(0).byDefault("1").describe("scene length of one file unit");
    s.real(p + ".size").atLeast(0).byDefault("0").describe("if > 0: scaled so that its largest bounding-box extent is this");
    declareRigidCommon(s, p);
}

void declareFlatImpeller(SceneSchema& s, const std::string& p) {
    declareImpellerCommon(s, p);
    s.real(p + ".bladeHeight").greaterThan(0).required().describe("blade height along the axis");
    declareRigidCommon(s, p);
}

void declarePitchedImpeller(SceneSchema& s, const std::string& p) {
    declareImpellerCommon(s, p);
    s.real(p + ".bladeWidth").greaterThan(0).required().describe("blade width W, measured along the inclined blade");
    s.real(p + ".pitch")
        .inRange(-90, 90)
        .byDefault("45")
        .describe("blade angle from the plane normal to the axis, degrees; with omega > 0, pitch > 0 pumps along -axis");
    s.real(p + ".bladeThickness").atLeast(0).byDefault("0").describe("geometric blade thickness (0: a single sheet of markers)");
    declareRigidCommon(s, p);
}

void declareFlexible(SceneSchema& s, const std::string& p, bool sheet) {
    s.real(p + ".length").greaterThan(0).required().describe("length along e1");
    if (sheet) s.real(p + ".width").greaterThan(0).required().describe("width along e2");
    s.vector3(p + ".origin").describe("position of material point (0, 0): the corner at the start of e1 and e2");
    s.vector3(p + ".centre").describe("position of the centre, instead of origin");
    s.vector3(p + ".e1").byDefault("1 0 0").describe("material direction i");
    s.vector3(p + ".e2").byDefault("0 0 1").describe(sheet ? "material direction j (made orthogonal to e1)"
                                                            : "the plane of a filament's tilt (with e1)");
    s.real(p + ".tilt").inRange(-180, 180).byDefault("0").describe("rotates e1 about e2 by this many degrees");
    s.real(p + ".pointsPerCell").greaterThan(0).byDefault("2").describe("Lagrangian points per lattice spacing along e1");
    s.integer(p + ".points").atLeast(0).byDefault("0").describe("points along e1 (0: from pointsPerCell; made odd)");
    s.real(p + ".massRatio").atLeast(0).describe("non-dimensional scenes: rho* = drho / (rho_f L)");
    s.real(p + ".density").atLeast(0).describe("physical scenes: excess mass per area drho [kg/m^2]");
    s.real(p + ".inertialMassRatio").atLeast(0).describe("the inertia's rho* if it differs (the paper's trick); default massRatio");
    s.real(p + ".inertialDensity").atLeast(0).describe("physical: the inertia's drho [kg/m^2]; default density");
    s.real(p + ".tension").greaterThan(0).required().describe("phi* (non-dimensional) or phi [N/m]");
    if (sheet) s.real(p + ".shear").atLeast(0).describe("phi_12, as tension (default: the tension)");
    s.real(p + ".bending").atLeast(0).byDefault("0").describe("zeta* (non-dimensional) or zeta [N m]");
    s.choice(p + ".scaling", {"structure", "fluid"})
        .byDefault("structure")
        .describe("non-dimensional: phi*, zeta* by drho U^2 (the paper's) or by rho_f U^2 L (needed at rho* = 0)");
    s.real(p + ".markerThickness").greaterThan(0).byDefault("1").describe("marker thickness h, lattice spacings");
    s.choice(p + ".scheme", {"implicit", "explicit"}).byDefault("implicit").describe("solid time scheme");
    s.real(p + ".theta").inRange(0.5, 1.0).byDefault("0.6").describe("implicit weight: 1/2 midpoint, 1 backward Euler");
    const std::vector<std::string> edges{"free", "pinned", "clamped"};
    s.choice(p + ".edges.iMin", edges).byDefault("free").describe("the edge at i = 0 (start of e1)");
    s.choice(p + ".edges.iMax", edges).byDefault("free").describe("the edge at the end of e1");
    if (sheet) {
        s.choice(p + ".edges.jMin", edges).byDefault("free").describe("the edge at j = 0 (start of e2)");
        s.choice(p + ".edges.jMax", edges).byDefault("free").describe("the edge at the end of e2");
    }
    s.real(p + ".insertTime").atLeast(0).byDefault("0").describe("the structure enters the flow at this time");
    s.real(p + ".holdUntil").atLeast(0).byDefault("0").describe("held at rest until this time (the flow develops around it)");
    s.real(p + ".releaseTime").atLeast(0).describe("its pinned and clamped edges let go at this time (default: never)");
    s.string(p + ".track")
        .byDefault(sheet ? "centre corners edges" : "ends centre")
        .describe(sheet ? "material points in <name>.csv: any of centre corners edges"
                        : "material points in <name>.csv: any of ends centre");
    declarePartContact(s, p);
}

}  // namespace

void setDefault(SceneSchema& schema, const std::string& path, const std::string& value) {
    ParamSpec& spec = schema.at(path);
    spec.isRequired = false;
    spec.byDefault(value);
}

std::vector<std::string> rigidKinds() {
    return {"cylinder", "sphere", "plate", "stl", "flatImpeller", "pitchedImpeller"};
}

std::vector<std::string> flexibleKinds() {
    return {"sheet", "filament"};
}

SceneSchema runnerSchema(const std::string& program,
                         const std::vector<std::pair<std::string, std::string>>& defaults) {
    SceneSchema s;
    declareUnits(s, "16", "cells per characteristic length L");
    s.real("flow.Fr").atLeast(0).byDefault("0").describe("non-dimensional: Froude number g L / U^2 (0: no gravity)");
    s.real("flow.gravity").atLeast(0).describe("physical: gravitational acceleration [m/s^2] (default 0: none)");
    s.vector3("flow.gravityDirection").byDefault("0 0 -1").describe("direction of gravity");
    s.real("flow.perturbation").atLeast(0).byDefault("0").describe("initial transverse velocity behind fixed parts, in U (starts shedding)");
    declareFluid(s, "D3Q19");
    s.integer("ibm.iterations").atLeast(0).byDefault("5").describe("multi-direct-forcing iterations l");
    s.choice("ibm.kernel", {"peskin4", "cosine4", "roma3", "hat2"}).byDefault("peskin4").describe("delta kernel");
    s.choice("ibm.forcing", {"guo", "direct"}).byDefault("guo").describe("guo: Guo-forced collision; direct: eq. 5 of the paper");
    s.choice("ibm.warmStart", {"auto", "true", "false"})
        .byDefault("auto")
        .describe("start each step from the last step's forces; auto: true with rigid parts only, false with flexible ones");
    s.real("ibm.spacing").greaterThan(0).byDefault("1").describe("rigid parts' marker spacing, lattice spacings");
    s.choice("coupling.scheme", {"addedMass", "staggered"}).byDefault("addedMass").describe("flexible structures' coupling");
    s.real("coupling.addedMassFactor").atLeast(0).byDefault("4").describe("multiplies the added-mass correction m_a");
    declareWatch(s);
    declareCheckpoint(s);
    declareContact(s);

    s.choice("domain.shape", {"box", "vessel", "none"})
        .byDefault("box")
        .describe("box: faces below; vessel: a closed cylinder about z; none: no fluid (structures alone)");
    s.vector3("domain.lower").byDefault("0 0 0").describe("box: the lower corner (scene lengths)");
    s.vector3("domain.upper").byDefault("1 1 1").describe("box: the upper corner");
    s.integer("domain.span").atLeast(0).byDefault("0").describe("box: > 0 makes z a periodic span of this many cells (a 2D flow)");
    const std::vector<std::string> faces{"periodic", "velocity", "outflow", "pressure", "noSlip", "freeSlip"};
    const char* const faceNames[6] = {"xMin", "xMax", "yMin", "yMax", "zMin", "zMax"};
    for (const char* face : faceNames)
        s.choice(std::string("domain.") + face, faces).byDefault("noSlip").describe(std::string("box: the ") + face + " face");
    s.vector3("domain.inflow").byDefault("1 0 0").describe("velocity of the velocity faces, in U (scene velocity units)");
    s.real("domain.sponge").atLeast(0).byDefault("0").describe("viscosity sponge before each outflow and pressure face, scene lengths");
    s.real("domain.absorbing")
        .atLeast(0)
        .byDefault("0")
        .describe("absorbing layers on every face but walls (periodic ones too, where the axis holds them), scene lengths (0: none)");
    s.real("domain.absorbingMemory").atLeast(0).byDefault("0").describe("absorbing layers relax toward a running mean over this time (0: toward the free stream)");
    s.choice("domain.farField", {"uniform", "oseen"})
        .byDefault("uniform")
        .describe("velocity faces impose U, or U plus the Oseen source of the first rigid part's running drag");
    s.real("domain.diameter").greaterThan(0).byDefault("1").describe("vessel: inner diameter T");
    s.real("domain.height").greaterThan(0).byDefault("1").describe("vessel: height H, bottom at z = 0");
    s.choice("domain.wall", {"bounceBack", "curved"}).byDefault("curved").describe("vessel: staircase bounce-back or interpolated curved wall");
    s.choice("domain.lid", {"noSlip", "freeSlip"}).byDefault("noSlip").describe("vessel: the top; freeSlip models a flat free surface");
    s.integer("domain.baffles").atLeast(0).byDefault("0").describe("vessel: number of baffles on the wall");
    s.real("domain.baffleWidth").atLeast(0).byDefault("0").describe("vessel: radial baffle width (0: T/10)");
    s.real("domain.baffleThickness").atLeast(0).byDefault("0").describe("vessel: baffle thickness (0: one lattice spacing)");

    s.real("numerics.endTime").greaterThan(0).required().describe("end time (scene time units)");
    s.real("numerics.settledFrom").inRange(0, 1).byDefault("0.5").describe("statistics over t > settledFrom x endTime");
    s.real("numerics.timeStep").greaterThan(0).byDefault("0.002").describe("no fluid (domain.shape = none): the solid's time step");
    s.string("output.dir").byDefault("results/" + program).describe("output directory");
    s.real("output.probeEvery").greaterThan(0).byDefault("0.02").describe("time between probe samples");
    s.real("output.fieldsEvery").atLeast(0).byDefault("2").describe("time between field outputs (0: none)");
    s.real("output.fluidEvery").atLeast(0).byDefault("1").describe("time between samples of fluid.csv (mean energy, density; 0: none)");
    s.choice("output.sliceAxis", {"none", "x", "y", "z"})
        .byDefault("none")
        .describe("a plane of the fluid written as slice_<step>.csv (and the structures' points as parts_<step>.csv): its normal");
    s.real("output.slicePosition").byDefault("0").describe("the slice plane's position along its normal (scene lengths)");
    s.string("output.sliceTimes").byDefault("").describe("times of the slices, e.g. '5 6 8' (empty: none)");
    s.string("output.fields").byDefault("velocity vorticity Q").describe("fields written: any of velocity vorticity Q pressure");

    s.partKind({"cylinder", "rigid", "a circular cylinder about its axis, closed or across a periodic span", declareCylinder});
    s.partKind({"sphere", "rigid", "a sphere", declareSphere});
    s.partKind({"plate", "rigid", "a flat rectangle (a baffle, a blade, a plate normal to the flow)", declarePlate});
    s.partKind({"stl", "rigid", "a triangulated surface from an STL file", declareStl});
    s.partKind({"flatImpeller", "rigid", "flat blades in planes through the axis (a paddle / Rushton-like turbine without disc)", declareFlatImpeller});
    s.partKind({"pitchedImpeller", "rigid", "a pitched-blade turbine: flat blades inclined about their radial line", declarePitchedImpeller});
    s.partKind({"sheet", "flexible", "a rectangular sheet (flag, rag): tension, bending, inertia, gravity (eq. 7 of the paper)",
                [](SceneSchema& schema, const std::string& part) { declareFlexible(schema, part, true); }});
    s.partKind({"filament", "flexible", "a filament (1D structure); in a 2D flow (domain.span) it acts as a sheet uniform in z",
                [](SceneSchema& schema, const std::string& part) { declareFlexible(schema, part, false); }});

    for (const auto& [path, value] : defaults) setDefault(s, path, value);
    return s;
}

}  // namespace pibm
