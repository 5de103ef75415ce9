// Writes the HDF5 cases of the fuzz corpus (tests/fuzz/make-corpus.sh runs it): copies of a valid
// packing and a valid trajectory, each damaged in one way with the HDF5 C API, as a forged or
// broken file would be (wrong shapes and types, sizes the file does not hold, absurd values).
//
//   fuzz_make_corpus PACKING.h5 TRAJECTORY.h5 OUT_H5MD_FOLDER OUT_TRAJECTORY_FOLDER
#include <hdf5.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

void check(bool ok, const std::string& what) {
    if (!ok) {
        std::fprintf(stderr, "fuzz_make_corpus: %s failed\n", what.c_str());
        std::exit(1);
    }
}

/// Copies source to folder/name and runs edit on the copy, opened read-write.
void forge(const fs::path& source, const fs::path& folder, const std::string& name,
           const std::function<void(hid_t)>& edit) {
    const fs::path out = folder / (name + ".h5");
    fs::copy_file(source, out, fs::copy_options::overwrite_existing);
    const hid_t f = H5Fopen(out.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    check(f >= 0, "opening " + out.string());
    edit(f);
    check(H5Fclose(f) >= 0, "closing " + out.string());
}

void remove(hid_t f, const std::string& path) {
    check(H5Ldelete(f, path.c_str(), H5P_DEFAULT) >= 0, "deleting " + path);
}

/// Replaces the dataset at path by one of the given shape and type. With data, it is written;
/// without, it is left unallocated (late allocation), so that its shape claims values the file
/// does not hold.
void dataset(hid_t f, const std::string& path, const std::vector<hsize_t>& dims, hid_t type,
             const void* data = nullptr, hid_t dcpl = H5P_DEFAULT) {
    if (H5Lexists(f, path.c_str(), H5P_DEFAULT) > 0)
        remove(f, path);
    const hid_t space = dims.empty()
                            ? H5Screate(H5S_SCALAR)
                            : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
    const hid_t d = H5Dcreate2(f, path.c_str(), type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
    check(d >= 0, "creating " + path);
    if (data)
        check(H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) >= 0, "writing " + path);
    H5Dclose(d);
    H5Sclose(space);
}

/// Replaces the attribute name of the object at path by a scalar of the given type and value.
void attribute(hid_t f, const std::string& path, const std::string& name, hid_t type,
               const void* value, const std::vector<hsize_t>& dims = {}) {
    const hid_t o = H5Oopen(f, path.c_str(), H5P_DEFAULT);
    check(o >= 0, "opening " + path);
    if (H5Aexists(o, name.c_str()) > 0)
        H5Adelete(o, name.c_str());
    const hid_t space = dims.empty()
                            ? H5Screate(H5S_SCALAR)
                            : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
    const hid_t a = H5Acreate2(o, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
    check(a >= 0, "creating attribute " + path + "/" + name);
    check(H5Awrite(a, type, value) >= 0, "writing attribute " + path + "/" + name);
    H5Aclose(a);
    H5Sclose(space);
    H5Oclose(o);
}

void stringAttribute(hid_t f, const std::string& path, const std::string& name,
                     const std::string& value) {
    const hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, value.size() + 1);
    attribute(f, path, name, t, value.c_str());
    H5Tclose(t);
}

void real(hid_t f, const std::string& path, const std::string& name, double v) {
    attribute(f, path, name, H5T_NATIVE_DOUBLE, &v);
}

std::vector<hsize_t> extent(hid_t f, const std::string& path) {
    const hid_t d = H5Dopen2(f, path.c_str(), H5P_DEFAULT);
    check(d >= 0, "opening " + path);
    const hid_t s = H5Dget_space(d);
    std::vector<hsize_t> dims(static_cast<std::size_t>(H5Sget_simple_extent_ndims(s)));
    H5Sget_simple_extent_dims(s, dims.data(), nullptr);
    H5Sclose(s);
    H5Dclose(d);
    return dims;
}

/// Reads the double dataset at path (for edits that keep its shape).
std::vector<double> values(hid_t f, const std::string& path) {
    const hid_t d = H5Dopen2(f, path.c_str(), H5P_DEFAULT);
    check(d >= 0, "opening " + path);
    const hid_t s = H5Dget_space(d);
    std::vector<double> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(s)));
    check(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) >= 0,
          "reading " + path);
    H5Sclose(s);
    H5Dclose(d);
    return v;
}

