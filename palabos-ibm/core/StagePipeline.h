// SPDX-License-Identifier: AGPL-3.0-or-later
// A time step as an explicit ordered list of named stages, assembled from the effects a scene
// declares: a stage the scene does not need is never added, so it costs nothing.
#pragma once

#include <string>
#include <vector>

#include "palabos-ibm/core/Stage.h"

namespace pibm {

struct StageCost {
    std::string name;
    long calls = 0;
    double seconds = 0.0;  // the slowest rank's time in the stage
    double percent = 0.0;  // of the summed stage times
};

class StagePipeline {
public:
    Stage& add(std::string name, std::string description, Stage::Action action, long every = 1);

    void runStep(long step);  // every due stage, in order

    bool empty() const { return stages_.empty(); }
    bool contains(const std::string& name) const;
    std::vector<std::string> names() const;
    const std::vector<Stage>& stages() const { return stages_; }

    // "assembled stages:\n  1. collide-and-stream   D3Q19 BGK   (every step)\n ..."
    std::string listing() const;

    // Collective (MPI_COMM_WORLD): each stage's seconds, reduced as the maximum over ranks.
    std::vector<StageCost> costs() const;
    static std::string costTable(const std::vector<StageCost>& costs, double wallSeconds);

private:
    std::vector<Stage> stages_;
};

}  // namespace pibm
