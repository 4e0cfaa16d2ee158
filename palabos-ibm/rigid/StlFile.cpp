// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/rigid/StlFile.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace pibm {
namespace {

struct Accumulator {
    StlInfo info;
    bool any = false;

    void add(const Vec3 (&v)[3]) {
        for (const Vec3& p : v)
            for (int c = 0; c < 3; ++c)
                if (!std::isfinite(p[c])) throw std::runtime_error("a vertex is not finite");
        const Vec3 a{v[1][0] - v[0][0], v[1][1] - v[0][1], v[1][2] - v[0][2]};
        const Vec3 b{v[2][0] - v[0][0], v[2][1] - v[0][1], v[2][2] - v[0][2]};
        const double cx = a[1] * b[2] - a[2] * b[1], cy = a[2] * b[0] - a[0] * b[2],
                     cz = a[0] * b[1] - a[1] * b[0];
        const double area = 0.5 * std::sqrt(cx * cx + cy * cy + cz * cz);
        if (!(area > 0.0)) return;  // degenerate: TriangleSet and the sampling skip it too
        ++info.triangles;
        info.area += area;
        for (const Vec3& p : v)
            for (int c = 0; c < 3; ++c) {
                info.lower[c] = any ? std::min(info.lower[c], p[c]) : p[c];
                info.upper[c] = any ? std::max(info.upper[c], p[c]) : p[c];
            }
        any = true;
    }
};

void readBinary(const std::string& bytes, Accumulator& acc) {
    std::uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, 4);
    for (std::uint32_t t = 0; t < count; ++t) {
        const char* record = bytes.data() + 84 + 50 * static_cast<std::size_t>(t);
        Vec3 v[3];
        for (int k = 0; k < 3; ++k)
            for (int c = 0; c < 3; ++c) {
                float value = 0.0f;
                std::memcpy(&value, record + 12 + 12 * k + 4 * c, 4);
                v[k][c] = value;
            }
        acc.add(v);
    }
}

// ASCII: solid name / (facet normal n n n / outer loop / vertex x y z (x3) / endloop / endfacet)* /
// endsolid.
void readAscii(const std::string& text, Accumulator& acc) {
    std::istringstream in(text);
    std::string line;
    int lineNumber = 0, vertices = 0;
    bool inSolid = false, ended = false;
    Vec3 v[3];
    auto fail = [&](const std::string& what) {
        throw std::runtime_error("line " + std::to_string(lineNumber) + ": " + what);
    };
    while (std::getline(in, line)) {
        ++lineNumber;
        std::istringstream words(line);
        std::string word;
        if (!(words >> word)) continue;
        if (!inSolid) {
            if (word != "solid") fail("expected 'solid' (an ASCII STL starts with it)");
            inSolid = true;
        } else if (word == "vertex") {
            if (vertices == 3) fail("more than three vertices in a facet");
            if (!(words >> v[vertices][0] >> v[vertices][1] >> v[vertices][2]))
                fail("expected 'vertex x y z' with three numbers");
            ++vertices;
        } else if (word == "endloop") {
            if (vertices != 3) fail("a facet with " + std::to_string(vertices) + " vertices (3 expected)");
            acc.add(v);
            vertices = 0;
        } else if (word == "endsolid") {
            ended = true;
            break;
        } else if (word != "facet" && word != "outer" && word != "endfacet") {
            fail("unexpected '" + word + "'");
        }
    }
    if (!inSolid) throw std::runtime_error("is empty");
    if (!ended) throw std::runtime_error("ASCII STL truncated: no 'endsolid'");
}

}  // namespace

Vec3 StlInfo::center() const {
    return {0.5 * (lower[0] + upper[0]), 0.5 * (lower[1] + upper[1]), 0.5 * (lower[2] + upper[2])};
}

double StlInfo::largestExtent() const {
    return std::max({upper[0] - lower[0], upper[1] - lower[1], upper[2] - lower[2]});
}

StlInfo inspectStl(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file) throw std::runtime_error("cannot be opened");
    std::ostringstream content;
    content << file.rdbuf();
    const std::string bytes = content.str();
    if (bytes.empty()) throw std::runtime_error("is empty");
    Accumulator acc;
    // Binary: an 80-byte header, a triangle count, 50 bytes per triangle. A binary header may begin with
    // "solid" too, so the size decides first.
    bool binary = false;
    if (bytes.size() >= 84) {
        std::uint32_t count = 0;
        std::memcpy(&count, bytes.data() + 80, 4);
        binary = bytes.size() == 84 + 50 * static_cast<std::size_t>(count);
        const bool text = std::find(bytes.begin(), bytes.end(), '\0') == bytes.end();
        if (!binary && !text)
            throw std::runtime_error("binary STL truncated or padded: " + std::to_string(count) +
                                     " triangles announced, the file has room for " +
                                     std::to_string((bytes.size() - 84) / 50));
    }
    if (binary)
        readBinary(bytes, acc);
    else
        readAscii(bytes, acc);
    acc.info.binary = binary;
    if (acc.info.triangles == 0) throw std::runtime_error("has no triangle of positive area");
    return acc.info;
}

}  // namespace pibm
