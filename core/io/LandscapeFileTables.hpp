#pragma once
// Internal to the landscape file (io/LandscapeFile.hpp): the names every section shares and the
// dataset helpers of its sections (LandscapeFileGrid, LandscapeFileCells, LandscapeFileChanges,
// LandscapeFileFamilies, LandscapeFileLines). Writing: every non-empty dataset chunked in whole
// leading rows with a Fletcher-32 checksum. Reading: every dataset checked for its type class, its
// shape and that the file really stores its bytes before anything is allocated, so that a damaged
// or forged file is refused with the item named, never read as wrong numbers or a huge allocation.
// Include only from .cpp files: it pulls in hdf5.h (io/Hdf5Handles.hpp).
#include "io/H5mdCommon.hpp"
#include "packing/ContactNetwork.hpp"
#include <string>
#include <type_traits>
#include <vector>

namespace jamscope::landscapefile {

using h5md::bad;
using h5md::kParameters;
using h5md::Source;
using hdf5::Group;

inline constexpr const char* kKind = "landscape";
inline constexpr const char* kSource = "particles/source";
inline constexpr const char* kRoot = "landscape";
inline constexpr int kVersion = 1;

// ---- writing ---------------------------------------------------------------------------------

/// A dataset holding data (already in the memory layout of type): chunked in whole leading rows
/// of about 1 MiB with a Fletcher-32 checksum (a damaged file is reported, not read as wrong
/// numbers). An empty one is contiguous: there is nothing to checksum.
void writeChecked(hid_t parent, const std::string& name, hid_t type,
                  const std::vector<hsize_t>& dims, const void* data);

/// values as a dataset of shape dims (default: one-dimensional).
template <class T>
void put(hid_t parent, const std::string& name, const std::vector<T>& values,
         std::vector<hsize_t> dims = {}) {
    if (dims.empty())
        dims = {values.size()};
    writeChecked(parent, name, hdf5::nativeType<T>(), dims,
                 hdf5::zeroPadded(values.data(), values.size()).data());
}

/// A table of rows of `width` values each, given row after row: shape [rows][width].
template <class T>
void putRows(hid_t parent, const std::string& name, const std::vector<T>& flat, std::size_t width) {
    put(parent, name, flat, {flat.size() / width, width});
}

/// Fixed-length strings, the type H5MD asks for and every reader understands.
void putStrings(hid_t parent, const std::string& name, const std::vector<std::string>& values);

/// Pairs as [K][4] (int: i, j, n1, n2).
void putPairs(hid_t parent, const std::string& name, const std::vector<PairImage>& pairs);

/// Ragged lists of pairs as offsets [n + 1] and the concatenated pairs.
void putPairLists(hid_t parent, const std::string& offsetName, const std::string& name,
                  const std::vector<const std::vector<PairImage>*>& lists);

// ---- reading ---------------------------------------------------------------------------------

/// Opens a dataset after checking its type class, its shape and that the file really holds its
/// bytes, so that a damaged or forged file can never make the reader allocate more than the file
/// stores.
hdf5::Dataset requireDataset(const Source& s, const std::string& name,
                             const std::vector<hsize_t>& shape, H5T_class_t typeClass);

template <class T>
std::vector<T> get(const Source& s, const std::string& name, const std::vector<hsize_t>& shape) {
    const H5T_class_t kind = std::is_integral_v<T> ? H5T_INTEGER : H5T_FLOAT;
    return hdf5::readDataset<T>(requireDataset(s, name, shape, kind), name);
}

/// count fixed-length strings.
std::vector<std::string> getStrings(const Source& s, const std::string& name, hsize_t count);

/// A count read from the file (an offset's last entry, an axis count) as a size, refused when
/// negative.
hsize_t sizeOf(const Source& s, long long v, const std::string& what);

/// Checks that offsets start at 0, never decrease, and returns their last entry.
hsize_t checkOffsets(const Source& s, const std::vector<int>& offset, const std::string& name);

/// `lists` ragged lists of pairs of disks 0 <= i < j < n, each sorted (written by putPairLists).
std::vector<std::vector<PairImage>> getPairLists(const Source& s, const std::string& offsetName,
                                                 const std::string& name, hsize_t lists, int n);

/// The length of a one-dimensional table, from its named dataset.
hsize_t tableLength(const Source& s, const std::string& name);

/// The datasets of one group that form a table: each has `rows` leading entries of `width`
/// values (shape [rows], or [rows][width] for width > 1).
struct Table {
    const Source& s;
    std::string group; ///< with its trailing '/'
    hsize_t rows;

    template <class T>
    std::vector<T> get(const std::string& name, hsize_t width = 1) const {
        return landscapefile::get<T>(s, group + name,
                                     width == 1 ? std::vector<hsize_t>{rows}
                                                : std::vector<hsize_t>{rows, width});
    }
    std::vector<std::string> strings(const std::string& name) const {
        return getStrings(s, group + name, rows);
    }
};

/// The table of group (under /landscape) whose length is that of its dataset `lengthFrom`.
Table table(const Source& s, const std::string& group, const std::string& lengthFrom);

/// A family index (or kUnjammed) read from the file, checked.
void checkFamily(const Source& s, int f, int families, const std::string& where);

} // namespace jamscope::landscapefile
