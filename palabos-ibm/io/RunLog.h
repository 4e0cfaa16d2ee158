// SPDX-License-Identifier: AGPL-3.0-or-later
// Messages of a run: rank 0 prints them to the console (stdout) and, once openFile() was called, appends
// them to a log file as well. Every other rank ignores every call, so code may log from all ranks.
#pragma once

#include <fstream>
#include <iosfwd>
#include <string>

namespace pibm {

class RunLog {
public:
    // Console: std::cout, treated as a terminal when stdout is one (isatty).
    RunLog();
    // Console: the given stream (tests, tools), which must outlive the log.
    RunLog(std::ostream& console, bool consoleIsTerminal);

    RunLog(const RunLog&) = delete;
    RunLog& operator=(const RunLog&) = delete;

    // Appends every later message to path (created if missing). Throws std::runtime_error naming the
    // path when it cannot be opened (on rank 0 only).
    void openFile(const std::string& path);

    void info(const std::string& message);
    void warn(const std::string& message);   // "warning: " + message
    void error(const std::string& message);  // "error: " + message

    bool isMainRank() const { return mainRank_; }
    bool consoleIsTerminal() const { return consoleIsTerminal_; }
    bool hasFile() const { return file_.is_open(); }

    // For progress displays. rewriteConsoleLine() replaces the current console line in place ('\r'; meant
    // for terminals); the next message, or endConsoleLine(), ends that line first. toFileOnly() appends one
    // line to the log file (if open) and not to the console.
    void rewriteConsoleLine(const std::string& line);
    void endConsoleLine();
    void toFileOnly(const std::string& line);

private:
    void message(const std::string& line);

    std::ostream* console_;  // not owned
    bool consoleIsTerminal_;
    bool mainRank_;
    std::ofstream file_;
    std::string::size_type inPlaceLength_ = 0;  // length of the in-place line on the console, 0 if none
};

}  // namespace pibm
