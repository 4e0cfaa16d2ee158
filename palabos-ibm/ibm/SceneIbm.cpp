// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/ibm/SceneIbm.h"

#include "palabos-ibm/scene/Scene.h"
#include "palabos-ibm/scene/SceneSchema.h"

namespace pibm {

void declareIbm(SceneSchema& schema) {
    schema.integer("ibm.iterations").atLeast(0).byDefault("5").describe("multi-direct-forcing iterations");
    schema.choice("ibm.kernel", {"peskin4", "cosine4", "roma3", "hat2"}).byDefault("peskin4");
    schema.choice("ibm.forcing", {"guo", "direct"}).byDefault("guo");
    schema.boolean("ibm.warmStart")
        .byDefault("true")
        .describe("start each step's iterations from the last step's forces (false: eq. 6 of the paper)");
    schema.real("ibm.spacing").greaterThan(0).byDefault("1").describe("marker spacing, lattice spacings");
}

IbmParameters ibmParametersFromScene(const Scene& scene) {
    IbmParameters p;
    p.iterations = static_cast<int>(scene.integer("ibm.iterations"));
    p.kernel = DeltaKernel(parseKernelKind(scene.string("ibm.kernel")));
    p.scheme = parseForcingScheme(scene.string("ibm.forcing"));
    p.warmStart = scene.boolean("ibm.warmStart");
    return p;
}

}  // namespace pibm
