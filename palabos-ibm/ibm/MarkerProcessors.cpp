// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/ibm/MarkerProcessors.h"

#include "palabos-ibm/ibm/MarkerBlockData.h"

namespace pibm {
namespace {

MarkerBlockData& heldMarkers(plb::AtomicBlock3D* block) {
    auto& container = dynamic_cast<plb::AtomicContainerBlock3D&>(*block);
    auto* data = dynamic_cast<MarkerBlockData*>(container.getData());
    if (!data) {
        container.setData(new MarkerBlockData);
        data = dynamic_cast<MarkerBlockData*>(container.getData());
    }
    return *data;
}

plb::Box3D toAbsolute(const plb::Box3D& local, const plb::AtomicBlock3D& block) {
    const plb::Dot3D o = block.getLocation();
    return local.shift(o.x, o.y, o.z);
}

// The kernel weights of one axis over [lo, hi].
struct AxisWeights {
    plb::plint lo = 0, hi = -1;
    double w[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    // The weights at x, on nodes shifted by `shift` cells (a periodic image).
    AxisWeights(double x, plb::plint shift, const DeltaKernel& kernel) {
        supportRange(x, kernel.halfWidth(), lo, hi);
        for (plb::plint i = lo; i <= hi; ++i) w[i - lo] = kernel(static_cast<double>(i) - x);
        lo += shift;
        hi += shift;
    }
};

}  // namespace

void SelectMarkers::processGenericBlocks(plb::Box3D domain, std::vector<plb::AtomicBlock3D*> blocks) {
    MarkerBlockData& data = heldMarkers(blocks[0]);
    data.markers.clear();
    const plb::Box3D bulk = toAbsolute(domain, *blocks[0]);
    const double h = kernel_.halfWidth();
    const plb::plint bulkLo[3] = {bulk.x0, bulk.y0, bulk.z0};
    const plb::plint bulkHi[3] = {bulk.x1, bulk.y1, bulk.z1};
    const auto& g = *geometry_;
    for (std::size_t k = 0; k < g.wrapped.size(); ++k) {
        // Images along the periodic axes: shifts -n, 0, +n.
        for (int sx = -1; sx <= 1; ++sx)
            for (int sy = -1; sy <= 1; ++sy)
                for (int sz = -1; sz <= 1; ++sz) {
                    const int s[3] = {sx, sy, sz};
                    const Vec3& p = g.wrapped[k];
                    std::array<plb::plint, 3> shift{0, 0, 0};
                    bool touches = true;
                    bool owned = true;
                    for (int a = 0; a < 3 && touches; ++a) {
                        if (s[a] != 0 && !g.periodic[a]) {
                            touches = false;
                            break;
                        }
                        shift[static_cast<std::size_t>(a)] = s[a] * g.extent[a];
                        plb::plint lo, hi;
                        supportRange(p[a], h, lo, hi);
                        lo += shift[static_cast<std::size_t>(a)];
                        hi += shift[static_cast<std::size_t>(a)];
                        touches = hi >= bulkLo[a] && lo <= bulkHi[a];
                        const auto nearest = static_cast<plb::plint>(std::floor(p[a] + 0.5));
                        owned = owned && s[a] == 0 && nearest >= bulkLo[a] && nearest <= bulkHi[a];
                    }
                    if (!touches) continue;
                    HeldMarker held;
                    held.index = k;
                    held.position = p;
                    held.shift = shift;
                    held.force = (*g.markers)[k].force;
                    held.owned = owned;
                    data.markers.push_back(held);
                }
    }
}

void SelectMarkers::getTypeOfModification(std::vector<plb::modif::ModifT>& modified) const {
    modified[0] = plb::modif::nothing;
}

void SpreadForces::processGenericBlocks(plb::Box3D domain, std::vector<plb::AtomicBlock3D*> blocks) {
    const MarkerBlockData& data = heldMarkers(blocks[0]);
    auto& force = dynamic_cast<plb::TensorField3D<double, 3>&>(*blocks[1]);
    const plb::Box3D box = toAbsolute(domain, *blocks[0]);
    const plb::Dot3D o = force.getLocation();
    for (plb::plint x = box.x0; x <= box.x1; ++x)
        for (plb::plint y = box.y0; y <= box.y1; ++y)
            for (plb::plint z = box.z0; z <= box.z1; ++z) force.get(x - o.x, y - o.y, z - o.z).resetToZero();
    for (const HeldMarker& m : data.markers) {
        const AxisWeights wx(m.position[0], m.shift[0], kernel_), wy(m.position[1], m.shift[1], kernel_),
            wz(m.position[2], m.shift[2], kernel_);
        const double dV = (*markers_)[m.index].weight;
        for (plb::plint x = std::max(wx.lo, box.x0); x <= std::min(wx.hi, box.x1); ++x)
            for (plb::plint y = std::max(wy.lo, box.y0); y <= std::min(wy.hi, box.y1); ++y)
                for (plb::plint z = std::max(wz.lo, box.z0); z <= std::min(wz.hi, box.z1); ++z) {
                    const double phi = wx.w[x - wx.lo] * wy.w[y - wy.lo] * wz.w[z - wz.lo] * dV;
                    auto& g = force.get(x - o.x, y - o.y, z - o.z);
                    for (int c = 0; c < 3; ++c) g[c] += phi * m.force[c];
                }
    }
}

void SpreadForces::getTypeOfModification(std::vector<plb::modif::ModifT>& modified) const {
    modified[0] = plb::modif::nothing;
    modified[1] = plb::modif::staticVariables;
}

void InterpolateVelocity::processGenericBlocks(plb::Box3D, std::vector<plb::AtomicBlock3D*> blocks) {
    MarkerBlockData& data = heldMarkers(blocks[0]);
    const auto& velocity = dynamic_cast<const plb::TensorField3D<double, 3>&>(*blocks[1]);
    const auto& density = dynamic_cast<const plb::ScalarField3D<double>&>(*blocks[2]);
    const auto& force = dynamic_cast<const plb::TensorField3D<double, 3>&>(*blocks[3]);
    const plb::Dot3D ov = velocity.getLocation(), od = density.getLocation(), of = force.getLocation();
    // Start: u' alone (G still holds the last step's force).
    const bool withForce = update_ != ForceUpdate::Start && gain_ != 0.0;
    for (HeldMarker& m : data.markers) {
        const AxisWeights wx(m.position[0], m.shift[0], kernel_), wy(m.position[1], m.shift[1], kernel_),
            wz(m.position[2], m.shift[2], kernel_);
        Vec3 u{0.0, 0.0, 0.0};
        double rho = 0.0;
        // Fixed order relative to the marker: every block holding it sums the same terms in the same order.
        for (plb::plint x = wx.lo; x <= wx.hi; ++x)
            for (plb::plint y = wy.lo; y <= wy.hi; ++y)
                for (plb::plint z = wz.lo; z <= wz.hi; ++z) {
                    const double phi = wx.w[x - wx.lo] * wy.w[y - wy.lo] * wz.w[z - wz.lo];
                    if (phi == 0.0) continue;
                    const auto& v = velocity.get(x - ov.x, y - ov.y, z - ov.z);
                    const double r = density.get(x - od.x, y - od.y, z - od.z);
                    const double rSafe = r > 0.0 ? r : 1.0;
                    rho += phi * r;
                    if (withForce) {
                        const auto& g = force.get(x - of.x, y - of.y, z - of.z);
                        for (int c = 0; c < 3; ++c) u[c] += phi * (v[c] + gain_ * g[c] / rSafe);
                    } else {
                        for (int c = 0; c < 3; ++c) u[c] += phi * v[c];
                    }
                }
        m.interpolated = u;
        m.density = rho;
        if (update_ == ForceUpdate::None) continue;
        const Vec3& target = (*markers_)[m.index].velocity;
        const double c = gain_ != 0.0 ? gain_ : 1.0;
        for (int a = 0; a < 3; ++a) {
            const double correction = rho * (target[a] - u[a]) / c;
            m.force[a] = update_ == ForceUpdate::Start ? correction : m.force[a] + correction;
        }
    }
}

void InterpolateVelocity::getTypeOfModification(std::vector<plb::modif::ModifT>& modified) const {
    modified[0] = plb::modif::nothing;
    for (std::size_t i = 1; i < modified.size(); ++i) modified[i] = plb::modif::nothing;
}

}  // namespace pibm
