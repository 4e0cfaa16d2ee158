// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/core/RunContext.h"

#include <sys/resource.h>

#include <mpi.h>

#include <core/plbInit.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "palabos-ibm/core/BlowUpWatch.h"
#include "palabos-ibm/core/CommandLine.h"
#include "palabos-ibm/core/LibraryThreads.h"
#include "palabos-ibm/io/AtomicFile.h"
#include "palabos-ibm/io/MainRank.h"
#include "palabos-ibm/io/ProgressLine.h"
#include "palabos-ibm/scene/SceneError.h"
#include "palabos-ibm/units/UnitConverter.h"

namespace pibm {
namespace {

int worldSize() {
    int size = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    return size;
}

// Rank 0's message (empty: success) on every rank.
std::string broadcastMessage(std::string message) {
    int length = static_cast<int>(message.size());
    MPI_Bcast(&length, 1, MPI_INT, 0, MPI_COMM_WORLD);
    message.resize(static_cast<std::size_t>(length));
    if (length > 0) MPI_Bcast(message.data(), length, MPI_CHAR, 0, MPI_COMM_WORLD);
    return message;
}

// Creates dir and proves it writable; returns a problem description, empty when fine.
std::string prepareDirectory(const std::string& dir) {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) return "cannot create the directory: " + ec.message();
    if (!fs::is_directory(dir, ec)) return "exists and is not a directory";
    const fs::path probe = fs::path(dir) / ".pibm-write-test";
    {
        std::ofstream out(probe);
        if (!(out << "ok")) return "the directory is not writable";
    }
    fs::remove(probe, ec);
    return {};
}

// A value as JSON: an integer or a number when the whole text is one, a boolean for true and false,
// else the text.
Json jsonValue(const std::string& text) {
    const char* const last = text.c_str() + text.size();
    char* end = nullptr;
    errno = 0;
    const long long integer = std::strtoll(text.c_str(), &end, 10);
    if (!text.empty() && end == last && errno == 0) return Json(integer);
    const double value = std::strtod(text.c_str(), &end);
    if (!text.empty() && end == last) return Json(value);
    if (text == "true" || text == "false") return Json(text == "true");
    return Json(text);
}

}  // namespace

RunContext::RunContext(std::string program, Scene scene)
    : program_(std::move(program)),
      scene_(std::move(scene)),
      summary_(Json::object()),
      start_(std::chrono::steady_clock::now()) {
    summary_["program"] = program_;
    summary_["scene_file"] = scene_.file();
    summary_["status"] = "starting";
    summary_["mpi_ranks"] = worldSize();
    summary_["palabos"] = PIBM_PALABOS_BUILT_AGAINST;  // cmake/FindPalabos.cmake: the Palabos linked
    Json parameters = Json::object();
    for (const auto& [key, value] : scene_.values()) parameters[key] = jsonValue(value);
    summary_["parameters"] = std::move(parameters);
}

std::string RunContext::outputPath(const std::string& fileName) const {
    return (std::filesystem::path(outputDir_) / fileName).string();
}

void RunContext::openOutput(const std::string& dirKey) {
    const std::string dir = scene_.string(dirKey);
    const std::string problem = broadcastMessage(isMainRank() ? prepareDirectory(dir) : std::string());
    if (!problem.empty()) throw scene_.error(dirKey, problem, "a directory that can be created and written");
    outputDir_ = dir;
    log_.openFile(outputPath(program_ + ".log"));
    onMainRankThenShare([&] { writeFileAtomically(outputPath("scene.xml"), scene_.toXml()); });
    summary_["output_dir"] = outputDir_;
    summary_["status"] = "running";
    writeSummary();
    log_.info("output in " + outputDir_ + "/ (log " + program_ +
              ".log, scene as used scene.xml, summary.json)");
}

void RunContext::recordUnits(const UnitConverter& units) {
    Json report = Json::object();
    for (const auto& [key, value] : units.report()) report[key] = value;
    report["physical_input"] = units.scales().physical;
    summary_["units"] = std::move(report);
    log_.info(units.reportText());
}

