// SPDX-License-Identifier: AGPL-3.0-or-later
// Multi-direct forcing on a fluid (1 and 2 ranks): a square flat plate, normal to a uniform stream, in a
// periodic box.
//  - the total Eulerian force sum_x G(x) equals the total Lagrangian force sum_k g_k dV_k to round-off
//    (the kernel sums to one exactly; Wang, Fan & Luo 2008, JCP 227, eq. for the total force);
//  - the slip residual mean |U_k - u(X_k)| / U (u including this step's force, after the last iteration)
//    falls with the number l of iterations, measured after 200 steps of an impulsively started stream,
//    and is below 1 % at l = 5: the acceptance (Suzuki & Inamuro 2011, Comput. Fluids 49, report
//    l = 5 as enough for no-slip). This holds with the warm start (ImmersedBoundary.h); the cold start of
//    eq. (6) of the paper measures 1.66 % (Guo) at l = 5 and is only printed, not bounded.
//    Guo + Smagorinsky: Palabos 1.5's GuoExternalForceSmagorinskyBGKdynamics builds its equilibrium from
//    the unshifted momentum (smagorinskyDynamics.hh, collide), so the half-force velocity model of the
//    forcing does not hold there (cold start 3.9 %); use the direct scheme with LES.
//  - the same holds for BGK and Smagorinsky, D3Q19 and D3Q27, Guo and direct (eq. 5 of the paper) forcing;
//  - Guo at density 1.3: the velocity Palabos' collision uses is the one the forcing solved for;
//  - the forcing writes Guo's force or the direct scheme's momentum into the lattice's envelope cells itself
//    (no refresh of the lattice's envelopes): every envelope cell holds what Palabos' refresh would copy.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>

#include "palabos-ibm/fluid/Fluid.h"
#include "palabos-ibm/fluid/PalabosFluid.h"
#include "palabos-ibm/ibm/DeltaKernel.h"
#include "palabos-ibm/ibm/ImmersedBoundary.h"
#include "palabos-ibm/rigid/RigidBody.h"

