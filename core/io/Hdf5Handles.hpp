#pragma once
// Thin RAII layer over the HDF5 C API, shared by every Jamscope HDF5 file (packings now;
// trajectories, events and landscapes later). Every identifier is owned by a move-only handle that
// closes it, every failed call becomes an hdf5::Error carrying HDF5's own innermost reason, and
// HDF5's automatic error printing is silenced while Jamscope works, so a bad file reaches the user
// as one clear message instead of a stack dump on stderr.
//
// Callers translate hdf5::Error into BadInput (reading: the file is wrong) or IoError (writing: the
// system failed) and add the file name. Include only from .cpp files: it pulls in hdf5.h, whose
// include directory is private to jamscope_core.
#include <hdf5.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace jamscope::hdf5 {

class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// The description of the innermost error on HDF5's error stack (the call where the failure was
/// detected, e.g. "truncated file: eof = ..."), or "" when the stack is empty. Clears the stack.
inline std::string lastErrorDetail() {
    std::string detail;
    auto visit = [](unsigned n, const H5E_error2_t* e, void* data) -> herr_t {
        if (n == 0 && e->desc)
            *static_cast<std::string*>(data) = e->desc;
        return 0;
    };
    H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, visit, &detail);
    H5Eclear2(H5E_DEFAULT);
    return detail;
}

[[noreturn]] inline void fail(const std::string& what) {
    const std::string detail = lastErrorDetail();
    throw Error(detail.empty() ? what : what + " (" + detail + ")");
}

inline herr_t check(herr_t status, const std::string& what) {
    if (status < 0)
        fail(what);
    return status;
}

/// Tells HDF5 not to shut itself down at exit; a no-op after the first call, and ineffective if
/// another HDF5 call came first, so every Jamscope entry point makes it (QuietErrors does). HDF5
/// 1.10 cannot free a file whose metadata is corrupt (closing it fails in the metadata cache, which
/// keeps it and its file descriptor, with no identifier left to close it by); its shutdown at exit
/// then loops and prints "HDF5: infinite loop closing library" and a line of interface codes after
/// Jamscope's own message. Nothing needs that shutdown: Jamscope builds every file it writes in
/// memory and closes every identifier itself (Handle), and the process is ending.
inline void skipLibraryShutdownAtExit() {
    static const herr_t once = H5dont_atexit();
    (void)once;
}

/// Turns off HDF5's automatic error printing for its lifetime and restores the previous handler
/// afterwards, so code around Jamscope that wants HDF5's diagnostics still gets them.
class QuietErrors {
public:
    QuietErrors() {
        skipLibraryShutdownAtExit();
        H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    }
    ~QuietErrors() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
    QuietErrors(const QuietErrors&) = delete;
    QuietErrors& operator=(const QuietErrors&) = delete;

private:
    H5E_auto2_t func_ = nullptr;
    void* data_ = nullptr;
};

/// Owns one HDF5 identifier and closes it with Close. Converts to hid_t for direct C API calls.
template <herr_t (*Close)(hid_t)>
class Handle {
public:
    Handle() = default;
    /// Takes ownership of id; a negative id (the C API's failure value) throws with what.
    Handle(hid_t id, const std::string& what) : id_(id) {
        if (id_ < 0)
            fail(what);
    }
    ~Handle() { reset(); }
    Handle(Handle&& o) noexcept : id_(std::exchange(o.id_, H5I_INVALID_HID)) {}
    Handle& operator=(Handle&& o) noexcept {
        if (this != &o) {
            reset();
            id_ = std::exchange(o.id_, H5I_INVALID_HID);
        }
        return *this;
    }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;

    hid_t get() const { return id_; }
    operator hid_t() const { return id_; }
    bool valid() const { return id_ >= 0; }

    /// Closes now and reports a failure: closing a file that was written is where HDF5 flushes, so
    /// a full disk may only show up here. The destructor, which cannot throw, ignores it.
    void close(const std::string& what) {
        if (id_ >= 0)
            check(Close(std::exchange(id_, H5I_INVALID_HID)), what);
    }

private:
    void reset() {
        if (id_ >= 0)
            Close(std::exchange(id_, H5I_INVALID_HID));
    }
    hid_t id_ = H5I_INVALID_HID;
};