void RunContext::runLoop(long first, long last, double simulatedTimePerStep, double cellsPerStep) {
    log_.info(pipeline_.listing());
    cellsPerStep_ = cellsPerStep;
    ProgressLine progress(last, simulatedTimePerStep, cellsPerStep, log_);
    const auto loopStart = std::chrono::steady_clock::now();
    try {
        for (long step = first; step <= last; ++step) {
            pipeline_.runStep(step);
            ++steps_;
            lastStep_ = step;
            progress.update(step);
            if (!saveCheckpoint_) continue;
            if (checkpointPolicy_.every > 0 && step % checkpointPolicy_.every == 0 && step != last) {
                writeCheckpoint(step);
            }
            if (step % checkpointPolicy_.pollEvery == 0 && step != last) {
                const double elapsed =
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
                // Why to stop, agreed by all ranks: any rank signalled, or any rank past the budget.
                int why[2] = {
                    checkpointSignalReceived() ? 1 : 0,
                    checkpointPolicy_.wallTimeSeconds > 0 && elapsed > checkpointPolicy_.wallTimeSeconds ? 1
                                                                                                         : 0};
                MPI_Allreduce(MPI_IN_PLACE, why, 2, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
                if (why[0] || why[1]) {
                    log_.endConsoleLine();
                    log_.info("stopping at step " + std::to_string(step) +
                              (why[0] ? " on a signal" : " at the wall-time budget") +
                              ": writing a checkpoint");
                    writeCheckpoint(step);
                    interrupted_ = true;
                    break;
                }
            }
        }
        if (!interrupted_) {
            if (saveCheckpoint_ && checkpointPolicy_.every > 0)
                writeCheckpoint(last);  // a longer run can continue
            progress.finish(last);
        }
    } catch (const Divergence& d) {
        loopSeconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - loopStart).count();
        log_.endConsoleLine();
        log_.error(d.what());
        Json diagnosis = Json::object();
        diagnosis["quantity"] = d.quantity();
        diagnosis["value"] = d.value();
        diagnosis["step"] = d.step();
        diagnosis["where"] = d.where();
        diagnosis["limit"] = d.limit();
        summary_["divergence"] = std::move(diagnosis);
        if (lastOutput_) {
            log_.info("writing a last output at step " + std::to_string(d.step()) + " for diagnosis");
            lastOutput_(d.step());
        }
        finish("diverged");
        throw;
    }
    loopSeconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - loopStart).count();
}

void RunContext::enableCheckpoints(const CheckpointPolicy& policy,
                                   std::function<void(const std::string& dir)> save) {
    checkpointPolicy_ = policy;
    saveCheckpoint_ = std::move(save);
    installCheckpointSignals();
}

std::string RunContext::restartCheckpoint(
    const std::function<bool(const std::string&, long, const SavedValue&)>& alsoFree) const {
    const std::string spec = scene_.string("checkpoint.restart");
    if (spec.empty()) return {};
    const std::string dir =
        CheckpointStore(scene_.string("output.dir"), checkpointPolicy_.keep).resolve(spec, scene_);
    // A restart continues the same scene: only the end time, the averaging window, the output and the
    // run-control keys may change.
    const Json state = CheckpointStore::readState(dir);
    if (state.contains("parameters")) {
        const Json& saved = state.at("parameters");
        const long savedStep = CheckpointStore::savedStep(dir);
        const SavedValue savedValue = [&saved](const std::string& key) -> std::optional<std::string> {
            if (!saved.contains(key)) return std::nullopt;
            const Json& v = saved.at(key);
            return v.is_string() ? v.get<std::string>() : v.dump();
        };
        for (const auto& [key, value] : scene_.values()) {
            const bool free = key == "numerics.endTime" || key == "numerics.settledFrom" ||
                              key == "fluid.blocks" || key.rfind("output.", 0) == 0 ||
                              key.rfind("checkpoint.", 0) == 0 || key.rfind("watch.", 0) == 0 ||
                              (alsoFree && alsoFree(key, savedStep, savedValue));
            if (free || !saved.contains(key)) continue;
            const std::string savedText = *savedValue(key);
            if (savedText != value) {
                throw scene_.error(
                    key, "differs from the checkpoint's value '" + savedText + "' (" + dir + ")",
                    "the scene of the checkpointed run: only numerics.endTime, numerics.settledFrom, "
                    "fluid.blocks, output.*, checkpoint.* and watch.* may change on restart");
            }
        }
    }
    return dir;
}

