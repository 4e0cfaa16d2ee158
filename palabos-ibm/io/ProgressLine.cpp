// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/io/ProgressLine.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <utility>

namespace pibm {

namespace {

// A terminal line is redrawn at most this often, whatever minIntervalSeconds says.
constexpr double inPlaceIntervalSeconds = 0.25;

double steadySeconds() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}

std::string formatMlups(double mlups) {
    if (!std::isfinite(mlups) || mlups < 0.0) return "-- MLUPS";
    char buffer[64];
    const char* format = mlups >= 100.0 ? "%.0f MLUPS" : (mlups >= 1.0 ? "%.1f MLUPS" : "%.3f MLUPS");
    std::snprintf(buffer, sizeof(buffer), format, mlups);
    return buffer;
}

}  // namespace

std::string formatDuration(double seconds) {
    if (!std::isfinite(seconds) || seconds < 0.0) return "--";
    // Beyond ~3000 years the number of days no longer fits comfortably; nobody waits that long.
    const double total = std::min(std::round(seconds), 1e11);
    const auto s = static_cast<long long>(total);
    char buffer[64];
    if (s < 60) {
        std::snprintf(buffer, sizeof(buffer), "%llds", s);
    } else if (s < 3600) {
        std::snprintf(buffer, sizeof(buffer), "%lldm %02llds", s / 60, s % 60);
    } else if (s < 86400) {
        std::snprintf(buffer, sizeof(buffer), "%lldh %02lldm", s / 3600, (s % 3600) / 60);
    } else {
        std::snprintf(buffer, sizeof(buffer), "%lldd %02lldh", s / 86400, (s % 86400) / 3600);
    }
    return buffer;
}

ProgressLine::ProgressLine(long totalSteps, double dtPhysical, double cellsPerStep, RunLog& log,
                           double minIntervalSeconds, Clock clock)
    : totalSteps_(totalSteps),
      dtPhysical_(dtPhysical),
      cellsPerStep_(cellsPerStep),
      log_(log),
      minInterval_(std::max(0.0, minIntervalSeconds)),
      clock_(clock ? std::move(clock) : Clock(steadySeconds)) {}

std::string ProgressLine::stepText(long step) const {
    const double percent =
        totalSteps_ > 0 ? 100.0 * static_cast<double>(step) / static_cast<double>(totalSteps_) : 100.0;
    char buffer[160];
    std::snprintf(buffer, sizeof(buffer), "step %ld/%ld (%.1f %%)  t = %g", step, totalSteps_, percent,
                  static_cast<double>(step) * dtPhysical_);
    return buffer;
}

std::string ProgressLine::formatLine(long step, double etaSeconds, double mlups) const {
    return stepText(step) + "  ETA " + formatDuration(etaSeconds) + "  " + formatMlups(mlups);
}

void ProgressLine::start(double now, long step) {
    started_ = true;
    first_ = older_ = newer_ = Sample{now, step};
}

double ProgressLine::recentStepsPerSecond(double now, long step) const {
    const double elapsed = now - older_.time;
    if (elapsed <= 0.0 || step <= older_.step) return -1.0;
    return static_cast<double>(step - older_.step) / elapsed;
}

void ProgressLine::print(const std::string& line, bool plain) {
    if (log_.consoleIsTerminal()) {
        log_.rewriteConsoleLine(line);
        if (plain) log_.toFileOnly(line);
    } else if (plain) {
        log_.info(line);
    }
}

void ProgressLine::update(long step) {
    if (!log_.isMainRank()) return;
    const double now = clock_();
    if (!started_) {
        // The first call only sets the reference point (and prints, so that the run shows it started).
        start(now, step);
        print(formatLine(step, -1.0, -1.0), true);
        lastPlain_ = lastInPlace_ = now;
        return;
    }

    const bool plainDue = now - lastPlain_ >= minInterval_;
    const bool inPlaceDue =
        log_.consoleIsTerminal() && now - lastInPlace_ >= std::min(inPlaceIntervalSeconds, minInterval_);
    if (plainDue || inPlaceDue) {
        const double stepsPerSecond = recentStepsPerSecond(now, step);
        const double eta = stepsPerSecond > 0.0
                               ? static_cast<double>(std::max(0L, totalSteps_ - step)) / stepsPerSecond
                               : -1.0;
        const double mlups = stepsPerSecond > 0.0 ? stepsPerSecond * cellsPerStep_ * 1e-6 : -1.0;
        print(formatLine(step, eta, mlups), plainDue);
        lastInPlace_ = now;
        if (plainDue) lastPlain_ = now;
    }

    // Rate window: measured from `older_`, which is between one and two intervals old.
    if (now - newer_.time >= std::max(minInterval_, inPlaceIntervalSeconds)) {
        older_ = newer_;
        newer_ = Sample{now, step};
    }
}

void ProgressLine::finish(long step) {
    if (!log_.isMainRank()) return;
    const double now = clock_();
    if (!started_) start(now, step);
    const double elapsed = now - first_.time;
    const long steps = step - first_.step;
    const double mlups =
        elapsed > 0.0 && steps > 0 ? static_cast<double>(steps) * cellsPerStep_ / elapsed * 1e-6 : -1.0;
    const std::string line =
        stepText(step) + "  done in " + formatDuration(elapsed) + "  " + formatMlups(mlups) + " (mean)";
    print(line, true);
    log_.endConsoleLine();
}

}  // namespace pibm