namespace pibm {
namespace {

constexpr double U = 0.04;

struct PlateRun {
    double slip = 0.0;
    Vec3 euler{}, lagrange{};
    double drag = 0.0;
};

PlateRun runPlate(LatticeKind lattice, bool les, ForcingScheme scheme, int iterations, int steps,
                  bool warmStart = true) {
    FluidModel model;
    model.lattice = lattice;
    model.collision = les ? Collision::Smagorinsky : Collision::BGK;
    model.omega = 1.0 / 0.6;
    model.forced = scheme == ForcingScheme::Guo;
    auto fluid = makeFluid(model, 32, 24, 24);
    fluid->setBoundaries(DomainBoundaries{});  // periodic
    fluid->initialize(1.0, {U, 0.0, 0.0});
    IbmParameters p;
    p.iterations = iterations;
    p.scheme = scheme;
    p.warmStart = warmStart;
    auto ib = makeImmersedBoundary(*fluid, p);
    const std::vector<RigidBody> bodies{
        RigidBody("plate", plateSurface({0.0, 8.0, 0.0}, {0.0, 0.0, 8.0}, 1.0), {10.3, 11.7, 12.2}, {})};
    const std::vector<Marker> markers = markersAt(bodies, 0.0);
    ib->setMarkers(markers);
    for (int s = 0; s < steps; ++s) {
        fluid->collideAndStream();
        ib->applyForcing();
    }
    PlateRun run;
    run.slip = ib->measureSlip(U);
    run.euler = ib->field().totalEulerianForce();
    run.lagrange = ib->field().totalLagrangianForce();
    run.drag = bodyLoads(bodies, markers, ib->field().gatherForces(), 0.0)[0].force[0];
    return run;
}

TEST(Forcing, EulerianForceEqualsLagrangianForce) {
    const PlateRun run = runPlate(LatticeKind::D3Q19, false, ForcingScheme::Guo, 5, 10);
    const double scale = std::abs(run.lagrange[0]);
    ASSERT_GT(scale, 0.0);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(run.euler[c], run.lagrange[c], 1e-12 * scale);
    EXPECT_GT(run.drag, 0.0);  // the stream pushes the plate downstream
}

TEST(Forcing, SlipFallsWithIterations) {
    double previous = 1e9;
    for (int l : {0, 1, 2, 3, 5}) {
        const double slip = runPlate(LatticeKind::D3Q19, false, ForcingScheme::Guo, l, 200).slip;
        if (plb::global::mpi().isMainProcessor())
            std::printf("[ slip ] warm start, l = %d: %.3e U\n", l, slip);
        EXPECT_LT(slip, previous) << "l = " << l;
        previous = slip;
        if (l == 5) {
            EXPECT_LT(slip, 0.01);  // the acceptance: < 1 % at l = 5
        }
    }
}

TEST(Forcing, ColdStartSlipFallsWithIterations) {
    double previous = 1e9;
    for (int l : {0, 5}) {
        const double slip = runPlate(LatticeKind::D3Q19, false, ForcingScheme::Guo, l, 200, false).slip;
        if (plb::global::mpi().isMainProcessor())
            std::printf("[ slip ] cold start, l = %d: %.3e U\n", l, slip);
        EXPECT_LT(slip, previous) << "l = " << l;
        previous = slip;
    }
}

class ForcingVariants : public ::testing::TestWithParam<std::tuple<LatticeKind, bool, ForcingScheme>> {};

TEST_P(ForcingVariants, NoSlipAndConservation) {
    const auto [lattice, les, scheme] = GetParam();
    const PlateRun run = runPlate(lattice, les, scheme, 5, 200);
    if (plb::global::mpi().isMainProcessor())
        std::printf("[ slip ] %s%s %s: %.3e U, drag %.6e\n", toString(lattice).c_str(), les ? " LES" : "",
                    toString(scheme).c_str(), run.slip, run.drag);
    EXPECT_LT(run.slip, 0.01);  // the acceptance at l = 5
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(run.euler[c], run.lagrange[c], 1e-12 * std::abs(run.lagrange[0]));
}

INSTANTIATE_TEST_SUITE_P(Models, ForcingVariants,
                         ::testing::Combine(::testing::Values(LatticeKind::D3Q19, LatticeKind::D3Q27),
                                            ::testing::Bool(),
                                            ::testing::Values(ForcingScheme::Guo, ForcingScheme::Direct)));

// The velocity that Palabos' Guo-forced collision uses, sum f c / rho + F / 2 (its external force F is an
// acceleration: basicDynamics/externalForceDynamics.hh, ExternalForceDynamics::computeVelocity), must be
// the velocity the forcing iterations solved for, u' + G / (2 rho) with G a force density (Guo, Zheng &
// Shi 2002, Phys. Rev. E 65, 046308, eq. 12). A fluid at density 1.3 tells the two apart: handing Palabos
// G itself gives u' + G / 2, an excess of (1 - 1 / rho) G / 2 = 0.115 G at every forced node (measured
// so: slip 3.98e-3 U of Palabos' velocity against the model's 2.41e-3 U). With G / rho the two slips,
// Palabos' own velocity interpolated at the markers with the same kernel and the forcing's model, agree
// to round-off (2.159e-3 U on 1 and 2 ranks), below the 1 % acceptance. This checks the hand-over to
// Palabos (the velocity of the next collision), not the momentum that collision adds, which is G only at
// rho = 1 (ImmersedBoundary.h).
TEST(Forcing, GuoVelocityHoldsAtAnyDensity) {
    constexpr double rho0 = 1.3;
    FluidModel model;
    model.lattice = LatticeKind::D3Q19;
    model.omega = 1.0 / 0.6;
    model.forced = true;
    auto fluid = makeFluid(model, 32, 24, 24);
    fluid->setBoundaries(DomainBoundaries{});  // periodic
    fluid->initialize(rho0, {U, 0.0, 0.0});
    IbmParameters p;  // Guo, l = 5, warm start, Peskin 4-point
    auto ib = makeImmersedBoundary(*fluid, p);
    const std::vector<RigidBody> bodies{
        RigidBody("plate", plateSurface({0.0, 8.0, 0.0}, {0.0, 0.0, 8.0}, 1.0), {10.3, 11.7, 12.2}, {})};
    const std::vector<Marker> markers = markersAt(bodies, 0.0);
    ib->setMarkers(markers);
    for (int s = 0; s < 50; ++s) {
        fluid->collideAndStream();
        ib->applyForcing();
    }
    const double modelSlip = ib->measureSlip(U);
    // Palabos' velocity on a box that holds every marker's support (x 9..12, y 7..17, z 7..17).
    const plb::Box3D box(6, 14, 3, 20, 4, 21);
    const std::vector<Vec3> u = fluid->velocities(box);
    const DeltaKernel kernel(KernelKind::Peskin4);
    double slip = 0.0;
    for (const Marker& m : markers) {
        Vec3 v{0.0, 0.0, 0.0};
        for (plb::plint z = box.z0; z <= box.z1; ++z)
            for (plb::plint y = box.y0; y <= box.y1; ++y)
                for (plb::plint x = box.x0; x <= box.x1; ++x) {
                    const double phi = kernel(static_cast<double>(x) - m.position[0]) *
                                       kernel(static_cast<double>(y) - m.position[1]) *
                                       kernel(static_cast<double>(z) - m.position[2]);
                    const auto i = static_cast<std::size_t>(
                        ((z - box.z0) * box.getNy() + (y - box.y0)) * box.getNx() + (x - box.x0));
                    for (int c = 0; c < 3; ++c) v[c] += phi * u[i][c];
                }
        slip += std::sqrt((m.velocity[0] - v[0]) * (m.velocity[0] - v[0]) +
                          (m.velocity[1] - v[1]) * (m.velocity[1] - v[1]) +
                          (m.velocity[2] - v[2]) * (m.velocity[2] - v[2]));
    }
    slip /= static_cast<double>(markers.size()) * U;
    if (plb::global::mpi().isMainProcessor())
        std::printf("[ slip ] Guo at rho %.1f: Palabos' velocity %.3e U, the forcing's model %.3e U\n", rho0,
                    slip, modelSlip);
    EXPECT_LT(slip, 0.01);
    EXPECT_NEAR(slip, modelSlip, 1e-9);
}

// Two ranks (one block each, x 0-15 | 16-31; on 1 rank there is no inner envelope and the test is skipped),
// the plate's support across their common face. After the forcing, a copy of every cell's populations and
// force over each block's bulk and envelope; then Palabos' own refresh of the envelopes, which the forcing
// does not ask for away from periodic faces, must leave every value as it was, bit for bit: Guo's force and
// the direct scheme's momentum are in the envelope cells already.
class EnvelopeWrites : public ::testing::TestWithParam<ForcingScheme> {};

TEST_P(EnvelopeWrites, AsTheRefreshWouldLeaveThem) {
    if (plb::global::mpi().getSize() < 2) GTEST_SKIP() << "one block: no inner envelope";
    using Forced = plb::descriptors::ForcedD3Q19Descriptor<double>;
    FluidModel model;
    model.lattice = LatticeKind::D3Q19;
    model.omega = 1.0 / 0.6;
    model.forced = true;
    auto fluid = makeFluid(model, 32, 24, 24);
    fluid->setBoundaries(DomainBoundaries{});  // periodic; the plate's support stays clear of the faces
    fluid->initialize(1.0, {U, 0.0, 0.0});
    IbmParameters p;
    p.scheme = GetParam();
    auto ib = makeImmersedBoundary(*fluid, p);
    const std::vector<RigidBody> bodies{
        RigidBody("plate", plateSurface({0.0, 8.0, 0.0}, {0.0, 0.0, 8.0}, 1.0), {15.3, 11.7, 12.2}, {})};
    ib->setMarkers(markersAt(bodies, 0.0));
    for (int s = 0; s < 5; ++s) {
        fluid->collideAndStream();
        ib->applyForcing();
    }
    // The forced cells straddle the inner face, and stay a cell off the periodic faces (where Palabos'
    // refresh would still be asked for).
    const plb::Box3D c = ib->field().clearingBox();
    EXPECT_TRUE(c.x0 < 15 && c.x1 > 16);
    EXPECT_TRUE(c.x0 > 0 && c.x1 < 31 && c.y0 > 0 && c.y1 < 23 && c.z0 > 0 && c.z1 < 23);
    auto& lattice = dynamic_cast<PalabosFluid<plb::descriptors::ForcedD3Q19Descriptor>&>(*fluid).lattice();
    const auto cells = [&lattice] {
        std::vector<double> all;
        for (plb::plint id : lattice.getMultiBlockManagement().getLocalInfo().getBlocks()) {
            auto& block = lattice.getComponent(id);
            for (plb::plint x = 0; x < block.getNx(); ++x)
                for (plb::plint y = 0; y < block.getNy(); ++y)
                    for (plb::plint z = 0; z < block.getNz(); ++z) {
                        auto& cell = block.get(x, y, z);
                        for (int i = 0; i < Forced::q; ++i) all.push_back(cell[i]);
                        const double* f = cell.getExternal(Forced::ExternalField::forceBeginsAt);
                        all.insert(all.end(), f, f + 3);
                    }
        }
        return all;
    };
    const std::vector<double> written = cells();
    lattice.duplicateOverlaps(plb::modif::staticVariables);
    const std::vector<double> refreshed = cells();
    ASSERT_EQ(written.size(), refreshed.size());
    long differing = 0;
    for (std::size_t i = 0; i < written.size(); ++i) differing += written[i] != refreshed[i] ? 1 : 0;
    MPI_Allreduce(MPI_IN_PLACE, &differing, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
    EXPECT_EQ(differing, 0);
    EXPECT_LT(ib->measureSlip(U),
              0.05);  // the plate does force the fluid (unforced it would slip by about 1)
}

std::string schemeName(const ::testing::TestParamInfo<ForcingScheme>& scheme) {
    return scheme.param == ForcingScheme::Guo ? "Guo" : "Direct";
}

INSTANTIATE_TEST_SUITE_P(Schemes, EnvelopeWrites,
                         ::testing::Values(ForcingScheme::Guo, ForcingScheme::Direct), schemeName);

TEST(Forcing, GuoNeedsAForcedFluid) {
    FluidModel model;
    auto fluid = makeFluid(model, 16, 16, 16);
    IbmParameters p;
    EXPECT_THROW(makeImmersedBoundary(*fluid, p), std::invalid_argument);
}

}  // namespace
}  // namespace pibm
