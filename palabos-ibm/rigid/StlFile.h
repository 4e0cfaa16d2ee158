// SPDX-License-Identifier: AGPL-3.0-or-later
// Checks an STL file before Palabos' TriangleSet reads it: TriangleSet guards its reads with PLB_ASSERT
// only, so a missing, truncated or malformed file would crash it (or be read as garbage) instead of
// giving the user a message. inspectStl reads the file itself (ASCII or binary) and reports what it is.
#pragma once

#include <string>

#include "palabos-ibm/ibm/Marker.h"

namespace pibm {

struct StlInfo {
    bool binary = false;
    long triangles = 0;         // with a positive area
    double area = 0.0;          // in the file's units squared
    Vec3 lower{0.0, 0.0, 0.0};  // bounding box, the file's units
    Vec3 upper{0.0, 0.0, 0.0};
    Vec3 center() const;  // of the bounding box
    double largestExtent() const;
};

// Throws std::runtime_error saying what is wrong ("cannot be opened", "is empty", "binary STL truncated:
// 12 triangles announced, 3 present", "line 7: expected 'vertex x y z'", "a vertex is not finite",
// "has no triangle of positive area") when the file is not a valid surface.
StlInfo inspectStl(const std::string& path);

}  // namespace pibm
