// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/runner/FlexiblePart.h"
#include "palabos-ibm/runner/PartGeometry.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "palabos-ibm/rigid/RigidBody.h"
#include "palabos-ibm/scene/Scene.h"
#include "palabos-ibm/solid/SolidScaling.h"

namespace pibm {
namespace {

using namespace partGeometry;

constexpr double pi = 3.14159265358979323846;

std::string number(double v) {
    std::ostringstream out;
    out.precision(6);
    out << v;
    return out.str();
}

EdgeCondition edgeOf(const Scene& scene, const std::string& key) {
    const std::string text = scene.string(key);
    return text == "free"     ? EdgeCondition::Free
           : text == "pinned" ? EdgeCondition::Fixed
                              : EdgeCondition::Clamped;
}

// The material in the solid's units: (inertia's drho, weight's drho, phi, phi_12, zeta), and a description.
struct Material {
    double inertia = 0.0, density = 0.0, tension = 0.0, shear = 0.0, bending = 0.0;
    std::string text;
};

Material materialOf(const Scene& scene, const std::string& p, bool sheet, bool physical,
                    const SceneFrame& frame) {
    Material m;
    const double tension = scene.real(p + ".tension");
    const double bending = scene.real(p + ".bending");
    const bool hasShear = sheet && scene.has(p + ".shear");
    const double shear = hasShear ? scene.real(p + ".shear") : tension;
    if (physical) {
        for (const char* key : {".massRatio", ".inertialMassRatio"})
            if (scene.has(p + key))
                throw scene.error(p + key, "is a non-dimensional key, and the scene is physical",
                                  std::string(key) == ".massRatio" ? p + ".density [kg/m^2]"
                                                                   : p + ".inertialDensity [kg/m^2]");
        if (!scene.has(p + ".density"))
            throw scene.error(p + ".density",
                              "missing: a structure in a physical scene needs its excess mass per area",
                              "drho [kg/m^2] >= 0 (0: neutrally buoyant)");
        // drho / (rho_f L), phi / (rho_f U^2 L), zeta / (rho_f U^2 L^3): the fluid scaling.
        const double rhoL = frame.densityUnit * frame.lengthUnit;
        const double q = frame.densityUnit * frame.velocityUnit * frame.velocityUnit;
        m.density = scene.real(p + ".density") / rhoL;
        m.inertia = scene.has(p + ".inertialDensity") ? scene.real(p + ".inertialDensity") / rhoL : m.density;
        m.tension = tension / (q * frame.lengthUnit);
        m.shear = shear / (q * frame.lengthUnit);
        m.bending = bending / (q * std::pow(frame.lengthUnit, 3));
        m.text = "drho " + number(scene.real(p + ".density")) + " kg/m^2" +
                 (scene.has(p + ".inertialDensity")
                      ? " (inertia " + number(scene.real(p + ".inertialDensity")) + ")"
                      : "") +
                 ", phi " + number(tension) + " N/m, zeta " + number(bending) + " N m (rho* " +
                 number(m.density) + ", phi+ " + number(m.tension) + ", zeta+ " + number(m.bending) + ")";
        return m;
    }
    for (const char* key : {".density", ".inertialDensity"})
        if (scene.has(p + key))
            throw scene.error(p + key, "is a physical key, and the scene is non-dimensional (flow.Re)",
                              std::string(key) == ".density" ? p + ".massRatio" : p + ".inertialMassRatio");
    if (!scene.has(p + ".massRatio"))
        throw scene.error(p + ".massRatio", "missing: a structure needs its mass ratio",
                          "rho* = drho / (rho_f L) >= 0");
    const double rho = scene.real(p + ".massRatio");
    const SolidScaling scaling = parseSolidScaling(scene.string(p + ".scaling"));
    if (rho == 0.0 && scaling == SolidScaling::Structure)
        throw scene.error(p + ".scaling", "the structure scaling degenerates at " + p + ".massRatio = 0",
                          "fluid");
    const DimensionalSolid d = dimensionalSolid(scaling, rho, tension, bending, 0.0);
    m.density = d.density;
    m.inertia = scene.has(p + ".inertialMassRatio") ? scene.real(p + ".inertialMassRatio") : rho;
    m.tension = d.tension;
    m.bending = d.bending;
    m.shear = scaling == SolidScaling::Structure ? shear * rho : shear;
    m.text = "rho* " + number(rho) +
             (scene.has(p + ".inertialMassRatio") ? " (inertia " + number(m.inertia) + ")" : "") + ", phi* " +
             number(tension) + ", zeta* " + number(bending) + " (" + scene.string(p + ".scaling") +
             " scaling)";
    return m;
}

std::vector<TrackedPoint> trackedPoints(const Scene& scene, const std::string& p, int ni, int nj) {
    std::vector<TrackedPoint> points;
    std::istringstream words(scene.string(p + ".track"));
    std::string word;
    auto at = [ni](int i, int j) { return i + ni * j; };
    while (words >> word) {
        if (nj > 1 && word == "centre") {
            points.push_back({"centre", at(ni / 2, nj / 2)});
        } else if (nj > 1 && word == "corners") {
            points.push_back({"corner_i0_j0", at(0, 0)});
            points.push_back({"corner_i1_j0", at(ni - 1, 0)});
            points.push_back({"corner_i0_j1", at(0, nj - 1)});
            points.push_back({"corner_i1_j1", at(ni - 1, nj - 1)});
        } else if (nj > 1 && word == "edges") {
            points.push_back({"edge_iMin", at(0, nj / 2)});
            points.push_back({"edge_iMax", at(ni - 1, nj / 2)});
            points.push_back({"edge_jMin", at(ni / 2, 0)});
            points.push_back({"edge_jMax", at(ni / 2, nj - 1)});
        } else if (nj == 1 && word == "ends") {
            points.push_back({"end_iMin", 0});
            points.push_back({"end_iMax", ni - 1});
        } else if (nj == 1 && word == "centre") {
            points.push_back({"centre", ni / 2});
        } else {
            throw scene.error(
                p + ".track",
                "names '" + word + "', which a " + std::string(nj > 1 ? "sheet" : "filament") + " has not",
                nj > 1 ? "words from: centre corners edges" : "words from: ends centre");
        }
    }
    return points;
}

}  // namespace

std::vector<FlexiblePart> flexiblePartsFromScene(const Scene& scene, const SceneFrame& frame,
                                                 const LatticeLayout& layout, const Vec3& structureOrigin,
                                                 const std::vector<RigidPart>& rigid,
                                                 double kernelHalfWidth) {
    std::vector<FlexiblePart> parts;
    const bool physical = scene.isSet("flow.viscosity");
    const bool noFluid = scene.string("domain.shape") == "none";
    // Gravity in the solid's units U^2 / L: Fr, or g L / U^2.
    double g = physical ? (scene.has("flow.gravity") ? scene.real("flow.gravity") : 0.0) * frame.lengthUnit /
                              (frame.velocityUnit * frame.velocityUnit)
                        : scene.real("flow.Fr");
    if (physical && scene.isSet("flow.Fr"))
        throw scene.error("flow.Fr", "is the non-dimensional gravity, and the scene is physical",
                          "flow.gravity [m/s^2]");
    if (!physical && scene.has("flow.gravity"))
        throw scene.error("flow.gravity", "is the physical gravity, and the scene is non-dimensional",
                          "flow.Fr");
    const Vec3 down = unit(scene, "flow.gravityDirection");
    const double cellsPerL = frame.cellsPerUnit * frame.lengthUnit;

    for (const ScenePart& part : scene.parts("flexible")) {
        const std::string& p = part.name;
        const bool sheet = part.kind == "sheet";
        FlexiblePart f;
        f.name = p;
        f.kind = part.kind;
        StructureSpec& spec = f.spec;
        spec.name = p;
        const double length = scene.real(p + ".length") / frame.lengthUnit;  // in L
        const long points = scene.integer(p + ".points");
        int ni = points > 0 ? static_cast<int>(points)
                            : std::max(3, static_cast<int>(std::lround(scene.real(p + ".pointsPerCell") *
                                                                       cellsPerL * length)) +
                                              1);
        ni |= 1;  // odd: a point at the middle
        spec.ni = ni;
        spec.spacing = length / (ni - 1);
        if (sheet) {
            const double width = scene.real(p + ".width") / frame.lengthUnit;
            spec.nj = std::max(3, static_cast<int>(std::lround(width / spec.spacing)) + 1) | 1;
        } else {
            spec.nj = 1;
        }
        // With a fluid, the blow-up watch stops a run whose points are further apart than watch.maxSpacing:
        // refuse a structure that would start there.
        const double apart = spec.spacing * cellsPerL, most = scene.real("watch.maxSpacing");
        if (!noFluid && apart > most)
            throw scene.error(points > 0 ? p + ".points" : p + ".pointsPerCell",
                              "places the points of " + p + " " + number(apart) +
                                  " lattice spacings apart, more than watch.maxSpacing = " + number(most),
                              "points at most watch.maxSpacing apart (" + p +
                                  ".pointsPerCell >= " + number(1.0 / most) + ")");
        // Placement: e1 tilted about e2, e2 made orthogonal to it.
        Vec3 e1 = unit(scene, p + ".e1");
        Vec3 e2 = scene.vector3(p + ".e2");
        e2 = minus(e2, scaled(e1, dot(e1, e2)));
        if (!(norm(e2) > 1e-12)) throw scene.error(p + ".e2", "is parallel to e1", "a second direction");
        e2 = scaled(e2, 1.0 / norm(e2));
        const double tilt = scene.real(p + ".tilt") * pi / 180.0;
        e1 = rotate(e1, scaled(e2, tilt));
        const double along = (ni - 1) * spec.spacing, across = (spec.nj - 1) * spec.spacing;
        if (scene.has(p + ".origin") && scene.has(p + ".centre"))
            throw scene.error(p + ".centre", "given together with " + p + ".origin",
                              "one of origin and centre");
        Vec3 origin{0.0, 0.0, 0.0};  // in L
        if (scene.has(p + ".origin")) origin = scaled(scene.vector3(p + ".origin"), 1.0 / frame.lengthUnit);
        if (scene.has(p + ".centre")) {
            const Vec3 centre = scaled(scene.vector3(p + ".centre"), 1.0 / frame.lengthUnit);
            origin = minus(minus(centre, scaled(e1, 0.5 * along)), scaled(e2, sheet ? 0.5 * across : 0.0));
        }
        if (layout.span > 0) {
            if (sheet) throw scene.error(p + ".kind", "a sheet in a 2D flow (domain.span > 0)", "filament");
            if (layout.span < 8)
                throw scene.error(
                    "domain.span",
                    "is below 8 cells: a filament's markers extruded across fewer layers blow the fluid up "
                    "(DEVELOPERS.md, quirk 6)",
                    "at least 8 cells with a filament in a 2D flow");
            spec.spanLayers = static_cast<int>(layout.span);
            origin[2] = 0.0;  // its markers are extruded across the lattice's layers 0 .. span - 1
        }
        spec.origin = origin;
        spec.e1 = e1;
        spec.e2 = e2;
        // Material and edges.
        const Material m = materialOf(scene, p, sheet, physical, frame);
        spec.density = m.inertia;
        spec.tension = m.tension;
        spec.shear = sheet ? m.shear : 0.0;
        spec.bending = m.bending;
        f.physicalDensity = m.density;
        f.material = m.text;
        if (g > 0.0 && m.density > 0.0) {
            if (m.inertia == 0.0)
                throw scene.error(physical ? p + ".inertialDensity" : p + ".inertialMassRatio",
                                  "is 0 while the weight is not",
                                  "an inertia > 0 when the structure has a weight");
            f.weight = scaled(down, g * m.density);
        }
        spec.gravity = {0.0, 0.0, 0.0};
        spec.edges.iMin = edgeOf(scene, p + ".edges.iMin");
        spec.edges.iMax = edgeOf(scene, p + ".edges.iMax");
        if (sheet) {
            spec.edges.jMin = edgeOf(scene, p + ".edges.jMin");
            spec.edges.jMax = edgeOf(scene, p + ".edges.jMax");
        }
        spec.thickness = scene.real(p + ".markerThickness");
        spec.explicitScheme = scene.string(p + ".scheme") == "explicit";
        if (spec.explicitScheme && spec.density == 0.0)
            throw scene.error(p + ".scheme", "the explicit solid scheme needs an inertia > 0", "implicit");
        spec.theta = scene.real(p + ".theta");
        // Schedule.
        f.insertTime = scene.real(p + ".insertTime");
        f.holdUntil = scene.real(p + ".holdUntil");
        if (scene.has(p + ".releaseTime")) {
            f.releaseTime = scene.real(p + ".releaseTime");
            if (*f.releaseTime < f.insertTime)
                throw scene.error(p + ".releaseTime",
                                  "is before " + p + ".insertTime (" + number(f.insertTime) + ")",
                                  "a time at or after the insertion");
        }
        f.tracked = trackedPoints(scene, p, ni, spec.nj);
        // Inside the domain, off its faces by the kernel support, and outside every rigid part.
        if (!noFluid) {
            const double margin = kernelHalfWidth + 1.0;
            const long extent[3] = {layout.nx, layout.ny, layout.nz};
            const std::string where = scene.has(p + ".centre") ? p + ".centre" : p + ".origin";
            for (int j = 0; j < spec.nj; ++j)
                for (int i = 0; i < ni; ++i) {
                    const Vec3 x =
                        plus(plus(origin, scaled(e1, i * spec.spacing)), scaled(e2, j * spec.spacing));
                    const Vec3 lattice = plus(structureOrigin, scaled(x, cellsPerL));
                    for (int a = 0; a < 3; ++a) {
                        if (layout.periodic[static_cast<std::size_t>(a)]) continue;
                        if (lattice[a] < margin || lattice[a] > static_cast<double>(extent[a] - 1) - margin)
                            throw scene.error(
                                where,
                                "puts " + p + " (with its kernel support) partly outside the domain along " +
                                    std::string(1, static_cast<char>('x' + a)),
                                "a placement inside the domain, " + number(margin) +
                                    " lattice spacings off its faces");
                    }
                    for (const RigidPart& r : rigid)
                        if (r.inside && !r.rotating && r.inside(lattice[0], lattice[1], lattice[2]))
                            throw scene.error(where, "puts " + p + " partly inside the rigid part " + r.name,
                                              "a placement outside every rigid part");
                }
        }
        parts.push_back(std::move(f));
    }
    return parts;
}

}  // namespace pibm
