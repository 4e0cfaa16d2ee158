// SPDX-License-Identifier: AGPL-3.0-or-later
// inspectStl (issue 7: an STL file that is missing or not a valid surface gets a clear message, never a
// crash in Palabos' reader). Exact expectations: a unit cube has 12 triangles, area 6, box [0,1]^3.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>

#include "palabos-ibm/rigid/StlFile.h"
#include "palabos-ibm/rigid/SurfaceSampling.h"

namespace {

using pibm::inspectStl;

const char* cubeAscii() {
    return "solid cube\n"
           " facet normal 0 0 -1\n  outer loop\n   vertex 0 0 0\n   vertex 0 1 0\n   vertex 1 1 0\n  "
           "endloop\n endfacet\n"
           " facet normal 0 0 -1\n  outer loop\n   vertex 0 0 0\n   vertex 1 1 0\n   vertex 1 0 0\n  "
           "endloop\n endfacet\n"
           " facet normal 0 0 1\n  outer loop\n   vertex 0 0 1\n   vertex 1 0 1\n   vertex 1 1 1\n  "
           "endloop\n endfacet\n"
           " facet normal 0 0 1\n  outer loop\n   vertex 0 0 1\n   vertex 1 1 1\n   vertex 0 1 1\n  "
           "endloop\n endfacet\n"
           " facet normal 0 -1 0\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 1 0 1\n  "
           "endloop\n endfacet\n"
           " facet normal 0 -1 0\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 1\n   vertex 0 0 1\n  "
           "endloop\n endfacet\n"
           " facet normal 0 1 0\n  outer loop\n   vertex 0 1 0\n   vertex 0 1 1\n   vertex 1 1 1\n  "
           "endloop\n endfacet\n"
           " facet normal 0 1 0\n  outer loop\n   vertex 0 1 0\n   vertex 1 1 1\n   vertex 1 1 0\n  "
           "endloop\n endfacet\n"
           " facet normal -1 0 0\n  outer loop\n   vertex 0 0 0\n   vertex 0 0 1\n   vertex 0 1 1\n  "
           "endloop\n endfacet\n"
           " facet normal -1 0 0\n  outer loop\n   vertex 0 0 0\n   vertex 0 1 1\n   vertex 0 1 0\n  "
           "endloop\n endfacet\n"
           " facet normal 1 0 0\n  outer loop\n   vertex 1 0 0\n   vertex 1 1 0\n   vertex 1 1 1\n  "
           "endloop\n endfacet\n"
           " facet normal 1 0 0\n  outer loop\n   vertex 1 0 0\n   vertex 1 1 1\n   vertex 1 0 1\n  "
           "endloop\n endfacet\n"
           "endsolid cube\n";
}

std::string write(const std::string& name, const std::string& content) {
    std::ofstream(name, std::ios::binary) << content;
    return name;
}

// A binary STL of the triangles of the ASCII cube (header, count, 50 bytes per triangle).
std::string binaryCube(std::uint32_t announced, int written) {
    const float v[12][9] = {
        {0, 0, 0, 0, 1, 0, 1, 1, 0}, {0, 0, 0, 1, 1, 0, 1, 0, 0}, {0, 0, 1, 1, 0, 1, 1, 1, 1},
        {0, 0, 1, 1, 1, 1, 0, 1, 1}, {0, 0, 0, 1, 0, 0, 1, 0, 1}, {0, 0, 0, 1, 0, 1, 0, 0, 1},
        {0, 1, 0, 0, 1, 1, 1, 1, 1}, {0, 1, 0, 1, 1, 1, 1, 1, 0}, {0, 0, 0, 0, 0, 1, 0, 1, 1},
        {0, 0, 0, 0, 1, 1, 0, 1, 0}, {1, 0, 0, 1, 1, 0, 1, 1, 1}, {1, 0, 0, 1, 1, 1, 1, 0, 1}};
    std::string bytes(80, ' ');
    bytes.replace(0, 5, "solid");  // a binary header may begin with "solid": the size decides
    bytes.append(reinterpret_cast<const char*>(&announced), 4);
    for (int t = 0; t < written; ++t) {
        const float normal[3] = {0, 0, 0};
        bytes.append(reinterpret_cast<const char*>(normal), 12);
        bytes.append(reinterpret_cast<const char*>(v[t]), 36);
        bytes.append(2, '\0');
    }
    return bytes;
}

void expectFailure(const std::string& file, const std::string& fragment) {
    try {
        inspectStl(file);
        FAIL() << file << " was accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
}

TEST(StlFile, AsciiCube) {
    const pibm::StlInfo info = inspectStl(write("stl_ascii_cube.stl", cubeAscii()));
    EXPECT_FALSE(info.binary);
    EXPECT_EQ(info.triangles, 12);
    EXPECT_NEAR(info.area, 6.0, 1e-12);
    for (int a = 0; a < 3; ++a) {
        EXPECT_EQ(info.lower[a], 0.0);
        EXPECT_EQ(info.upper[a], 1.0);
    }
    EXPECT_EQ(info.largestExtent(), 1.0);
}

TEST(StlFile, BinaryCube) {
    const pibm::StlInfo info = inspectStl(write("stl_binary_cube.stl", binaryCube(12, 12)));
    EXPECT_TRUE(info.binary);
    EXPECT_EQ(info.triangles, 12);
    EXPECT_NEAR(info.area, 6.0, 1e-6);
    // And Palabos' reader, behind the check, gives the same area (scaled by 2: 24).
    EXPECT_NEAR(pibm::totalArea(pibm::stlSurface("stl_binary_cube.stl", 2.0, {0.5, 0.5, 0.5}, 0.5)), 24.0,
                1e-5);
}

TEST(StlFile, BadFiles) {
    expectFailure("stl_does_not_exist.stl", "cannot be opened");
    expectFailure(write("stl_empty.stl", ""), "is empty");
    expectFailure(write("stl_text.stl", "hello world\n"), "expected 'solid'");
    expectFailure(write("stl_binary_truncated.stl", binaryCube(12, 5)), "12 triangles announced");
    const std::string ascii = cubeAscii();
    expectFailure(write("stl_ascii_truncated.stl", ascii.substr(0, ascii.size() / 2)), "truncated");
    std::string badNumber = ascii;
    badNumber.replace(badNumber.find("vertex 0 1 0"), 12, "vertex 0 x 0");
    expectFailure(write("stl_ascii_bad_number.stl", badNumber), "line 5: expected 'vertex x y z'");
    std::string nan = binaryCube(12, 12);
    const float notANumber = std::numeric_limits<float>::quiet_NaN();
    std::memcpy(&nan[84 + 50 * 3 + 12 + 4], &notANumber, 4);  // triangle 3, vertex 0, y
    expectFailure(write("stl_binary_nan.stl", nan), "not finite");
    expectFailure(write("stl_degenerate.stl",
                        "solid flat\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n"
                        "   vertex 1 1 1\n   vertex 2 2 2\n  endloop\n endfacet\nendsolid\n"),
                  "no triangle of positive area");
    // The sampling refuses the same files with the path in the message.
    try {
        pibm::stlSurface("stl_text.stl", 1.0, {0.0, 0.0, 0.0}, 1.0);
        FAIL() << "stlSurface accepted a text file";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("STL file stl_text.stl"), std::string::npos) << e.what();
    }
}

}  // namespace
