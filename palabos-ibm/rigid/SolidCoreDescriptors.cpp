// SPDX-License-Identifier: AGPL-3.0-or-later
// The solid core's lattice side for the plugin's four descriptors, and the factory that picks one.
#include <stdexcept>

#include "palabos-ibm/rigid/PalabosSolidCore.hh"

namespace pibm {
namespace {

template <template <typename U> class Descriptor>
std::unique_ptr<SolidCore> tryMake(Fluid& fluid, std::vector<NodeIndex>& nodes) {
    if (auto* f = dynamic_cast<PalabosFluid<Descriptor>*>(&fluid))
        return std::make_unique<PalabosSolidCore<Descriptor>>(*f, std::move(nodes));
    return nullptr;
}

}  // namespace

std::unique_ptr<SolidCore> makeSolidCore(Fluid& fluid, std::vector<NodeIndex> nodes) {
    using namespace plb::descriptors;
    if (auto core = tryMake<ForcedD3Q19Descriptor>(fluid, nodes)) return core;
    if (auto core = tryMake<ForcedD3Q27Descriptor>(fluid, nodes)) return core;
    if (auto core = tryMake<D3Q19Descriptor>(fluid, nodes)) return core;
    if (auto core = tryMake<D3Q27Descriptor>(fluid, nodes)) return core;
    throw std::invalid_argument("solid core: the fluid is not a Palabos fluid of a known descriptor");
}

}  // namespace pibm
