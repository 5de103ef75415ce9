#include "io/H5mdFile.hpp"
#include "Error.hpp"
#include "io/AtomicFile.hpp"
#include "io/H5mdCommon.hpp"
#include <cmath>
#include <cstdlib>
#include <limits>

#ifndef JAMSCOPE_VERSION
#define JAMSCOPE_VERSION "unknown"
#endif

namespace jamscope {

namespace h5md {

namespace {

std::string authorName() {
    for (const char* var : {"USER", "LOGNAME"})
        if (const char* v = std::getenv(var); v && *v)
            return v;
    return "unknown";
}

} // namespace

void writeHeader(hid_t file) {
    using namespace hdf5;
    const Group h5md = createGroup(file, "h5md");
    writeAttribute<int>(h5md, "version", {1, 1});
    writeStringAttribute(createGroup(h5md, "author"), "name", authorName());
    const Group creator = createGroup(h5md, "creator");
    writeStringAttribute(creator, "name", "Jamscope");
    writeStringAttribute(creator, "version", JAMSCOPE_VERSION);
}

} // namespace h5md

namespace {

using h5md::bad;
using h5md::kParameters;
using h5md::kParticles;
using h5md::Source;

const char* const kKind = "packing";

// ---- writing ---------------------------------------------------------------------------------

/// Builds the whole file in memory (h5md::createInMemory explains why) and returns its bytes. A
/// packing file is small (N x 2 reals and a few attributes).
template <class Real>
std::string fileImage(const std::string& label, const Packing<Real>& p) {
    using namespace hdf5;
    File f = h5md::createInMemory(label);
    h5md::writeHeader(f);
    {
        const Group particles = createGroup(f, "particles");
        const Group all = createGroup(particles, "all");
        const Group box = createGroup(all, "box");
        writeScalarAttribute<int>(box, "dimension", 2);
        writeStringArrayAttribute(box, "boundary", {"periodic", "periodic"});
        const Real edges[4] = {p.box.Lx, Real(0), p.box.gamma * p.box.Lx, p.box.Ly};
        writeDataset<Real>(box, "edges", edges, {2, 2});

        const hsize_t n = static_cast<hsize_t>(p.size());
        // Eigen stores (x0, y0, x1, y1, ...) contiguously, which is exactly an N x 2 row-major
        // array.
        writeDataset<Real>(all, "position", p.positions.data(), {n, 2});
        Vector<Real> sigma(p.size());
        for (int i = 0; i < p.size(); ++i)
            sigma[i] = p.diameter(i);
        writeDataset<Real>(all, "diameter", sigma.data(), {n});
        writeDataset<Real>(all, "delta", p.delta.data(), {n});
    }
    {
        const Group par = createGroup(f, kParameters);
        h5md::writePackingParameters(par, p);
    }
    return h5md::takeImage(f);
}

// ---- reading ---------------------------------------------------------------------------------

void requireGroup(const Source& s, const std::string& name) {
    h5md::requireGroup(s, name, kKind);
}

hdf5::Dataset requireDataset(const Source& s, const std::string& name,
                             const std::vector<hsize_t>& shape) {
    if (!hdf5::exists(s.file, name))
        bad(s.path, "missing dataset '" + name + "'");
    if (hdf5::objectType(s.file, name) != H5O_TYPE_DATASET)
        bad(s.path, "'" + name +
                        "' should be a time-independent dataset (time-dependent elements belong "
                        "to trajectories)");
    hdf5::Dataset d = hdf5::openDataset(s.file, name);
    const H5T_class_t c = hdf5::typeClass(d, false);
    if (c != H5T_FLOAT && c != H5T_INTEGER)
        bad(s.path, "dataset '" + name + "' is not numeric");
    const auto actual = hdf5::datasetShape(d);
    if (actual != shape)
        bad(s.path, "dataset '" + name + "' has shape " + hdf5::shapeString(actual) +
                        ", expected " + hdf5::shapeString(shape));
    return d;
}

using h5md::numericAttribute;
using h5md::stringAttribute;

void checkHeader(const Source& s) {
    h5md::checkHeader(s, kKind);
}

Precision readPrecision(const Source& s) {
    return h5md::readPrecision(s, kKind);
}

template <class Real>
bool close(Real a, Real b, Real scale) {
    // Redundant copies (edges, diameters) are rounded once more than the primary values; anything
    // beyond a few rounding errors means the file was edited inconsistently.
    return std::abs(a - b) <= Real(1e-9) * scale;
}

template <class Real>
Packing<Real> readContents(const Source& s) {
    const std::string all = kParticles;
    requireGroup(s, all);
    requireGroup(s, all + "/box");

    const auto dimension = numericAttribute<int>(s, all + "/box", "dimension", 1, true);
    if (dimension[0] != 2)
        bad(s.path, "particles/all/box/dimension is " + std::to_string(dimension[0]) +
                        "; Jamscope packings are two-dimensional");
    const auto boundary = stringAttribute(s, all + "/box", "boundary");
    if (boundary.size() != 2 || boundary[0] != "periodic" || boundary[1] != "periodic")
        bad(s.path, "particles/all/box/boundary must be [\"periodic\", \"periodic\"]");

    auto scalar = [&](const char* name) {
        return numericAttribute<Real>(s, kParameters, name, 1, false)[0];
    };
    Packing<Real> p;
    p.alpha = scalar("alpha");
    p.eta = scalar("eta");
    p.meanDiameter = scalar("mean_diameter");
    p.box.gamma = scalar("gamma");
    p.box.Lx = scalar("Lx");
    p.box.Ly = scalar("Ly");
    p.seed = numericAttribute<std::uint64_t>(s, kParameters, "seed", 1, true)[0];

    const auto edges = hdf5::readDataset<Real>(requireDataset(s, all + "/box/edges", {2, 2}),
                                               "particles/all/box/edges");
    for (Real e : edges)
        if (!std::isfinite(e))
            bad(s.path, "particles/all/box/edges contains a non-finite value");
    const Real scale = std::abs(p.box.Lx) + std::abs(p.box.Ly);
    if (!close(edges[0], p.box.Lx, scale) || !close(edges[1], Real(0), scale) ||
        !close(edges[2], p.box.gamma * p.box.Lx, scale) || !close(edges[3], p.box.Ly, scale))
        bad(s.path, "particles/all/box/edges is not [[Lx, 0], [gamma Lx, Ly]] for the Lx, Ly and "
                    "gamma in parameters");

    // N is set by the position element; the other per-particle elements must agree with it.
    const std::string position = all + "/position";
    if (!hdf5::exists(s.file, position))
        bad(s.path, "missing dataset '" + position + "'");
    if (hdf5::objectType(s.file, position) != H5O_TYPE_DATASET)
        requireDataset(s, position, {}); // reports the time-dependent case
    const auto posShape = hdf5::datasetShape(hdf5::openDataset(s.file, position));
    if (posShape.size() != 2 || posShape[1] != 2)
        bad(s.path, "dataset '" + position + "' has shape " + hdf5::shapeString(posShape) +
                        ", expected N x 2");
    const hsize_t n = posShape[0];
    if (n == 0)
        bad(s.path, "the packing has no disks (N = 0)");
    if (n > static_cast<hsize_t>(kMaxDisks))
        bad(s.path, "N = " + std::to_string(n) + " disks is more than the " +
                        std::to_string(kMaxDisks) + " Jamscope handles");
    auto perParticle = [&](const std::string& name) {
        const std::string full = all + "/" + name;
        if (!hdf5::exists(s.file, full))
            bad(s.path, "missing dataset '" + full + "'");
        const auto shape = hdf5::datasetShape(hdf5::openDataset(s.file, full));
        if (shape.size() != 1 || shape[0] != n)
            bad(s.path, "inconsistent N: '" + position + "' has " + std::to_string(n) +
                            " disks but '" + full + "' has shape " + hdf5::shapeString(shape));
        return hdf5::readDataset<Real>(requireDataset(s, full, {n}), full);
    };
    const auto delta = perParticle("delta");
    const auto diameter = perParticle("diameter");
    const auto pos = hdf5::readDataset<Real>(requireDataset(s, position, {n, 2}), position);

    p.positions = Eigen::Map<const Vector<Real>>(pos.data(), static_cast<Eigen::Index>(2 * n));
    p.delta = Eigen::Map<const Vector<Real>>(delta.data(), static_cast<Eigen::Index>(n));
    try {
        p.validate();
    } catch (const BadInput& e) {
        bad(s.path, e.what());
    }
    for (int i = 0; i < p.size(); ++i)
        if (!std::isfinite(diameter[i]) || !close(diameter[i], p.diameter(i), p.diameter(i)))
            bad(s.path, "particles/all/diameter of disk " + std::to_string(i) +
                            " disagrees with mean_diameter (1 + eta delta)");
    return p;
}

using h5md::reading;

} // namespace

template <class Real>
void writeH5md(const std::string& path, const Packing<Real>& p) {
    try {
        p.validate();
    } catch (const BadInput& e) {
        throw BadInput("not writing '" + path + "': " + e.what());
    }
    std::string image;
    {
        const hdf5::QuietErrors quiet;
        try {
            image = fileImage("in-memory image of " + path, p);
        } catch (const hdf5::Error& e) {
            throw IoError("cannot write '" + path + "': " + e.what());
        }
    }
    writeFileAtomically(path, image);
}

Precision h5mdPrecision(const std::string& path) {
    return reading(path, [](const Source& s) {
        checkHeader(s);
        return readPrecision(s);
    });
}

template <class Real>
Packing<Real> readH5md(const std::string& path) {
    return reading(path, [](const Source& s) {
        checkHeader(s);
        const Precision stored = readPrecision(s);
        if (stored == precisionOf<Real>())
            return readContents<Real>(s);
        // Read in the file's own precision (so the consistency checks see the stored bits), then
        // round or widen, and check again: rounding can move a marginal state out of validity.
        Packing<Real> p = stored == Precision::Double
                              ? convertPacking<Real>(readContents<double>(s))
                              : convertPacking<Real>(readContents<long double>(s));
        try {
            p.validate();
        } catch (const BadInput& e) {
            bad(s.path, std::string("after conversion to ") + toString(precisionOf<Real>()) + ": " +
                            e.what());
        }
        return p;
    });
}

template void writeH5md(const std::string&, const Packing<double>&);
template void writeH5md(const std::string&, const Packing<long double>&);
template Packing<double> readH5md(const std::string&);
template Packing<long double> readH5md(const std::string&);

} // namespace jamscope
