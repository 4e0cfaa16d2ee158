// SPDX-License-Identifier: AGPL-3.0-or-later
// A progress display for the time loop, printed by rank 0 through a RunLog:
//   step 1200/5000 (24.0 %)  t = 3.12  ETA 1m 05s  14.3 MLUPS
// On a terminal the console line is rewritten in place; the log file (and a console that is no terminal)
// gets plain lines, at most one every minIntervalSeconds. No MPI communication: every rank may call it,
// only rank 0 prints.
#pragma once

#include <functional>
#include <string>

#include "palabos-ibm/io/RunLog.h"

namespace pibm {

// "42s", "1m 05s", "2h 03m", "3d 04h"; "--" for a negative or non-finite number of seconds.
std::string formatDuration(double seconds);

class ProgressLine {
public:
    // Seconds on a monotonic clock; the default reads std::chrono::steady_clock.
    using Clock = std::function<double()>;

    // dtPhysical: simulated time per step (t = step * dtPhysical). cellsPerStep: cell updates per step
    // (for MLUPS). The log must outlive this object.
    ProgressLine(long totalSteps, double dtPhysical, double cellsPerStep, RunLog& log,
                 double minIntervalSeconds = 2.0, Clock clock = {});

    // Reports that `step` steps are done. Cheap when nothing is due to be printed.
    void update(long step);
    // Prints the final line (elapsed time, mean MLUPS since the first update) and ends the console line.
    void finish(long step);

    // The text of a progress line, without printing it (exposed for tests).
    std::string formatLine(long step, double etaSeconds, double mlups) const;

private:
    struct Sample {
        double time = 0.0;
        long step = 0;
    };

    std::string stepText(long step) const;  // "step 1200/5000 (24.0 %)  t = 3.12"
    void start(double now, long step);
    // Terminal: rewrites the console line, and appends it to the log file if plain. Else: a plain line.
    void print(const std::string& line, bool plain);
    double recentStepsPerSecond(double now, long step) const;

    long totalSteps_;
    double dtPhysical_;
    double cellsPerStep_;
    RunLog& log_;
    double minInterval_;
    Clock clock_;

    bool started_ = false;
    Sample first_;              // first update: the reference for the mean rate
    Sample older_;              // the recent rate is measured from here ...
    Sample newer_;              // ... and this sample replaces it once it is minInterval_ old
    double lastPlain_ = 0.0;    // time of the last plain line
    double lastInPlace_ = 0.0;  // time of the last in-place rewrite
};

}  // namespace pibm