using File = Handle<H5Fclose>;
using Group = Handle<H5Gclose>;
using Dataset = Handle<H5Dclose>;
using Attribute = Handle<H5Aclose>;
using Dataspace = Handle<H5Sclose>;
using Datatype = Handle<H5Tclose>;
using PropertyList = Handle<H5Pclose>;

/// The native (in-memory) HDF5 type of T. Reals are stored with the same type as in memory, so
/// double and x87 long double values round-trip bit for bit.
template <class T>
hid_t nativeType();
template <>
inline hid_t nativeType<double>() {
    return H5T_NATIVE_DOUBLE;
}
template <>
inline hid_t nativeType<long double>() {
    return H5T_NATIVE_LDOUBLE;
}
template <>
inline hid_t nativeType<int>() {
    return H5T_NATIVE_INT;
}
template <>
inline hid_t nativeType<std::uint64_t>() {
    return H5T_NATIVE_UINT64;
}
template <>
inline hid_t nativeType<long long>() {
    return H5T_NATIVE_LLONG;
}

// ---- structure -------------------------------------------------------------------------------

/// True if every component of the relative path (e.g. "particles/all/box") exists. Checked one
/// link at a time because H5Lexists fails, rather than returning false, on a missing parent.
inline bool exists(hid_t loc, const std::string& path) {
    std::string prefix;
    std::size_t start = 0;
    while (start <= path.size()) {
        const std::size_t end = std::min(path.find('/', start), path.size());
        prefix += (prefix.empty() ? "" : "/") + path.substr(start, end - start);
        const htri_t e = H5Lexists(loc, prefix.c_str(), H5P_DEFAULT);
        if (e <= 0) {
            H5Eclear2(H5E_DEFAULT);
            return false;
        }
        // A link may dangle (e.g. an external link to a missing file).
        const htri_t o = H5Oexists_by_name(loc, prefix.c_str(), H5P_DEFAULT);
        if (o <= 0) {
            H5Eclear2(H5E_DEFAULT);
            return false;
        }
        start = end + 1;
    }
    return true;
}

inline bool hasAttribute(hid_t obj, const std::string& name) {
    const htri_t e = H5Aexists(obj, name.c_str());
    if (e < 0)
        fail("cannot look up attribute '" + name + "'");
    return e > 0;
}

/// The type of object at path (H5O_TYPE_GROUP, H5O_TYPE_DATASET, ...).
inline H5O_type_t objectType(hid_t loc, const std::string& path) {
    H5O_info_t info;
    check(H5Oget_info_by_name(loc, path.c_str(), &info, H5P_DEFAULT),
          "cannot inspect '" + path + "'");
    return info.type;
}

/// Creation properties without modification times (HDF5 records them by default), so that the
/// same data always gives the same bytes: files can be compared and checksummed across runs.
inline PropertyList creationProperties(hid_t propertyClass) {
    PropertyList p(H5Pcreate(propertyClass), "cannot create object creation properties");
    check(H5Pset_obj_track_times(p, 0), "cannot turn off time tracking");
    return p;
}

inline Group createGroup(hid_t parent, const std::string& name) {
    const PropertyList gcpl = creationProperties(H5P_GROUP_CREATE);
    return Group(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, gcpl, H5P_DEFAULT),
                 "cannot create group '" + name + "'");
}

inline Group openGroup(hid_t parent, const std::string& name) {
    return Group(H5Gopen2(parent, name.c_str(), H5P_DEFAULT), "cannot open group '" + name + "'");
}

inline Dataset openDataset(hid_t parent, const std::string& name) {
    return Dataset(H5Dopen2(parent, name.c_str(), H5P_DEFAULT),
                   "cannot open dataset '" + name + "'");
}

inline Attribute openAttribute(hid_t obj, const std::string& name) {
    return Attribute(H5Aopen(obj, name.c_str(), H5P_DEFAULT),
                     "cannot open attribute '" + name + "'");
}

// ---- dataspaces and types --------------------------------------------------------------------

/// A simple dataspace; an empty dims gives a scalar one. maxDims (same rank, H5S_UNLIMITED allowed)
/// makes it extensible, as time-dependent H5MD elements need.
inline Dataspace makeSpace(const std::vector<hsize_t>& dims,
                           const std::vector<hsize_t>& maxDims = {}) {
    if (dims.empty())
        return Dataspace(H5Screate(H5S_SCALAR), "cannot create a scalar dataspace");
    return Dataspace(H5Screate_simple(static_cast<int>(dims.size()), dims.data(),
                                      maxDims.empty() ? nullptr : maxDims.data()),
                     "cannot create a dataspace");
}

