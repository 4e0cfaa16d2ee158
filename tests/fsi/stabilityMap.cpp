// SPDX-License-Identifier: AGPL-3.0-or-later
// fsiStabilityMap [cellsPerLength] [steps] [pointsPerCell] [latticeVelocity] [paper]: the full stability
// grid of the coupled sheet (SheetInFlow.h), phi* in {100, 1000}, zeta* in {1e-8, 1e-4, 1e-2}, rho* in
// {0, 0.01, 1, 10}, for the explicit scheme (the paper's explicit solid, staggered coupling), the staggered
// coupling with the implicit solid, and the added-mass corrected one. "paper" as the fifth argument runs
// only the added-mass corrected scheme at phi* = 1000, zeta* = 1e-4 (the paper's resolution: 25 2 0.05).
// One Markdown table row per run on stdout, with the cost per step, the solid update's cost per point and
// its share of the coupled step (after the release). benchmarks/stabilityMap.sh runs it.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "SheetInFlow.h"
#include "palabos-ibm/base/Palabos.h"
#include "palabos-ibm/core/LibraryThreads.h"

int main(int argc, char** argv) {
    pibm::limitLibraryThreads(argv);
    plb::plbInit(&argc, &argv);
    const int n = argc > 1 ? std::atoi(argv[1]) : 8;
    const long steps = argc > 2 ? std::atol(argv[2]) : 2000;
    const double pointsPerCell = argc > 3 ? std::atof(argv[3]) : 1.0;
    const double latticeVelocity = argc > 4 ? std::atof(argv[4]) : 0.05;
    // Rows on the main rank only (the runs are collective).
    auto say = [](const char* format, auto... values) {
        if (!plb::global::mpi().isMainProcessor()) return;
        if constexpr (sizeof...(values) == 0)
            std::fputs(format, stdout);
        else
            std::printf(format, values...);
    };
    const bool paperOnly = argc > 5 && std::string(argv[5]) == "paper";
    say("| scheme | phi* | zeta* | rho* | result | steps | max strain | max speed / U | ms / step | solid "
        "us / point / step | solid share |\n");
    say("|---|---|---|---|---|---|---|---|---|---|---|\n");
    struct Scheme {
        const char* name;
        const char* coupling;
        bool explicitSolid;
        bool addedMass() const { return std::string(coupling) == "addedMass"; }
    };
    for (const Scheme& s :
         {Scheme{"explicit", "staggered", true}, Scheme{"staggered+implicit", "staggered", false},
          Scheme{"addedMass+implicit", "addedMass", false}})
        for (double phi : {100.0, 1000.0})
            for (double zeta : {1e-8, 1e-4, 1e-2})
                for (double rho : {0.0, 0.01, 1.0, 10.0}) {
                    pibm::test::SheetCase c;
                    c.tension = phi;
                    c.bending = zeta;
                    c.density = rho;
                    c.coupling = s.coupling;
                    c.explicitSolid = s.explicitSolid;
                    c.cellsPerLength = n;
                    c.steps = steps;
                    c.pointsPerCell = pointsPerCell;
                    c.latticeVelocity = latticeVelocity;
                    if (paperOnly && (!s.addedMass() || phi != 1000.0 || zeta != 1e-4)) continue;
                    if (s.explicitSolid && rho == 0.0) {
                        say("| %s | %g | %g | %g | n/a (needs drho > 0) | | | | | | |\n", s.name, phi, zeta,
                            rho);
                        continue;
                    }
                    const pibm::test::SheetOutcome o = pibm::test::runSheet(c);
                    const double perPoint = o.points > 0 ? 1e6 * o.solidSecondsPerStep / o.points : 0.0;
                    const double share = o.releasedSecondsPerStep > 0
                                             ? 100.0 * o.solidSecondsPerStep / o.releasedSecondsPerStep
                                             : 0.0;
                    say("| %s | %g | %g | %g | %s | %ld | %.3g | %.3g | %.2f | %.2f | %.1f %% |\n", s.name,
                        phi, zeta, rho, o.stable() ? "stable" : "unstable", o.stepsRun, o.maxStrain,
                        o.maxSpeed, 1e3 * o.secondsPerStep, perPoint, share);
                    std::fflush(stdout);
                }
    return 0;
}
