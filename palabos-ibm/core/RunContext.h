// SPDX-License-Identifier: AGPL-3.0-or-later
// Everything one run of a scene shares: the scene, the log, the output directory, the summary,
// the stage pipeline and the time loop with its progress line and closing cost table.
//
// Order of a run: read and validate everything -> openOutput() (the first write) -> assemble the
// pipeline -> runLoop() -> finish(). Bad input is refused before anything is written.
#pragma once

#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "palabos-ibm/core/Checkpoint.h"
#include "palabos-ibm/core/StagePipeline.h"
#include "palabos-ibm/io/Json.h"
#include "palabos-ibm/io/RunLog.h"
#include "palabos-ibm/scene/Scene.h"

namespace pibm {

class UnitConverter;

class RunContext {
public:
    RunContext(std::string program, Scene scene);

    const std::string& program() const { return program_; }
    const Scene& scene() const { return scene_; }
    RunLog& log() { return log_; }
    StagePipeline& pipeline() { return pipeline_; }
    Json& summary() { return summary_; }
    const std::string& outputDir() const { return outputDir_; }
    std::string outputPath(const std::string& fileName) const;

    // Collective. Creates the directory named by the scene key (mkdir -p), checks that it can be
    // written (SceneError naming the key otherwise), opens <dir>/<program>.log, writes the scene as
    // used (<dir>/scene.xml) and a first summary.json with status "running".
    void openOutput(const std::string& dirKey = "output.dir");

    void recordUnits(const UnitConverter& units);  // into the summary, and printed

    // Runs steps [first, last] through the pipeline, with a progress line. cellsPerStep for MLUPS.
    // A Divergence thrown by a stage ends the loop: the log and summary.json get the diagnosis
    // (status "diverged"), the last-output hook runs, the cost table is written, and it is rethrown.
    void runLoop(long first, long last, double simulatedTimePerStep, double cellsPerStep);
    // What to write when the run diverges (e.g. the fields, for a look at where it broke). Collective.
    void onDivergence(std::function<void(long step)> lastOutput) { lastOutput_ = std::move(lastOutput); }

    // Checkpoints during runLoop (after openOutput): on the policy's schedule, on SIGTERM/SIGUSR1 and at
    // the wall-time budget (then the loop stops and the status is "checkpointed"). `save(dir)` writes the
    // showCase's state into the checkpoint folder (collective).
    void enableCheckpoints(const CheckpointPolicy& policy, std::function<void(const std::string& dir)> save);
    // The checkpoint folder named by checkpoint.restart ("latest" or a path), or "" for a fresh run. The
    // scene must be the checkpoint's, but for numerics.endTime, fluid.blocks, output.*, checkpoint.*, watch.*
    // and the keys `alsoFree` accepts: alsoFree(key, savedStep, savedValue), savedValue(key) giving the
    // checkpointed scene's value of a key (empty when it had none).
    using SavedValue = std::function<std::optional<std::string>(const std::string& key)>;
    std::string restartCheckpoint(
        const std::function<bool(const std::string& key, long savedStep, const SavedValue& savedValue)>&
            alsoFree = {}) const;
    // Collective. The bookkeeping of every restart: the series files (CSV) come back from the checkpoint
    // into the output folder, the summary records restarted_from, the log says so. Returns the next step.
    long resume(const std::string& checkpointDir, const std::vector<std::string>& seriesFiles);
    // Main rank, inside a checkpoint's save: copies the output folder's series files into the checkpoint.
    void keepSeries(const std::string& checkpointDir, const std::vector<std::string>& seriesFiles) const;
    // The step the run stopped at (the last one run).
    long lastStep() const { return lastStep_; }
    bool interrupted() const { return interrupted_; }

    // Collective. Prints the cost table, completes summary.json (stages, wall time, MLUPS, status).
    void finish(const std::string& status = "completed");

    void writeSummary();  // rank 0, atomically

private:
    std::string program_;
    Scene scene_;
    RunLog log_;
    StagePipeline pipeline_;
    Json summary_;
    std::string outputDir_;
    std::chrono::steady_clock::time_point start_;
    double loopSeconds_ = 0.0;
    long steps_ = 0;
    std::function<void(long)> lastOutput_;
    CheckpointPolicy checkpointPolicy_;
    std::function<void(const std::string&)> saveCheckpoint_;
    long lastStep_ = 0;
    bool interrupted_ = false;
    void writeCheckpoint(long step);
    double cellsPerStep_ = 0.0;
};

// Wraps a showCase's main: limitLibraryThreads, plbInit, then `body`. A SceneError (bad input) prints one
// message and returns 1; a Divergence returns 4; any other exception prints "internal error" and returns 3.
int runShowCase(int argc, char** argv, int (*body)(int, char**));

}  // namespace pibm