/// The current extent; {} for a scalar dataspace.
inline std::vector<hsize_t> extent(hid_t space) {
    const int rank = H5Sget_simple_extent_ndims(space);
    if (rank < 0)
        fail("cannot read a dataspace");
    std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
    if (rank > 0)
        check(H5Sget_simple_extent_dims(space, dims.data(), nullptr), "cannot read a dataspace");
    return dims;
}

inline std::vector<hsize_t> datasetShape(hid_t dataset) {
    return extent(Dataspace(H5Dget_space(dataset), "cannot get a dataset's dataspace"));
}

inline std::vector<hsize_t> attributeShape(hid_t attribute) {
    return extent(Dataspace(H5Aget_space(attribute), "cannot get an attribute's dataspace"));
}

inline std::string shapeString(const std::vector<hsize_t>& dims) {
    if (dims.empty())
        return "scalar";
    std::string s;
    for (std::size_t i = 0; i < dims.size(); ++i)
        s += (i ? " x " : "") + std::to_string(dims[i]);
    return s;
}

/// A fixed-length, null-terminated ASCII string type of the given size (at least 1). Fixed-length
/// strings are what the H5MD specification asks for and what every reader understands.
inline Datatype fixedStringType(std::size_t size) {
    Datatype t(H5Tcopy(H5T_C_S1), "cannot create a string type");
    check(H5Tset_size(t, size > 0 ? size : 1), "cannot size a string type");
    check(H5Tset_strpad(t, H5T_STR_NULLTERM), "cannot set string padding");
    check(H5Tset_cset(t, H5T_CSET_ASCII), "cannot set string character set");
    return t;
}

inline H5T_class_t typeClass(hid_t typed, bool isAttribute) {
    Datatype t(isAttribute ? H5Aget_type(typed) : H5Dget_type(typed), "cannot get a type");
    const H5T_class_t c = H5Tget_class(t);
    if (c == H5T_NO_CLASS)
        fail("cannot classify a type");
    return c;
}

/// Number of elements of a shape (1 for scalar).
inline hsize_t elementCount(const std::vector<hsize_t>& dims) {
    hsize_t n = 1;
    for (hsize_t d : dims)
        n *= d;
    return n;
}

// ---- writing ---------------------------------------------------------------------------------

/// A copy of n values whose bytes outside the value bits are zero. An x87 long double fills 16
/// bytes but only 10 hold the value, and HDF5 stores all 16: without this a file would contain
/// whatever memory held there, different bytes on every run and a leak of process memory.
template <class T>
std::vector<T> zeroPadded(const T* data, std::size_t n) {
    std::vector<T> out(n);
    if (n == 0)
        return out;
    auto* o = reinterpret_cast<unsigned char*>(out.data());
    const auto* in = reinterpret_cast<const unsigned char*>(data);
    std::memset(o, 0, n * sizeof(T));
    std::size_t first = 0, end = sizeof(T);
    const hid_t t = nativeType<T>();
    const int offset = H5Tget_offset(t);
    const std::size_t precision = H5Tget_precision(t);
    // H5T offsets count bits from the least significant end, i.e. from byte 0 on little-endian.
    if (H5Tget_order(t) == H5T_ORDER_LE && offset >= 0 && precision > 0) {
        first = static_cast<std::size_t>(offset) / 8;
        end = std::min(sizeof(T), (static_cast<std::size_t>(offset) + precision + 7) / 8);
    }
    for (std::size_t i = 0; i < n; ++i)
        std::memcpy(o + i * sizeof(T) + first, in + i * sizeof(T) + first, end - first);
    return out;
}

template <class T>
void writeAttribute(hid_t obj, const std::string& name, const std::vector<T>& values,
                    std::vector<hsize_t> dims = {}) {
    if (dims.empty())
        dims = {values.size()};
    const Dataspace space = makeSpace(dims);
    const Attribute a(
        H5Acreate2(obj, name.c_str(), nativeType<T>(), space, H5P_DEFAULT, H5P_DEFAULT),
        "cannot create attribute '" + name + "'");
    check(H5Awrite(a, nativeType<T>(), zeroPadded(values.data(), values.size()).data()),
          "cannot write attribute '" + name + "'");
}

