// SPDX-License-Identifier: AGPL-3.0-or-later
// 2D Taylor-Green vortex in a periodic box (thin in z). Reference: the Navier-Stokes solution decays
// as u ~ exp(-2 nu k^2 t) (Taylor & Green 1937); lattice Boltzmann converges at second order under
// diffusive scaling (dx -> dx/2, dt -> dt/4, tau fixed).
// Tolerances: the decayed amplitude within 2 % of exp(-2 nu k^2 t) after one decay time; the observed
// order of the field error between N = 16 and N = 32 above 1.8 (second order is 2).
#include <gtest/gtest.h>

#include <cmath>

#include "palabos-ibm/fluid/Fluid.h"

namespace pibm {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct TaylorGreenResult {
    double amplitudeRatio;  // measured amplitude / analytic amplitude
    double fieldError;      // relative L2 error of the velocity field
};

TaylorGreenResult runTaylorGreen(plb::plint n, LatticeKind lattice) {
    const double tau = 0.8, nu = (tau - 0.5) / 3.0;
    const double u0 = 0.32 / static_cast<double>(n);  // diffusive scaling: u_LB ~ 1/N
    const double k = 2.0 * kPi / static_cast<double>(n);
    const long steps = std::lround(1.0 / (2.0 * nu * k * k));  // one decay time

    FluidModel model;
    model.lattice = lattice;
    model.omega = 1.0 / tau;
    auto fluid = makeFluid(model, n, n, 2);
    fluid->setBoundaries(DomainBoundaries{});  // periodic
    auto exact = [&](double x, double y, double t) -> Vec3 {
        const double decay = std::exp(-2.0 * nu * k * k * t);
        return {-u0 * std::cos(k * x) * std::sin(k * y) * decay,
                u0 * std::sin(k * x) * std::cos(k * y) * decay, 0.0};
    };
    fluid->initialize([&](plb::plint x, plb::plint y, plb::plint, double& rho, Vec3& u) {
        const double xx = static_cast<double>(x), yy = static_cast<double>(y);
        u = exact(xx, yy, 0.0);
        const double p = -0.25 * u0 * u0 * (std::cos(2 * k * xx) + std::cos(2 * k * yy));
        rho = 1.0 + 3.0 * p;  // p = c_s^2 (rho - 1)
    });
    for (long s = 0; s < steps; ++s) fluid->collideAndStream();

    const std::vector<Vec3> u = fluid->velocities(plb::Box3D(0, n - 1, 0, n - 1, 0, 0));
    double projection = 0.0, norm = 0.0, errorSq = 0.0, exactSq = 0.0;
    for (plb::plint y = 0; y < n; ++y)
        for (plb::plint x = 0; x < n; ++x) {
            const Vec3& v = u[static_cast<std::size_t>(y * n + x)];
            const Vec3 shape = exact(static_cast<double>(x), static_cast<double>(y), 0.0);
            const Vec3 e = exact(static_cast<double>(x), static_cast<double>(y), static_cast<double>(steps));
            for (int c = 0; c < 2; ++c) {
                projection += v[c] * shape[c];
                norm += shape[c] * shape[c];
                errorSq += (v[c] - e[c]) * (v[c] - e[c]);
                exactSq += e[c] * e[c];
            }
        }
    const double analytic = std::exp(-2.0 * nu * k * k * static_cast<double>(steps));
    return {projection / norm / analytic, std::sqrt(errorSq / exactSq)};
}

TEST(TaylorGreen, DecaysAtTheViscousRateD3Q19) {
    EXPECT_NEAR(runTaylorGreen(32, LatticeKind::D3Q19).amplitudeRatio, 1.0, 0.02);
}

TEST(TaylorGreen, DecaysAtTheViscousRateD3Q27) {
    EXPECT_NEAR(runTaylorGreen(32, LatticeKind::D3Q27).amplitudeRatio, 1.0, 0.02);
}

TEST(TaylorGreen, ConvergesAtSecondOrder) {
    const double coarse = runTaylorGreen(16, LatticeKind::D3Q19).fieldError;
    const double fine = runTaylorGreen(32, LatticeKind::D3Q19).fieldError;
    const double order = std::log2(coarse / fine);
    RecordProperty("observed_order", std::to_string(order));
    EXPECT_GT(order, 1.8) << "errors " << coarse << " (N=16), " << fine << " (N=32)";
}

}  // namespace
}  // namespace pibm
