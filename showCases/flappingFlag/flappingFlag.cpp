// SPDX-License-Identifier: AGPL-3.0-or-later
// flappingFlag: the paper's Case 1 (Huang & Sung 2010): a square flag of side L, leading edge pinned,
// inclined 0.1 pi from the streamwise (x, z) plane, in a uniform stream along x; two-way coupled by the
// immersed boundary. The program is palabos-ibm/fsi/FlappingScene.h, shared with flappingFilament.
//
//   flappingFlag [scene.xml] [section.key=value ...] [--dry-run] [--help]
#include "palabos-ibm/core/RunContext.h"
#include "palabos-ibm/fsi/FlappingScene.h"

namespace {

int run(int argc, char** argv) {
    pibm::FlappingSetup setup;
    setup.program = "flappingFlag";
    setup.structure = "flag";
    setup.sheet = true;
    // The paper's L/25 (L/50 Lagrangian); the shipped scene sets 16 for a quick first run.
    setup.resolution = "25";
    setup.massRatio = "1";
    setup.tension = "1000";  // Huang & Sung's; the paper ran 100
    setup.bending = "1e-4";
    setup.froude = "0";
    setup.scaling = "structure";
    // reference.md sec. 2: Huang & Sung 2010 (St also Lee & Choi 2015: 0.265).
    setup.reference = {0.264, 0.74, 0.55, "Huang & Sung 2010, phi* = 1000: St 0.264, A/L 0.74, C_D 0.55"};
    return pibm::runFlappingScene(argc, argv, setup);
}

}  // namespace

int main(int argc, char** argv) {
    return pibm::runShowCase(argc, argv, run);
}