template <class T>
void writeScalarAttribute(hid_t obj, const std::string& name, const T& value) {
    const Dataspace space = makeSpace({});
    const Attribute a(
        H5Acreate2(obj, name.c_str(), nativeType<T>(), space, H5P_DEFAULT, H5P_DEFAULT),
        "cannot create attribute '" + name + "'");
    check(H5Awrite(a, nativeType<T>(), zeroPadded(&value, 1).data()),
          "cannot write attribute '" + name + "'");
}

inline void writeStringAttribute(hid_t obj, const std::string& name, const std::string& value) {
    const Datatype t = fixedStringType(value.size() + 1);
    const Dataspace space = makeSpace({});
    const Attribute a(H5Acreate2(obj, name.c_str(), t, space, H5P_DEFAULT, H5P_DEFAULT),
                      "cannot create attribute '" + name + "'");
    check(H5Awrite(a, t, value.c_str()), "cannot write attribute '" + name + "'");
}

/// A 1-D array of fixed-length strings (e.g. H5MD's box/boundary).
inline void writeStringArrayAttribute(hid_t obj, const std::string& name,
                                      const std::vector<std::string>& values) {
    std::size_t width = 1;
    for (const auto& v : values)
        width = std::max(width, v.size() + 1);
    std::vector<char> buffer(width * values.size(), '\0');
    for (std::size_t i = 0; i < values.size(); ++i)
        values[i].copy(buffer.data() + i * width, values[i].size());
    const Datatype t = fixedStringType(width);
    const Dataspace space = makeSpace({values.size()});
    const Attribute a(H5Acreate2(obj, name.c_str(), t, space, H5P_DEFAULT, H5P_DEFAULT),
                      "cannot create attribute '" + name + "'");
    check(H5Awrite(a, t, buffer.data()), "cannot write attribute '" + name + "'");
}

/// A contiguous dataset of the given shape, stored with T's native type.
template <class T>
Dataset writeDataset(hid_t parent, const std::string& name, const T* data,
                     const std::vector<hsize_t>& dims) {
    const Dataspace space = makeSpace(dims);
    const PropertyList dcpl = creationProperties(H5P_DATASET_CREATE);
    Dataset d(
        H5Dcreate2(parent, name.c_str(), nativeType<T>(), space, H5P_DEFAULT, dcpl, H5P_DEFAULT),
        "cannot create dataset '" + name + "'");
    check(H5Dwrite(d, nativeType<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT,
                   zeroPadded(data, elementCount(dims)).data()),
          "cannot write dataset '" + name + "'");
    return d;
}

// ---- reading ---------------------------------------------------------------------------------

/// How many times smaller than its values a filtered (compressed) dataset may be stored. Jamscope
/// writes no compression; other tools' deflate reaches a few hundred on constant data.
inline constexpr hsize_t kMaxCompression = 1024;

/// Number of elements of a shape whose bytes (each of size bytes) fit in limit; throws Error
/// naming the dataset otherwise. Computed without overflow, so a forged extent of 2^64 is caught.
inline hsize_t boundedElements(const std::vector<hsize_t>& dims, std::size_t size, hsize_t limit,
                               const std::string& name, const std::string& what) {
    hsize_t n = 1;
    for (hsize_t d : dims) {
        if (d != 0 && n > limit / d)
            throw Error("'" + name + "' has shape " + shapeString(dims) + ", more than " + what);
        n *= d;
    }
    if (size != 0 && n > limit / size)
        throw Error("'" + name + "' has shape " + shapeString(dims) + ", more than " + what);
    return n;
}

/// The size of the file that holds object.
inline hsize_t fileSize(hid_t object) {
    const Handle<H5Fclose> file(H5Iget_file_id(object), "cannot find the file of an object");
    hsize_t size = 0;
    check(H5Fget_filesize(file, &size), "cannot get the size of the file");
    return size;
}

