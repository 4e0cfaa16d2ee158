// SPDX-License-Identifier: AGPL-3.0-or-later
// A structured Lagrangian surface (ni x nj points, i fastest, 3 x N) as a legacy VTK STRUCTURED_GRID file
// (ASCII), with the time as a FIELD; ParaView groups flag_<step>.vtk files into a series. Call on one rank.
#pragma once

#include <Eigen/Core>
#include <string>

namespace pibm {

// Throws std::runtime_error naming the path when it cannot be written.
void writeSurfaceVtk(const std::string& path, const Eigen::Matrix3Xd& points, int ni, int nj, double time);

}  // namespace pibm
