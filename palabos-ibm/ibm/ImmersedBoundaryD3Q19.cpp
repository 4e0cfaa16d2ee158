// SPDX-License-Identifier: AGPL-3.0-or-later
// Explicit instantiation of the immersed boundary's lattice side for D3Q19Descriptor.
#include "palabos-ibm/ibm/PalabosImmersedBoundary.hh"

namespace pibm {
template class PalabosImmersedBoundary<plb::descriptors::D3Q19Descriptor>;
}  // namespace pibm
