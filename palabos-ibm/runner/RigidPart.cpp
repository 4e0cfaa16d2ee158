// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/runner/RigidPart.h"
#include "palabos-ibm/runner/PartGeometry.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "palabos-ibm/contact/AnalyticDistances.h"
#include "palabos-ibm/contact/StlDistance.h"
#include "palabos-ibm/rigid/StlFile.h"
#include "palabos-ibm/rigid/SurfaceSampling.h"
#include "palabos-ibm/scene/Scene.h"

namespace pibm {
namespace {

using namespace partGeometry;

constexpr double pi = 3.14159265358979323846;

// A relative path: from the working directory, else from the scene file's folder.
std::string resolvePath(const Scene& scene, const std::string& file) {
    std::filesystem::path path(file);
    if (path.is_relative() && !std::filesystem::exists(path) && !scene.file().empty()) {
        const std::filesystem::path besideScene = std::filesystem::path(scene.file()).parent_path() / path;
        if (std::filesystem::exists(besideScene)) path = besideScene;
    }
    return path.string();
}

// The rotation that alongAxis() applies: z onto the unit `axis` (about z x axis; half a turn about x for -z).
Eigen::Matrix3d zOnto(const Vec3& axis) {
    const Eigen::Vector3d e(axis[0], axis[1], axis[2]);
    const Eigen::Vector3d k = Eigen::Vector3d::UnitZ().cross(e);
    const double s = k.norm();
    if (s > 1e-14) return Eigen::AngleAxisd(std::atan2(s, e.z()), k / s).toRotationMatrix();
    return e.z() < 0.0 ? Eigen::AngleAxisd(pi, Eigen::Vector3d::UnitX()).toRotationMatrix()
                       : Eigen::Matrix3d::Identity();
}

// A zero-thickness plate or blade as contact sees it: a box this thin (lattice spacings), seen from both
// sides.
constexpr double kThinSheet = 1e-3;

// The shaft and hub of an impeller about z, in the body frame (lattice units).
void appendHubAndShaft(const Scene& scene, const std::string& p, const SceneFrame& frame, double spacing,
                       std::vector<SurfacePoint>& surface) {
    const double hubR = 0.5 * frame.cells(scene.real(p + ".hubDiameter"));
    const double hubH = frame.cells(scene.real(p + ".hubHeight"));
    // A hub diameter alone sets where the blades start; with a height it is also a closed surface.
    if (hubR > 0.0 && hubH > 0.0)
        for (const SurfacePoint& q : shaftSurface(hubR, hubH, spacing)) surface.push_back(q);
    const double shaftR = 0.5 * frame.cells(scene.real(p + ".shaftDiameter"));
    const double shaftL = frame.cells(scene.real(p + ".shaftLength"));
    if ((shaftR > 0.0) != (shaftL > 0.0))
        throw scene.error(p + ".shaftLength", "a shaft needs both a diameter and a length",
                          "both shaftDiameter and shaftLength > 0, or both 0");
    if (shaftR > 0.0) {
        if (hubR > 0.0 && hubH > 0.0 && shaftR > hubR)
            throw scene.error(p + ".shaftDiameter", "is larger than the hub", "at most hubDiameter");
        // From the hub's top (or the centre) to shaftLength along +z; its lower end inside the hub is left
        // out.
        const double z0 = hubR > 0.0 && hubH > 0.0 ? 0.5 * hubH : 0.0;
        if (!(shaftL > z0))
            throw scene.error(p + ".shaftLength", "ends inside the hub", "more than hubHeight / 2");
        const double length = shaftL - z0;
        for (SurfacePoint q : cylinderSurface(shaftR, length, spacing)) {
            q.position[2] += z0 + 0.5 * length;
            surface.push_back(q);
        }
        for (const SurfacePoint& q : discSurface(shaftR, shaftL, spacing)) surface.push_back(q);
        if (z0 == 0.0)
            for (const SurfacePoint& q : discSurface(shaftR, z0, spacing)) surface.push_back(q);
    }
}

// The swept bounding box of a body's markers about its axis through the centre (lattice), for the domain
// check: a rotating part sweeps every angle.
void sweptBoxOf(const RigidPart& part, Vec3& lo, Vec3& hi) {
    const Vec3 c = part.centre();
    lo = c;
    hi = c;
    for (const SurfacePoint& q : part.body.surface()) {
        const Vec3& r = q.position;
        if (!part.rotating) {
            for (int i = 0; i < 3; ++i) {
                lo[i] = std::min(lo[i], c[i] + r[i]);
                hi[i] = std::max(hi[i], c[i] + r[i]);
            }
            continue;
        }
        const double s = dot(r, part.axis);
        const Vec3 radial = minus(r, scaled(part.axis, s));
        const double rho = norm(radial);
        for (int i = 0; i < 3; ++i) {
            const double reach = rho * std::sqrt(std::max(0.0, 1.0 - part.axis[i] * part.axis[i]));
            lo[i] = std::min(lo[i], c[i] + s * part.axis[i] - reach);
            hi[i] = std::max(hi[i], c[i] + s * part.axis[i] + reach);
        }
    }
}

RigidPart buildPart(const Scene& scene, const ScenePart& part, const SceneFrame& frame,
                    const LatticeLayout& layout, double kernelHalfWidth) {
    const std::string& p = part.name;
    const std::string& kind = part.kind;
    const Vec3 centre = frame.toLattice(scene.vector3(p + ".centre"));
    const Vec3 axis = unit(scene, p + ".axis");
    const bool immersed = scene.string(p + ".method") == "immersed";
    const double spacing =
        scene.has(p + ".markerSpacing") ? scene.real(p + ".markerSpacing") : scene.real("ibm.spacing");
    const double retraction = scene.real(p + ".retraction");
    const bool solidCore = scene.boolean(p + ".solidCore");

    // Motion.
    PrescribedMotion motion;
    const bool rotating = scene.string(p + ".motion") == "rotating";
    if (rotating) {
        const bool byOmega = scene.has(p + ".omega"), byFrequency = scene.has(p + ".frequency");
        if (byOmega == byFrequency)
            throw scene.error(
                byOmega ? p + ".frequency" : p + ".omega",
                byOmega ? "given together with " + p + ".omega" : "missing: a rotating part needs its rate",
                "one of " + p + ".omega (rad per time unit) and " + p +
                    ".frequency (revolutions per time unit)");
        const double omega = byOmega ? scene.real(p + ".omega") : 2.0 * pi * scene.real(p + ".frequency");
        if (omega == 0.0)
            throw scene.error(byOmega ? p + ".omega" : p + ".frequency", "is zero for a rotating part",
                              "a non-zero rate, or " + p + ".motion = fixed");
        motion.angularVelocity = scaled(axis, omega * frame.timePerStep);  // rad per lattice step
        motion.rampTime = scene.real(p + ".rampTime") / frame.timePerStep;
        if (!immersed)
            throw scene.error(p + ".method", "bounceBack is for fixed parts; " + p + " rotates",
                              "immersed for a moving part");
    } else {
        for (const char* key : {".omega", ".frequency"})
            if (scene.has(p + key))
                throw scene.error(p + key, "given for a fixed part",
                                  "nothing, or " + p + ".motion = rotating");
    }

    std::vector<SurfacePoint> surface;
    InsideTest inside;
    std::function<std::shared_ptr<const SignedDistance>(double)> distance;
    bool closed = false;
    double diameter = 0.0;
    Vec3 half{0.0, 0.0, 0.0};
    const double rm =
        scene.schema().find(p + ".diameter") ? 0.5 * frame.cells(scene.real(p + ".diameter")) : 0.0;
    if (kind == "cylinder" || kind == "sphere") {
        diameter = 2.0 * rm;
        if (retraction >= 0.5 * rm)
            throw scene.error(p + ".retraction", "is at least a quarter of the diameter",
                              "a fraction of a lattice spacing, below D / 4");
    } else if (retraction > 0.0 && kind != "flatImpeller" && kind != "pitchedImpeller") {
        throw scene.error(
            p + ".retraction",
            "applies to cylinders, spheres and impellers' blades only (" + p + " is a " + kind + ")", "0");
    }
    const double r = rm - retraction;
    Vec3 c = centre;
    if (kind == "cylinder") {
        closed = true;
        const double length = frame.cells(scene.real(p + ".length"));
        if (length == 0.0) {
            // Across the whole domain along z, which must be periodic (a 2D span, or periodic z faces).
            if (!layout.periodic[2])
                throw scene.error(p + ".length",
                                  "is 0 (across the domain), but the domain is not periodic along z",
                                  "a length > 0, or periodic z faces (domain.span > 0, or domain.zMin = "
                                  "domain.zMax = periodic)");
            if (std::abs(axis[2]) < 1.0 - 1e-12)
                throw scene.error(
                    p + ".axis", "is not z: a cylinder across the domain lies along its periodic z", "0 0 1");
            const auto span = static_cast<double>(layout.nz);
            if (immersed && span < 2.0 * kernelHalfWidth)
                throw scene.error("domain.span",
                                  "is narrower than the kernel's support (" +
                                      std::to_string(static_cast<int>(2.0 * kernelHalfWidth)) +
                                      " cells): two periodic images of one marker would share a node",
                                  "at least " +
                                      std::to_string(static_cast<int>(std::ceil(2.0 * kernelHalfWidth))) +
                                      " cells");
            surface = cylinderSurface(r, span, spacing);
            c[2] = 0.5 * (span - 1.0);
            inside = [c, r](double x, double y, double) {
                return (x - c[0]) * (x - c[0]) + (y - c[1]) * (y - c[1]) < r * r;
            };
            half = {rm, rm, 0.5 * span};
            distance = [rm, span](double unit) -> std::shared_ptr<const SignedDistance> {
                return std::make_shared<CylinderDistance>(rm * unit,
                                                          (span + 8.0) * unit);  // beyond the span's ends
            };
        } else {
            const double lm = length - 2.0 * retraction;
            surface = alongAxis(shaftSurface(r, lm, spacing), axis);
            inside = [c, r, lm, axis](double x, double y, double z) {
                const Vec3 d{x - c[0], y - c[1], z - c[2]};
                const double s = dot(d, axis);
                const Vec3 radial = minus(d, scaled(axis, s));
                return std::abs(s) < 0.5 * lm && dot(radial, radial) < r * r;
            };
            for (int i = 0; i < 3; ++i)
                half[i] =
                    0.5 * length * std::abs(axis[i]) + rm * std::sqrt(std::max(0.0, 1.0 - axis[i] * axis[i]));
            distance = [rm, length, axis](double unit) -> std::shared_ptr<const SignedDistance> {
                return std::make_shared<TransformedDistance>(
                    std::make_shared<CylinderDistance>(rm * unit, length * unit), zOnto(axis),
                    Eigen::Vector3d::Zero());
            };
        }
    } else if (kind == "sphere") {
        closed = true;
        surface = sphereSurface(r, spacing);
        inside = [c, r](double x, double y, double z) {
            return (x - c[0]) * (x - c[0]) + (y - c[1]) * (y - c[1]) + (z - c[2]) * (z - c[2]) < r * r;
        };
        half = {rm, rm, rm};
        distance = [rm](double unit) -> std::shared_ptr<const SignedDistance> {
            return std::make_shared<SphereDistance>(rm * unit);
        };
    } else if (kind == "plate") {
        const Vec3 e1 = unit(scene, p + ".e1");
        Vec3 e2 = scene.vector3(p + ".e2");
        e2 = minus(e2, scaled(e1, dot(e1, e2)));
        if (!(norm(e2) > 1e-12))
            throw scene.error(p + ".e2", "is parallel to e1", "a second in-plane direction");
        e2 = scaled(e2, 1.0 / norm(e2));
        const Vec3 n = cross(e1, e2);
        const double w = frame.cells(scene.real(p + ".width")), h = frame.cells(scene.real(p + ".height"));
        const double t = frame.cells(scene.real(p + ".thickness"));
        closed = t > 0.0;
        surface = t > 0.0 ? boxSurface(scaled(e1, w), scaled(e2, h), scaled(n, t), spacing)
                          : plateSurface(scaled(e1, w), scaled(e2, h), spacing);
        const double halfT = std::max(0.5 * t, 0.5);  // a bounce-back plate is at least one node thick
        inside = [c, e1, e2, n, w, h, halfT](double x, double y, double z) {
            const Vec3 d{x - c[0], y - c[1], z - c[2]};
            return std::abs(dot(d, e1)) <= 0.5 * w && std::abs(dot(d, e2)) <= 0.5 * h &&
                   std::abs(dot(d, n)) <= halfT;
        };
        for (int i = 0; i < 3; ++i)
            half[i] = 0.5 * (w * std::abs(e1[i]) + h * std::abs(e2[i]) + t * std::abs(n[i]));
        distance = [e1, e2, n, w, h, t](double unit) -> std::shared_ptr<const SignedDistance> {
            Eigen::Matrix3d axes;
            axes << e1[0], e2[0], n[0], e1[1], e2[1], n[1], e1[2], e2[2], n[2];
            const Eigen::Vector3d halfExtents(0.5 * w * unit, 0.5 * h * unit,
                                              std::max(0.5 * t, kThinSheet) * unit);
            return std::make_shared<TransformedDistance>(std::make_shared<BoxDistance>(halfExtents), axes,
                                                         Eigen::Vector3d::Zero());
        };
    } else if (kind == "stl") {
        const std::string file = scene.string(p + ".file");
        const std::string path = resolvePath(scene, file);
        StlMesh stl;
        try {
            stl = readStl(path);
        } catch (const StlError& e) {
            throw scene.error(p + ".file", e.problem() + (path != file ? " (" + path + ")" : ""),
                              "an STL surface (ASCII or binary) with at least one triangle of positive area");
        }
        const double scale = scene.real(p + ".size") > 0.0
                                 ? frame.cells(scene.real(p + ".size")) / stl.largestExtent()
                                 : frame.cells(scene.real(p + ".fileUnit"));
        surface = stlSurface(stl, scale, stl.center(), spacing);
        for (int i = 0; i < 3; ++i) half[i] = 0.5 * (stl.upper[i] - stl.lower[i]) * scale;
        const Vec3 origin = stl.center();
        distance = [path, scale, origin](double unit) -> std::shared_ptr<const SignedDistance> {
            return stlDistance(path, scale * unit, Eigen::Vector3d(origin[0], origin[1], origin[2]));
        };
    } else if (kind == "flatImpeller" || kind == "pitchedImpeller") {
        diameter = 2.0 * rm;
        const double hubR = 0.5 * frame.cells(scene.real(p + ".hubDiameter"));
        if (hubR >= rm)
            throw scene.error(p + ".hubDiameter", "is at least the impeller's diameter",
                              "less than diameter");
        const int blades = static_cast<int>(scene.integer(p + ".blades"));
        // retraction: the markers' outline (tip r, leading and trailing edges; the faces of a blade of a
        // thickness) that far inside the blade's, against the diffuse wall's widening; the blade's root stays
        // at the hub, and the hub and the shaft are not retracted.
        const bool flat = kind == "flatImpeller";
        const double across = frame.cells(scene.real(p + (flat ? ".bladeHeight" : ".bladeWidth")));
        if (retraction > 0.0 && (retraction >= 0.25 * across || retraction >= 0.5 * (rm - hubR)))
            throw scene.error(p + ".retraction",
                              "is at least a quarter of the blade's width or half its span",
                              "a fraction of a lattice spacing, below a quarter of the blade's width");
        const double inner = across - 2.0 * retraction;
        if (flat) {
            surface = impellerSurface(blades, hubR, r, inner, spacing);
        } else {
            const double thickness = frame.cells(scene.real(p + ".bladeThickness"));
            surface = pitchedImpellerSurface(blades, hubR, r, inner, scene.real(p + ".pitch") * pi / 180.0,
                                             std::max(0.0, thickness - 2.0 * retraction), spacing);
        }
        appendHubAndShaft(scene, p, frame, spacing, surface);
        surface = alongAxis(std::move(surface), axis);
        // The same impeller for contact (AnalyticDistances.h turns a blade from a plane through the axis,
        // the markers' pitch from the plane normal to it).
        ImpellerShape shape;
        shape.blades = blades;
        shape.hubRadius = hubR;
        shape.radius = rm;
        shape.bladeHeight = across;
        shape.bladeThickness =
            flat ? kThinSheet : std::max(frame.cells(scene.real(p + ".bladeThickness")), kThinSheet);
        shape.pitch = flat ? 0.0 : scene.real(p + ".pitch") * pi / 180.0 - 0.5 * pi;
        const double hubH = frame.cells(scene.real(p + ".hubHeight"));
        shape.hubLength = hubR > 0.0 && hubH > 0.0 ? hubH : 0.0;
        shape.shaftRadius = 0.5 * frame.cells(scene.real(p + ".shaftDiameter"));
        shape.shaftLength = frame.cells(scene.real(p + ".shaftLength"));
        distance = [shape, axis](double unit) -> std::shared_ptr<const SignedDistance> {
            ImpellerShape scaled = shape;
            for (double* length :
                 {&scaled.hubRadius, &scaled.radius, &scaled.bladeHeight, &scaled.bladeThickness,
                  &scaled.hubLength, &scaled.shaftRadius, &scaled.shaftLength})
                *length *= unit;
            return std::make_shared<TransformedDistance>(impellerDistance(scaled), zOnto(axis),
                                                         Eigen::Vector3d::Zero());
        };
    } else {
        throw std::logic_error("rigid part kind " + kind + " has no builder");
    }

    if (solidCore && (!closed || rotating || !immersed || !inside))
        throw scene.error(p + ".solidCore",
                          "needs a fixed, immersed, closed part (a cylinder, a sphere, a thick plate): " + p +
                              " is " +
                              (rotating    ? "rotating"
                               : !immersed ? "bounce-back"
                                           : "not closed"),
                          "false");
    if (!immersed && !inside)
        throw scene.error(p + ".method",
                          "bounceBack voxelises cylinders, spheres and plates; " + p + " is a " + kind,
                          "immersed");
    if (immersed && surface.empty())
        throw scene.error(p + ".markerSpacing", "leaves no marker on " + p, "a smaller spacing");

    RigidPart result{RigidBody(p, std::move(surface), c, motion)};
    result.name = p;
    result.kind = kind;
    result.immersed = immersed;
    result.rotating = rotating;
    result.closed = closed;
    result.retraction = retraction;
    result.solidCore = solidCore;
    result.axis = axis;
    result.diameter = diameter;
    result.halfExtent = half;
    result.inside = inside;
    result.distance = distance;
    return result;
}

}  // namespace

RigidPart::RigidPart(RigidBody b) : body(std::move(b)) {}

void latticeBounds(const RigidPart& part, Vec3& lo, Vec3& hi) {
    sweptBoxOf(part, lo, hi);
}

std::vector<RigidPart> rigidPartsFromScene(const Scene& scene, const SceneFrame& frame,
                                           const LatticeLayout& layout, double kernelHalfWidth) {
    std::vector<RigidPart> parts;
    for (const ScenePart& part : scene.parts("rigid")) {
        parts.push_back(buildPart(scene, part, frame, layout, kernelHalfWidth));
        const RigidPart& built = parts.back();
        // Every marker's kernel support (and a bounce-back part) inside the domain, off its faces.
        Vec3 lo, hi;
        sweptBoxOf(built, lo, hi);
        const double margin = built.immersed ? kernelHalfWidth + 1.0 : 1.0;
        const long extent[3] = {layout.nx, layout.ny, layout.nz};
        for (int i = 0; i < 3; ++i) {
            if (layout.periodic[static_cast<std::size_t>(i)]) continue;
            if (lo[i] < margin || hi[i] > static_cast<double>(extent[i] - 1) - margin)
                throw scene.error(part.name + ".centre",
                                  "puts " + part.name + " (or its kernel support" +
                                      std::string(built.rotating ? ", swept as it turns" : "") +
                                      ") outside the domain along " +
                                      std::string(1, static_cast<char>('x' + i)),
                                  "a part inside the domain, " + std::to_string(margin) +
                                      " lattice spacings off its faces");
        }
    }
    return parts;
}

std::vector<Marker> rigidMarkers(const std::vector<RigidPart>& parts, double t) {
    std::vector<Marker> markers;
    for (std::size_t i = 0; i < parts.size(); ++i)
        if (parts[i].immersed) parts[i].body.appendMarkers(t, static_cast<int>(i), markers);
    return markers;
}

}  // namespace pibm
