// SPDX-License-Identifier: AGPL-3.0-or-later
// Serial reading of HDF5 files (those of FieldWriter, for instance) on the calling rank, for tests and
// tools. Every function opens and closes the file itself and throws std::runtime_error naming the file
// and the object on failure.
#pragma once

#include <string>
#include <vector>

namespace pibm {

// All values of a numeric dataset, converted to double, in HDF5's row-major order. dims, if given,
// receives the dataset's shape (slowest index first: [nz][ny][nx] for FieldWriter's scalar fields).
std::vector<double> readHdf5Dataset(const std::string& file, const std::string& dataset,
                                    std::vector<unsigned long long>* dims = nullptr);

// Paths of every dataset in the file ("density", "group/velocity"), in the file's name order.
std::vector<std::string> listHdf5Datasets(const std::string& file);

// A numeric attribute holding one value, converted to double; objectPath "/" is the root group.
double readHdf5Attribute(const std::string& file, const std::string& objectPath,
                         const std::string& attribute);

}  // namespace pibm
