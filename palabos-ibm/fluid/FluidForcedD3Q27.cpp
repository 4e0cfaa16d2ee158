// SPDX-License-Identifier: AGPL-3.0-or-later
// Explicit instantiation of the Palabos fluid for ForcedD3Q27Descriptor (one descriptor per unit keeps
// each compile near 30 s and lets the two cores build them side by side).
#include "palabos-ibm/fluid/PalabosFluid.hh"

namespace pibm {
template class PalabosFluid<plb::descriptors::ForcedD3Q27Descriptor>;
}  // namespace pibm
