// SPDX-License-Identifier: AGPL-3.0-or-later
#include "palabos-ibm/io/Hdf5Reader.h"

#include <exception>
#include <stdexcept>

#include "palabos-ibm/io/Hdf5Handle.h"

namespace pibm {

namespace {

hdf5::File openReadOnly(const std::string& file) {
    return hdf5::File(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "open '" + file + "' for reading");
}

// Collects dataset paths below one group; recursion goes through nested H5Literate calls.
struct DatasetListing {
    std::string prefix;
    std::vector<std::string>* paths;
    std::exception_ptr error;
};

herr_t collectDatasets(hid_t group, const char* name, const H5L_info_t* info, void* data) {
    auto& listing = *static_cast<DatasetListing*>(data);
    try {
        if (info->type != H5L_TYPE_HARD) return 0;  // soft and external links may dangle: skip them
        const hdf5::Object object(H5Oopen(group, name, H5P_DEFAULT),
                                  std::string("open object '") + name + "'");
        const std::string path = listing.prefix + name;
        const H5I_type_t type = H5Iget_type(object.get());
        if (type == H5I_DATASET) {
            listing.paths->push_back(path);
        } else if (type == H5I_GROUP) {
            DatasetListing inner{path + "/", listing.paths, nullptr};
            const herr_t status =
                H5Literate(object.get(), H5_INDEX_NAME, H5_ITER_INC, nullptr, collectDatasets, &inner);
            if (inner.error) std::rethrow_exception(inner.error);
            hdf5::check(status, "list group '" + path + "'");
        }
        return 0;
    } catch (...) {
        listing.error = std::current_exception();  // exceptions must not cross HDF5's C frames
        return -1;
    }
}

}  // namespace

std::vector<double> readHdf5Dataset(const std::string& file, const std::string& dataset,
                                    std::vector<unsigned long long>* dims) {
    const hdf5::QuietErrors quiet;
    const std::string where = "'" + dataset + "' in '" + file + "'";
    const hdf5::File h5file = openReadOnly(file);
    const hdf5::Dataset h5dataset(H5Dopen2(h5file.get(), dataset.c_str(), H5P_DEFAULT),
                                  "open dataset " + where);
    const hdf5::Dataspace space(H5Dget_space(h5dataset.get()), "get the dataspace of " + where);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    if (rank < 0) throw std::runtime_error("HDF5: cannot get the rank of " + where);
    std::vector<hsize_t> shape(static_cast<std::size_t>(rank));
    hdf5::check(H5Sget_simple_extent_dims(space.get(), shape.data(), nullptr), "get the shape of " + where);

    std::size_t count = 1;
    for (const hsize_t extent : shape) count *= static_cast<std::size_t>(extent);
    std::vector<double> values(count);
    if (count > 0) {
        hdf5::check(H5Dread(h5dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
                    "read " + where);
    }
    if (dims) dims->assign(shape.begin(), shape.end());
    return values;
}

std::vector<std::string> listHdf5Datasets(const std::string& file) {
    const hdf5::QuietErrors quiet;
    const hdf5::File h5file = openReadOnly(file);
    std::vector<std::string> paths;
    DatasetListing listing{"", &paths, nullptr};
    const herr_t status =
        H5Literate(h5file.get(), H5_INDEX_NAME, H5_ITER_INC, nullptr, collectDatasets, &listing);
    if (listing.error) std::rethrow_exception(listing.error);
    hdf5::check(status, "list the datasets of '" + file + "'");
    return paths;
}

double readHdf5Attribute(const std::string& file, const std::string& objectPath,
                         const std::string& attribute) {
    const hdf5::QuietErrors quiet;
    const std::string where = "attribute '" + attribute + "' of '" + objectPath + "' in '" + file + "'";
    const hdf5::File h5file = openReadOnly(file);
    const hdf5::Attribute h5attribute(
        H5Aopen_by_name(h5file.get(), objectPath.c_str(), attribute.c_str(), H5P_DEFAULT, H5P_DEFAULT),
        "open " + where);
    const hdf5::Dataspace space(H5Aget_space(h5attribute.get()), "get the dataspace of " + where);
    const hssize_t points = H5Sget_simple_extent_npoints(space.get());
    if (points != 1)
        throw std::runtime_error("HDF5: " + where + " holds " + std::to_string(points) + " values, not 1");
    double value = 0.0;
    hdf5::check(H5Aread(h5attribute.get(), H5T_NATIVE_DOUBLE, &value), "read " + where);
    return value;
}

}  // namespace pibm
