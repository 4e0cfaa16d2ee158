// SPDX-License-Identifier: AGPL-3.0-or-later
// What the implicit solid costs per point and step, alone: the flag's sheet (Huang & Sung 2010's material,
// phi* = 1000, zeta* = 1e-4, rho* = 1 plus the coupling's added mass, theta = 0.6, the leading edge pinned)
// at the flag's Lagrangian spacing (half a lattice spacing) and time step (lattice velocity 0.1) for L/16,
// L/25 and L/40, driven by a load shaped like the fluid's on a flapping flag: a drag along the chord and a
// lift wave travelling down it (amplitude 0.5 rho_f U^2, period 4 L/U, wavelength 1 L), so that the sheet
// flaps with an amplitude of the order of the flag's. The load is ramped over 1 L/U; after 2 L/U of warm-up
// the next 1 L/U is timed.
//
//   build/benchmarks/solidBenchmark             (all three grids)
//   build/benchmarks/solidBenchmark 25          (one grid: cells per L)
//   build/benchmarks/solidBenchmark 25 1e-9     (and the Newton tolerance on max |dX| / ds; default the
//                                                coupled structures', StructureSpec::newtonTolerance)
//
// Columns: points, steps timed, us per point and step, ms per step, Newton iterations and factorisations per
// step, the tip's transverse amplitude (L).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "palabos-ibm/core/LibraryThreads.h"
#include "palabos-ibm/fsi/StructureSpec.h"
#include "palabos-ibm/solid/SolidSolver.h"

namespace {

using namespace pibm;
constexpr double kPi = 3.14159265358979323846;

struct Result {
    int points = 0, steps = 0;
    double microsecondsPerPoint = 0.0, millisecondsPerStep = 0.0, newtonPerStep = 0.0,
           factorizationsPerStep = 0.0, tipAmplitude = 0.0;
};

Result run(int cellsPerLength, double tolerance) {
    const int n = 2 * cellsPerLength + 1;  // half a lattice spacing
    const double ds = 1.0 / (n - 1), dt = 0.1 / cellsPerLength, addedMass = 4.0 / cellsPerLength;
    SolidParameters p;
    p.density = 1.0 + addedMass;
    p.elastic = {1000.0, 1000.0, 1000.0, 1e-4, 1e-4, 1e-4};
    p.edges.iMin = EdgeCondition::Fixed;
    TimeIntegration integration;
    integration.theta = 0.6;
    integration.newtonTolerance = tolerance;
    integration.maxNewtonIterations = 100;
    SolidSolver solid(LagrangianGrid::flatSheet(n, n, ds, Eigen::Vector3d(0.0, 0.0, -0.5),
                                                Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ()),
                      p, integration);
    Points load = Points::Zero(3, solid.pointCount());
    const auto setLoad = [&](double t) {
        const double ramp = std::min(1.0, t);
        for (int k = 0; k < solid.pointCount(); ++k) {
            const double s = solid.grid().reference()(0, k);
            load(0, k) = 0.3 * ramp;
            load(1, k) = 0.5 * ramp * s * std::sin(2.0 * kPi * (t / 4.0 - s));
        }
        solid.setExternalForce(load);
    };
    const int warmUp = static_cast<int>(std::lround(2.0 / dt)),
              timed = static_cast<int>(std::lround(1.0 / dt));
    for (int s = 0; s < warmUp; ++s) {
        setLoad(solid.time());
        solid.step(dt);
    }
    const long newton0 = solid.totalNewtonIterations(), factor0 = solid.factorizations();
    double tipMin = 1e300, tipMax = -1e300;
    const auto start = std::chrono::steady_clock::now();
    for (int s = 0; s < timed; ++s) {
        setLoad(solid.time());
        solid.step(dt);
        const double tip = solid.positions()(1, solid.grid().index(n - 1, n / 2));
        tipMin = std::min(tipMin, tip);
        tipMax = std::max(tipMax, tip);
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    Result r;
    r.points = solid.pointCount();
    r.steps = timed;
    r.millisecondsPerStep = 1e3 * seconds / timed;
    r.microsecondsPerPoint = 1e6 * seconds / (static_cast<double>(timed) * r.points);
    r.newtonPerStep = static_cast<double>(solid.totalNewtonIterations() - newton0) / timed;
    r.factorizationsPerStep = static_cast<double>(solid.factorizations() - factor0) / timed;
    r.tipAmplitude = 0.5 * (tipMax - tipMin);
    return r;
}

}  // namespace

int main(int argc, char** argv) {
    pibm::limitLibraryThreads(argv);
    std::vector<int> grids{16, 25, 40};
    if (argc > 1) grids = {std::atoi(argv[1])};
    const double tolerance = argc > 2 ? std::atof(argv[2]) : StructureSpec{}.newtonTolerance;
    if (!(tolerance > 0.0)) {
        std::fprintf(stderr, "solidBenchmark: the Newton tolerance must be > 0 (got '%s')\n", argv[2]);
        return 1;
    }
    std::printf(
        "| cells per L | points | steps | us / point / step | ms / step | Newton / step | "
        "factorisations / step | tip amplitude (L) |\n|---|---|---|---|---|---|---|---|\n");
    for (const int g : grids) {
        if (g < 4) {
            std::fprintf(stderr, "solidBenchmark: cells per L must be >= 4 (got '%s')\n", argv[1]);
            return 1;
        }
        const Result r = run(g, tolerance);
        std::printf("| %d | %d | %d | %.2f | %.2f | %.2f | %.3f | %.3f |\n", g, r.points, r.steps,
                    r.microsecondsPerPoint, r.millisecondsPerStep, r.newtonPerStep, r.factorizationsPerStep,
                    r.tipAmplitude);
        std::fflush(stdout);
    }
    return 0;
}
