// SPDX-License-Identifier: AGPL-3.0-or-later
// What one block of the marker container holds: every marker (or periodic image of one) whose kernel
// support touches the block's bulk. A marker near a block boundary is held by several blocks, which
// compute its interpolation and force update redundantly, on identical data in identical order, so
// that all copies agree to the bit. Exactly one held copy of each marker is `owned`: the image inside
// the domain, in the block whose bulk holds the node nearest to it. Reductions count owned copies only.
#pragma once

#include <array>

#include <cstddef>
#include <vector>

#include "palabos-ibm/base/Palabos.h"
#include "palabos-ibm/ibm/Marker.h"

namespace pibm {

// A marker's kernel weights along each axis, on the nodes [lo, lo + count) of its support (this image's
// nodes: shifted like it); the nodes of zero weight at the ends are left out. Computed once when the
// markers are selected, used by every spread and interpolation until the markers move.
struct AxisSupport {
    static constexpr int maxNodes = 5;  // ceil(2 h) + 1 nodes for the widest kernel (h = 2)
    plb::plint lo = 0;
    int count = 0;
    std::array<double, maxNodes> w{};
};

struct HeldMarker {
    std::size_t index = 0;         // into the marker list of the MarkerField
    Vec3 position{0.0, 0.0, 0.0};  // of the marker, wrapped into the domain (lattice coordinates)
    // This image's offset in cells along the periodic axes (0, or -+ the domain's extent): its kernel
    // weights are the marker's own, at nodes shifted by it, so every copy computes the same force bit
    // for bit (a checkpoint keeps one force per marker).
    std::array<plb::plint, 3> shift{0, 0, 0};
    std::array<AxisSupport, 3> support{};
    Vec3 force{0.0, 0.0, 0.0};          // this copy of g_k
    Vec3 interpolated{0.0, 0.0, 0.0};   // u(X_k) of the last interpolation
    Vec3 fluidVelocity{0.0, 0.0, 0.0};  // I[u'](X_k) of the last interpolation
    double density = 1.0;               // rho(X_k) = I[rho](X_k) of the last interpolation
    bool owned = false;
};

class MarkerBlockData final : public plb::ContainerBlockData {
public:
    std::vector<HeldMarker> markers;
    MarkerBlockData* clone() const override { return new MarkerBlockData(*this); }
};

}  // namespace pibm
