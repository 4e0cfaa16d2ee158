// SPDX-License-Identifier: AGPL-3.0-or-later
// fsiStabilityMap [cellsPerLength] [steps]: the full stability grid of issue 4 (SheetInFlow.h), phi* in
// {100, 1000}, zeta* in {1e-8, 1e-4, 1e-2}, rho* in {0, 0.01, 1, 10}, for the explicit scheme (the paper's
// explicit solid, staggered coupling), the staggered coupling with the implicit solid, and the added-mass
// corrected one. One Markdown table row per run on stdout. benchmarks/stabilityMap.sh runs it.
#include <cstdio>
#include <cstdlib>

#include "SheetInFlow.h"
#include "palabos-ibm/fluid/Palabos.h"

int main(int argc, char** argv) {
    plb::plbInit(&argc, &argv);
    const int n = argc > 1 ? std::atoi(argv[1]) : 8;
    const long steps = argc > 2 ? std::atol(argv[2]) : 2000;
    std::printf("| scheme | phi* | zeta* | rho* | result | steps | max strain | max speed / U | ms / step |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    struct Scheme {
        const char* name;
        const char* coupling;
        bool explicitSolid;
    };
    for (const Scheme& s : {Scheme{"explicit", "staggered", true}, Scheme{"staggered+implicit", "staggered", false},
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
                    if (s.explicitSolid && rho == 0.0) {
                        std::printf("| %s | %g | %g | %g | n/a (needs drho > 0) | | | | |\n", s.name, phi, zeta, rho);
                        continue;
                    }
                    const pibm::test::SheetOutcome o = pibm::test::runSheet(c);
                    std::printf("| %s | %g | %g | %g | %s | %ld | %.3g | %.3g | %.2f |\n", s.name, phi, zeta, rho,
                                o.stable() ? "stable" : "unstable", o.stepsRun, o.maxStrain, o.maxSpeed,
                                1e3 * o.secondsPerStep);
                    std::fflush(stdout);
                }
    return 0;
}
