// SPDX-License-Identifier: AGPL-3.0-or-later
// A small binary archive for the non-fluid part of a checkpoint (structures, marker forces, probe
// series): tagged sections of doubles and integers, read back exactly (bit for bit). Each value set is
// written under a name; the reader checks the names, counts and the end of the file, so a checkpoint
// from another scene or a truncated file gives a std::runtime_error naming the file and the section.
//
//   StateWriter out;                 StateReader in(path);
//   out.put("x", values);            in.get("x", values);     // the same order
//   out.save(path);                  in.finish();             // nothing left over
#pragma once

#include <string>
#include <vector>

namespace pibm {

class StateWriter {
public:
    void put(const std::string& name, const std::vector<double>& values);
    void put(const std::string& name, const double* values, std::size_t count);
    void put(const std::string& name, double value) { put(name, &value, 1); }
    void putInteger(const std::string& name, long value);
    // Writes the archive to path (one process: the caller picks the rank). std::runtime_error on failure.
    void save(const std::string& path) const;

private:
    std::string bytes_;
};

class StateReader {
public:
    explicit StateReader(std::string path);  // reads the whole file; std::runtime_error if unreadable
    std::vector<double> get(const std::string& name);
    // Exactly `count` values into `values`.
    void get(const std::string& name, double* values, std::size_t count);
    double getValue(const std::string& name);
    long getInteger(const std::string& name);
    void finish() const;  // std::runtime_error unless every section was read

    const std::string& path() const { return path_; }

private:
    std::string path_;
    std::string bytes_;
    std::size_t offset_ = 0;

    std::size_t readHeader(const std::string& name, char kind);
    [[noreturn]] void fail(const std::string& what) const;
};

}  // namespace pibm
