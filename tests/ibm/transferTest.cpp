// SPDX-License-Identifier: AGPL-3.0-or-later
// Spreading and interpolation on the block decomposition (1 and 2 ranks), without a fluid:
//  - adjointness: <S g, u>_Euler = sum_x G(x).u(x) equals <g, I u>_Lagrange = sum_k g_k.(I u)(X_k) dV_k,
//    since both are sum_k sum_x g_k.u(x) delta(x - X_k) dV_k (dx = 1); to round-off (1e-12 relative);
//  - the total spread force sum_x G(x) equals sum_k g_k dV_k, because the kernel sums to one;
//  - an interpolation that reuses its samples of u' and rho (the forcing iterations of one step) gives
//    the velocities of the last sampling, bit for bit, whatever u' holds since;
//  - every marker is owned by exactly one block, including markers whose support wraps periodically
//    or straddles the rank boundary.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>

#include "palabos-ibm/base/Palabos.h"
#include "palabos-ibm/ibm/MarkerField.h"

namespace pibm {
namespace {

double pseudoRandom(double x, double y, double z, int c) {
    return std::sin(12.9898 * x + 78.233 * y + 37.719 * z + 4.1 * c) * 0.5 + 0.25 * std::cos(3.1 * x - z);
}

std::vector<Marker> scatteredMarkers(long count, const plb::Box3D& d) {
    std::vector<Marker> markers;
    for (long k = 0; k < count; ++k) {
        Marker m;
        // Near the periodic faces too: x and z wrap; y stays 2 nodes inside (y is not periodic below).
        m.position = {std::fmod(7.31 * k, static_cast<double>(d.getNx())) - 0.4,
                      4.0 + std::fmod(3.77 * k, static_cast<double>(d.getNy() - 8)),
                      std::fmod(5.13 * k + 0.3, static_cast<double>(d.getNz()))};
        m.force = {pseudoRandom(k, 1, 2, 0), pseudoRandom(k, 1, 2, 1), pseudoRandom(k, 1, 2, 2)};
        m.weight = 0.5 + 0.5 * std::abs(std::sin(1.0 * k));
        m.id = k;
        markers.push_back(m);
    }
    return markers;
}

class Transfer : public ::testing::TestWithParam<KernelKind> {};

// Sets u' on the bulk of the field's blocks and lets Palabos refresh the envelopes (so that a missing
// periodicity or neighbour of the cropped fields shows), spreads the markers' forces, interpolates
// u = u' + c G (rho = 1) with the gain c = 1/2, and checks <S g, u> = <g, I u> and
// sum_x G = sum_k g_k dV_k to round-off. Both sides are sum_k sum_x g_k.u(x) delta(x - X_k) dV_k, with
// G's envelopes read by the interpolation as well.
void expectAdjointAndConservative(MarkerField& field, const std::vector<Marker>& markers) {
    constexpr double gain = 0.5;
    auto& velocity = field.velocity();
    const auto& management = velocity.getMultiBlockManagement();
    for (plb::plint id : management.getLocalInfo().getBlocks()) {
        const plb::Box3D bulk = management.getBulk(id);
        auto& block = velocity.getComponent(id);
        const plb::Dot3D o = block.getLocation();
        for (plb::plint x = bulk.x0; x <= bulk.x1; ++x)
            for (plb::plint y = bulk.y0; y <= bulk.y1; ++y)
                for (plb::plint z = bulk.z0; z <= bulk.z1; ++z)
                    for (int c = 0; c < 3; ++c)
                        block.get(x - o.x, y - o.y, z - o.z)[c] = pseudoRandom(x, y, z, c);
    }
    velocity.duplicateOverlaps(plb::modif::staticVariables);
    field.spread();
    field.interpolate(gain, ForceUpdate::None);

    double euler = 0.0;
    for (plb::plint id : management.getLocalInfo().getBlocks()) {
        const plb::Box3D bulk = management.getBulk(id);
        const auto& u = velocity.getComponent(id);
        const auto& g = field.force().getComponent(id);
        const plb::Dot3D o = u.getLocation();
        for (plb::plint x = bulk.x0; x <= bulk.x1; ++x)
            for (plb::plint y = bulk.y0; y <= bulk.y1; ++y)
                for (plb::plint z = bulk.z0; z <= bulk.z1; ++z)
                    for (int c = 0; c < 3; ++c) {
                        const double gc = g.get(x - o.x, y - o.y, z - o.z)[c];
                        euler += (u.get(x - o.x, y - o.y, z - o.z)[c] + gain * gc) * gc;
                    }
    }
    MPI_Allreduce(MPI_IN_PLACE, &euler, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    const std::vector<Vec3> iu = field.gatherVelocities();
    double lagrange = 0.0, scale = 0.0;
    for (std::size_t k = 0; k < markers.size(); ++k)
        for (int c = 0; c < 3; ++c) {
            lagrange += markers[k].force[c] * iu[k][c] * markers[k].weight;
            scale += std::abs(markers[k].force[c] * iu[k][c] * markers[k].weight);
        }
    EXPECT_NEAR(euler, lagrange, 1e-12 * scale);

    const Vec3 fe = field.totalEulerianForce(), fl = field.totalLagrangianForce();
    const double n = static_cast<double>(markers.size());
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(fe[c], fl[c], 1e-12 * n);
}

// A marker field on a lattice layout of nx x ny x nz nodes, periodic in x and z (y has walls).
struct PeriodicXZField {
    plb::MultiScalarField3D<double> layout;
    MarkerField field;
    plb::Box3D domain;
    PeriodicXZField(plb::plint nx, plb::plint ny, plb::plint nz, KernelKind kernel)
        : layout(nx, ny, nz),
          field(periodicInXAndZ(layout), DeltaKernel(kernel)),
          domain(layout.getBoundingBox()) {}
    static plb::MultiScalarField3D<double>& periodicInXAndZ(plb::MultiScalarField3D<double>& block) {
        block.periodicity().toggle(0, true);
        block.periodicity().toggle(2, true);
        return block;
    }
};

TEST_P(Transfer, ReusedFluidSamplesMatchFreshOnes) {
    PeriodicXZField layout(40, 24, 20, GetParam());
    MarkerField& field = layout.field;
    field.setMarkers(scatteredMarkers(300, layout.domain));
    field.loadMarkerForces();
    auto& velocity = field.velocity();
    auto& density = field.density();
    const auto& management = velocity.getMultiBlockManagement();
    for (plb::plint id : management.getLocalInfo().getBlocks()) {
        const plb::Box3D bulk = management.getBulk(id);
        auto& v = velocity.getComponent(id);
        auto& r = density.getComponent(id);
        const plb::Dot3D o = v.getLocation(), od = r.getLocation();
        for (plb::plint x = bulk.x0; x <= bulk.x1; ++x)
            for (plb::plint y = bulk.y0; y <= bulk.y1; ++y)
                for (plb::plint z = bulk.z0; z <= bulk.z1; ++z) {
                    for (int c = 0; c < 3; ++c)
                        v.get(x - o.x, y - o.y, z - o.z)[c] = pseudoRandom(x, y, z, c);
                    r.get(x - od.x, y - od.y, z - od.z) = 1.0 + 0.1 * pseudoRandom(x, y, z, 3);
                }
    }
    velocity.duplicateOverlaps(plb::modif::staticVariables);
    density.duplicateOverlaps(plb::modif::staticVariables);
    field.spread();
    field.interpolate(0.5, ForceUpdate::None, FluidSamples::Read);
    const std::vector<Vec3> fresh = field.gatherVelocities();
    // u' changed after the sampling: a Reuse that read the fields again would see it.
    for (plb::plint id : management.getLocalInfo().getBlocks()) {
        auto& v = velocity.getComponent(id);
        for (plb::plint x = 0; x < v.getNx(); ++x)
            for (plb::plint y = 0; y < v.getNy(); ++y)
                for (plb::plint z = 0; z < v.getNz(); ++z) v.get(x, y, z)[0] += 1.0;
    }
    field.interpolate(0.5, ForceUpdate::None, FluidSamples::Reuse);
    const std::vector<Vec3> reused = field.gatherVelocities();
    ASSERT_EQ(fresh.size(), reused.size());
    double largest = 0.0;
    for (std::size_t k = 0; k < fresh.size(); ++k)
        for (int c = 0; c < 3; ++c) {
            EXPECT_EQ(fresh[k][c], reused[k][c]) << "marker " << k;
            largest = std::max(largest, std::abs(fresh[k][c]));
        }
    EXPECT_GT(largest, 0.1);  // the samples are not all zero
}

TEST_P(Transfer, AdjointAndConservative) {
    PeriodicXZField layout(40, 24, 20, GetParam());
    MarkerField& field = layout.field;
    const plb::Box3D d = layout.domain;
    const std::vector<Marker> markers = scatteredMarkers(300, d);
    field.setMarkers(markers);
    EXPECT_EQ(field.ownedCount(), 300);
    EXPECT_GE(field.heldCount(), 300);
    expectAdjointAndConservative(field, markers);
}

// The fields cover the markers' support and a margin, not the domain, and follow the markers: across the
// blocks (and the ranks, on 2), and across the periodic face, where the box takes the whole axis.
TEST_P(Transfer, FieldsFollowACompactCluster) {
    PeriodicXZField layout(128, 24, 20, GetParam());
    MarkerField& field = layout.field;
    const plb::Box3D d = layout.domain;
    const plb::plint m = field.fieldMargin();
    // 40 markers within 2 cells of a centre, with the forces and weights of scatteredMarkers.
    auto clusterAt = [&](double cx) {
        std::vector<Marker> markers = scatteredMarkers(40, d);
        for (std::size_t k = 0; k < markers.size(); ++k) {
            const double a = 0.7 * static_cast<double>(k);
            markers[k].position = {cx + 2.0 * std::cos(a), 12.0 + 2.0 * std::sin(a),
                                   10.0 + std::fmod(0.37 * k, 2.0)};
        }
        return markers;
    };
    plb::Box3D previous;
    // Placed at x = 20; moved to 80 (the clearing box spans both places); held at 80 (the box stays);
    // moved across the periodic face (x = 0.2).
    for (const double cx : {20.0, 80.0, 80.0, 0.2}) {
        SCOPED_TRACE("cluster centre x = " + std::to_string(cx));
        const std::vector<Marker> markers = clusterAt(cx);
        field.setMarkers(markers);
        const plb::Box3D c = field.clearingBox(), f = field.fieldBox();
        EXPECT_TRUE(plb::contained(c, f));
        EXPECT_TRUE(plb::contained(f, d));
        // Across the axes (y: 24 cells, not periodic; z: 20 cells): the margin on each side, clipped.
        EXPECT_EQ(f.y0, std::max<plb::plint>(0, c.y0 - m));
        EXPECT_EQ(f.y1, std::min<plb::plint>(d.y1, c.y1 + m));
        EXPECT_EQ(f.z0, std::max<plb::plint>(0, c.z0 - m));
        EXPECT_EQ(f.z1, std::min<plb::plint>(d.z1, c.z1 + m));
        if (cx == 0.2) {  // the support wraps the periodic x face: the whole axis
            EXPECT_EQ(f.x0, 0);
            EXPECT_EQ(f.x1, d.x1);
        } else if (plb::contained(c, previous)) {  // no new box while the support stays inside the old one
            EXPECT_EQ(f.x0, previous.x0);
            EXPECT_EQ(f.x1, previous.x1);
        } else {
            EXPECT_EQ(f.x0, c.x0 - m);
            EXPECT_EQ(f.x1, c.x1 + m);
        }
        if (cx == 20.0) {
            EXPECT_LT(f.getNx(), d.getNx() / 2);
        }
        previous = f;
        EXPECT_EQ(field.ownedCount(), 40);
        expectAdjointAndConservative(field, markers);
    }
}

INSTANTIATE_TEST_SUITE_P(Kernels, Transfer,
                         ::testing::Values(KernelKind::Peskin4, KernelKind::Cosine4, KernelKind::Roma3,
                                           KernelKind::Hat2));

TEST(Transfer, RefusesSupportAcrossAWall) {
    plb::MultiScalarField3D<double> templateBlock(20, 20, 20);
    MarkerField field(templateBlock, DeltaKernel(KernelKind::Peskin4));
    Marker m;
    m.position = {0.5, 10.0, 10.0};
    EXPECT_THROW(field.setMarkers({m}), std::invalid_argument);
}

}  // namespace
}  // namespace pibm
