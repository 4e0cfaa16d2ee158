// SPDX-License-Identifier: AGPL-3.0-or-later
// A time series written as CSV by rank 0: one header line with the column names, then one line per
// append() with every value at full precision (%.17g). Other ranks ignore every call.
#pragma once

#include <fstream>
#include <string>
#include <vector>

namespace pibm {

class CsvSeries {
public:
    // Creates (truncates) path and writes the header. Throws std::invalid_argument for no columns and
    // std::runtime_error naming the path when it cannot be written (on rank 0 only).
    CsvSeries(std::string path, std::vector<std::string> columns);
    // Continue: append to an existing series (a restart restored it from a checkpoint); no header.
    enum class Mode { Create, Continue };
    CsvSeries(std::string path, std::vector<std::string> columns, Mode mode);

    CsvSeries(const CsvSeries&) = delete;
    CsvSeries& operator=(const CsvSeries&) = delete;

    // Throws std::invalid_argument (on every rank) when the row length differs from the column count.
    void append(const std::vector<double>& row);
    // Hands the buffered lines to the operating system; throws std::runtime_error on a write error.
    void flush();

    const std::string& path() const { return path_; }
    const std::vector<std::string>& columns() const { return columns_; }

private:
    void checkStream() const;

    std::string path_;
    std::vector<std::string> columns_;
    bool mainRank_;
    std::ofstream file_;
};

}  // namespace pibm
