#include "io/TrajectoryFile.hpp"
#include "Error.hpp"
#include "io/AtomicFile.hpp"
#include "io/FileFormat.hpp"
#include "io/H5mdCommon.hpp"
#include "io/TrajectoryEvents.hpp"
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <type_traits>
#include <utility>

namespace jamscope {

namespace {

using h5md::bad;
using h5md::kParameters;
using h5md::kParticles;
using h5md::Source;

const char* const kKind = "trajectory";
const char* const kObservables = "observables";
/// The element that owns the step and time datasets; every other element links to them.
const char* const kClock = "particles/all/position";

// ---- the observables -------------------------------------------------------------------------
// One table for writing and reading, so the two cannot drift apart. eta, gamma (from the frames)
// and network (a string) are handled on their own.

template <class Real>
std::vector<std::pair<const char*, Real StateRecord<Real>::*>> realObservables() {
    using R = StateRecord<Real>;
    return {{"energy", &R::energy},
            {"potential_energy", &R::potentialEnergy},
            {"pressure", &R::pressure},
            {"phi", &R::phi},
            {"area", &R::area},
            {"stress", &R::stress},
            {"modulus", &R::modulus},
            {"modulus_affine", &R::modulusAffine},
            {"force_balance", &R::gradient}};
}

template <class Real>
std::vector<std::pair<const char*, double StateRecord<Real>::*>> doubleObservables() {
    using R = StateRecord<Real>;
    return {{"strain", &R::strain}, {"z", &R::z}};
}

template <class Real>
std::vector<std::pair<const char*, int StateRecord<Real>::*>> intObservables() {
    using R = StateRecord<Real>;
    return {
        {"contacts", &R::contacts}, {"contacts_iso", &R::contactsIso}, {"rattlers", &R::rattlers}};
}

// ---- writing ---------------------------------------------------------------------------------

/// The frame's strain coordinate in its own precision (exact for gamma and eta).
template <class Real>
Real strainCoordinate(Protocol protocol, const Packing<Real>& p) {
    switch (protocol) {
    case Protocol::Shear:
        return p.box.gamma;
    case Protocol::Polydispersity:
        return p.eta;
    case Protocol::Compression:
        return p.packingFraction();
    }
    return 0;
}

/// Refuses (BadInput) a run that is not a trajectory this format can hold.
template <class Real>
void checkRun(const std::string& path, const ProtocolSpec& spec, const RunResult<Real>& run) {
    auto refuse = [&](const std::string& why) {
        throw BadInput("not writing '" + path + "': " + why);
    };
    try {
        spec.validate();
    } catch (const BadInput& e) {
        refuse(e.what());
    }
    if (run.records.size() != run.states.size())
        refuse("the run has " + std::to_string(run.records.size()) + " records but " +
               std::to_string(run.states.size()) + " states (one record per state)");
    if (run.states.empty())
        refuse("the run has no states");
    if (run.states.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
        refuse("the run has too many states");
    const Packing<Real>& first = run.states.front();
    for (std::size_t k = 0; k < run.states.size(); ++k) {
        const Packing<Real>& p = run.states[k];
        const std::string state = "state " + std::to_string(k);
        try {
            p.validate();
        } catch (const BadInput& e) {
            refuse(state + ": " + e.what());
        }
        if (p.size() != first.size())
            refuse(state + " has N = " + std::to_string(p.size()) + " disks but state 0 has " +
                   std::to_string(first.size()) + " (all frames of a trajectory have the same N)");
        if (!(p.delta.array() == first.delta.array()).all() || p.alpha != first.alpha ||
            p.meanDiameter != first.meanDiameter || p.seed != first.seed)
            refuse(state + " differs from state 0 in delta, alpha, the mean diameter or the seed, "
                           "which a trajectory stores once");
    }
    for (std::size_t k = 0; k < run.events.size(); ++k) {
        const ContactChange& e = run.events[k];
        if (e.stepIndex < 1)
            refuse("event " + std::to_string(k) + " happened in step " +
                   std::to_string(e.stepIndex) + ", before the first step of the run");
        for (const auto* list : {&e.added, &e.removed})
            for (const PairImage& q : *list)
                if (q.i < 0 || q.j < 0 || q.i >= first.size() || q.j >= first.size())
                    refuse("event " + std::to_string(k) + " names a disk outside 0 to " +
                           std::to_string(first.size() - 1));
    }
}

/// The run's events that belong to a step it holds: an interrupted run may have found an event
/// in the step it did not finish, which reached no frame.
template <class Real>
std::vector<ContactChange> eventsOfFrames(const RunResult<Real>& run) {
    std::vector<ContactChange> out;
    for (const ContactChange& e : run.events)
        if (static_cast<std::size_t>(e.stepIndex) < run.states.size())
            out.push_back(e);
    return out;
}

/// A chunked dataset filled with data (already in the memory layout of type), extensible in its
/// first dimension (H5MD's [variable]) unless it is time-independent. Every chunk carries a
/// Fletcher-32 checksum (a filter built into every HDF5), so a damaged file is reported instead of
/// read as wrong numbers.
void writeSeries(hid_t parent, const std::string& name, hid_t type,
                 const std::vector<hsize_t>& dims, const void* data, bool extensible = true) {
    using namespace hdf5;
    std::vector<hsize_t> maxDims = dims;
    if (extensible)
        maxDims[0] = H5S_UNLIMITED;
    const Dataspace space = makeSpace(dims, maxDims);
    const PropertyList dcpl = creationProperties(H5P_DATASET_CREATE);
    check(H5Pset_fletcher32(dcpl), "cannot add a checksum to '" + name + "'");
    // Chunks of whole frames, about 1 MiB: large enough to read quickly, small enough to extend.
    const std::size_t frameBytes =
        std::max<std::size_t>(1, H5Tget_size(type) * elementCount(dims) / dims[0]);
    std::vector<hsize_t> chunk = dims;
    chunk[0] = std::clamp<hsize_t>((hsize_t(1) << 20) / frameBytes, 1, dims[0]);
    check(H5Pset_chunk(dcpl, static_cast<int>(chunk.size()), chunk.data()),
          "cannot set the chunks of '" + name + "'");
    const Dataset d(H5Dcreate2(parent, name.c_str(), type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT),
                    "cannot create dataset '" + name + "'");
    check(H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
          "cannot write dataset '" + name + "'");
}

template <class T>
void writeSeries(hid_t parent, const std::string& name, const std::vector<T>& values,
                 const std::vector<hsize_t>& dims, bool extensible = true) {
    writeSeries(parent, name, hdf5::nativeType<T>(), dims,
                hdf5::zeroPadded(values.data(), values.size()).data(), extensible);
}

/// The group of a time-dependent element whose step and time are those of the clock element.
hdf5::Group createElement(hid_t file, hid_t parent, const std::string& name) {
    hdf5::Group g = hdf5::createGroup(parent, name);
    for (const char* member : {"step", "time"}) {
        const std::string target = std::string("/") + kClock + "/" + member;
        hdf5::check(H5Lcreate_hard(file, target.c_str(), g, member, H5P_DEFAULT, H5P_DEFAULT),
                    "cannot link '" + name + "/" + member + "' to '" + target + "'");
    }
    return g;
}

/// A time-dependent element: values of shape dims = [F, ...], frames first.
template <class T>
void writeElement(hid_t file, hid_t parent, const std::string& name, const std::vector<T>& values,
                  std::vector<hsize_t> dims) {
    const hdf5::Group g = createElement(file, parent, name);
    writeSeries(g, "value", values, dims);
}

/// Builds the whole file in memory (h5md::createInMemory explains why) and returns its bytes.
template <class Real>
std::string fileImage(const std::string& label, const ProtocolSpec& spec,
                      const RunResult<Real>& run) {
    using namespace hdf5;
    const std::size_t frames = run.states.size();
    const Packing<Real>& first = run.states.front();
    const std::size_t n = static_cast<std::size_t>(first.size());
    const hsize_t F = frames, N = n;
    // Grow the in-memory file in one or two steps: the bulk is positions and diameters.
    const std::size_t estimate = frames * (3 * n + 4 + 20) * sizeof(Real) + (std::size_t(1) << 20);
    File f = h5md::createInMemory(label, estimate);
    h5md::writeHeader(f);

    auto perFrame = [&](auto get) {
        using T = std::decay_t<decltype(get(std::size_t(0)))>;
        std::vector<T> v(frames);
        for (std::size_t k = 0; k < frames; ++k)
            v[k] = get(k);
        return v;
    };
    {
        const Group particles = createGroup(f, "particles");
        const Group all = createGroup(particles, "all");
        {
            // The clock: step = frame index, time = strain coordinate.
            const Group position = createGroup(all, "position");
            std::vector<int> step(frames);
            std::iota(step.begin(), step.end(), 0);
            writeSeries(position, "step", step, {F});
            writeSeries(position, "time", perFrame([&](std::size_t k) {
                            return strainCoordinate(spec.protocol, run.states[k]);
                        }),
                        {F});
            // Eigen stores (x0, y0, x1, y1, ...) contiguously: frame after frame, an F x N x 2
            // row-major array.
            std::vector<Real> pos(frames * 2 * n);
            for (std::size_t k = 0; k < frames; ++k)
                std::copy_n(run.states[k].positions.data(), 2 * n, pos.begin() + 2 * n * k);
            writeSeries(position, "value", pos, {F, N, 2});
        }
        {
            const Group box = createGroup(all, "box");
            writeScalarAttribute<int>(box, "dimension", 2);
            writeStringArrayAttribute(box, "boundary", {"periodic", "periodic"});
            std::vector<Real> edges(frames * 4);
            for (std::size_t k = 0; k < frames; ++k) {
                const Box<Real>& b = run.states[k].box;
                const Real e[4] = {b.Lx, Real(0), b.gamma * b.Lx, b.Ly};
                std::copy_n(e, 4, edges.begin() + 4 * k);
            }
            writeElement(f, box, "edges", edges, {F, 2, 2});
        }
        std::vector<Real> sigma(frames * n);
        for (std::size_t k = 0; k < frames; ++k)
            for (std::size_t i = 0; i < n; ++i)
                sigma[k * n + i] = run.states[k].diameter(static_cast<int>(i));
        writeElement(f, all, "diameter", sigma, {F, N});
        writeSeries(all, "delta", std::vector<Real>(first.delta.data(), first.delta.data() + n),
                    {N}, false);
    }
    {
        const Group obs = createGroup(f, kObservables);
        for (const auto& [name, member] : doubleObservables<Real>())
            writeElement(f, obs, name,
                         perFrame([&, m = member](std::size_t k) { return run.records[k].*m; }),
                         {F});
        for (const auto& [name, member] : realObservables<Real>())
            writeElement(f, obs, name,
                         perFrame([&, m = member](std::size_t k) { return run.records[k].*m; }),
                         {F});
        for (const auto& [name, member] : intObservables<Real>())
            writeElement(f, obs, name,
                         perFrame([&, m = member](std::size_t k) { return run.records[k].*m; }),
                         {F});
        writeElement(f, obs, "eta", perFrame([&](std::size_t k) { return run.states[k].eta; }),
                     {F});
        writeElement(f, obs, "gamma",
                     perFrame([&](std::size_t k) { return run.states[k].box.gamma; }), {F});

        // Fixed-length strings, the type H5MD asks for and every reader understands.
        std::size_t width = 1;
        for (const auto& r : run.records)
            width = std::max(width, r.network.size() + 1);
        std::vector<char> buffer(width * frames, '\0');
        for (std::size_t k = 0; k < frames; ++k)
            run.records[k].network.copy(buffer.data() + k * width, run.records[k].network.size());
        const Group network = createElement(f, obs, "network");
        writeSeries(network, "value", fixedStringType(width), {F}, buffer.data());
    }
    h5md::writeEvents(f, eventsOfFrames(run));
    {
        const Group par = createGroup(f, kParameters);
        writeStringAttribute(par, "protocol", toString(spec.protocol));
        writeStringAttribute(par, "ensemble", toString(spec.ensemble));
        writeScalarAttribute<double>(par, "target_pressure", spec.targetPressure);
        writeStringAttribute(par, "strain_name", strainName(spec.protocol));
        writeScalarAttribute<Real>(par, "alpha", first.alpha);
        writeScalarAttribute<Real>(par, "mean_diameter", first.meanDiameter);
        writeScalarAttribute<std::uint64_t>(par, "seed", first.seed);
        writeStringAttribute(par, "precision", toString(precisionOf<Real>()));
    }
    return h5md::takeImage(f);
}

// ---- reading ---------------------------------------------------------------------------------

/// The step and time of the clock element, which every other element must share.
template <class Real>
struct Clock {
    hsize_t frames = 0;
    std::vector<int> step;
    std::vector<Real> time;
};

enum class Kind { Number, Integer, String };

const char* kindName(Kind k) {
    switch (k) {
    case Kind::Number:
        return "numeric";
    case Kind::Integer:
        return "of integers";
    case Kind::String:
        return "of strings";
    }
    return "";
}

bool hasKind(H5T_class_t c, Kind k) {
    switch (k) {
    case Kind::Number:
        return c == H5T_FLOAT || c == H5T_INTEGER;
    case Kind::Integer:
        return c == H5T_INTEGER;
    case Kind::String:
        return c == H5T_STRING;
    }
    return false;
}

hdf5::Dataset requireDataset(const Source& s, const std::string& full, Kind kind) {
    if (!hdf5::exists(s.file, full))
        bad(s.path, "missing dataset '" + full + "'");
    if (hdf5::objectType(s.file, full) != H5O_TYPE_DATASET)
        bad(s.path, "'" + full + "' should be a dataset");
    hdf5::Dataset d = hdf5::openDataset(s.file, full);
    if (!hasKind(hdf5::typeClass(d, false), kind))
        bad(s.path, "dataset '" + full + "' should be " + kindName(kind));
    return d;
}

struct Element {
    std::string name; ///< e.g. "observables/energy"
    hdf5::Dataset value;
    std::vector<hsize_t> shape; ///< of value, frames first
};

/// Opens a time-dependent element after checking its structure, and its step and time against
/// the clock's (or makes them the clock, for the first element read).
template <class Real>
Element requireElement(const Source& s, const std::string& name, Kind kind, Clock<Real>& clock) {
    if (!hdf5::exists(s.file, name))
        bad(s.path, "missing element '" + name + "'");
    if (hdf5::objectType(s.file, name) != H5O_TYPE_GROUP)
        bad(s.path, "'" + name +
                        "' should be a time-dependent element (a group with step, time and "
                        "value), not a dataset");
    const hdf5::Dataset step = requireDataset(s, name + "/step", Kind::Integer);
    const hdf5::Dataset time = requireDataset(s, name + "/time", Kind::Number);
    Element e{name, requireDataset(s, name + "/value", kind), {}};
    e.shape = hdf5::datasetShape(e.value);
    if (e.shape.empty())
        bad(s.path, "dataset '" + name + "/value' is a scalar, expected one value per frame");
    const hsize_t frames = e.shape[0];
    const std::pair<const char*, hid_t> members[] = {{"step", step}, {"time", time}};
    for (const auto& [member, d] : members) {
        const auto shape = hdf5::datasetShape(d);
        if (shape.size() != 1 || shape[0] != frames)
            bad(s.path, "inconsistent frame count: '" + name + "/value' has " +
                            std::to_string(frames) + " frames but '" + name + "/" + member +
                            "' has shape " + hdf5::shapeString(shape));
    }
    auto steps = hdf5::readDataset<int>(step, name + "/step");
    auto times = hdf5::readDataset<Real>(time, name + "/time");
    if (clock.frames == 0) {
        if (frames == 0)
            bad(s.path, "the trajectory has no frames ('" + name + "/value' has shape " +
                            hdf5::shapeString(e.shape) + ")");
        for (Real t : times)
            if (!std::isfinite(t))
                bad(s.path, "'" + name + "/time' contains a non-finite value");
        clock = {frames, std::move(steps), std::move(times)};
        return e;
    }
    if (frames != clock.frames)
        bad(s.path, "inconsistent frame count: '" + std::string(kClock) + "' has " +
                        std::to_string(clock.frames) + " frames but '" + name + "' has " +
                        std::to_string(frames));
    if (steps != clock.step || times != clock.time)
        bad(s.path, "the step or time of '" + name + "' differs from that of '" + kClock +
                        "' (Jamscope trajectories sample every element at every frame)");
    return e;
}

void requireShape(const Source& s, const Element& e, const std::vector<hsize_t>& shape) {
    if (e.shape != shape)
        bad(s.path, "dataset '" + e.name + "/value' has shape " + hdf5::shapeString(e.shape) +
                        ", expected " + hdf5::shapeString(shape));
}

/// Reads a string dataset (fixed- or variable-length, as other tools write either).
std::vector<std::string> readStrings(const Source& s, hid_t dataset, const std::string& name) {
    using namespace hdf5;
    const Datatype fileType(H5Dget_type(dataset), "cannot get the type of '" + name + "'");
    const std::size_t n = requireStored(dataset, name);
    if (H5Tis_variable_str(fileType) == 0 && H5Tget_size(fileType) == 0)
        bad(s.path, "cannot size the string type of '" + name + "'");
    const Dataspace space(H5Dget_space(dataset), "cannot get a dataspace");
    return hdf5::readStrings(
        fileType, space, n, "dataset '" + name + "'", [&](hid_t memType, void* buffer) {
            return H5Dread(dataset, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer);
        });
}

/// The header, and a clear word when a packing file is given where a trajectory belongs.
void checkTrajectory(const Source& s) {
    h5md::checkHeader(s, kKind);
    h5md::requireGroup(s, kParticles, kKind);
    if (hdf5::exists(s.file, kClock) && hdf5::objectType(s.file, kClock) == H5O_TYPE_DATASET)
        bad(s.path, std::string("this is a packing, not a trajectory ('") + kClock +
                        "' is time-independent); read it as a packing");
}

ProtocolSpec readSpec(const Source& s) {
    h5md::requireGroup(s, kParameters, kKind);
    ProtocolSpec spec;
    const std::string protocol = h5md::singleString(s, kParameters, "protocol");
    try {
        spec.protocol = parseProtocol(protocol);
    } catch (const BadInput& e) {
        bad(s.path, std::string("parameters/protocol: ") + e.what());
    }
    const std::string ensemble = h5md::singleString(s, kParameters, "ensemble");
    try {
        spec.ensemble = parseEnsemble(ensemble);
    } catch (const BadInput& e) {
        bad(s.path, std::string("parameters/ensemble: ") + e.what());
    }
    spec.targetPressure =
        h5md::numericAttribute<double>(s, kParameters, "target_pressure", 1, false)[0];
    if (!std::isfinite(spec.targetPressure))
        bad(s.path, "parameters/target_pressure is not finite");
    try {
        spec.validate();
    } catch (const BadInput& e) {
        bad(s.path, std::string("inconsistent parameters: ") + e.what());
    }
    const std::string strain = h5md::singleString(s, kParameters, "strain_name");
    if (strain != strainName(spec.protocol))
        bad(s.path, "parameters/strain_name is '" + strain + "' but the strain of protocol '" +
                        toString(spec.protocol) + "' is '" + strainName(spec.protocol) + "'");
    return spec;
}

template <class Real>
bool close(Real a, Real b, Real scale) {
    // Derived copies (the sheared edge, the diameters) are rounded once more than the primary
    // values; anything beyond a few rounding errors means the file was edited inconsistently.
    return std::abs(a - b) <= Real(1e-9) * scale;
}

template <class Real>
Trajectory<Real> readContents(const Source& s) {
    const ProtocolSpec spec = readSpec(s);
    const std::string all = kParticles;
    Clock<Real> clock;

    // F and N are set by the position element; every other element must agree with them.
    const Element position = requireElement(s, kClock, Kind::Number, clock);
    if (position.shape.size() != 3 || position.shape[2] != 2)
        bad(s.path, "dataset '" + position.name + "/value' has shape " +
                        hdf5::shapeString(position.shape) + ", expected F x N x 2");
    const hsize_t F = position.shape[0], N = position.shape[1];
    if (N == 0)
        bad(s.path, "the trajectory has no disks (N = 0)");
    if (N > static_cast<hsize_t>(std::numeric_limits<int>::max() / 2) ||
        F > static_cast<hsize_t>(std::numeric_limits<int>::max()))
        bad(s.path, "F = " + std::to_string(F) + " frames of N = " + std::to_string(N) +
                        " disks is too large");
    if (N > static_cast<hsize_t>(kMaxDisks))
        bad(s.path, "N = " + std::to_string(N) + " disks is more than the " +
                        std::to_string(kMaxDisks) + " Jamscope handles");
    hdf5::requireStored(position.value, position.name + "/value"); // before sizing by F and N
    const std::size_t frames = F, n = N;

    h5md::requireGroup(s, all + "/box", kKind);
    const auto dimension = h5md::numericAttribute<int>(s, all + "/box", "dimension", 1, true);
    if (dimension[0] != 2)
        bad(s.path, "particles/all/box/dimension is " + std::to_string(dimension[0]) +
                        "; Jamscope trajectories are two-dimensional");
    const auto boundary = h5md::stringAttribute(s, all + "/box", "boundary");
    if (boundary.size() != 2 || boundary[0] != "periodic" || boundary[1] != "periodic")
        bad(s.path, "particles/all/box/boundary must be [\"periodic\", \"periodic\"]");
    const Element edgesElement = requireElement(s, all + "/box/edges", Kind::Number, clock);
    requireShape(s, edgesElement, {F, 2, 2});

    const Element diameterElement = requireElement(s, all + "/diameter", Kind::Number, clock);
    if (diameterElement.shape != std::vector<hsize_t>{F, N})
        bad(s.path, "inconsistent N: '" + position.name + "/value' has " + std::to_string(N) +
                        " disks but '" + diameterElement.name + "/value' has shape " +
                        hdf5::shapeString(diameterElement.shape) + ", expected " +
                        hdf5::shapeString({F, N}));
    const std::string deltaName = all + "/delta";
    if (hdf5::exists(s.file, deltaName) && hdf5::objectType(s.file, deltaName) != H5O_TYPE_DATASET)
        bad(s.path, "'" + deltaName + "' should be a time-independent dataset of N values");
    const hdf5::Dataset deltaSet = requireDataset(s, deltaName, Kind::Number);
    if (const auto shape = hdf5::datasetShape(deltaSet); shape != std::vector<hsize_t>{N})
        bad(s.path, "inconsistent N: '" + position.name + "/value' has " + std::to_string(N) +
                        " disks but '" + deltaName + "' has shape " + hdf5::shapeString(shape));

    const std::string obs = kObservables;
    h5md::requireGroup(s, obs, kKind);
    auto scalarSeries = [&](const char* name, Kind kind) {
        Element e = requireElement(s, obs + "/" + name, kind, clock);
        requireShape(s, e, {F});
        return e;
    };

    Trajectory<Real> t;
    t.protocol = spec.protocol;
    t.ensemble = spec.ensemble;
    t.targetPressure = spec.targetPressure;
    t.observables.resize(frames);
    for (const auto& [name, member] : doubleObservables<Real>()) {
        const Element e = scalarSeries(name, Kind::Number);
        const auto v = hdf5::readDataset<double>(e.value, e.name);
        for (std::size_t k = 0; k < frames; ++k)
            t.observables[k].*member = v[k];
    }
    for (const auto& [name, member] : realObservables<Real>()) {
        const Element e = scalarSeries(name, Kind::Number);
        const auto v = hdf5::readDataset<Real>(e.value, e.name);
        for (std::size_t k = 0; k < frames; ++k)
            t.observables[k].*member = v[k];
    }
    for (const auto& [name, member] : intObservables<Real>()) {
        const Element e = scalarSeries(name, Kind::Integer);
        const auto v = hdf5::readDataset<int>(e.value, e.name);
        for (std::size_t k = 0; k < frames; ++k)
            t.observables[k].*member = v[k];
    }
    {
        const Element e = scalarSeries("network", Kind::String);
        const auto v = readStrings(s, e.value, e.name + "/value");
        for (std::size_t k = 0; k < frames; ++k)
            t.observables[k].network = v[k];
    }
    const Element etaElement = scalarSeries("eta", Kind::Number);
    const Element gammaElement = scalarSeries("gamma", Kind::Number);

    auto parameter = [&](const char* name) {
        return h5md::numericAttribute<Real>(s, kParameters, name, 1, false)[0];
    };
    Packing<Real> base;
    base.alpha = parameter("alpha");
    base.meanDiameter = parameter("mean_diameter");
    base.seed = h5md::numericAttribute<std::uint64_t>(s, kParameters, "seed", 1, true)[0];
    const auto delta = hdf5::readDataset<Real>(deltaSet, deltaName);
    base.delta = Eigen::Map<const Vector<Real>>(delta.data(), static_cast<Eigen::Index>(n));

    const auto pos = hdf5::readDataset<Real>(position.value, position.name + "/value");
    const auto edges = hdf5::readDataset<Real>(edgesElement.value, edgesElement.name + "/value");
    const auto sigma =
        hdf5::readDataset<Real>(diameterElement.value, diameterElement.name + "/value");
    const auto eta = hdf5::readDataset<Real>(etaElement.value, etaElement.name + "/value");
    const auto gamma = hdf5::readDataset<Real>(gammaElement.value, gammaElement.name + "/value");

    t.frames.reserve(frames);
    for (std::size_t k = 0; k < frames; ++k) {
        const std::string frame = "frame " + std::to_string(k);
        const Real* e = edges.data() + 4 * k;
        for (int c = 0; c < 4; ++c)
            if (!std::isfinite(e[c]))
                bad(s.path, "particles/all/box/edges of " + frame + " contains a non-finite value");
        Packing<Real> p = base;
        p.box.Lx = e[0];
        p.box.Ly = e[3];
        p.box.gamma = gamma[k];
        p.eta = eta[k];
        const Real scale = std::abs(p.box.Lx) + std::abs(p.box.Ly);
        if (!close(e[1], Real(0), scale) || !close(e[2], p.box.gamma * p.box.Lx, scale))
            bad(s.path, "particles/all/box/edges of " + frame +
                            " is not [[Lx, 0], [gamma Lx, Ly]] for the gamma in observables/gamma");
        p.positions = Eigen::Map<const Vector<Real>>(pos.data() + 2 * n * k,
                                                     static_cast<Eigen::Index>(2 * n));
        try {
            p.validate();
        } catch (const BadInput& err) {
            bad(s.path, frame + ": " + err.what());
        }
        for (int i = 0; i < p.size(); ++i) {
            const Real d = sigma[k * n + static_cast<std::size_t>(i)];
            if (!std::isfinite(d) || !close(d, p.diameter(i), p.diameter(i)))
                bad(s.path, "particles/all/diameter of disk " + std::to_string(i) + " in " + frame +
                                " disagrees with mean_diameter (1 + eta delta)");
        }
        t.frames.push_back(std::move(p));
    }
    if (auto events = h5md::readEvents(s, frames, n)) {
        t.events = std::move(*events);
        t.hasEvents = true;
    }
    return t;
}

template <class To, class From>
Trajectory<To> convertTrajectory(const Trajectory<From>& t) {
    Trajectory<To> out;
    out.protocol = t.protocol;
    out.ensemble = t.ensemble;
    out.targetPressure = t.targetPressure;
    for (const auto& p : t.frames)
        out.frames.push_back(convertPacking<To>(p));
    for (const auto& r : t.observables) {
        StateRecord<To> q;
        q.strain = r.strain;
        q.energy = static_cast<To>(r.energy);
        q.potentialEnergy = static_cast<To>(r.potentialEnergy);
        q.pressure = static_cast<To>(r.pressure);
        q.phi = static_cast<To>(r.phi);
        q.area = static_cast<To>(r.area);
        q.stress = static_cast<To>(r.stress);
        q.modulus = static_cast<To>(r.modulus);
        q.modulusAffine = static_cast<To>(r.modulusAffine);
        q.contacts = r.contacts;
        q.contactsIso = r.contactsIso;
        q.rattlers = r.rattlers;
        q.z = r.z;
        q.gradient = static_cast<To>(r.gradient);
        q.network = r.network;
        out.observables.push_back(std::move(q));
    }
    out.events = t.events;
    out.hasEvents = t.hasEvents;
    return out;
}

} // namespace

template <class Real>
void writeTrajectory(const std::string& path, const ProtocolSpec& spec,
                     const RunResult<Real>& run) {
    checkRun(path, spec, run);
    std::string image;
    {
        const hdf5::QuietErrors quiet;
        try {
            image = fileImage("in-memory image of " + path, spec, run);
        } catch (const hdf5::Error& e) {
            throw IoError("cannot write '" + path + "': " + e.what());
        }
    }
    writeFileAtomically(path, image);
}

Precision trajectoryPrecision(const std::string& path) {
    return h5md::reading(path, [](const Source& s) {
        checkTrajectory(s);
        return h5md::readPrecision(s, kKind);
    });
}

template <class Real>
Trajectory<Real> readTrajectory(const std::string& path) {
    return h5md::reading(path, [](const Source& s) {
        checkTrajectory(s);
        const Precision stored = h5md::readPrecision(s, kKind);
        if (stored == precisionOf<Real>())
            return readContents<Real>(s);
        // Read in the file's own precision (so the consistency checks see the stored bits), then
        // round or widen, and check again: rounding can move a marginal state out of validity.
        Trajectory<Real> t = stored == Precision::Double
                                 ? convertTrajectory<Real>(readContents<double>(s))
                                 : convertTrajectory<Real>(readContents<long double>(s));
        for (std::size_t k = 0; k < t.frames.size(); ++k) {
            try {
                t.frames[k].validate();
            } catch (const BadInput& e) {
                bad(s.path, std::string("after conversion to ") + toString(precisionOf<Real>()) +
                                ": frame " + std::to_string(k) + ": " + e.what());
            }
        }
        return t;
    });
}

bool isTrajectoryFile(const std::string& path) {
    return h5md::reading(path, [](const Source& s) {
        return hdf5::exists(s.file, kClock) && hdf5::objectType(s.file, kClock) == H5O_TYPE_GROUP;
    });
}

template <class Real>
Packing<Real> readTrajectoryFrame(const std::string& path, long frame) {
    Trajectory<Real> t = readTrajectory<Real>(path);
    return std::move(t.frames[frameIndex(path, frame, t.frames.size())]);
}

template void writeTrajectory(const std::string&, const ProtocolSpec&, const RunResult<double>&);
template void writeTrajectory(const std::string&, const ProtocolSpec&,
                              const RunResult<long double>&);
template Trajectory<double> readTrajectory(const std::string&);
template Trajectory<long double> readTrajectory(const std::string&);
template Packing<double> readTrajectoryFrame(const std::string&, long);
template Packing<long double> readTrajectoryFrame(const std::string&, long);

} // namespace jamscope
