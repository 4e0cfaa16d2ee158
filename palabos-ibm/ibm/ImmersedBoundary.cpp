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
    bool anyWarm = false, anyCold = false;
    for (const Marker& m : markers) (warmFor(m.body) ? anyWarm : anyCold) = true;
    start_ = anyWarm && anyCold ? Start::Mixed : anyWarm ? Start::Warm : Start::Cold;
    // The markers that repeat the last list's first ones, in order, take over their forces (warm ones).
    const std::vector<Marker>& previous = field_.markers();
    std::size_t same = 0;
    while (anyWarm && same < markers.size() && same < previous.size() &&
           markers[same].id == previous[same].id)
        ++same;
    if (same > 0) {
        const std::vector<Vec3> forces = field_.gatherForces();
        for (std::size_t k = 0; k < same; ++k)
            if (warmFor(markers[k].body)) markers[k].force = forces[k];
    }
    if (start_ == Start::Mixed)
        for (Marker& m : markers)
            if (!warmFor(m.body)) m.force = {0.0, 0.0, 0.0};
    field_.setMarkers(std::move(markers));
    spreadCurrent_ = false;
}

void ImmersedBoundary::restoreMarkers(std::vector<Marker> markers) {
    bool anyWarm = false, anyCold = false;
    for (const Marker& m : markers) (warmFor(m.body) ? anyWarm : anyCold) = true;
    start_ = anyWarm && anyCold ? Start::Mixed : anyWarm ? Start::Warm : Start::Cold;
    field_.setMarkers(std::move(markers));
    spreadCurrent_ = false;
}

void ImmersedBoundary::applyForcing() {
    if (field_.markers().empty()) return;
    const double c = velocityGain();
    computeFluidVelocity();
    if (start_ != Start::Cold) {
        // G = S[g_prev] at the current positions (the cold markers' g_prev is 0: they start from the warm
        // markers' field, eq. 6 of the paper where no warm marker reaches).
        if (!spreadCurrent_) field_.spread();
        field_.interpolate(c, ForceUpdate::Correct);
    } else {
        field_.interpolate(c, ForceUpdate::Start);
    }
    for (int l = 0; l < parameters_.iterations; ++l) {
        field_.spread();
        field_.interpolate(c, ForceUpdate::Correct, FluidSamples::Reuse);  // u', rho as sampled above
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
