// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/io/CsvSeries.h"

#include <cstdio>
#include <stdexcept>
#include <utility>

#include "palabos-ibm/io/MainRank.h"

namespace pibm {

namespace {

// RFC 4180: a field with a comma, quote or line break is quoted, inner quotes doubled.
std::string csvField(const std::string& text) {
    if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
    std::string quoted = "\"";
    for (const char c : text) {
        if (c == '"') quoted += '"';
        quoted += c;
    }
    return quoted + '"';
}

}  // namespace

CsvSeries::CsvSeries(std::string path, std::vector<std::string> columns)
    : CsvSeries(std::move(path), std::move(columns), Mode::Create) {}

CsvSeries::CsvSeries(std::string path, std::vector<std::string> columns, Mode mode)
    : path_(std::move(path)), columns_(std::move(columns)), mainRank_(isMainRank()) {
    if (columns_.empty()) throw std::invalid_argument("CsvSeries '" + path_ + "': no columns");
    if (!mainRank_) return;
    if (mode == Mode::Continue) {
        file_.open(path_, std::ios::out | std::ios::app);
        if (!file_) throw std::runtime_error("CsvSeries: cannot append to '" + path_ + "'");
        return;
    }
    file_.open(path_, std::ios::out | std::ios::trunc);
    if (!file_) throw std::runtime_error("CsvSeries: cannot create '" + path_ + "'");
    for (std::size_t i = 0; i < columns_.size(); ++i) {
        if (i > 0) file_ << ',';
        file_ << csvField(columns_[i]);
    }
    file_ << '\n';
    checkStream();
}

void CsvSeries::append(const std::vector<double>& row) {
    if (row.size() != columns_.size()) {
        throw std::invalid_argument("CsvSeries '" + path_ + "': row of " + std::to_string(row.size()) +
                                    " values for " + std::to_string(columns_.size()) + " columns");
    }
    if (!mainRank_) return;
    std::string line;
    char buffer[40];
    for (std::size_t i = 0; i < row.size(); ++i) {
        if (i > 0) line += ',';
        std::snprintf(buffer, sizeof(buffer), "%.17g", row[i]);
        line += buffer;
    }
    line += '\n';
    file_ << line;
    checkStream();
}

void CsvSeries::flush() {
    if (!mainRank_) return;
    file_.flush();
    checkStream();
}

void CsvSeries::checkStream() const {
    if (!file_) throw std::runtime_error("CsvSeries: cannot write '" + path_ + "'");
}

}  // namespace pibm
