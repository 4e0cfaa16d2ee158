// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/fluid/PalabosFluid.h"

namespace pibm {

extern template class PalabosFluid<plb::descriptors::D3Q19Descriptor>;
extern template class PalabosFluid<plb::descriptors::D3Q27Descriptor>;
extern template class PalabosFluid<plb::descriptors::ForcedD3Q19Descriptor>;
extern template class PalabosFluid<plb::descriptors::ForcedD3Q27Descriptor>;

// Here, where the Palabos field types are complete.
FluidFields::FluidFields() = default;
FluidFields::FluidFields(FluidFields&&) noexcept = default;
FluidFields& FluidFields::operator=(FluidFields&&) noexcept = default;
FluidFields::~FluidFields() = default;

std::unique_ptr<Fluid> makeFluid(const FluidModel& model, plb::plint nx, plb::plint ny, plb::plint nz) {
    using namespace plb::descriptors;
    if (model.lattice == LatticeKind::D3Q19) {
        if (model.forced) return std::make_unique<PalabosFluid<ForcedD3Q19Descriptor>>(model, nx, ny, nz);
        return std::make_unique<PalabosFluid<D3Q19Descriptor>>(model, nx, ny, nz);
    }
    if (model.forced) return std::make_unique<PalabosFluid<ForcedD3Q27Descriptor>>(model, nx, ny, nz);
    return std::make_unique<PalabosFluid<D3Q27Descriptor>>(model, nx, ny, nz);
}

}  // namespace pibm
