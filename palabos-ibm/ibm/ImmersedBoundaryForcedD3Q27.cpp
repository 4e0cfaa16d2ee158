// SPDX-License-Identifier: AGPL-3.0-or-later
// Explicit instantiation of the immersed boundary's lattice side for ForcedD3Q27Descriptor.
#include "palabos-ibm/ibm/PalabosImmersedBoundary.hh"

namespace pibm {
template class PalabosImmersedBoundary<plb::descriptors::ForcedD3Q27Descriptor>;
}  // namespace pibm