/// Checks, before anything is allocated for them, that the file really holds the values of the
/// dataset's shape: a forged shape (an 11 kB file claiming 1e9 disks) is refused instead of making
/// the reader allocate gigabytes. Unfiltered values must all be stored, in the file itself;
/// filtered ones may be up to kMaxCompression times smaller.
inline hsize_t requireStored(hid_t dataset, const std::string& name) {
    const Datatype type(H5Dget_type(dataset), "cannot get the type of '" + name + "'");
    const PropertyList dcpl(H5Dget_create_plist(dataset),
                            "cannot get the creation properties of '" + name + "'");
    const int external = H5Pget_external_count(dcpl);
    if (external != 0)
        throw Error("'" + name + "' is stored in external files, which Jamscope does not read");
    const int filters = H5Pget_nfilters(dcpl);
    if (filters < 0)
        fail("cannot get the filters of '" + name + "'");
    const hsize_t file = fileSize(dataset);
    const hsize_t stored = std::min<hsize_t>(H5Dget_storage_size(dataset), file);
    const bool compressed = filters > 0 && H5Pget_layout(dcpl) == H5D_CHUNKED;
    const hsize_t limit = compressed ? stored * kMaxCompression : stored;
    return boundedElements(datasetShape(dataset), H5Tget_size(type), limit, name,
                           "the " + std::to_string(stored) + " bytes the file stores for it");
}

/// Reads a whole numeric dataset, converting to T. The caller checks the shape first; the values
/// must be in the file (requireStored).
template <class T>
std::vector<T> readDataset(hid_t dataset, const std::string& name) {
    std::vector<T> values(requireStored(dataset, name));
    if (!values.empty())
        check(H5Dread(dataset, nativeType<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
              "cannot read dataset '" + name + "'");
    return values;
}

/// Number of elements of an attribute, checked like requireStored: an attribute's values are in
/// the file's object headers, so all of them fit in the file.
inline hsize_t attributeElements(hid_t attribute, const std::string& name) {
    const Datatype type(H5Aget_type(attribute), "cannot get the type of '" + name + "'");
    return boundedElements(attributeShape(attribute), H5Tget_size(type), fileSize(attribute), name,
                           "the file holds");
}

/// Reads a whole numeric attribute, converting to T.
template <class T>
std::vector<T> readAttribute(hid_t attribute, const std::string& name) {
    std::vector<T> values(attributeElements(attribute, name));
    if (!values.empty())
        check(H5Aread(attribute, nativeType<T>(), values.data()),
              "cannot read attribute '" + name + "'");
    return values;
}

/// Reads n strings of fileType, fixed- or variable-length (other tools write either), through
/// read(memoryType, buffer) (H5Aread or H5Dread); space is the object's dataspace, for releasing
/// variable-length strings; what names the object in messages ("attribute 'x'").
template <class Read>
std::vector<std::string> readStrings(hid_t fileType, hid_t space, std::size_t n,
                                     const std::string& what, Read read) {
    std::vector<std::string> out;
    out.reserve(n);
    const htri_t variable = H5Tis_variable_str(fileType);
    if (variable < 0)
        fail("cannot inspect the string type of " + what);
    if (variable > 0) {
        Datatype memType(H5Tcopy(H5T_C_S1), "cannot create a string type");
        check(H5Tset_size(memType, H5T_VARIABLE), "cannot create a string type");
        std::vector<char*> ptrs(n, nullptr);
        check(read(memType, ptrs.data()), "cannot read " + what);
        for (char* p : ptrs)
            out.emplace_back(p ? p : "");
        H5Dvlen_reclaim(memType, space, H5P_DEFAULT, ptrs.data());
        return out;
    }
    const std::size_t width = H5Tget_size(fileType);
    if (width == 0)
        fail("cannot size the string type of " + what);
    const Datatype memType = fixedStringType(width);
    std::vector<char> buffer(width * n, '\0');
    check(read(memType, buffer.data()), "cannot read " + what);
    for (std::size_t i = 0; i < n; ++i) {
        const char* s = buffer.data() + i * width;
        std::size_t len = 0;
        while (len < width && s[len] != '\0')
            ++len;
        // Space-padded strings (Fortran style) carry trailing blanks that are not part of the
        // value.
        while (len > 0 && s[len - 1] == ' ')
            --len;
        out.emplace_back(s, len);
    }
    return out;
}

/// Reads a string attribute (scalar or 1-D) into one string per element.
inline std::vector<std::string> readStringAttribute(hid_t attribute, const std::string& name) {
    const Datatype fileType(H5Aget_type(attribute), "cannot get the type of '" + name + "'");
    if (H5Tget_class(fileType) != H5T_STRING)
        throw Error("attribute '" + name + "' is not a string");
    const std::size_t n = attributeElements(attribute, name);
    const Dataspace space(H5Aget_space(attribute), "cannot get a dataspace");
    return readStrings(
        fileType, space, n, "attribute '" + name + "'",
        [&](hid_t memType, void* buffer) { return H5Aread(attribute, memType, buffer); });
}

} // namespace jamscope::hdf5
