// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/fsi/FsiCoupling.h"

#include "palabos-ibm/io/StateArchive.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "palabos-ibm/ibm/ImmersedBoundary.h"

namespace pibm {

CouplingScheme parseCouplingScheme(const std::string& name) {
    if (name == "staggered") return CouplingScheme::Staggered;
    if (name == "addedMass") return CouplingScheme::AddedMass;
    throw std::invalid_argument("unknown coupling scheme '" + name + "' (staggered|addedMass)");
}

std::string toString(CouplingScheme scheme) {
    return scheme == CouplingScheme::Staggered ? "staggered" : "addedMass";
}

namespace {

// sum_j phi(j - r)^2, averaged over the offsets r of a marker from the nodes (exactly 3/8 for peskin4).
double kernelSquareSum(const DeltaKernel& kernel) {
    const int offsets = 8;
    const int reach = static_cast<int>(std::ceil(kernel.halfWidth())) + 1;
    double sum = 0.0;
    for (int o = 0; o < offsets; ++o) {
        const double r = static_cast<double>(o) / offsets;
        for (int j = -reach; j <= reach; ++j) sum += std::pow(kernel(static_cast<double>(j) - r), 2);
    }
    return sum / offsets;
}

}  // namespace

FsiCoupling::FsiCoupling(ImmersedBoundary& ib, LatticeFrame frame, CouplingParameters parameters)
    : ib_(ib), frame_(frame), parameters_(parameters) {
    if (!(frame_.cellsPerLength > 0.0) || !(frame_.latticeVelocity > 0.0))
        throw std::invalid_argument("FsiCoupling: cells per length and lattice velocity must be positive");
    if (!(parameters_.addedMassFactor >= 0.0))
        throw std::invalid_argument("FsiCoupling: the added-mass factor must be >= 0");
}

FsiCoupling::~FsiCoupling() = default;

double FsiCoupling::addedMass(int dimension) const {
    if (parameters_.scheme == CouplingScheme::Staggered) return 0.0;
    // A sheet: a slab dx / S thick (mass per area, in rho_f L); a filament: a tube (dx / S)^2 (rho_f L^2).
    const double slab = 1.0 / (frame_.cellsPerLength * kernelSquareSum(ib_.parameters().kernel));
    return parameters_.addedMassFactor * (dimension == 2 ? slab : slab * slab);
}

std::string FsiCoupling::describe() const {
    std::ostringstream text;
    if (parameters_.scheme == CouplingScheme::Staggered)
        text << "staggered (explicit force lag)";
    else
        text << "added-mass corrected staggered, m_a = " << addedMass() << " rho_f L";
    text << ", " << structures_.size() << " structure(s)";
    const bool implicit = std::any_of(structures_.begin(), structures_.end(),
                                      [](const FlexibleStructure& s) { return !s.spec().explicitScheme; });
    if (implicit) {
        // CHOLMOD's OpenMP threads (core/LibraryThreads.h).
        const char* limit = std::getenv("OMP_THREAD_LIMIT");
        text << ", solver threads per rank: " << (limit ? limit : "not limited (OMP_THREAD_LIMIT unset)");
    }
    return text.str();
}

FlexibleStructure& FsiCoupling::add(const StructureSpec& spec) {
    if (!(spec.thickness > 0.0)) throw std::invalid_argument("structure '" + spec.name + "': thickness <= 0");
    if (spec.spanLayers < 0 || (spec.spanLayers > 0 && spec.nj != 1))
        throw std::invalid_argument("structure '" + spec.name + "': span layers are for filaments (nj = 1)");
    // Structures lighter than half of m_a (the returned part min(m_a, drho) is then small) keep the inertia
    // of the coupling's step-to-step mode, drho + m_a, above the forcing's response only with twice the
    // factor: measured on the L/8 sheet at drho = 0 and 0.01, factor 4 diverges and 8 is stable
    // (docs/method.md).
    double ma = addedMass(actsAsSheet(spec) ? 2 : 1);
    if (spec.density < 0.5 * ma) ma *= 2.0;
    structures_.emplace_back(spec, ma);
    present_.push_back(true);
    held_.push_back(false);
    return structures_.back();
}

bool FsiCoupling::actsAsSheet(const StructureSpec& spec) {
    return spec.nj > 1 || spec.spanLayers > 0;
}

int FsiCoupling::layers(const StructureSpec& spec) {
    return spec.spanLayers > 0 ? spec.spanLayers : 1;
}

long FsiCoupling::markerCount() const {
    long n = 0;
    for (const FlexibleStructure& s : structures_) n += static_cast<long>(s.pointCount()) * layers(s.spec());
    return n;
}

std::array<double, 3> FsiCoupling::latticePosition(int s, int k) const {
    const Eigen::Matrix3Xd& x = structures_[static_cast<std::size_t>(s)].positions();
    return {frame_.origin[0] + frame_.cellsPerLength * x(0, k),
            frame_.origin[1] + frame_.cellsPerLength * x(1, k),
            frame_.origin[2] + frame_.cellsPerLength * x(2, k)};
}

void FsiCoupling::placeMarkers() {
    ib_.setMarkers(currentMarkers());
}

long FsiCoupling::presentMarkerCount() const {
    long n = 0;
    for (std::size_t s = 0; s < structures_.size(); ++s)
        if (present_[s]) n += static_cast<long>(structures_[s].pointCount()) * layers(structures_[s].spec());
    return n;
}

std::vector<Marker> FsiCoupling::currentMarkers() const {
    return markers(0, 0);
}

std::vector<Marker> FsiCoupling::markers(long firstId, int firstBody) const {
    std::vector<Marker> markers;
    markers.reserve(static_cast<std::size_t>(presentMarkerCount()));
    const double n = frame_.cellsPerLength, u = frame_.latticeVelocity;
    long id = firstId;
    for (int s = 0; s < static_cast<int>(structures_.size()); ++s) {
        if (!present_[static_cast<std::size_t>(s)]) continue;
        const FlexibleStructure& structure = structures_[static_cast<std::size_t>(s)];
        const StructureSpec& spec = structure.spec();
        const Eigen::Matrix3Xd& v = structure.velocities();
        const bool sheet = actsAsSheet(spec);
        for (int layer = 0; layer < layers(spec); ++layer) {
            for (int k = 0; k < structure.pointCount(); ++k) {
                Marker m;
                m.position = latticePosition(s, k);
                m.position[2] += static_cast<double>(layer);
                m.velocity = {u * v(0, k), u * v(1, k), u * v(2, k)};
                // area (n^2 lattice) x thickness, an extruded filament's length x one layer x thickness,
                // or a 3D filament's length x thickness^2: a volume in cells either way.
                m.weight = sheet ? structure.pointArea(k) * (spec.nj > 1 ? n * n : n) * spec.thickness
                                 : structure.pointArea(k) * n * spec.thickness * spec.thickness;
                m.body = firstBody + s;
                m.id = id++;
                markers.push_back(m);
            }
        }
    }
    return markers;
}

void FsiCoupling::save(StateWriter& out) const {
    out.put("coupling.time", time_);
    out.putInteger("coupling.structures", static_cast<long>(structures_.size()));
    for (std::size_t s = 0; s < structures_.size(); ++s)
        structures_[s].save(out, "structure" + std::to_string(s));
    const std::vector<Vec3> g = ib_.field().gatherForces();
    out.putInteger("coupling.markers", static_cast<long>(g.size()));
    out.put("coupling.markerForces", g.empty() ? nullptr : g.front().data(), 3 * g.size());
}

void FsiCoupling::load(StateReader& in) {
    time_ = in.getValue("coupling.time");
    const long count = in.getInteger("coupling.structures");
    if (count != static_cast<long>(structures_.size()))
        throw std::runtime_error("state archive " + in.path() + ": " + std::to_string(count) +
                                 " structures, the scene has " + std::to_string(structures_.size()));
    for (std::size_t s = 0; s < structures_.size(); ++s)
        structures_[s].load(in, "structure" + std::to_string(s));
    const long saved = in.getInteger("coupling.markers");
    std::vector<Marker> markers = currentMarkers();
    if (saved == 0) return;  // saved before the first forcing: the next step places the markers
    if (saved != static_cast<long>(markers.size()))
        throw std::runtime_error("state archive " + in.path() + ": " + std::to_string(saved) +
                                 " markers, the scene has " + std::to_string(markers.size()));
    std::vector<Vec3> g(markers.size());
    in.get("coupling.markerForces", g.front().data(), 3 * g.size());
    for (std::size_t k = 0; k < markers.size(); ++k) markers[k].force = g[k];
    ib_.restoreMarkers(std::move(markers));
}

void FsiCoupling::updateStructures(const std::vector<std::array<double, 3>>& g, std::size_t offset,
                                   const std::vector<Eigen::Matrix3Xd>& otherForces) {
    if (presentMarkerCount() > 0 && g.size() < offset + static_cast<std::size_t>(presentMarkerCount()))
        throw std::logic_error("FsiCoupling: fewer marker forces than the present structures' markers");
    const double u = frame_.latticeVelocity;
    time_ += frame_.dtStar();
    std::size_t m = offset;
    for (std::size_t s = 0; s < structures_.size(); ++s) {
        if (!present_[s]) continue;
        FlexibleStructure& structure = structures_[s];
        const StructureSpec& spec = structure.spec();
        const int copies = layers(spec);
        if (held_[s]) {
            m += static_cast<std::size_t>(structure.pointCount() * copies);
            continue;
        }
        // As in updateStructures() below.
        const double h = spec.thickness;
        const double scale =
            actsAsSheet(spec) ? -h / (u * u * copies) : -h * h / (u * u * frame_.cellsPerLength);
        Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, structure.pointCount());
        for (int layer = 0; layer < copies; ++layer)
            for (int k = 0; k < structure.pointCount(); ++k, ++m)
                for (int c = 0; c < 3; ++c) f(c, k) += scale * g[m][static_cast<std::size_t>(c)];
        if (s < otherForces.size() && otherForces[s].cols() == structure.pointCount())
            structure.step(frame_.dtStar(), f, otherForces[s]);
        else
            structure.step(frame_.dtStar(), f);
    }
}

