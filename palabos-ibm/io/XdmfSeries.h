// SPDX-License-Identifier: AGPL-3.0-or-later
// The XDMF (version 2) text of a temporal collection of uniform grids whose attributes live in HDF5
// files: what FieldWriter rewrites after every output so that ParaView can open the series at any time.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "palabos-ibm/io/Json.h"

namespace pibm {

struct XdmfAttribute {
    std::string name;    // dataset name in the step's HDF5 file, also the name shown in ParaView
    int components = 1;  // 1: Scalar, shape [nz][ny][nx]; 3: Vector, shape [nz][ny][nx][3]
};

struct XdmfStep {
    long iteration = 0;
    double time = 0.0;
    std::string h5File;                     // relative to the .xmf file
    std::array<long, 3> size{};             // nx, ny, nz (points)
    std::array<double, 3> origin{};         // physical position of point (0, 0, 0): x, y, z
    double dx = 1.0;                        // spacing, the same along x, y and z
    std::vector<XdmfAttribute> attributes;  // in dataset order
};

// One <Grid GridType="Uniform"> per step with a 3DCoRectMesh topology (Dimensions "nz ny nx") and
// ORIGIN_DXDYDZ geometry (values in z, y, x order, as XDMF lists them for this mesh).
// The steps as JSON and back (checkpoints keep the series so far); fromJson throws std::runtime_error
// on a malformed list.
Json xdmfStepsToJson(const std::vector<XdmfStep>& steps);
std::vector<XdmfStep> xdmfStepsFromJson(const Json& json);

std::string xdmfTemporalCollection(const std::string& collectionName, const std::vector<XdmfStep>& steps);

}  // namespace pibm
