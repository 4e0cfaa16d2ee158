// SPDX-License-Identifier: AGPL-3.0-or-later
// compareFields a.h5 b.h5 [relTol]
// Compares every dataset of a.h5 with the dataset of the same name in b.h5 and prints, per dataset, the
// largest difference relative to the largest |value| of a's dataset. Exit status: 0 when every dataset is
// within relTol (default 1e-12), 1 when one differs (or is missing in b, or has another shape), 2 on errors
// (bad arguments, unreadable files).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "palabos-ibm/io/Hdf5Reader.h"

namespace {

constexpr int exitSame = 0;
constexpr int exitDifferent = 1;
constexpr int exitError = 2;

// max |a - b| / max |a| (or / max |b| when a is all zeros; the plain difference when both are).
// NaN equals NaN at the same position; a NaN against a number is an infinite difference.
double maxRelativeDifference(const std::vector<double>& a, const std::vector<double>& b) {
    double maxDifference = 0.0;
    double scaleA = 0.0;
    double scaleB = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const bool nanA = std::isnan(a[i]);
        const bool nanB = std::isnan(b[i]);
        if (nanA || nanB) {
            if (nanA != nanB) maxDifference = INFINITY;
            continue;
        }
        if (std::isinf(a[i]) || std::isinf(b[i])) {
            if (a[i] != b[i]) maxDifference = INFINITY;
            continue;
        }
        maxDifference = std::fmax(maxDifference, std::fabs(a[i] - b[i]));
        scaleA = std::fmax(scaleA, std::fabs(a[i]));
        scaleB = std::fmax(scaleB, std::fabs(b[i]));
    }
    const double scale = scaleA > 0.0 ? scaleA : scaleB;
    return scale > 0.0 ? maxDifference / scale : maxDifference;
}

std::string shapeText(const std::vector<unsigned long long>& dims) {
    std::string text = "[";
    for (std::size_t i = 0; i < dims.size(); ++i) text += (i > 0 ? " " : "") + std::to_string(dims[i]);
    return text + "]";
}

int run(const std::string& fileA, const std::string& fileB, double relTol) {
    const std::vector<std::string> datasets = pibm::listHdf5Datasets(fileA);
    const std::vector<std::string> datasetsB = pibm::listHdf5Datasets(fileB);
    if (datasets.empty()) {
        std::fprintf(stderr, "compareFields: '%s' holds no dataset\n", fileA.c_str());
        return exitError;
    }
    bool allSame = true;
    for (const std::string& name : datasetsB) {  // a field that only b has is a difference too
        bool inA = false;
        for (const std::string& other : datasets) inA = inA || other == name;
        if (!inA) {
            std::printf("%-24s missing in %s  FAIL\n", name.c_str(), fileA.c_str());
            allSame = false;
        }
    }
    for (const std::string& name : datasets) {
        bool inB = false;
        for (const std::string& other : datasetsB) inB = inB || other == name;
        if (!inB) {
            std::printf("%-24s missing in %s  FAIL\n", name.c_str(), fileB.c_str());
            allSame = false;
            continue;
        }
        std::vector<unsigned long long> dimsA;
        std::vector<unsigned long long> dimsB;
        const std::vector<double> a = pibm::readHdf5Dataset(fileA, name, &dimsA);
        const std::vector<double> b = pibm::readHdf5Dataset(fileB, name, &dimsB);
        if (dimsA != dimsB) {
            std::printf("%-24s shape %s vs %s  FAIL\n", name.c_str(), shapeText(dimsA).c_str(),
                        shapeText(dimsB).c_str());
            allSame = false;
            continue;
        }
        const double difference = maxRelativeDifference(a, b);
        const bool same = difference <= relTol;
        std::printf("%-24s max rel diff %.3e  %s\n", name.c_str(), difference, same ? "ok" : "FAIL");
        allSame = allSame && same;
    }
    return allSame ? exitSame : exitDifferent;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3 || argc > 4) {
        std::fprintf(stderr, "usage: %s a.h5 b.h5 [relTol (default 1e-12)]\n", argv[0]);
        return exitError;
    }
    double relTol = 1e-12;
    if (argc == 4) {
        char* end = nullptr;
        relTol = std::strtod(argv[3], &end);
        if (end == argv[3] || *end != '\0' || !(relTol >= 0.0)) {
            std::fprintf(stderr, "compareFields: invalid relTol '%s'\n", argv[3]);
            return exitError;
        }
    }
    try {
        return run(argv[1], argv[2], relTol);
    } catch (const std::exception& error) {
        std::fprintf(stderr, "compareFields: %s\n", error.what());
        return exitError;
    }
}
