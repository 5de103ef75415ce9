#pragma once
// Editing HDF5 files by hand, for the tests that make bad files out of good ones: remove a link,
// replace a dataset or a parameter with a wrong one.
#include "io/Hdf5Handles.hpp"

#include <string>
#include <vector>

namespace hdf5edit {

/// Opens an existing file for modification.
inline jamscope::hdf5::File openForEditing(const std::string& path) {
    return jamscope::hdf5::File(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), "open " + path);
}

inline void removeLink(const std::string& path, const std::string& name) {
    const jamscope::hdf5::File f = openForEditing(path);
    jamscope::hdf5::check(H5Ldelete(f, name.c_str(), H5P_DEFAULT), "delete " + name);
}

template <class T>
void replaceDataset(const std::string& path, const std::string& name, const std::vector<T>& v,
                    const std::vector<hsize_t>& dims) {
    removeLink(path, name);
    const jamscope::hdf5::File f = openForEditing(path);
    jamscope::hdf5::writeDataset<T>(f, name, v.data(), dims);
}

/// Replaces the attribute name of the group "parameters" by one holding value.
template <class T>
void replaceParameter(const std::string& path, const std::string& name, const T& value) {
    using namespace jamscope;
    const hdf5::File f = openForEditing(path);
    const hdf5::Group g = hdf5::openGroup(f, "parameters");
    hdf5::check(H5Adelete(g, name.c_str()), "delete " + name);
    if constexpr (std::is_same_v<T, std::string>)
        hdf5::writeStringAttribute(g, name, value);
    else
        hdf5::writeScalarAttribute<T>(g, name, value);
}

} // namespace hdf5edit
