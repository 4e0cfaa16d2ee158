// SPDX-License-Identifier: AGPL-3.0-or-later
// The factory: finds the descriptor behind a Fluid and builds the matching lattice side.
#include <stdexcept>

#include "palabos-ibm/ibm/PalabosImmersedBoundary.h"

namespace pibm {

extern template class PalabosImmersedBoundary<plb::descriptors::D3Q19Descriptor>;
extern template class PalabosImmersedBoundary<plb::descriptors::D3Q27Descriptor>;
extern template class PalabosImmersedBoundary<plb::descriptors::ForcedD3Q19Descriptor>;
extern template class PalabosImmersedBoundary<plb::descriptors::ForcedD3Q27Descriptor>;

namespace {

template <template <typename U> class Descriptor>
std::unique_ptr<ImmersedBoundary> tryMake(Fluid& fluid, const IbmParameters& parameters) {
    if (auto* f = dynamic_cast<PalabosFluid<Descriptor>*>(&fluid))
        return std::make_unique<PalabosImmersedBoundary<Descriptor>>(*f, parameters);
    return nullptr;
}

}  // namespace

std::unique_ptr<ImmersedBoundary> makeImmersedBoundary(Fluid& fluid, const IbmParameters& parameters) {
    using namespace plb::descriptors;
    if (auto ib = tryMake<ForcedD3Q19Descriptor>(fluid, parameters)) return ib;
    if (auto ib = tryMake<ForcedD3Q27Descriptor>(fluid, parameters)) return ib;
    if (auto ib = tryMake<D3Q19Descriptor>(fluid, parameters)) return ib;
    if (auto ib = tryMake<D3Q27Descriptor>(fluid, parameters)) return ib;
    throw std::invalid_argument("immersed boundary: the fluid is not a Palabos fluid of a known descriptor");
}

}  // namespace pibm
