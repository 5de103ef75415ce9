#pragma once
// Internal: the pieces every Jamscope H5MD file shares (packings in H5mdFile.cpp, trajectories in
// TrajectoryFile.cpp): the /h5md header, building the file in memory and taking its bytes, and the
// checks with which a reader reports the file and the missing or bad item. Include only from .cpp
// files: it pulls in hdf5.h (io/Hdf5Handles.hpp).
#include "Error.hpp"
#include "Real.hpp"
#include "io/Hdf5Handles.hpp"
#include "packing/Packing.hpp"

#include <filesystem>
#include <string>
#include <type_traits>
#include <vector>

namespace jamscope::h5md {

inline constexpr const char* kParticles = "particles/all";
inline constexpr const char* kParameters = "parameters";

[[noreturn]] inline void bad(const std::string& path, const std::string& why) {
    throw BadInput("'" + path + "': " + why);
}

// ---- writing ---------------------------------------------------------------------------------

/// An empty HDF5 file in memory (the core driver without backing store, growing by increment
/// bytes). Files are built in memory and their bytes written by writeFileAtomically: HDF5 1.10
/// cannot recover from a failed write (a file whose H5Fclose fails on a full disk stays registered
/// half-destroyed and crashes the process at exit; fixed only in HDF5 1.14.1, HDFGroup/hdf5#2291),
/// so HDF5 must never see a write fail.
inline hdf5::File createInMemory(const std::string& label, std::size_t increment = 1 << 16) {
    using namespace hdf5;
    const PropertyList fapl(H5Pcreate(H5P_FILE_ACCESS), "cannot create file access properties");
    check(H5Pset_fapl_core(fapl, increment, 0), "cannot select the in-memory driver");
    // The default (earliest) file format on purpose: with the 1.8 format, which checksums its
    // metadata, HDF5 1.10.8's H5Fget_file_image returns a superblock whose checksum is wrong (it
    // clears the write-access flag without updating the checksum), an unreadable file.
    return File(H5Fcreate(label.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl),
                "cannot create the HDF5 file");
}

/// The /h5md group: version = [1, 1], author/name (the user), creator/name = "Jamscope" and
/// creator/version. Defined in H5mdFile.cpp, which knows the version.
void writeHeader(hid_t file);

/// Flushes the in-memory file, returns its bytes and closes it.
inline std::string takeImage(hdf5::File& f) {
    using namespace hdf5;
    check(H5Fflush(f, H5F_SCOPE_GLOBAL), "cannot flush the HDF5 file");
    const ssize_t size = H5Fget_file_image(f, nullptr, 0);
    if (size <= 0)
        fail("cannot get the HDF5 file image");
    std::string image(static_cast<std::size_t>(size), '\0');
    if (H5Fget_file_image(f, image.data(), image.size()) != size)
        fail("cannot get the HDF5 file image");
    f.close("cannot close the HDF5 file");
    return image;
}

/// The packing's parameters as attributes of group, in the order every Jamscope file writes them
/// (packings and the source packings of landscapes; docs/formats.md).
template <class Real>
void writePackingParameters(hid_t group, const Packing<Real>& p) {
    using namespace hdf5;
    writeScalarAttribute<Real>(group, "alpha", p.alpha);
    writeScalarAttribute<Real>(group, "eta", p.eta);
    writeScalarAttribute<Real>(group, "mean_diameter", p.meanDiameter);
    writeScalarAttribute<Real>(group, "gamma", p.box.gamma);
    writeScalarAttribute<Real>(group, "Lx", p.box.Lx);
    writeScalarAttribute<Real>(group, "Ly", p.box.Ly);
    writeScalarAttribute<std::uint64_t>(group, "seed", p.seed);
    writeStringAttribute(group, "precision", toString(precisionOf<Real>()));
}

// ---- reading ---------------------------------------------------------------------------------

/// An open file together with its name, so every check can say which file is wrong.
struct Source {
    std::string path;
    hdf5::File file;
};

inline Source openSource(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::exists(path, ec))
        bad(path, "no such file");
    if (fs::is_directory(path, ec))
        bad(path, "is a directory, not an HDF5 file");
    const htri_t isHdf5 = H5Fis_hdf5(path.c_str());
    if (isHdf5 < 0)
        bad(path, "cannot be opened (" + hdf5::lastErrorDetail() + ")");
    if (isHdf5 == 0)
        bad(path, "not an HDF5 file (no HDF5 signature)");
    const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (id < 0)
        bad(path, "corrupt or truncated HDF5 file (" + hdf5::lastErrorDetail() + ")");
    return {path, hdf5::File(id, "H5Fopen")};
}

