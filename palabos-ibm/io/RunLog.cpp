// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/io/RunLog.h"

#include <cstdlib>
#include <string>

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <stdexcept>

#include "palabos-ibm/io/MainRank.h"

namespace pibm {

namespace {
// Under mpirun, rank 0's stdout is a pseudo-terminal even when the user's output goes to a file, so
// isatty() alone would rewrite progress lines in place into that file. scripts/run.sh exports
// PIBM_PLAIN_PROGRESS=1 when its own stdout is not a terminal.
bool consoleIsInteractive() {
    const char* plain = std::getenv("PIBM_PLAIN_PROGRESS");
    if (plain != nullptr && std::string(plain) != "0") return false;
    return ::isatty(::fileno(stdout)) == 1;
}
}  // namespace

RunLog::RunLog() : RunLog(std::cout, consoleIsInteractive()) {}

RunLog::RunLog(std::ostream& console, bool consoleIsTerminal)
    : console_(&console), consoleIsTerminal_(consoleIsTerminal), mainRank_(pibm::isMainRank()) {}

void RunLog::openFile(const std::string& path) {
    if (!mainRank_) return;
    if (file_.is_open()) file_.close();
    file_.clear();
    file_.open(path, std::ios::out | std::ios::app);
    if (!file_) throw std::runtime_error("RunLog: cannot open log file '" + path + "'");
}

void RunLog::info(const std::string& message) {
    this->message(message);
}

void RunLog::warn(const std::string& message) {
    this->message("warning: " + message);
}

void RunLog::error(const std::string& message) {
    this->message("error: " + message);
}

void RunLog::message(const std::string& line) {
    if (!mainRank_) return;
    endConsoleLine();
    *console_ << line << '\n' << std::flush;
    toFileOnly(line);
}

void RunLog::rewriteConsoleLine(const std::string& line) {
    if (!mainRank_) return;
    *console_ << '\r' << line;
    // Blank out what is left of a longer previous line.
    if (line.size() < inPlaceLength_) *console_ << std::string(inPlaceLength_ - line.size(), ' ');
    *console_ << std::flush;
    inPlaceLength_ = line.empty() ? 1 : line.size();
}

void RunLog::endConsoleLine() {
    if (!mainRank_ || inPlaceLength_ == 0) return;
    *console_ << '\n' << std::flush;
    inPlaceLength_ = 0;
}

void RunLog::toFileOnly(const std::string& line) {
    if (!mainRank_ || !file_.is_open()) return;
    file_ << line << '\n' << std::flush;
}

}  // namespace pibm
