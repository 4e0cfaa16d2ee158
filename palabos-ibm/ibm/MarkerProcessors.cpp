// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/ibm/MarkerProcessors.h"

#include "palabos-ibm/ibm/MarkerBlockData.h"

#include <algorithm>
#include <stdexcept>
#include <string>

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

// The kernel weights at x along one axis, on nodes shifted by `shift` cells (a periodic image).
AxisSupport axisSupport(double x, plb::plint shift, const DeltaKernel& kernel) {
    plb::plint lo, hi;
    supportRange(x, kernel.halfWidth(), lo, hi);
    while (lo <= hi && kernel(static_cast<double>(lo) - x) == 0.0) ++lo;
    while (hi >= lo && kernel(static_cast<double>(hi) - x) == 0.0) --hi;
    AxisSupport a;
    a.count = static_cast<int>(hi - lo + 1);
    if (a.count > AxisSupport::maxNodes)
        throw std::logic_error("delta kernel support of " + std::to_string(a.count) + " nodes (at most " +
                               std::to_string(AxisSupport::maxNodes) + ")");
    for (int i = 0; i < a.count; ++i)
        a.w[static_cast<std::size_t>(i)] = kernel(static_cast<double>(lo + i) - x);
    a.lo = lo + shift;
    return a;
}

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
                    for (std::size_t a = 0; a < 3; ++a)
                        held.support[a] = axisSupport(p[a], shift[a], kernel_);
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
        for (plb::plint y = box.y0; y <= box.y1; ++y) {
            plb::Array<double, 3>* line = &force.get(x - o.x, y - o.y, box.z0 - o.z);
            for (plb::plint z = 0; z <= box.z1 - box.z0; ++z) line[z].resetToZero();
        }
    for (const HeldMarker& m : data.markers) {
        const AxisSupport &wx = m.support[0], &wy = m.support[1], &wz = m.support[2];
        const double dV = (*markers_)[m.index].weight;
        const plb::plint x0 = std::max(wx.lo, box.x0), x1 = std::min(wx.lo + wx.count - 1, box.x1);
        const plb::plint y0 = std::max(wy.lo, box.y0), y1 = std::min(wy.lo + wy.count - 1, box.y1);
        const plb::plint z0 = std::max(wz.lo, box.z0), z1 = std::min(wz.lo + wz.count - 1, box.z1);
        if (z0 > z1) continue;
        const Vec3 f = m.force;
        for (plb::plint x = x0; x <= x1; ++x)
            for (plb::plint y = y0; y <= y1; ++y) {
                const double wxy =
                    wx.w[static_cast<std::size_t>(x - wx.lo)] * wy.w[static_cast<std::size_t>(y - wy.lo)];
                plb::Array<double, 3>* line = &force.get(x - o.x, y - o.y, z0 - o.z);
                for (plb::plint z = z0; z <= z1; ++z) {
                    const double phi = wxy * wz.w[static_cast<std::size_t>(z - wz.lo)] * dV;
                    plb::Array<double, 3>& g = line[z - z0];
                    g[0] += phi * f[0];
                    g[1] += phi * f[1];
                    g[2] += phi * f[2];
                }
            }
    }
}

void SpreadForces::getTypeOfModification(std::vector<plb::modif::ModifT>& modified) const {
    modified[0] = plb::modif::nothing;
    modified[1] = plb::modif::staticVariables;
}

namespace {

// I[u'] and I[rho] (readFluid: else the ones m holds, of the same step) and I[gain G / rho] (withForce) at
// one marker; returns their sum u(X_k) = I[u'] + I[gain G / rho]. The terms are summed in a fixed order
// relative to the marker, so that every block holding it computes the same bits.
template <bool readFluid, bool withForce>
Vec3 interpolateAt(HeldMarker& m, const plb::TensorField3D<double, 3>& velocity,
                   const plb::ScalarField3D<double>& density, const plb::TensorField3D<double, 3>& force,
                   double gain) {
    const AxisSupport &wx = m.support[0], &wy = m.support[1], &wz = m.support[2];
    const plb::Dot3D ov = velocity.getLocation(), od = density.getLocation(), of = force.getLocation();
    Vec3 fluid = readFluid ? Vec3{0.0, 0.0, 0.0} : m.fluidVelocity;
    double rho = readFluid ? 0.0 : m.density;
    Vec3 forced{0.0, 0.0, 0.0};
    for (int i = 0; i < wx.count; ++i)
        for (int j = 0; j < wy.count; ++j) {
            const plb::plint x = wx.lo + i, y = wy.lo + j;
            const double wxy = wx.w[static_cast<std::size_t>(i)] * wy.w[static_cast<std::size_t>(j)];
            const plb::Array<double, 3>* v = &velocity.get(x - ov.x, y - ov.y, wz.lo - ov.z);
            const double* r = &density.get(x - od.x, y - od.y, wz.lo - od.z);
            const plb::Array<double, 3>* g = &force.get(x - of.x, y - of.y, wz.lo - of.z);
            for (int k = 0; k < wz.count; ++k) {
                const double phi = wxy * wz.w[static_cast<std::size_t>(k)];
                if constexpr (readFluid) {
                    rho += phi * r[k];
                    for (int c = 0; c < 3; ++c) fluid[c] += phi * v[k][c];
                }
                if constexpr (withForce) {
                    const double s = phi * gain / (r[k] > 0.0 ? r[k] : 1.0);
                    for (int c = 0; c < 3; ++c) forced[c] += s * g[k][c];
                }
            }
        }
    m.fluidVelocity = fluid;
    m.density = rho;
    return {fluid[0] + forced[0], fluid[1] + forced[1], fluid[2] + forced[2]};
}

}  // namespace

void InterpolateVelocity::processGenericBlocks(plb::Box3D, std::vector<plb::AtomicBlock3D*> blocks) {
    MarkerBlockData& data = heldMarkers(blocks[0]);
    const auto& velocity = dynamic_cast<const plb::TensorField3D<double, 3>&>(*blocks[1]);
    const auto& density = dynamic_cast<const plb::ScalarField3D<double>&>(*blocks[2]);
    const auto& force = dynamic_cast<const plb::TensorField3D<double, 3>&>(*blocks[3]);
    // Start: u' alone (G still holds the last step's force).
    const bool withForce = update_ != ForceUpdate::Start && gain_ != 0.0;
    const bool readFluid = fluid_ == FluidSamples::Read;
    for (HeldMarker& m : data.markers) {
        const Vec3 u = readFluid
                           ? (withForce ? interpolateAt<true, true>(m, velocity, density, force, gain_)
                                        : interpolateAt<true, false>(m, velocity, density, force, gain_))
                           : (withForce ? interpolateAt<false, true>(m, velocity, density, force, gain_)
                                        : interpolateAt<false, false>(m, velocity, density, force, gain_));
        m.interpolated = u;
        if (update_ == ForceUpdate::None) continue;
        const double rho = m.density;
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
