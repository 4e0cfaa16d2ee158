// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/ibm/ImmersedBoundary.h"

#include <stdexcept>

namespace pibm {

ForcingScheme parseForcingScheme(const std::string& name) {
    if (name == "guo") return ForcingScheme::Guo;
    if (name == "direct") return ForcingScheme::Direct;
    throw std::invalid_argument("unknown forcing scheme '" + name + "' (guo, direct)");
}

std::string toString(ForcingScheme scheme) {
    return scheme == ForcingScheme::Guo ? "guo" : "direct";
}

std::string IbmParameters::describe() const {
    return "MDF l = " + std::to_string(iterations) + ", " + toString(kernel.kind()) + " kernel, " +
           (scheme == ForcingScheme::Guo ? "Guo forcing" : "direct forcing (eq. 5)");
}

ImmersedBoundary::ImmersedBoundary(const plb::MultiBlock3D& lattice, IbmParameters parameters)
    : parameters_(parameters), field_(lattice, parameters.kernel) {
    if (parameters_.iterations < 0) throw std::invalid_argument("ibm.iterations must be >= 0");
}

ImmersedBoundary::~ImmersedBoundary() = default;

void ImmersedBoundary::applyForcing() {
    if (field_.markers().empty()) return;
    const double c = velocityGain();
    computeFluidVelocity();
    field_.interpolate(c, ForceUpdate::Start);
    for (int l = 0; l < parameters_.iterations; ++l) {
        field_.spread();
        field_.interpolate(c, ForceUpdate::Correct);
    }
    field_.spread();
    applyEulerianForce();
}

double ImmersedBoundary::measureSlip(double referenceSpeed) {
    field_.interpolate(velocityGain(), ForceUpdate::None);
    return field_.meanSlip(referenceSpeed);
}

}  // namespace pibm
