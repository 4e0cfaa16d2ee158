// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/fluid/SceneFluid.h"

#include "palabos-ibm/scene/Scene.h"
#include "palabos-ibm/scene/SceneSchema.h"
#include "palabos-ibm/units/UnitConverter.h"

namespace pibm {

void declareFluid(SceneSchema& schema, const std::string& defaultLattice) {
    schema.choice("fluid.lattice", {"D3Q19", "D3Q27"}).byDefault(defaultLattice).describe("velocity set");
    schema.boolean("fluid.les").byDefault("false").describe("Smagorinsky large-eddy simulation");
    schema.real("fluid.smagorinsky").inRange(0.0, 0.5).byDefault("0.14").describe("Smagorinsky constant c_s");
}

FluidModel fluidModelFromScene(const Scene& scene, const UnitConverter& units, bool forced) {
    FluidModel model;
    model.lattice = parseLatticeKind(scene.string("fluid.lattice"));
    model.collision = scene.boolean("fluid.les") ? Collision::Smagorinsky : Collision::BGK;
    model.smagorinsky = scene.real("fluid.smagorinsky");
    model.omega = units.omega();
    model.forced = forced;
    return model;
}

}  // namespace pibm