long RunContext::resume(const std::string& checkpointDir, const std::vector<std::string>& seriesFiles) {
    const long next = CheckpointStore::savedStep(checkpointDir) + 1;
    onMainRankThenShare([&] {
        for (const std::string& file : seriesFiles)
            std::filesystem::copy_file(checkpointDir + "/" + file, outputPath(file),
                                       std::filesystem::copy_options::overwrite_existing);
    });
    summary_["restarted_from"] = checkpointDir;
    log_.info("restarting from " + checkpointDir + " at step " + std::to_string(next));
    return next;
}

void RunContext::keepSeries(const std::string& checkpointDir,
                            const std::vector<std::string>& seriesFiles) const {
    for (const std::string& file : seriesFiles)
        std::filesystem::copy_file(outputPath(file), checkpointDir + "/" + file);
}

void RunContext::writeCheckpoint(long step) {
    Json state = Json::object();
    state["time_steps_run_in_this_job"] = steps_;
    state["scene"] = scene_.toXml();
    Json parameters = Json::object();
    for (const auto& [key, value] : scene_.values()) parameters[key] = value;
    state["parameters"] = std::move(parameters);
    const std::string dir =
        CheckpointStore(outputDir_, checkpointPolicy_.keep).write(step, state, saveCheckpoint_);
    summary_["last_checkpoint"] = dir;
    summary_["last_checkpoint_step"] = step;
    writeSummary();
}

void RunContext::finish(const std::string& status) {
    const std::vector<StageCost> costs = pipeline_.costs();
    double loop = loopSeconds_;
    MPI_Allreduce(MPI_IN_PLACE, &loop, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    log_.info("cost by stage (slowest rank):\n" + StagePipeline::costTable(costs, loop));
    Json stages = Json::array();
    for (const StageCost& c : costs) {
        Json entry = Json::object();
        entry["name"] = c.name;
        entry["calls"] = c.calls;
        entry["seconds"] = c.seconds;
        entry["percent"] = c.percent;
        stages.push_back(std::move(entry));
    }
    summary_["stages"] = std::move(stages);
    summary_["steps"] = steps_;
    summary_["loop_seconds"] = loop;
    summary_["wall_seconds"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    summary_["cell_updates_per_second"] = loop > 0 ? cellsPerStep_ * static_cast<double>(steps_) / loop : 0.0;
    // Peak resident memory (getrusage, kB on Linux): the largest rank's and the sum over the ranks.
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    double peak[2] = {static_cast<double>(usage.ru_maxrss) / 1024.0,
                      static_cast<double>(usage.ru_maxrss) / 1024.0};
    MPI_Allreduce(MPI_IN_PLACE, &peak[0], 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    MPI_Allreduce(MPI_IN_PLACE, &peak[1], 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    summary_["peak_memory_mb"] = peak[0];
    summary_["peak_memory_total_mb"] = peak[1];
    int ranks = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &ranks);
    summary_["ranks"] = ranks;
    summary_["status"] = interrupted_ && status == "completed" ? std::string("checkpointed") : status;
    summary_["last_step"] = lastStep_;
    writeSummary();
    log_.info("results in " + outputDir_ + "/ (summary.json)");
}

void RunContext::writeSummary() {
    if (outputDir_.empty()) return;
    onMainRankThenShare([&] {
        // Text that is not valid UTF-8 (a path, a scene value) is written with U+FFFD, never refused.
        writeFileAtomically(outputPath("summary.json"),
                            summary_.dump(2, ' ', false, Json::error_handler_t::replace) + "\n");
    });
}

int runShowCase(int argc, char** argv, int (*body)(int, char**)) {
    limitLibraryThreads(argv);
    plb::plbInit(&argc, &argv);
    try {
        return body(argc, argv);
    } catch (const SceneError& e) {
        if (isMainRank()) std::cerr << "error: " << e.what() << std::endl;
        return 1;
    } catch (const Divergence&) {
        return 4;  // already reported by RunContext::runLoop
    } catch (const std::exception& e) {
        if (isMainRank()) std::cerr << "internal error: " << e.what() << std::endl;
        return 3;
    }
}

}  // namespace pibm
