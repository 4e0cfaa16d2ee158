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
           (scheme == ForcingScheme::Guo ? "Guo forcing" : "direct forcing (eq. 5)") +
           (warmStart ? "" : ", cold start");
}

ImmersedBoundary::ImmersedBoundary(const plb::MultiBlock3D& lattice, IbmParameters parameters)
    : parameters_(parameters), field_(lattice, parameters.kernel) {
    if (parameters_.iterations < 0) throw std::invalid_argument("ibm.iterations must be >= 0");
}

ImmersedBoundary::~ImmersedBoundary() = default;

void ImmersedBoundary::setMarkers(std::vector<Marker> markers) {
    const std::vector<Marker>& previous = field_.markers();
    bool same = parameters_.warmStart && !markers.empty() && markers.size() == previous.size();
    for (std::size_t k = 0; same && k < markers.size(); ++k) same = markers[k].id == previous[k].id;
    if (same) {
        const std::vector<Vec3> forces = field_.gatherForces();
        for (std::size_t k = 0; k < markers.size(); ++k) markers[k].force = forces[k];
    }
    field_.setMarkers(std::move(markers));
    spreadCurrent_ = false;
}

void ImmersedBoundary::restoreMarkers(std::vector<Marker> markers) {
    field_.setMarkers(std::move(markers));
    spreadCurrent_ = false;
}

void ImmersedBoundary::applyForcing() {
    if (field_.markers().empty()) return;
    const double c = velocityGain();
    computeFluidVelocity();
    if (parameters_.warmStart) {
        if (!spreadCurrent_) field_.spread();  // G = S[g_prev] at the current positions
        field_.interpolate(c, ForceUpdate::Correct);
    } else {
        field_.interpolate(c, ForceUpdate::Start);
    }
    for (int l = 0; l < parameters_.iterations; ++l) {
        field_.spread();
        field_.interpolate(c, ForceUpdate::Correct);
    }
    field_.spread();
    spreadCurrent_ = true;
    applyEulerianForce();
}

double ImmersedBoundary::measureSlip(double referenceSpeed) {
    field_.interpolate(velocityGain(), ForceUpdate::None);
    return field_.meanSlip(referenceSpeed);
}

}  // namespace pibm