void overwrite(hid_t f, const std::string& path, const std::vector<double>& v) {
    const hid_t d = H5Dopen2(f, path.c_str(), H5P_DEFAULT);
    check(d >= 0, "opening " + path);
    check(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) >= 0,
          "writing " + path);
    H5Dclose(d);
}

/// Creation properties of a chunked dataset (any extent, even one whose bytes overflow).
hid_t chunked(const std::vector<hsize_t>& chunk) {
    const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_chunk(dcpl, static_cast<int>(chunk.size()), chunk.data());
    return dcpl;
}

void packings(const fs::path& src, const fs::path& out) {
    const std::string all = "particles/all";
    const double nan = std::numeric_limits<double>::quiet_NaN();
    // Sizes the file does not hold: the 11 kB file claiming 1e8-1e9 disks.
    for (const hsize_t n : {hsize_t(4000000), hsize_t(1000000000), hsize_t(1) << 62})
        forge(src, out, "claims-" + std::to_string(n) + "-disks", [&](hid_t f) {
            dataset(f, all + "/position", {n, 2}, H5T_NATIVE_DOUBLE, nullptr, chunked({1, 2}));
            dataset(f, all + "/delta", {n}, H5T_NATIVE_DOUBLE, nullptr, chunked({1}));
            dataset(f, all + "/diameter", {n}, H5T_NATIVE_DOUBLE, nullptr, chunked({1}));
        });
    forge(src, out, "external-dev-zero", [&](hid_t f) {
        const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
        H5Pset_external(dcpl, "/dev/zero", 0, H5F_UNLIMITED);
        dataset(f, all + "/delta", {16}, H5T_NATIVE_DOUBLE, nullptr, dcpl);
        H5Pclose(dcpl);
    });
    // Wrong shapes and types.
    forge(src, out, "position-n-by-3", [&](hid_t f) {
        std::vector<double> v(16 * 3, 0.5);
        dataset(f, all + "/position", {16, 3}, H5T_NATIVE_DOUBLE, v.data());
    });
    forge(src, out, "position-scalar", [&](hid_t f) {
        const double v = 1;
        dataset(f, all + "/position", {}, H5T_NATIVE_DOUBLE, &v);
    });
    forge(src, out, "position-strings", [&](hid_t f) {
        const hid_t t = H5Tcopy(H5T_C_S1);
        H5Tset_size(t, 4);
        std::vector<char> v(16 * 2 * 4, 'x');
        dataset(f, all + "/position", {16, 2}, t, v.data());
        H5Tclose(t);
    });
    forge(src, out, "position-is-a-group", [&](hid_t f) {
        remove(f, all + "/position");
        H5Gclose(H5Gcreate2(f, (all + "/position").c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    });
    forge(src, out, "delta-wrong-n", [&](hid_t f) {
        std::vector<double> v(15, 0);
        dataset(f, all + "/delta", {15}, H5T_NATIVE_DOUBLE, v.data());
    });
    forge(src, out, "edges-3-by-3", [&](hid_t f) {
        std::vector<double> v(9, 1);
        dataset(f, all + "/box/edges", {3, 3}, H5T_NATIVE_DOUBLE, v.data());
    });
    forge(src, out, "missing-parameters", [&](hid_t f) { remove(f, "parameters"); });
    forge(src, out, "missing-position", [&](hid_t f) { remove(f, all + "/position"); });
    // Values.
    forge(src, out, "seed-minus-5", [&](hid_t f) {
        const long long v = -5;
        attribute(f, "parameters", "seed", H5T_NATIVE_LLONG, &v);
    });
    forge(src, out, "seed-minus-5-int8", [&](hid_t f) {
        const signed char v = -5;
        attribute(f, "parameters", "seed", H5T_NATIVE_SCHAR, &v);
    });
    forge(src, out, "seed-real", [&](hid_t f) { real(f, "parameters", "seed", 2.5); });
    forge(src, out, "alpha-string",
          [&](hid_t f) { stringAttribute(f, "parameters", "alpha", "two"); });
    forge(src, out, "alpha-nan", [&](hid_t f) { real(f, "parameters", "alpha", nan); });
    forge(src, out, "alpha-one", [&](hid_t f) { real(f, "parameters", "alpha", 1); });
    forge(src, out, "alpha-array-1000", [&](hid_t f) {
        std::vector<double> v(1000, 2);
        attribute(f, "parameters", "alpha", H5T_NATIVE_DOUBLE, v.data(), {1000});
    });
    forge(src, out, "version-2", [&](hid_t f) {
        const int v[2] = {2, 0};
        attribute(f, "h5md", "version", H5T_NATIVE_INT, v, {2});
    });
    forge(src, out, "dimension-3", [&](hid_t f) {
        const int v = 3;
        attribute(f, all + "/box", "dimension", H5T_NATIVE_INT, &v);
    });
    forge(src, out, "precision-quad",
          [&](hid_t f) { stringAttribute(f, "parameters", "precision", "quad"); });
    forge(src, out, "boundary-none",
          [&](hid_t f) { stringAttribute(f, all + "/box", "boundary", "none"); });
    // Boxes: edges kept consistent with Lx, Ly and gamma, so that only the value is wrong.
    auto box = [&](const std::string& name, double Lx, double Ly, double gamma) {
        forge(src, out, name, [&](hid_t f) {
            real(f, "parameters", "Lx", Lx);
            real(f, "parameters", "Ly", Ly);
            real(f, "parameters", "gamma", gamma);
            overwrite(f, all + "/box/edges", {Lx, 0, gamma * Lx, Ly});
        });
    };
    box("box-1e12", 1e12, 1e12, 0);
    box("box-1e300", 1e300, 1e300, 0);
    box("box-1e5", 1e5, 1e5, 0);
    box("box-negative", -4, 4, 0);
    box("tilt-1e10", 4, 4, 2.5e9);
    box("tilt-2.6e9", 1, 4, 2.6e9);
    box("tilt-2.6e11", 1, 4, 2.6e11);
    forge(src, out, "positions-nan", [&](hid_t f) {
        auto v = values(f, all + "/position");
        v[3] = nan;
        overwrite(f, all + "/position", v);
    });
    forge(src, out, "positions-1e300", [&](hid_t f) {
        auto v = values(f, all + "/position");
        v[0] = 1e300;
        overwrite(f, all + "/position", v);
    });
    forge(src, out, "two-disks-coincide", [&](hid_t f) {
        auto v = values(f, all + "/position");
        v[2] = v[0];
        v[3] = v[1];
        overwrite(f, all + "/position", v);
    });
    forge(src, out, "delta-inf", [&](hid_t f) {
        auto v = values(f, all + "/delta");
        v[1] = std::numeric_limits<double>::infinity();
        overwrite(f, all + "/delta", v);
    });
}

void trajectories(const fs::path& src, const fs::path& out) {
    const std::string pos = "particles/all/position";
    for (const hsize_t frames : {hsize_t(1000000000), hsize_t(1) << 40})
        forge(src, out, "claims-" + std::to_string(frames) + "-frames", [&](hid_t f) {
            dataset(f, pos + "/value", {frames, 8, 2}, H5T_NATIVE_DOUBLE, nullptr,
                    chunked({1, 8, 2}));
            dataset(f, pos + "/step", {frames}, H5T_NATIVE_INT, nullptr, chunked({1}));
            dataset(f, pos + "/time", {frames}, H5T_NATIVE_DOUBLE, nullptr, chunked({1}));
        });
    forge(src, out, "claims-1e8-disks", [&](hid_t f) {
        dataset(f, pos + "/value", {extent(f, pos + "/time")[0], 100000000, 2}, H5T_NATIVE_DOUBLE,
                nullptr, chunked({1, 1, 2}));
    });
    forge(src, out, "claims-4e6-disks", [&](hid_t f) {
        dataset(f, pos + "/value", {extent(f, pos + "/time")[0], 4000000, 2}, H5T_NATIVE_DOUBLE,
                nullptr, chunked({1, 1, 2}));
    });
    forge(src, out, "step-wrong-length", [&](hid_t f) {
        const int v[1] = {0};
        dataset(f, pos + "/step", {1}, H5T_NATIVE_INT, v);
    });
    forge(src, out, "time-nan", [&](hid_t f) {
        auto v = values(f, pos + "/time");
        v[0] = std::numeric_limits<double>::quiet_NaN();
        overwrite(f, pos + "/time", v);
    });
    forge(src, out, "value-is-a-dataset", [&](hid_t f) {
        remove(f, "observables/energy");
        const double v[1] = {0};
        dataset(f, "observables/energy", {1}, H5T_NATIVE_DOUBLE, v);
    });
    forge(src, out, "network-integers", [&](hid_t f) {
        const hid_t d = H5Dopen2(f, "observables/network/value", H5P_DEFAULT);
        const hid_t s = H5Dget_space(d);
        const auto n = static_cast<hsize_t>(H5Sget_simple_extent_npoints(s));
        H5Sclose(s);
        H5Dclose(d);
        std::vector<int> v(n, 7);
        dataset(f, "observables/network/value", {n}, H5T_NATIVE_INT, v.data());
    });
    forge(src, out, "protocol-unknown",
          [&](hid_t f) { stringAttribute(f, "parameters", "protocol", "twist"); });
    forge(src, out, "seed-minus-5", [&](hid_t f) {
        const long long v = -5;
        attribute(f, "parameters", "seed", H5T_NATIVE_LLONG, &v);
    });
    // Events: counts, steps and disks that do not fit the trajectory.
    auto count = [&](const std::string& name, int v) {
        forge(src, out, name,
              [&](hid_t f) { attribute(f, "events", "count", H5T_NATIVE_INT, &v); });
    };
    count("events-count-negative", -1);
    count("events-count-1e9", 1000000000);
    count("events-count-plus-one", 2);
    forge(src, out, "events-step-beyond", [&](hid_t f) {
        const int v[1] = {1000000};
        dataset(f, "events/step", {1}, H5T_NATIVE_INT, v);
    });
    forge(src, out, "events-disk-beyond", [&](hid_t f) {
        const int v[4] = {0, 1000000, 0, 0};
        dataset(f, "events/added", {1, 4}, H5T_NATIVE_INT, v);
        const int c[1] = {1};
        dataset(f, "events/added_count", {1}, H5T_NATIVE_INT, c);
    });
    forge(src, out, "events-pair-count-huge", [&](hid_t f) {
        const int c[1] = {std::numeric_limits<int>::max()};
        dataset(f, "events/added_count", {1}, H5T_NATIVE_INT, c);
    });
    forge(src, out, "events-type-long-string", [&](hid_t f) {
        const hid_t t = H5Tcopy(H5T_C_S1);
        H5Tset_size(t, 4096);
        std::vector<char> v(4096, 'p');
        dataset(f, "events/type", {1}, t, v.data());
        H5Tclose(t);
    });
    forge(src, out, "events-type-unknown", [&](hid_t f) {
        const hid_t t = H5Tcopy(H5T_C_S1);
        H5Tset_size(t, 8);
        dataset(f, "events/type", {1}, t, "slide\0\0\0");
        H5Tclose(t);
    });
    forge(src, out, "events-strain-nan", [&](hid_t f) {
        const double v[1] = {std::numeric_limits<double>::quiet_NaN()};
        dataset(f, "events/strain", {1}, H5T_NATIVE_DOUBLE, v);
    });
    forge(src, out, "events-bracket-wrong-shape", [&](hid_t f) {
        const double v[3] = {0, 1, 2};
        dataset(f, "events/bracket", {3}, H5T_NATIVE_DOUBLE, v);
    });
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 5) {
        std::fprintf(stderr, "usage: fuzz_make_corpus PACKING.h5 TRAJECTORY.h5 OUT_H5MD "
                             "OUT_TRAJECTORY\n");
        return 1;
    }
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    packings(argv[1], argv[3]);
    trajectories(argv[2], argv[4]);
    return 0;
}