Eigen::Matrix3Xd FsiCoupling::fluidForcePerArea(int s, const std::vector<std::array<double, 3>>& g,
                                                std::size_t offset) const {
    const auto index = static_cast<std::size_t>(s);
    const FlexibleStructure& structure = structures_.at(index);
    Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, structure.pointCount());
    if (!present_[index]) return f;
    std::size_t m = offset;
    for (std::size_t k = 0; k < index; ++k)
        if (present_[k])
            m += static_cast<std::size_t>(structures_[k].pointCount() * layers(structures_[k].spec()));
    const StructureSpec& spec = structure.spec();
    const double u = frame_.latticeVelocity, h = spec.thickness;
    const int copies = layers(spec);
    const double scale = actsAsSheet(spec) ? -h / (u * u * copies) : -h * h / (u * u * frame_.cellsPerLength);
    if (g.size() < m + static_cast<std::size_t>(structure.pointCount() * copies)) return f;
    for (int layer = 0; layer < copies; ++layer)
        for (int k = 0; k < structure.pointCount(); ++k, ++m)
            for (int c = 0; c < 3; ++c) f(c, k) += scale * g[m][static_cast<std::size_t>(c)];
    return f;
}

void FsiCoupling::updateStructures() {
    const std::vector<Vec3> g = ib_.field().gatherForces();
    if (static_cast<long>(g.size()) != markerCount())
        throw std::logic_error("FsiCoupling: updateStructures without placeMarkers");
    const double u = frame_.latticeVelocity;
    time_ += frame_.dtStar();
    if (time_ <= parameters_.releaseTime + 1e-12) return;  // still held
    std::size_t m = 0;
    for (FlexibleStructure& structure : structures_) {
        // A sheet's force per area is g h; a filament's force per length g h^2 (h: thickness), over rho_0 u^2
        // (per length: also times dx / L = 1 / n, lattice lengths to L). An extruded filament: per length
        // and span, g h averaged over its layers.
        const StructureSpec& spec = structure.spec();
        const double h = spec.thickness;
        const int copies = layers(spec);
        const double scale =
            actsAsSheet(spec) ? -h / (u * u * copies) : -h * h / (u * u * frame_.cellsPerLength);
        Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, structure.pointCount());
        for (int layer = 0; layer < copies; ++layer)
            for (int k = 0; k < structure.pointCount(); ++k, ++m)
                for (int c = 0; c < 3; ++c) f(c, k) += scale * g[m][static_cast<std::size_t>(c)];
        structure.step(frame_.dtStar(), f);
    }
}

}  // namespace pibm
