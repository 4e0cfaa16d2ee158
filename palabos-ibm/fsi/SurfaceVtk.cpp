// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/fsi/SurfaceVtk.h"

#include <fstream>
#include <stdexcept>

namespace pibm {

void writeSurfaceVtk(const std::string& path, const Eigen::Matrix3Xd& points, int ni, int nj, double time) {
    if (points.cols() != static_cast<long>(ni) * nj)
        throw std::invalid_argument("writeSurfaceVtk: " + std::to_string(points.cols()) + " points for a " +
                                    std::to_string(ni) + " x " + std::to_string(nj) + " grid");
    std::ofstream out(path);
    out.precision(9);
    out << "# vtk DataFile Version 3.0\nflexible structure\nASCII\nDATASET STRUCTURED_GRID\n";
    out << "FIELD FieldData 1\nTIME 1 1 double\n" << time << "\n";
    out << "DIMENSIONS " << ni << ' ' << nj << " 1\nPOINTS " << points.cols() << " double\n";
    for (long k = 0; k < points.cols(); ++k)
        out << points(0, k) << ' ' << points(1, k) << ' ' << points(2, k) << '\n';
    if (!out) throw std::runtime_error("cannot write " + path);
}

}  // namespace pibm
