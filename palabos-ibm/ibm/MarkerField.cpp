// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/ibm/MarkerField.h"

#include <mpi.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "palabos-ibm/base/Palabos.h"
#include "palabos-ibm/ibm/MarkerBlockData.h"
#include "palabos-ibm/ibm/MarkerProcessors.h"

namespace pibm {
namespace {

template <typename Visit>
void forEachHeld(plb::MultiContainerBlock3D& container, Visit visit) {
    for (plb::plint id : container.getMultiBlockManagement().getLocalInfo().getBlocks()) {
        auto* data = dynamic_cast<MarkerBlockData*>(container.getComponent(id).getData());
        if (!data) continue;
        for (HeldMarker& m : data->markers) visit(m);
    }
}

void sumOverRanks(double* values, int count) {
    MPI_Allreduce(MPI_IN_PLACE, values, count, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
}

}  // namespace

MarkerField::MarkerField(const plb::MultiBlock3D& lattice, DeltaKernel kernel)
    : kernel_(kernel), latticeEnvelope_(lattice.getMultiBlockManagement().getEnvelopeWidth()) {
    const plb::Box3D d = lattice.getBoundingBox();
    extent_ = {d.getNx(), d.getNy(), d.getNz()};
    const plb::MultiBlockManagement3D& source = lattice.getMultiBlockManagement();
    layout_ = std::make_unique<plb::MultiBlockManagement3D>(
        source.getSparseBlockStructure(), source.getThreadAttribution().clone(), kernel_.envelopeWidth(),
        source.getRefinementLevel());
    for (int a = 0; a < 3; ++a) periodic_[a] = lattice.periodicity().get(a);
    allocateFields(plb::Box3D(0, 0, 0, 0, 0, 0));  // until the first setMarkers
}

void MarkerField::allocateFields(const plb::Box3D& box) {
    fieldBox_ = box;
    const plb::MultiBlockManagement3D management = plb::intersect(*layout_, box, true);
    velocity_ = std::make_unique<plb::MultiTensorField3D<double, 3>>(
        management, plb::defaultMultiBlockPolicy3D().getBlockCommunicator(),
        plb::defaultMultiBlockPolicy3D().getCombinedStatistics(),
        plb::defaultMultiBlockPolicy3D().getMultiTensorAccess<double, 3>());
    density_ = std::make_unique<plb::MultiScalarField3D<double>>(
        management, plb::defaultMultiBlockPolicy3D().getBlockCommunicator(),
        plb::defaultMultiBlockPolicy3D().getCombinedStatistics(),
        plb::defaultMultiBlockPolicy3D().getMultiScalarAccess<double>(), 1.0);
    force_ = std::make_unique<plb::MultiTensorField3D<double, 3>>(*velocity_);
    container_ = std::make_unique<plb::MultiContainerBlock3D>(*velocity_);
    // Periodic only along an axis the box spans whole: elsewhere no support wraps (setMarkers).
    const plb::plint lo[3] = {box.x0, box.y0, box.z0}, hi[3] = {box.x1, box.y1, box.z1};
    for (int a = 0; a < 3; ++a) {
        const bool periodic = periodic_[a] && lo[a] == 0 && hi[a] == extent_[a] - 1;
        velocity_->periodicity().toggle(a, periodic);
        density_->periodicity().toggle(a, periodic);
        force_->periodicity().toggle(a, periodic);
        container_->periodicity().toggle(a, periodic);
    }
    plb::setToConstant(*density_, density_->getBoundingBox(), 1.0);
    plb::setToConstant<double, 3>(*velocity_, velocity_->getBoundingBox(),
                                  plb::Array<double, 3>(0.0, 0.0, 0.0));
    plb::setToConstant<double, 3>(*force_, force_->getBoundingBox(), plb::Array<double, 3>(0.0, 0.0, 0.0));
}

MarkerField::~MarkerField() = default;

void MarkerField::setMarkers(std::vector<Marker> markers) {
    markers_ = std::move(markers);
    MarkerGeometry geometry;
    geometry.markers = &markers_;
    geometry.periodic = periodic_;
    geometry.extent = extent_;
    geometry.wrapped.reserve(markers_.size());
    const double h = kernel_.halfWidth();
    bool any = false;
    plb::Box3D box;
    for (const Marker& m : markers_) {
        Vec3 p = m.position;
        plb::plint lo[3], hi[3];
        for (int a = 0; a < 3; ++a) {
            const double n = static_cast<double>(extent_[a]);
            if (periodic_[a]) p[a] -= n * std::floor((p[a] + 0.5) / n);  // into [-1/2, n - 1/2)
            supportRange(p[a], h, lo[a], hi[a]);
            if (periodic_[a]) {
                if (lo[a] < 0 || hi[a] > extent_[a] - 1) {
                    lo[a] = 0;
                    hi[a] = extent_[a] - 1;
                }
            } else if (lo[a] < 0 || hi[a] > extent_[a] - 1) {
                throw std::invalid_argument("immersed-boundary marker " + std::to_string(m.id) +
                                            " is too close to a non-periodic face of the domain: its kernel "
                                            "support must lie inside the domain");
            }
        }
        const plb::Box3D own(lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]);
        box = any ? plb::bound(box, own) : own;
        any = true;
        geometry.wrapped.push_back(p);
    }
    if (!any) box = plb::Box3D(0, 0, 0, 0, 0, 0);
    clearing_ = hasSupport_ ? plb::bound(support_, box) : box;
    support_ = box;
    hasSupport_ = true;
    const plb::Box3D domain(0, extent_[0] - 1, 0, extent_[1] - 1, 0, extent_[2] - 1);
    plb::Box3D needed;  // the clearing box and the lattice envelopes that copy it
    plb::intersect(clearing_.enlarge(latticeEnvelope_), domain, needed);
    if (!plb::contained(needed, fieldBox_)) {
        // A new box with the margin on every side, clipped (G is rebuilt over clearingBox() by the next
        // spread).
        plb::Box3D stored;
        plb::intersect(clearing_.enlarge(fieldMargin()), domain, stored);
        allocateFields(stored);
    }
    plb::applyProcessingFunctional(new SelectMarkers(&geometry, kernel_), container_->getBoundingBox(),
                                   std::vector<plb::MultiBlock3D*>{container_.get()});
}

void MarkerField::spread() {
    plb::applyProcessingFunctional(new SpreadForces(&markers_, kernel_), clearing_,
                                   std::vector<plb::MultiBlock3D*>{container_.get(), force_.get()});
}

void MarkerField::interpolate(double gain, ForceUpdate update, FluidSamples fluid) {
    plb::applyProcessingFunctional(
        new InterpolateVelocity(&markers_, kernel_, gain, update, fluid), container_->getBoundingBox(),
        std::vector<plb::MultiBlock3D*>{container_.get(), velocity_.get(), density_.get(), force_.get()});
}

void MarkerField::loadMarkerForces() {
    forEachHeld(*container_, [&](HeldMarker& m) { m.force = markers_[m.index].force; });
}

std::vector<Vec3> MarkerField::gather(bool forces) const {
    std::vector<double> flat(3 * markers_.size(), 0.0);
    forEachHeld(*container_, [&](HeldMarker& m) {
        if (!m.owned) return;
        const Vec3& v = forces ? m.force : m.interpolated;
        for (int c = 0; c < 3; ++c) flat[3 * m.index + c] = v[c];
    });
    sumOverRanks(flat.data(), static_cast<int>(flat.size()));
    std::vector<Vec3> result(markers_.size());
    for (std::size_t k = 0; k < result.size(); ++k)
        result[k] = {flat[3 * k], flat[3 * k + 1], flat[3 * k + 2]};
    return result;
}

std::vector<Vec3> MarkerField::gatherForces() const {
    return gather(true);
}

std::vector<Vec3> MarkerField::gatherVelocities() const {
    return gather(false);
}

Vec3 MarkerField::totalLagrangianForce() const {
    const std::vector<Vec3> g = gatherForces();
    Vec3 total{0.0, 0.0, 0.0};
    for (std::size_t k = 0; k < g.size(); ++k)
        for (int c = 0; c < 3; ++c) total[c] += g[k][c] * markers_[k].weight;
    return total;
}

Vec3 MarkerField::totalEulerianForce() const {
    double total[3] = {0.0, 0.0, 0.0};
    const auto& management = force_->getMultiBlockManagement();
    for (plb::plint id : management.getLocalInfo().getBlocks()) {
        const plb::Box3D bulk = management.getBulk(id);
        const auto& field = force_->getComponent(id);
        const plb::Dot3D o = field.getLocation();
        for (plb::plint x = bulk.x0; x <= bulk.x1; ++x)
            for (plb::plint y = bulk.y0; y <= bulk.y1; ++y)
                for (plb::plint z = bulk.z0; z <= bulk.z1; ++z) {
                    const auto& g = field.get(x - o.x, y - o.y, z - o.z);
                    for (int c = 0; c < 3; ++c) total[c] += g[c];
                }
    }
    sumOverRanks(total, 3);
    return {total[0], total[1], total[2]};
}

long MarkerField::ownedCount() const {
    double count[2] = {0.0, 0.0};
    forEachHeld(*container_, [&](HeldMarker& m) {
        count[0] += m.owned ? 1.0 : 0.0;
        count[1] += 1.0;
    });
    sumOverRanks(count, 2);
    return std::lround(count[0]);
}

long MarkerField::heldCount() const {
    double count = 0.0;
    forEachHeld(*container_, [&](HeldMarker&) { count += 1.0; });
    sumOverRanks(&count, 1);
    return std::lround(count);
}

double MarkerField::meanSlip(double referenceSpeed) const {
    double sum[2] = {0.0, 0.0};
    forEachHeld(*container_, [&](HeldMarker& m) {
        if (!m.owned) return;
        const Vec3& target = markers_[m.index].velocity;
        double d2 = 0.0;
        for (int c = 0; c < 3; ++c) d2 += (target[c] - m.interpolated[c]) * (target[c] - m.interpolated[c]);
        sum[0] += std::sqrt(d2);
        sum[1] += 1.0;
    });
    sumOverRanks(sum, 2);
    return sum[1] > 0.0 ? sum[0] / sum[1] / referenceSpeed : 0.0;
}

}  // namespace pibm
