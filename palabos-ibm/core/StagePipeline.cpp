// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/core/StagePipeline.h"

#include <mpi.h>

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace pibm {

Stage& StagePipeline::add(std::string name, std::string description, Stage::Action action, long every) {
    if (contains(name)) throw std::logic_error("stage '" + name + "' added twice");
    stages_.emplace_back(std::move(name), std::move(description), std::move(action), every);
    return stages_.back();
}

void StagePipeline::runStep(long step) {
    for (Stage& stage : stages_) {
        if (stage.isDue(step)) stage.run(step);
    }
}

bool StagePipeline::contains(const std::string& name) const {
    return std::any_of(stages_.begin(), stages_.end(), [&](const Stage& s) { return s.name() == name; });
}

std::vector<std::string> StagePipeline::names() const {
    std::vector<std::string> result;
    for (const Stage& s : stages_) result.push_back(s.name());
    return result;
}

std::string StagePipeline::listing() const {
    std::ostringstream out;
    out << "assembled stages (" << stages_.size() << "):\n";
    int index = 1;
    for (const Stage& s : stages_) {
        char line[256];
        const std::string every =
            s.every() == 1 ? "every step" : "every " + std::to_string(s.every()) + " steps";
        std::snprintf(line, sizeof line, "  %2d. %-22s %-44s (%s)\n", index++, s.name().c_str(),
                      s.description().c_str(), every.c_str());
        out << line;
    }
    return out.str();
}

std::vector<StageCost> StagePipeline::costs() const {
    std::vector<double> seconds;
    for (const Stage& s : stages_) seconds.push_back(s.seconds());
    if (!seconds.empty()) {
        MPI_Allreduce(MPI_IN_PLACE, seconds.data(), static_cast<int>(seconds.size()), MPI_DOUBLE, MPI_MAX,
                      MPI_COMM_WORLD);
    }
    double total = 0.0;
    for (double s : seconds) total += s;
    std::vector<StageCost> result;
    for (std::size_t i = 0; i < stages_.size(); ++i) {
        result.push_back({stages_[i].name(), stages_[i].calls(), seconds[i],
                          total > 0 ? 100.0 * seconds[i] / total : 0.0});
    }
    return result;
}

std::string StagePipeline::costTable(const std::vector<StageCost>& costs, double wallSeconds) {
    std::ostringstream out;
    char line[256];
    std::snprintf(line, sizeof line, "%-24s %10s %12s %8s %14s\n", "stage", "calls", "seconds", "%",
                  "ms per call");
    out << line;
    double total = 0.0;
    for (const StageCost& c : costs) {
        total += c.seconds;
        std::snprintf(line, sizeof line, "%-24s %10ld %12.3f %8.1f %14.4f\n", c.name.c_str(), c.calls,
                      c.seconds, c.percent,
                      c.calls > 0 ? 1e3 * c.seconds / static_cast<double>(c.calls) : 0.0);
        out << line;
    }
    std::snprintf(line, sizeof line, "%-24s %10s %12.3f %8.1f\n", "all stages", "", total, 100.0);
    out << line;
    if (wallSeconds > 0) {
        std::snprintf(line, sizeof line, "%-24s %10s %12.3f   (%.1f %% of the loop in stages)\n",
                      "time loop wall", "", wallSeconds, 100.0 * total / wallSeconds);
        out << line;
    }
    return out.str();
}

}  // namespace pibm
