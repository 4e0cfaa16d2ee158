// SPDX-License-Identifier: AGPL-3.0-or-later
// The blow-up watch: a cheap check every `watch.every` steps that stops an unstable run with a
// diagnosis (quantity, value, step, where) instead of letting it fill the disk with NaNs.
#pragma once

#include <array>
#include <stdexcept>
#include <string>

namespace pibm {

class SceneSchema;
class Scene;
struct FluidHealth;

// Thrown by a watch stage; RunContext::runLoop records it in summary.json (status "diverged") and
// runShowCase exits with status 4.
class Divergence : public std::runtime_error {
public:
    Divergence(std::string quantity, double value, long step, std::string where, std::string limit);
    const std::string& quantity() const { return quantity_; }
    double value() const { return value_; }
    long step() const { return step_; }
    const std::string& where() const { return where_; }
    const std::string& limit() const { return limit_; }

private:
    std::string quantity_;
    double value_;
    long step_;
    std::string where_;
    std::string limit_;
};

struct WatchLimits {
    long every = 50;           // steps between checks
    double maxMach = 0.5;      // lattice Mach |u| sqrt(3)
    double densityBand = 0.3;  // rho within [1 - band, 1 + band]
    double maxStrain = 3.0;    // |T - T0| / T0 of the structures (T = |dX/ds|^2): 3 is a doubled length
    double maxSpacing = 1.0;  // largest distance between neighbouring points of a structure, lattice spacings
};

void declareWatch(SceneSchema& schema);
WatchLimits watchFromScene(const Scene& scene);

// Throws Divergence for a non-finite node, a Mach above the bound, or a density outside the band.
void checkFluidHealth(const FluidHealth& health, long step, const WatchLimits& limits);

std::string nodeText(const std::array<long, 3>& node);  // "cell (12, 4, 7)"

}  // namespace pibm
