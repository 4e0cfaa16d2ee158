// SPDX-License-Identifier: AGPL-3.0-or-later
// The immersed-boundary part of a scene:
//   ibm.iterations  multi-direct-forcing iterations l (default 5)
//   ibm.kernel      peskin4 | cosine4 | roma3 | hat2
//   ibm.forcing     guo (Guo-forced collision, default) | direct (eq. 5 of the paper)
//   ibm.warmStart   start from the last step's forces (default true; false: eq. 6 of the paper)
//   ibm.spacing     marker spacing in lattice spacings (default 1)
#pragma once

#include "palabos-ibm/ibm/ImmersedBoundary.h"

namespace pibm {

class Scene;
class SceneSchema;

void declareIbm(SceneSchema& schema);
IbmParameters ibmParametersFromScene(const Scene& scene);

}  // namespace pibm
