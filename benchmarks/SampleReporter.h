// SPDX-License-Identifier: AGPL-3.0-or-later
// Reporters shared by the benchmarks: a console reporter that keeps one value per iteration run (a
// counter, or the real time) for medians at the end, and a silent one for the ranks other than 0.
#pragma once

#include <benchmark/benchmark.h>

#include <algorithm>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace pibm::bench {

class SampleReporter : public benchmark::ConsoleReporter {
public:
    using Sample = std::function<double(const Run&)>;
    explicit SampleReporter(Sample sample) : sample_(std::move(sample)) {}

    void ReportRuns(const std::vector<Run>& runs) override {
        ConsoleReporter::ReportRuns(runs);
        for (const Run& run : runs) {
            if (run.run_type == Run::RT_Iteration) samples_[run.benchmark_name()].push_back(sample_(run));
        }
    }
    // Median of the runs of the first benchmark whose name starts with prefix; 0 when none ran.
    double median(const std::string& prefix) const {
        for (const auto& [name, values] : samples_) {
            if (name.rfind(prefix, 0) == 0 && !values.empty()) {
                std::vector<double> v = values;
                std::sort(v.begin(), v.end());
                return v[v.size() / 2];
            }
        }
        return 0.0;
    }

private:
    Sample sample_;
    std::map<std::string, std::vector<double>> samples_;
};

class SilentReporter : public benchmark::BenchmarkReporter {
public:
    bool ReportContext(const Context&) override { return true; }
    void ReportRuns(const std::vector<Run>&) override {}
};

}  // namespace pibm::bench