/// kind ("packing", "trajectory") says what the file should have been.
inline void requireGroup(const Source& s, const std::string& name, const std::string& kind) {
    if (!hdf5::exists(s.file, name))
        bad(s.path, "not a Jamscope H5MD " + kind + ": missing group '" + name + "'");
    if (hdf5::objectType(s.file, name) != H5O_TYPE_GROUP)
        bad(s.path, "'" + name + "' should be a group");
}

inline hdf5::Attribute requireAttribute(const Source& s, const std::string& object,
                                        const std::string& name) {
    const hdf5::Group g = hdf5::openGroup(s.file, object);
    if (!hdf5::hasAttribute(g, name))
        bad(s.path, "missing attribute '" + object + "/" + name + "'");
    return hdf5::openAttribute(g, name);
}

/// A numeric attribute with exactly count elements (count 1 accepts a scalar or a 1-element array).
template <class T>
std::vector<T> numericAttribute(const Source& s, const std::string& object, const std::string& name,
                                std::size_t count, bool integral) {
    const hdf5::Attribute a = requireAttribute(s, object, name);
    const H5T_class_t c = hdf5::typeClass(a, true);
    const std::string full = object + "/" + name;
    if (c != H5T_INTEGER && (integral || c != H5T_FLOAT))
        bad(s.path, "attribute '" + full + "' should be " + (integral ? "an integer" : "a number"));
    const auto shape = hdf5::attributeShape(a);
    if (hdf5::elementCount(shape) != count || shape.size() > 1)
        bad(s.path, "attribute '" + full + "' has shape " + hdf5::shapeString(shape) +
                        ", expected " + (count == 1 ? "a scalar" : std::to_string(count)));
    if constexpr (std::is_unsigned_v<T>) {
        // HDF5 converts a negative value to an unsigned type as 0 (a seed of -5 became 0): read
        // signed values as such and refuse the negative ones.
        const hdf5::Datatype type(H5Aget_type(a), "cannot get the type of '" + full + "'");
        if (H5Tget_sign(type) == H5T_SGN_2)
            for (long long v : hdf5::readAttribute<long long>(a, full))
                if (v < 0)
                    bad(s.path, "attribute '" + full + "' is " + std::to_string(v) +
                                    ", expected a non-negative integer");
    }
    return hdf5::readAttribute<T>(a, full);
}

inline std::vector<std::string> stringAttribute(const Source& s, const std::string& object,
                                                const std::string& name) {
    const hdf5::Attribute a = requireAttribute(s, object, name);
    if (hdf5::typeClass(a, true) != H5T_STRING)
        bad(s.path, "attribute '" + object + "/" + name + "' should be a string");
    return hdf5::readStringAttribute(a, object + "/" + name);
}

/// A string attribute holding exactly one string.
inline std::string singleString(const Source& s, const std::string& object,
                                const std::string& name) {
    const auto values = stringAttribute(s, object, name);
    if (values.size() != 1)
        bad(s.path, "attribute '" + object + "/" + name + "' should be a single string");
    return values[0];
}

inline void checkHeader(const Source& s, const std::string& kind) {
    requireGroup(s, "h5md", kind);
    const auto version = numericAttribute<int>(s, "h5md", "version", 2, true);
    if (version[0] != 1)
        bad(s.path, "H5MD version " + std::to_string(version[0]) + "." +
                        std::to_string(version[1]) + " is not supported (need 1.x)");
}

inline Precision readPrecision(const Source& s, const std::string& kind) {
    requireGroup(s, kParameters, kind);
    const auto names = stringAttribute(s, kParameters, "precision");
    if (names.size() != 1)
        bad(s.path, "attribute 'parameters/precision' should be a single string");
    try {
        return parsePrecision(names[0]);
    } catch (const BadInput& e) {
        bad(s.path, std::string("parameters/precision: ") + e.what());
    }
}

/// Runs f(source) with HDF5's printing off, turning HDF5 failures into BadInput for the file.
template <class F>
auto reading(const std::string& path, F&& f) {
    const hdf5::QuietErrors quiet;
    try {
        return f(openSource(path));
    } catch (const hdf5::Error& e) {
        bad(path, std::string("unreadable HDF5 content: ") + e.what());
    }
}

} // namespace jamscope::h5md
