// SPDX-License-Identifier: AGPL-3.0-or-later
#include "SheetInFlow.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>

#include "palabos-ibm/fluid/Fluid.h"
#include "palabos-ibm/fsi/FsiCoupling.h"
#include "palabos-ibm/ibm/ImmersedBoundary.h"
#include "palabos-ibm/solid/SolidScaling.h"

namespace pibm::test {

StructureSpec pinnedSheetSpec(const std::string& name, int points, double angle,
                              const DimensionalSolid& solid, double theta) {
    StructureSpec spec;
    spec.name = name;
    spec.ni = spec.nj = points;
    spec.spacing = 1.0 / (points - 1);
    spec.e1 = {std::cos(angle), std::sin(angle), 0.0};
    spec.e2 = {0.0, 0.0, 1.0};
    spec.density = solid.density;
    spec.tension = spec.shear = solid.tension;
    spec.bending = solid.bending;
    spec.edges.iMin = EdgeCondition::Fixed;
    spec.theta = theta;
    return spec;
}

SheetOutcome runSheet(const SheetCase& c) {
    const double n = c.cellsPerLength, u = c.latticeVelocity;
    const UnitConverter units = UnitConverter::fromReynolds(c.reynolds, n, u);
    FluidModel model;
    model.omega = units.omega();
    model.forced = true;
    const auto nx = static_cast<plb::plint>(4 * n), ny = static_cast<plb::plint>(3 * n);
    auto fluid = makeFluid(model, nx, ny, ny);
    const DomainBoundaries boundaries = DomainBoundaries::channel(
        FaceCondition::Velocity, u, false, FaceCondition::Pressure, static_cast<int>(std::lround(0.5 * n)));
    fluid->setBoundaries(boundaries);
    fluid->initialize(1.0, {u, 0.0, 0.0});
    IbmParameters ibm;
    ibm.warmStart = c.warmStart;
    auto ib = makeImmersedBoundary(*fluid, ibm);

    LatticeFrame frame;
    frame.origin = {n, 0.5 * static_cast<double>(ny - 1), 0.5 * static_cast<double>(ny - 1) - 0.5 * n};
    frame.cellsPerLength = n;
    frame.latticeVelocity = u;
    CouplingParameters coupling;
    coupling.scheme = parseCouplingScheme(c.coupling);
    coupling.releaseTime = c.releaseTime;
    coupling.addedMassFactor = c.addedMassFactor;
    FsiCoupling fsi(*ib, frame, coupling);

    const DimensionalSolid solid =
        dimensionalSolid(SolidScaling::Fluid, c.density, c.tension, c.bending, 0.0);
    StructureSpec spec = pinnedSheetSpec("sheet", static_cast<int>(std::lround(c.pointsPerCell * n)) + 1,
                                         0.1 * M_PI, solid, c.theta);
    spec.explicitScheme = c.explicitSolid;
    spec.thickness = 1.0;

    SheetOutcome out;
    const auto start = std::chrono::steady_clock::now();
    try {
        FlexibleStructure& sheet = fsi.add(spec);
        out.points = sheet.pointCount();
        const int trailing = sheet.index(spec.ni - 1, spec.nj / 2);
        using Clock = std::chrono::steady_clock;
        long released = 0;
        double releasedSeconds = 0.0, solidSeconds = 0.0;
        for (long step = 1; step <= c.steps; ++step) {
            const auto stepStart = Clock::now();
            fluid->collideAndStream();
            fsi.placeMarkers();
            ib->applyForcing();
            const auto solidStart = Clock::now();
            fsi.updateStructures();
            const auto stepEnd = Clock::now();
            if (fsi.time() > c.releaseTime + 1e-12) {
                ++released;
                releasedSeconds += std::chrono::duration<double>(stepEnd - stepStart).count();
                solidSeconds += std::chrono::duration<double>(stepEnd - solidStart).count();
                out.releasedSecondsPerStep = releasedSeconds / static_cast<double>(released);
                out.solidSecondsPerStep = solidSeconds / static_cast<double>(released);
            }
            out.stepsRun = step;
            out.maxStrain = std::max(out.maxStrain, sheet.maxStrain());
            out.maxSpeed = std::max(out.maxSpeed, sheet.maxSpeed());
            if (c.printEvery > 0 && step % c.printEvery == 0) {
                const Eigen::Vector3d x = sheet.positions().col(trailing), f = sheet.fluidForce();
                std::printf(
                    "  step %ld t %.3f te (%.3f %.3f %.3f) strain %.4f speed %.3f F (%.3f %.3f %.3f)\n", step,
                    fsi.time(), x[0], x[1], x[2], sheet.maxStrain(), sheet.maxSpeed(), f[0], f[1], f[2]);
            }
            if (step % 50 == 0 || step == c.steps) {
                const double e = fluid->averageEnergy() / (u * u);
                out.maxFluidEnergy = std::max(out.maxFluidEnergy, e);
                if (!std::isfinite(e) || !std::isfinite(out.maxSpeed)) {
                    out.finite = false;
                    out.failure = "non-finite state at step " + std::to_string(step);
                    break;
                }
                if (!(out.maxStrain < 1.0) || !(out.maxSpeed < 100.0)) {
                    out.failure = "diverging (strain or speed) at step " + std::to_string(step);
                    break;
                }
            }
        }
        out.trailingEdgeY = sheet.positions()(1, trailing);
    } catch (const std::exception& e) {
        out.finite = false;
        out.failure = e.what();
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out.secondsPerStep = out.stepsRun > 0 ? seconds / static_cast<double>(out.stepsRun) : 0.0;
    return out;
}

}  // namespace pibm::test
