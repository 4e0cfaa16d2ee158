// SPDX-License-Identifier: AGPL-3.0-or-later
// Markers on an STL surface, read by Palabos' TriangleSet (its own unit: it needs Palabos' headers).
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "palabos-ibm/fluid/Palabos.h"
#include "palabos-ibm/rigid/StlFile.h"
#include "palabos-ibm/rigid/SurfaceSampling.h"

namespace pibm {
namespace {

double norm(const Vec3& v) {
    return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

Vec3 cross(const Vec3& a, const Vec3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

}  // namespace

std::vector<SurfacePoint> stlSurface(const std::string& file, double scale, const Vec3& origin,
                                     double spacing) {
    try {
        inspectStl(file);  // TriangleSet itself would crash on a bad file
    } catch (const std::runtime_error& e) {
        throw std::runtime_error("STL file " + file + " " + e.what());
    }
    plb::TriangleSet<double> set(file, plb::DBL);
    std::vector<SurfacePoint> out;
    for (const auto& tri : set.getTriangles()) {
        Vec3 p[3];
        for (int v = 0; v < 3; ++v)
            for (int c = 0; c < 3; ++c) p[v][c] = (tri[v][c] - origin[c]) * scale;
        const Vec3 e1{p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
        const Vec3 e2{p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
        const Vec3 e3{p[2][0] - p[1][0], p[2][1] - p[1][1], p[2][2] - p[1][2]};
        const double area = 0.5 * norm(cross(e1, e2));
        if (area <= 0.0) continue;
        const long m = std::max(
            1L, static_cast<long>(std::ceil(std::max({norm(e1), norm(e2), norm(e3)}) / spacing - 1e-9)));
        const double sub = area / static_cast<double>(m * m);
        auto at = [&](double u, double v) {
            return Vec3{p[0][0] + u * e1[0] + v * e2[0], p[0][1] + u * e1[1] + v * e2[1],
                        p[0][2] + u * e1[2] + v * e2[2]};
        };
        for (long i = 0; i < m; ++i)
            for (long j = 0; i + j < m; ++j) {
                out.push_back({at((i + 1.0 / 3.0) / m, (j + 1.0 / 3.0) / m), sub});
                if (i + j < m - 1) out.push_back({at((i + 2.0 / 3.0) / m, (j + 2.0 / 3.0) / m), sub});
            }
    }
    return out;
}

}  // namespace pibm
