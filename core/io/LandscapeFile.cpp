#include "io/LandscapeFile.hpp"
#include "Error.hpp"
#include "io/AtomicFile.hpp"
#include "io/H5mdCommon.hpp"
#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

namespace jamscope {

namespace {

using h5md::bad;
using h5md::kParameters;
using h5md::Source;
using hdf5::Group;

const char* const kKind = "landscape";
const char* const kSource = "particles/source";
const char* const kRoot = "landscape";
constexpr int kVersion = 1;

// ---- the per-cell scalars --------------------------------------------------------------------
// One table for writing and reading, so that the two cannot drift apart.

template <class Real>
std::vector<std::pair<const char*, Real LandscapeCell<Real>::*>> realFields() {
    using C = LandscapeCell<Real>;
    return {{"energy", &C::energy},
            {"pressure", &C::pressure},
            {"stress", &C::stress},
            {"modulus", &C::modulus},
            {"stress_rate", &C::stressRate},
            {"pressure_rate", &C::pressureRate},
            {"phi", &C::phi},
            {"force_balance", &C::forceBalance},
            {"eta", &C::eta}};
}

template <class Real>
std::vector<std::pair<const char*, int LandscapeCell<Real>::*>> intFields() {
    using C = LandscapeCell<Real>;
    return {
        {"contacts", &C::contacts}, {"contacts_iso", &C::contactsIso}, {"rattlers", &C::rattlers}};
}

template <class Real>
std::vector<std::pair<const char*, Real Box<Real>::*>> boxFields() {
    using B = Box<Real>;
    return {{"Lx", &B::Lx}, {"Ly", &B::Ly}, {"gamma", &B::gamma}};
}

// ---- writing ---------------------------------------------------------------------------------

/// A dataset holding data (already in the memory layout of type): chunked in whole leading rows
/// of about 1 MiB with a Fletcher-32 checksum (a damaged file is reported, not read as wrong
/// numbers). An empty one is contiguous: there is nothing to checksum.
void writeChecked(hid_t parent, const std::string& name, hid_t type,
                  const std::vector<hsize_t>& dims, const void* data) {
    using namespace hdf5;
    const Dataspace space = makeSpace(dims);
    const PropertyList dcpl = creationProperties(H5P_DATASET_CREATE);
    const hsize_t count = elementCount(dims);
    if (count > 0) {
        check(H5Pset_fletcher32(dcpl), "cannot add a checksum to '" + name + "'");
        const std::size_t rowBytes = std::max<std::size_t>(1, H5Tget_size(type) * count / dims[0]);
        std::vector<hsize_t> chunk = dims;
        chunk[0] = std::clamp<hsize_t>((hsize_t(1) << 20) / rowBytes, 1, dims[0]);
        check(H5Pset_chunk(dcpl, static_cast<int>(chunk.size()), chunk.data()),
              "cannot set the chunks of '" + name + "'");
    }
    const Dataset d(H5Dcreate2(parent, name.c_str(), type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT),
                    "cannot create dataset '" + name + "'");
    if (count > 0)
        check(H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
              "cannot write dataset '" + name + "'");
}

template <class T>
void put(hid_t parent, const std::string& name, const std::vector<T>& values,
         std::vector<hsize_t> dims = {}) {
    if (dims.empty())
        dims = {values.size()};
    writeChecked(parent, name, hdf5::nativeType<T>(), dims,
                 hdf5::zeroPadded(values.data(), values.size()).data());
}

/// Fixed-length strings, the type H5MD asks for and every reader understands.
void putStrings(hid_t parent, const std::string& name, const std::vector<std::string>& values) {
    std::size_t width = 1;
    for (const auto& v : values)
        width = std::max(width, v.size() + 1);
    std::vector<char> buffer(width * values.size(), '\0');
    for (std::size_t k = 0; k < values.size(); ++k)
        values[k].copy(buffer.data() + k * width, values[k].size());
    writeChecked(parent, name, hdf5::fixedStringType(width), {values.size()}, buffer.data());
}

void putPairs(hid_t parent, const std::string& name, const std::vector<PairImage>& pairs) {
    std::vector<int> flat;
    flat.reserve(4 * pairs.size());
    for (const PairImage& q : pairs)
        flat.insert(flat.end(), {q.i, q.j, q.n1, q.n2});
    put(parent, name, flat, {pairs.size(), 4});
}

/// Ragged lists of pairs as offsets [n + 1] and the concatenated pairs.
void putPairLists(hid_t parent, const std::string& offsetName, const std::string& name,
                  const std::vector<const std::vector<PairImage>*>& lists) {
    std::vector<int> offset{0};
    std::vector<PairImage> all;
    for (const auto* l : lists) {
        all.insert(all.end(), l->begin(), l->end());
        offset.push_back(static_cast<int>(all.size()));
    }
    put(parent, offsetName, offset);
    putPairs(parent, name, all);
}

template <class Real>
void writeSource(hid_t file, const Packing<Real>& p) {
    using namespace hdf5;
    const Group particles = createGroup(file, "particles");
    const Group source = createGroup(particles, "source");
    const Group box = createGroup(source, "box");
    writeScalarAttribute<int>(box, "dimension", 2);
    writeStringArrayAttribute(box, "boundary", {"periodic", "periodic"});
    put<Real>(box, "edges", {p.box.Lx, Real(0), p.box.gamma * p.box.Lx, p.box.Ly}, {2, 2});
    const hsize_t n = static_cast<hsize_t>(p.size());
    put(source, "position", std::vector<Real>(p.positions.data(), p.positions.data() + 2 * n),
        {n, 2});
    std::vector<Real> sigma(n);
    for (int i = 0; i < p.size(); ++i)
        sigma[i] = p.diameter(i);
    put(source, "diameter", sigma);
    put(source, "delta", std::vector<Real>(p.delta.data(), p.delta.data() + n));
}

void writeAxis(hid_t group, const std::string& name, const Axis& a) {
    hdf5::writeAttribute<double>(group, name, {a.start, a.step, double(a.count)});
}

template <class Real>
void writeParameters(hid_t file, const Landscape<Real>& ls) {
    using namespace hdf5;
    const LandscapeSpec& s = ls.spec;
    const Group par = createGroup(file, kParameters);
    writeScalarAttribute<int>(par, "landscape_version", kVersion);
    writeStringAttribute(par, "protocol", toString(s.strain));
    writeStringAttribute(par, "strain_name", strainName(s.strain));
    writeAxis(par, "strain_axis", s.strainAxis);
    writeAxis(par, "phi_axis", s.phiAxis);
    writeScalarAttribute<double>(par, "below", s.below);
    writeScalarAttribute<double>(par, "jammed_pressure", s.jammedPressure);
    writeScalarAttribute<double>(par, "tolerance", s.tolerance);
    writeScalarAttribute<double>(par, "refine", s.refine);
    writeScalarAttribute<double>(par, "approach_step", s.approachStep);
    const Packing<Real>& p = ls.source;
    writeScalarAttribute<Real>(par, "alpha", p.alpha);
    writeScalarAttribute<Real>(par, "eta", p.eta);
    writeScalarAttribute<Real>(par, "mean_diameter", p.meanDiameter);
    writeScalarAttribute<Real>(par, "gamma", p.box.gamma);
    writeScalarAttribute<Real>(par, "Lx", p.box.Lx);
    writeScalarAttribute<Real>(par, "Ly", p.box.Ly);
    writeScalarAttribute<std::uint64_t>(par, "seed", p.seed);
    writeStringAttribute(par, "precision", toString(precisionOf<Real>()));
}

template <class Real>
void writeColumns(hid_t root, const Landscape<Real>& ls) {
    const Group columns = hdf5::createGroup(root, "columns");
    const std::size_t C = ls.columns.size(), n = ls.source.size();
    std::vector<int> finished(C);
    std::vector<std::string> reason(C);
    std::vector<std::uint64_t> minimizations(C);
    std::vector<Real> position(C * 2 * n), Lx(C), Ly(C), gamma(C), eta(C);
    for (std::size_t j = 0; j < C; ++j) {
        const ColumnResult<Real>& c = ls.columns[j];
        finished[j] = c.finished ? 1 : 0;
        reason[j] = c.finished ? c.stopReason : "";
        minimizations[j] = c.finished ? static_cast<std::uint64_t>(c.minimizations) : 0;
        const Packing<Real>& start = ls.starts[j];
        std::copy_n(start.positions.data(), 2 * n, position.begin() + 2 * n * j);
        Lx[j] = start.box.Lx;
        Ly[j] = start.box.Ly;
        gamma[j] = start.box.gamma;
        eta[j] = start.eta;
    }
    put(columns, "finished", finished);
    putStrings(columns, "stop_reason", reason);
    put(columns, "minimizations", minimizations);
    put(columns, "start_position", position, {C, n, 2});
    put(columns, "start_Lx", Lx);
    put(columns, "start_Ly", Ly);
    put(columns, "start_gamma", gamma);
    put(columns, "start_eta", eta);
}

template <class Real>
void writeCells(hid_t root, const Landscape<Real>& ls, const LandscapeAnalysis& a) {
    const Group cells = hdf5::createGroup(root, "cells");
    const std::size_t C = a.columns, R = a.rows, n = ls.source.size();
    const std::vector<hsize_t> dims{C, R};
    const LandscapeCell<Real> none;
    auto cellAt = [&](std::size_t j, std::size_t k) -> const LandscapeCell<Real>& {
        const auto& column = ls.columns[j];
        return column.finished && column.cells[k].computed ? column.cells[k] : none;
    };
    auto field = [&](auto get) {
        using T = std::decay_t<decltype(get(none))>;
        std::vector<T> v(C * R);
        for (std::size_t j = 0; j < C; ++j)
            for (std::size_t k = 0; k < R; ++k)
                v[j * R + k] = get(cellAt(j, k));
        return v;
    };
    put(cells, "network", a.cellNetwork, dims);
    put(cells, "family", a.cellFamily, dims);
    put(cells, "jammed", field([](const LandscapeCell<Real>& c) { return c.jammed ? 1 : 0; }),
        dims);
    for (const auto& [name, member] : intFields<Real>())
        put(cells, name, field([m = member](const LandscapeCell<Real>& c) { return c.*m; }), dims);
    put(cells, "status",
        field([](const LandscapeCell<Real>& c) { return static_cast<int>(c.status); }), dims);
    put(cells, "z", field([](const LandscapeCell<Real>& c) { return c.z; }), dims);
    for (const auto& [name, member] : realFields<Real>())
        put(cells, name, field([m = member](const LandscapeCell<Real>& c) { return c.*m; }), dims);
    for (const auto& [name, member] : boxFields<Real>())
        put(cells, name, field([m = member](const LandscapeCell<Real>& c) { return c.box.*m; }),
            dims);
    std::vector<Real> position(C * R * 2 * n, Real(0));
    for (std::size_t j = 0; j < C; ++j)
        for (std::size_t k = 0; k < R; ++k)
            if (const auto& c = cellAt(j, k); c.computed)
                std::copy_n(c.positions.data(), 2 * n, position.begin() + 2 * n * (j * R + k));
    put(cells, "position", position, {C, R, n, 2});
}

void writeNetworks(hid_t root, const LandscapeAnalysis& a) {
    const Group networks = hdf5::createGroup(root, "networks");
    std::vector<std::string> identity;
    std::vector<int> count;
    std::vector<const std::vector<PairImage>*> lists;
    for (const auto& n : a.networks) {
        identity.push_back(networkIdentity(n));
        count.push_back(static_cast<int>(n.size()));
        lists.push_back(&n);
    }
    putStrings(networks, "identity", identity);
    put(networks, "contact_count", count);
    putPairLists(networks, "offset", "contacts", lists);
}

/// A table of located changes: their coordinate (named `at`: phi along a column, the strain along a
/// seam), bracket, type, dU, dG, displacement excess, and the contacts added and removed.
void putChanges(hid_t group, const std::string& at,
                const std::vector<const ContactChange*>& changes) {
    std::vector<int> type;
    std::vector<double> where, bracket, dEnergy, dModulus, excess;
    std::vector<const std::vector<PairImage>*> added, removed;
    for (const ContactChange* c : changes) {
        type.push_back(static_cast<int>(c->type));
        where.push_back(c->strain);
        bracket.insert(bracket.end(), {c->bracketLow, c->bracketHigh});
        dEnergy.push_back(c->dEnergy);
        dModulus.push_back(c->dModulus);
        excess.push_back(c->displacementExcess);
        added.push_back(&c->added);
        removed.push_back(&c->removed);
    }
    put(group, "type", type);
    put(group, at, where);
    put(group, "bracket", bracket, {where.size(), 2});
    put(group, "d_energy", dEnergy);
    put(group, "d_modulus", dModulus);
    put(group, "displacement_excess", excess);
    putPairLists(group, "added_offset", "added", added);
    putPairLists(group, "removed_offset", "removed", removed);
}

template <class Real>
void writeEvents(hid_t root, const Landscape<Real>& ls, const LandscapeAnalysis& a) {
    const Group events = hdf5::createGroup(root, "events");
    std::vector<int> column, cell, before, after;
    std::vector<double> pressure;
    std::vector<const ContactChange*> changes;
    for (const auto& c : ls.columns) {
        if (!c.finished)
            continue;
        for (const ColumnEvent& e : c.events) {
            column.push_back(c.index);
            cell.push_back(e.cell);
            before.push_back(a.networkIndex(*e.before));
            after.push_back(a.networkIndex(*e.after));
            pressure.push_back(e.pressure);
            changes.push_back(&e.change);
        }
    }
    put(events, "column", column);
    put(events, "cell", cell);
    put(events, "network_before", before);
    put(events, "network_after", after);
    put(events, "pressure", pressure);
    putChanges(events, "phi", changes);
}

template <class Real>
void writeSeams(hid_t root, const Landscape<Real>& ls) {
    const Group seams = hdf5::createGroup(root, "seams");
    std::vector<int> finished, crossingOffset{0}, row, fromRight, reaches, changeOffset{0};
    std::vector<std::uint64_t> minimizations;
    std::vector<std::string> reason;
    std::vector<double> residuals;
    std::vector<const ContactChange*> changes;
    for (const SeamResult& seam : ls.seams) {
        finished.push_back(seam.finished ? 1 : 0);
        minimizations.push_back(seam.finished ? static_cast<std::uint64_t>(seam.minimizations) : 0);
        if (seam.finished)
            for (const SeamCrossing& c : seam.crossings) {
                row.push_back(c.row);
                fromRight.push_back(c.fromRight ? 1 : 0);
                reaches.push_back(c.reaches ? 1 : 0);
                reason.push_back(c.stopReason);
                residuals.insert(residuals.end(),
                                 {c.stressResidual, c.pressureResidual, c.displacementResidual});
                for (const ContactChange& change : c.changes)
                    changes.push_back(&change);
                changeOffset.push_back(static_cast<int>(changes.size()));
            }
        crossingOffset.push_back(static_cast<int>(row.size()));
    }
    put(seams, "finished", finished);
    put(seams, "minimizations", minimizations);
    put(seams, "crossing_offset", crossingOffset);
    put(seams, "row", row);
    put(seams, "from_right", fromRight);
    put(seams, "reaches", reaches);
    putStrings(seams, "stop_reason", reason);
    put(seams, "residuals", residuals, {row.size(), 3});
    put(seams, "change_offset", changeOffset);
    const Group g = hdf5::createGroup(seams, "changes");
    putChanges(g, "strain", changes);
}

void writeFamilies(hid_t root, const LandscapeAnalysis& a) {
    const Group families = hdf5::createGroup(root, "families");
    std::vector<int> network, contacts, iso, cells, bounds, offset{0}, neighbors;
    std::vector<double> z, area, pressure;
    for (const Family& f : a.families) {
        network.push_back(f.network);
        contacts.push_back(f.contacts);
        iso.push_back(f.contactsIso);
        cells.push_back(f.cells);
        z.push_back(f.z);
        area.push_back(f.area);
        bounds.insert(bounds.end(), {f.columnMin, f.columnMax, f.rowMin, f.rowMax});
        pressure.insert(pressure.end(), {f.pressureMin, f.pressureMax});
        for (const FamilyNeighbor& n : f.neighbors)
            neighbors.insert(neighbors.end(), {n.family, n.pointEdges, n.jumpEdges});
        offset.push_back(static_cast<int>(neighbors.size() / 3));
    }
    const std::size_t F = a.families.size();
    put(families, "network", network);
    put(families, "contacts", contacts);
    put(families, "contacts_iso", iso);
    put(families, "cells", cells);
    put(families, "z", z);
    put(families, "area", area);
    put(families, "bounds", bounds, {F, 4});
    put(families, "pressure_range", pressure, {F, 2});
    put(families, "neighbor_offset", offset);
    put(families, "neighbors", neighbors, {neighbors.size() / 3, 3});
}

void writeBoundaries(hid_t root, const LandscapeAnalysis& a) {
    const Group g = hdf5::createGroup(root, "boundaries");
    std::vector<int> cell, direction, families, type, events;
    std::vector<double> position, residuals;
    for (const Boundary& b : a.boundaries) {
        position.push_back(b.position);
        cell.insert(cell.end(), {b.column, b.row});
        direction.push_back(static_cast<int>(b.direction));
        families.insert(families.end(), {b.familyA, b.familyB});
        type.push_back(static_cast<int>(b.type));
        events.push_back(b.events);
        residuals.insert(residuals.end(),
                         {b.stressResidual, b.pressureResidual, b.displacementResidual});
    }
    const std::size_t B = a.boundaries.size();
    put(g, "cell", cell, {B, 2});
    put(g, "direction", direction);
    put(g, "families", families, {B, 2});
    put(g, "type", type);
    put(g, "events", events);
    put(g, "position", position);
    put(g, "residuals", residuals, {B, 3});
}

void writeLines(hid_t root, const LandscapeAnalysis& a) {
    const Group g = hdf5::createGroup(root, "lines");
    std::vector<int> families, type, edges;
    std::vector<double> extent, pressure;
    for (const BoundaryLine& l : a.lines) {
        families.insert(families.end(), {l.familyA, l.familyB});
        type.push_back(static_cast<int>(l.type));
        edges.insert(edges.end(), {l.strainEdges, l.phiEdges, l.events});
        extent.insert(extent.end(), {l.strainMin, l.strainMax, l.phiMin, l.phiMax});
        pressure.push_back(l.pressureMin);
    }
    const std::size_t L = a.lines.size();
    put(g, "families", families, {L, 2});
    put(g, "type", type);
    put(g, "edges", edges, {L, 3});
    put(g, "extent", extent, {L, 4});
    put(g, "pressure_min", pressure);
}

void writeMerges(hid_t root, const LandscapeAnalysis& a) {
    const Group g = hdf5::createGroup(root, "merges");
    std::vector<int> families, rows;
    std::vector<double> tip, width;
    for (const MergePoint& m : a.merges) {
        families.insert(families.end(), {m.family, m.familyA, m.familyB});
        tip.insert(tip.end(), {m.strain, m.phi, m.pressure});
        rows.push_back(m.rows);
        width.insert(width.end(),
                     {m.lowestWidth, m.lowestPressure, m.widthAtZeroPressure, m.widthPerPressure});
    }
    const std::size_t G = a.merges.size();
    put(g, "families", families, {G, 3});
    put(g, "tip", tip, {G, 3});
    put(g, "rows", rows);
    put(g, "width", width, {G, 4});
}

template <class Real>
std::string fileImage(const std::string& label, const Landscape<Real>& ls,
                      const LandscapeAnalysis& a) {
    const std::size_t cells = std::size_t(a.columns) * a.rows;
    const std::size_t estimate =
        cells * (2 * ls.source.size() + 24) * sizeof(Real) + (std::size_t(1) << 20);
    hdf5::File f = h5md::createInMemory(label, estimate);
    h5md::writeHeader(f);
    writeSource(f, ls.source);
    writeParameters(f, ls);
    const Group root = hdf5::createGroup(f, kRoot);
    writeColumns(root, ls);
    writeCells(root, ls, a);
    writeNetworks(root, a);
    writeEvents(root, ls, a);
    writeSeams(root, ls);
    writeFamilies(root, a);
    writeBoundaries(root, a);
    writeLines(root, a);
    writeMerges(root, a);
    return h5md::takeImage(f);
}

// ---- reading ---------------------------------------------------------------------------------

/// Opens a dataset after checking its type class, its shape and that the file really holds its
/// bytes, so that a damaged or forged file can never make the reader allocate more than the file
/// stores.
hdf5::Dataset requireDataset(const Source& s, const std::string& name,
                             const std::vector<hsize_t>& shape, H5T_class_t typeClass) {
    if (!hdf5::exists(s.file, name))
        bad(s.path, "missing dataset '" + name + "'");
    if (hdf5::objectType(s.file, name) != H5O_TYPE_DATASET)
        bad(s.path, "'" + name + "' should be a dataset");
    hdf5::Dataset d = hdf5::openDataset(s.file, name);
    const H5T_class_t c = hdf5::typeClass(d, false);
    const bool numeric =
        typeClass == H5T_FLOAT ? (c == H5T_FLOAT || c == H5T_INTEGER) : c == typeClass;
    if (!numeric)
        bad(s.path, "dataset '" + name + "' should be " +
                        (typeClass == H5T_STRING    ? "of strings"
                         : typeClass == H5T_INTEGER ? "of integers"
                                                    : "numeric"));
    const auto actual = hdf5::datasetShape(d);
    if (actual != shape)
        bad(s.path, "dataset '" + name + "' has shape " + hdf5::shapeString(actual) +
                        ", expected " + hdf5::shapeString(shape));
    const hdf5::Datatype type(H5Dget_type(d), "cannot get the type of '" + name + "'");
    const double bytes = double(hdf5::elementCount(shape)) * double(H5Tget_size(type));
    if (bytes > 0 && double(H5Dget_storage_size(d)) < bytes)
        bad(s.path, "dataset '" + name + "' of shape " + hdf5::shapeString(shape) +
                        " is not stored in the file (truncated or damaged)");
    return d;
}

template <class T>
std::vector<T> get(const Source& s, const std::string& name, const std::vector<hsize_t>& shape) {
    const H5T_class_t kind = std::is_integral_v<T> ? H5T_INTEGER : H5T_FLOAT;
    return hdf5::readDataset<T>(requireDataset(s, name, shape, kind), name);
}

std::vector<std::string> getStrings(const Source& s, const std::string& name, hsize_t count) {
    using namespace hdf5;
    const Dataset d = requireDataset(s, name, {count}, H5T_STRING);
    const Datatype fileType(H5Dget_type(d), "cannot get the type of '" + name + "'");
    if (H5Tis_variable_str(fileType) != 0)
        bad(s.path, "dataset '" + name + "' should hold fixed-length strings");
    const std::size_t width = H5Tget_size(fileType);
    const Datatype memType = fixedStringType(width);
    std::vector<char> buffer(width * count, '\0');
    if (count > 0)
        check(H5Dread(d, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data()),
              "cannot read dataset '" + name + "'");
    std::vector<std::string> out;
    for (std::size_t k = 0; k < count; ++k) {
        const char* p = buffer.data() + k * width;
        out.emplace_back(p, std::find(p, p + width, '\0') - p);
    }
    return out;
}

/// A count read from the file (an offset's last entry, an axis count) as a size, refused when
/// negative.
hsize_t sizeOf(const Source& s, long long v, const std::string& what) {
    if (v < 0)
        bad(s.path, what + " is negative");
    return static_cast<hsize_t>(v);
}

/// Checks that offsets start at 0, never decrease, and returns their last entry.
hsize_t checkOffsets(const Source& s, const std::vector<int>& offset, const std::string& name) {
    if (offset.empty() || offset.front() != 0)
        bad(s.path, "'" + name + "' must start at 0");
    for (std::size_t k = 1; k < offset.size(); ++k)
        if (offset[k] < offset[k - 1])
            bad(s.path, "'" + name + "' decreases at entry " + std::to_string(k));
    return sizeOf(s, offset.back(), name);
}

std::vector<std::vector<PairImage>> getPairLists(const Source& s, const std::string& offsetName,
                                                 const std::string& name, hsize_t lists, int n) {
    const auto offset = get<int>(s, offsetName, {lists + 1});
    const hsize_t total = checkOffsets(s, offset, offsetName);
    const auto flat = get<int>(s, name, {total, 4});
    std::vector<std::vector<PairImage>> out(lists);
    for (hsize_t l = 0; l < lists; ++l)
        for (int k = offset[l]; k < offset[l + 1]; ++k) {
            const PairImage q{flat[4 * k], flat[4 * k + 1], flat[4 * k + 2], flat[4 * k + 3]};
            if (q.i < 0 || q.j <= q.i || q.j >= n)
                bad(s.path, "'" + name + "' entry " + std::to_string(k) +
                                " is not a pair of disks 0 <= i < j < N");
            out[l].push_back(q);
        }
    for (auto& l : out)
        if (!std::is_sorted(l.begin(), l.end()))
            bad(s.path, "the pairs of a list in '" + name + "' are not sorted");
    return out;
}

Axis readAxis(const Source& s, const std::string& name) {
    const auto v = h5md::numericAttribute<double>(s, kParameters, name, 3, false);
    if (!(v[2] >= 1 && v[2] <= 1e7 && v[2] == std::floor(v[2])))
        bad(s.path, "parameters/" + name + " has no valid count");
    return {v[0], v[1], static_cast<int>(v[2])};
}

LandscapeSpec readSpec(const Source& s) {
    h5md::requireGroup(s, kParameters, kKind);
    const auto version = h5md::numericAttribute<int>(s, kParameters, "landscape_version", 1, true);
    if (version[0] != kVersion)
        bad(s.path, "landscape file version " + std::to_string(version[0]) +
                        " is not supported (need " + std::to_string(kVersion) + ")");
    LandscapeSpec spec;
    try {
        spec.strain = parseLandscapeKind(h5md::singleString(s, kParameters, "protocol"));
    } catch (const BadInput& e) {
        bad(s.path, std::string("parameters/protocol: ") + e.what());
    }
    spec.strainAxis = readAxis(s, "strain_axis");
    spec.phiAxis = readAxis(s, "phi_axis");
    auto number = [&](const char* name) {
        return h5md::numericAttribute<double>(s, kParameters, name, 1, false)[0];
    };
    spec.below = number("below");
    spec.jammedPressure = number("jammed_pressure");
    spec.tolerance = number("tolerance");
    spec.refine = number("refine");
    spec.approachStep = number("approach_step");
    try {
        spec.validate();
    } catch (const BadInput& e) {
        bad(s.path, std::string("inconsistent parameters: ") + e.what());
    }
    return spec;
}

template <class Real>
Packing<Real> readSource(const Source& s) {
    h5md::requireGroup(s, kSource, kKind);
    const std::string src = kSource;
    const std::string position = src + "/position";
    if (!hdf5::exists(s.file, position))
        bad(s.path, "missing dataset '" + position + "'");
    const auto shape = hdf5::datasetShape(hdf5::openDataset(s.file, position));
    if (shape.size() != 2 || shape[1] != 2 || shape[0] == 0 || shape[0] > 1000000)
        bad(s.path, "dataset '" + position + "' has shape " + hdf5::shapeString(shape) +
                        ", expected N x 2 with 0 < N <= 1000000");
    const hsize_t n = shape[0];
    auto parameter = [&](const char* name) {
        return h5md::numericAttribute<Real>(s, kParameters, name, 1, false)[0];
    };
    Packing<Real> p;
    p.alpha = parameter("alpha");
    p.eta = parameter("eta");
    p.meanDiameter = parameter("mean_diameter");
    p.box = {parameter("Lx"), parameter("Ly"), parameter("gamma")};
    p.seed = h5md::numericAttribute<std::uint64_t>(s, kParameters, "seed", 1, true)[0];
    const auto pos = get<Real>(s, position, {n, 2});
    const auto delta = get<Real>(s, src + "/delta", {n});
    p.positions = Eigen::Map<const Vector<Real>>(pos.data(), Eigen::Index(2 * n));
    p.delta = Eigen::Map<const Vector<Real>>(delta.data(), Eigen::Index(n));
    try {
        p.validate();
    } catch (const BadInput& e) {
        bad(s.path, std::string("the source packing: ") + e.what());
    }
    // The derived copies must be the ones written from these values.
    const auto edges = get<Real>(s, src + "/box/edges", {2, 2});
    const auto sigma = get<Real>(s, src + "/diameter", {n});
    bool same = edges == std::vector<Real>{p.box.Lx, Real(0), p.box.gamma * p.box.Lx, p.box.Ly};
    for (int i = 0; i < p.size(); ++i)
        same = same && sigma[i] == p.diameter(i);
    if (!same)
        bad(s.path, "particles/source/box/edges or diameter disagree with the parameters");
    return p;
}

template <class Real>
void readColumns(const Source& s, Landscape<Real>& ls) {
    const std::string g = std::string(kRoot) + "/columns/";
    const hsize_t C = ls.spec.strainAxis.count, n = ls.source.size();
    const auto finished = get<int>(s, g + "finished", {C});
    const auto reason = getStrings(s, g + "stop_reason", C);
    const auto minimizations = get<std::uint64_t>(s, g + "minimizations", {C});
    const auto position = get<Real>(s, g + "start_position", {C, n, 2});
    const auto Lx = get<Real>(s, g + "start_Lx", {C});
    const auto Ly = get<Real>(s, g + "start_Ly", {C});
    const auto gamma = get<Real>(s, g + "start_gamma", {C});
    const auto eta = get<Real>(s, g + "start_eta", {C});
    ls.columns.resize(C);
    for (hsize_t j = 0; j < C; ++j) {
        Packing<Real> p = ls.source;
        p.box = {Lx[j], Ly[j], gamma[j]};
        p.eta = eta[j];
        p.positions =
            Eigen::Map<const Vector<Real>>(position.data() + 2 * n * j, Eigen::Index(2 * n));
        try {
            p.validate();
        } catch (const BadInput& e) {
            bad(s.path, "the start of column " + std::to_string(j) + ": " + e.what());
        }
        ls.starts.push_back(std::move(p));
        ColumnResult<Real>& c = ls.columns[j];
        c.index = static_cast<int>(j);
        if (finished[j] != 0 && finished[j] != 1)
            bad(s.path, "landscape/columns/finished must be 0 or 1");
        c.finished = finished[j] == 1;
        c.stopReason = reason[j];
        c.minimizations = static_cast<long>(minimizations[j]);
    }
}

template <class Real>
void readCells(const Source& s, Landscape<Real>& ls, LandscapeAnalysis& a) {
    const std::string g = std::string(kRoot) + "/cells/";
    const hsize_t C = a.columns, R = a.rows, n = ls.source.size();
    const std::vector<hsize_t> dims{C, R};
    a.cellNetwork = get<int>(s, g + "network", dims);
    a.cellFamily = get<int>(s, g + "family", dims);
    const auto jammed = get<int>(s, g + "jammed", dims);
    const auto status = get<int>(s, g + "status", dims);
    const auto z = get<double>(s, g + "z", dims);
    std::vector<std::vector<int>> ints;
    for (const auto& field : intFields<Real>())
        ints.push_back(get<int>(s, g + field.first, dims));
    std::vector<std::vector<Real>> reals, box;
    for (const auto& field : realFields<Real>())
        reals.push_back(get<Real>(s, g + field.first, dims));
    for (const auto& field : boxFields<Real>())
        box.push_back(get<Real>(s, g + field.first, dims));
    const auto position = get<Real>(s, g + "position", {C, R, n, 2});
    const int networks = static_cast<int>(a.networks.size());
    std::vector<NetworkPtr> shared;
    for (const auto& net : a.networks)
        shared.push_back(std::make_shared<const std::vector<PairImage>>(net));
    for (hsize_t j = 0; j < C; ++j) {
        ColumnResult<Real>& column = ls.columns[j];
        if (column.finished)
            column.cells.resize(R);
        for (hsize_t k = 0; k < R; ++k) {
            const hsize_t at = j * R + k;
            const int net = a.cellNetwork[at];
            if (net < -1 || net >= networks || (net >= 0 && !column.finished))
                bad(s.path, "landscape/cells/network of cell (" + std::to_string(j) + ", " +
                                std::to_string(k) + ") is not a network of a finished column");
            if (net < 0)
                continue;
            if (status[at] < 0 || status[at] > static_cast<int>(MinimizationStatus::Unstable))
                bad(s.path, "landscape/cells/status has an unknown value");
            LandscapeCell<Real>& c = column.cells[k];
            c.computed = true;
            c.network = shared[net];
            c.jammed = jammed[at] != 0;
            c.status = static_cast<MinimizationStatus>(status[at]);
            c.z = z[at];
            for (std::size_t f = 0; f < ints.size(); ++f)
                c.*(intFields<Real>()[f].second) = ints[f][at];
            for (std::size_t f = 0; f < reals.size(); ++f)
                c.*(realFields<Real>()[f].second) = reals[f][at];
            for (std::size_t f = 0; f < box.size(); ++f)
                c.box.*(boxFields<Real>()[f].second) = box[f][at];
            c.positions =
                Eigen::Map<const Vector<Real>>(position.data() + 2 * n * at, Eigen::Index(2 * n));
        }
    }
}

void readNetworks(const Source& s, LandscapeAnalysis& a, int n) {
    const std::string g = std::string(kRoot) + "/networks/";
    if (!hdf5::exists(s.file, g + "identity"))
        bad(s.path, "missing dataset '" + g + "identity'");
    const auto shape = hdf5::datasetShape(hdf5::openDataset(s.file, g + "identity"));
    if (shape.size() != 1)
        bad(s.path, "dataset '" + g + "identity' should be one-dimensional");
    const hsize_t M = shape[0];
    const auto identity = getStrings(s, g + "identity", M);
    a.networks = getPairLists(s, g + "offset", g + "contacts", M, n);
    for (hsize_t m = 0; m < M; ++m) {
        if (networkIdentity(a.networks[m]) != identity[m])
            bad(s.path, "network " + std::to_string(m) +
                            ": its identity does not match its "
                            "contacts");
        if (!a.lookup.emplace(a.networks[m], static_cast<int>(m)).second)
            bad(s.path, "network " + std::to_string(m) + " appears twice");
    }
}

/// The length of a one-dimensional table, from its named dataset.
hsize_t tableLength(const Source& s, const std::string& name) {
    if (!hdf5::exists(s.file, name))
        bad(s.path, "missing dataset '" + name + "'");
    const auto shape = hdf5::datasetShape(hdf5::openDataset(s.file, name));
    if (shape.size() != 1)
        bad(s.path, "dataset '" + name + "' should be one-dimensional");
    return shape[0];
}

/// Reads a table written by putChanges with n rows (N disks).
std::vector<ContactChange> getChanges(const Source& s, const std::string& g, const std::string& at,
                                      hsize_t n, int disks) {
    const auto type = get<int>(s, g + "type", {n});
    const auto where = get<double>(s, g + at, {n});
    const auto bracket = get<double>(s, g + "bracket", {n, 2});
    const auto dEnergy = get<double>(s, g + "d_energy", {n});
    const auto dModulus = get<double>(s, g + "d_modulus", {n});
    const auto excess = get<double>(s, g + "displacement_excess", {n});
    const auto added = getPairLists(s, g + "added_offset", g + "added", n, disks);
    const auto removed = getPairLists(s, g + "removed_offset", g + "removed", n, disks);
    std::vector<ContactChange> out(n);
    for (hsize_t e = 0; e < n; ++e) {
        if (type[e] != 0 && type[e] != 1)
            bad(s.path, "'" + g + "type' entry " + std::to_string(e) + " is neither 0 nor 1");
        ContactChange& c = out[e];
        c.type = static_cast<ChangeType>(type[e]);
        c.strain = where[e];
        c.bracketLow = bracket[2 * e];
        c.bracketHigh = bracket[2 * e + 1];
        c.dEnergy = dEnergy[e];
        c.dModulus = dModulus[e];
        c.displacementExcess = excess[e];
        c.added = added[e];
        c.removed = removed[e];
    }
    return out;
}

template <class Real>
void readEvents(const Source& s, Landscape<Real>& ls, const LandscapeAnalysis& a) {
    const std::string g = std::string(kRoot) + "/events/";
    const hsize_t E = tableLength(s, g + "column");
    const auto column = get<int>(s, g + "column", {E});
    const auto cell = get<int>(s, g + "cell", {E});
    const auto before = get<int>(s, g + "network_before", {E});
    const auto after = get<int>(s, g + "network_after", {E});
    const auto pressure = get<double>(s, g + "pressure", {E});
    std::vector<ContactChange> changes = getChanges(s, g, "phi", E, ls.source.size());
    std::vector<NetworkPtr> shared;
    for (const auto& net : a.networks)
        shared.push_back(std::make_shared<const std::vector<PairImage>>(net));
    const int networks = static_cast<int>(a.networks.size());
    for (hsize_t e = 0; e < E; ++e) {
        const std::string which = "event " + std::to_string(e);
        if (column[e] < 0 || column[e] >= a.columns || !ls.columns[column[e]].finished)
            bad(s.path, which + " is not in a finished column");
        if (e > 0 &&
            (column[e] < column[e - 1] || (column[e] == column[e - 1] && cell[e] < cell[e - 1])))
            bad(s.path, which + " is out of order (events are stored column by column, along "
                                "each column)");
        if (cell[e] < 0 || cell[e] >= a.rows || before[e] < 0 || before[e] >= networks ||
            after[e] < 0 || after[e] >= networks)
            bad(s.path, which + " has a cell or network out of range");
        ColumnEvent ev;
        ev.cell = cell[e];
        ev.before = shared[before[e]];
        ev.after = shared[after[e]];
        ev.pressure = pressure[e];
        ev.change = std::move(changes[e]);
        ev.change.stepIndex = cell[e];
        ls.columns[column[e]].events.push_back(std::move(ev));
    }
}

template <class Real>
void readSeams(const Source& s, Landscape<Real>& ls) {
    const std::string g = std::string(kRoot) + "/seams/";
    const hsize_t S = ls.spec.strainAxis.count - 1;
    const auto finished = get<int>(s, g + "finished", {S});
    const auto minimizations = get<std::uint64_t>(s, g + "minimizations", {S});
    const auto crossingOffset = get<int>(s, g + "crossing_offset", {S + 1});
    const hsize_t X = checkOffsets(s, crossingOffset, g + "crossing_offset");
    const auto row = get<int>(s, g + "row", {X});
    const auto fromRight = get<int>(s, g + "from_right", {X});
    const auto reaches = get<int>(s, g + "reaches", {X});
    const auto reason = getStrings(s, g + "stop_reason", X);
    const auto residuals = get<double>(s, g + "residuals", {X, 3});
    const auto changeOffset = get<int>(s, g + "change_offset", {X + 1});
    const hsize_t Y = checkOffsets(s, changeOffset, g + "change_offset");
    const std::vector<ContactChange> changes =
        getChanges(s, g + "changes/", "strain", Y, ls.source.size());
    ls.seams.resize(S);
    for (hsize_t j = 0; j < S; ++j) {
        SeamResult& seam = ls.seams[j];
        seam.index = static_cast<int>(j);
        seam.finished = finished[j] == 1;
        seam.minimizations = static_cast<long>(minimizations[j]);
        if ((finished[j] != 0 && finished[j] != 1) ||
            (seam.finished && !(ls.columns[j].finished && ls.columns[j + 1].finished)) ||
            (!seam.finished && crossingOffset[j + 1] != crossingOffset[j]))
            bad(s.path, "seam " + std::to_string(j) + " is inconsistent with its columns");
        for (int x = crossingOffset[j]; x < crossingOffset[j + 1]; ++x) {
            if (row[x] < 0 || row[x] >= ls.spec.phiAxis.count ||
                (x > crossingOffset[j] && row[x] <= row[x - 1]))
                bad(s.path, "seam " + std::to_string(j) + " has a row out of range or order");
            SeamCrossing c;
            c.row = row[x];
            c.fromRight = fromRight[x] != 0;
            c.reaches = reaches[x] != 0;
            c.stopReason = reason[x];
            c.stressResidual = residuals[3 * x];
            c.pressureResidual = residuals[3 * x + 1];
            c.displacementResidual = residuals[3 * x + 2];
            c.changes.assign(changes.begin() + changeOffset[x],
                             changes.begin() + changeOffset[x + 1]);
            seam.crossings.push_back(std::move(c));
        }
    }
}

/// A family index (or kUnjammed) read from the file, checked.
void checkFamily(const Source& s, int f, int families, const std::string& where) {
    if (f < kUnjammed || f >= families)
        bad(s.path, where + " refers to family " + std::to_string(f) + ", not in the file");
}

void readFamilies(const Source& s, LandscapeAnalysis& a) {
    const std::string g = std::string(kRoot) + "/families/";
    const hsize_t F = tableLength(s, g + "network");
    const auto network = get<int>(s, g + "network", {F});
    const auto contacts = get<int>(s, g + "contacts", {F});
    const auto iso = get<int>(s, g + "contacts_iso", {F});
    const auto cells = get<int>(s, g + "cells", {F});
    const auto z = get<double>(s, g + "z", {F});
    const auto area = get<double>(s, g + "area", {F});
    const auto bounds = get<int>(s, g + "bounds", {F, 4});
    const auto pressure = get<double>(s, g + "pressure_range", {F, 2});
    const auto offset = get<int>(s, g + "neighbor_offset", {F + 1});
    const hsize_t K = checkOffsets(s, offset, g + "neighbor_offset");
    const auto neighbors = get<int>(s, g + "neighbors", {K, 3});
    const int families = static_cast<int>(F);
    for (hsize_t f = 0; f < F; ++f) {
        if (network[f] < 0 || network[f] >= static_cast<int>(a.networks.size()))
            bad(s.path, "family " + std::to_string(f) + " has no valid network");
        Family fam;
        fam.network = network[f];
        fam.contacts = contacts[f];
        fam.contactsIso = iso[f];
        fam.cells = cells[f];
        fam.z = z[f];
        fam.area = area[f];
        fam.columnMin = bounds[4 * f];
        fam.columnMax = bounds[4 * f + 1];
        fam.rowMin = bounds[4 * f + 2];
        fam.rowMax = bounds[4 * f + 3];
        fam.pressureMin = pressure[2 * f];
        fam.pressureMax = pressure[2 * f + 1];
        for (int k = offset[f]; k < offset[f + 1]; ++k) {
            checkFamily(s, neighbors[3 * k], families,
                        "a neighbour of family " + std::to_string(f));
            fam.neighbors.push_back({neighbors[3 * k], neighbors[3 * k + 1], neighbors[3 * k + 2]});
        }
        a.families.push_back(std::move(fam));
    }
    for (int f : a.cellFamily)
        if (f < kNotComputed || f >= families)
            bad(s.path, "landscape/cells/family refers to a family not in the file");
}

void readBoundaries(const Source& s, LandscapeAnalysis& a) {
    const std::string g = std::string(kRoot) + "/boundaries/";
    const hsize_t B = tableLength(s, g + "direction");
    const auto cell = get<int>(s, g + "cell", {B, 2});
    const auto direction = get<int>(s, g + "direction", {B});
    const auto families = get<int>(s, g + "families", {B, 2});
    const auto type = get<int>(s, g + "type", {B});
    const auto events = get<int>(s, g + "events", {B});
    const auto position = get<double>(s, g + "position", {B});
    const auto residuals = get<double>(s, g + "residuals", {B, 3});
    const int F = static_cast<int>(a.families.size());
    for (hsize_t b = 0; b < B; ++b) {
        Boundary x;
        x.column = cell[2 * b];
        x.row = cell[2 * b + 1];
        if (x.column < 0 || x.column >= a.columns || x.row < 0 || x.row >= a.rows ||
            (direction[b] != 0 && direction[b] != 1) || (type[b] != 0 && type[b] != 1))
            bad(s.path, "boundary " + std::to_string(b) +
                            " has a cell, direction or type out "
                            "of range");
        x.direction = static_cast<EdgeDirection>(direction[b]);
        x.familyA = families[2 * b];
        x.familyB = families[2 * b + 1];
        checkFamily(s, x.familyA, F, "boundary " + std::to_string(b));
        checkFamily(s, x.familyB, F, "boundary " + std::to_string(b));
        x.type = static_cast<ChangeType>(type[b]);
        x.events = events[b];
        x.position = position[b];
        x.stressResidual = residuals[3 * b];
        x.pressureResidual = residuals[3 * b + 1];
        x.displacementResidual = residuals[3 * b + 2];
        a.boundaries.push_back(x);
    }
}

void readLines(const Source& s, LandscapeAnalysis& a) {
    const std::string g = std::string(kRoot) + "/lines/";
    const hsize_t L = tableLength(s, g + "type");
    const auto families = get<int>(s, g + "families", {L, 2});
    const auto type = get<int>(s, g + "type", {L});
    const auto edges = get<int>(s, g + "edges", {L, 3});
    const auto extent = get<double>(s, g + "extent", {L, 4});
    const auto pressure = get<double>(s, g + "pressure_min", {L});
    const int F = static_cast<int>(a.families.size());
    for (hsize_t l = 0; l < L; ++l) {
        BoundaryLine x;
        x.familyA = families[2 * l];
        x.familyB = families[2 * l + 1];
        checkFamily(s, x.familyA, F, "line " + std::to_string(l));
        checkFamily(s, x.familyB, F, "line " + std::to_string(l));
        if (type[l] != 0 && type[l] != 1)
            bad(s.path, "line " + std::to_string(l) + " has an unknown type");
        x.type = static_cast<ChangeType>(type[l]);
        x.strainEdges = edges[3 * l];
        x.phiEdges = edges[3 * l + 1];
        x.events = edges[3 * l + 2];
        x.strainMin = extent[4 * l];
        x.strainMax = extent[4 * l + 1];
        x.phiMin = extent[4 * l + 2];
        x.phiMax = extent[4 * l + 3];
        x.pressureMin = pressure[l];
        a.lines.push_back(x);
    }
}

void readMerges(const Source& s, LandscapeAnalysis& a) {
    const std::string g = std::string(kRoot) + "/merges/";
    const hsize_t G = tableLength(s, g + "rows");
    const auto families = get<int>(s, g + "families", {G, 3});
    const auto tip = get<double>(s, g + "tip", {G, 3});
    const auto rows = get<int>(s, g + "rows", {G});
    const auto width = get<double>(s, g + "width", {G, 4});
    const int F = static_cast<int>(a.families.size());
    for (hsize_t m = 0; m < G; ++m) {
        MergePoint x;
        x.family = families[3 * m];
        x.familyA = families[3 * m + 1];
        x.familyB = families[3 * m + 2];
        for (int f : {x.family, x.familyA, x.familyB})
            if (f < 0 || f >= F)
                bad(s.path, "merge " + std::to_string(m) + " refers to a family not in the file");
        x.strain = tip[3 * m];
        x.phi = tip[3 * m + 1];
        x.pressure = tip[3 * m + 2];
        x.rows = rows[m];
        x.lowestWidth = width[4 * m];
        x.lowestPressure = width[4 * m + 1];
        x.widthAtZeroPressure = width[4 * m + 2];
        x.widthPerPressure = width[4 * m + 3];
        a.merges.push_back(x);
    }
}

void checkLandscape(const Source& s) {
    h5md::checkHeader(s, kKind);
    h5md::requireGroup(s, kRoot, kKind);
}

template <class Real>
LandscapeFileContents<Real> readContents(const Source& s) {
    LandscapeFileContents<Real> out;
    Landscape<Real>& ls = out.landscape;
    LandscapeAnalysis& a = out.analysis;
    ls.spec = readSpec(s);
    ls.source = readSource<Real>(s);
    a.columns = ls.spec.strainAxis.count;
    a.rows = ls.spec.phiAxis.count;
    readColumns(s, ls);
    readNetworks(s, a, ls.source.size());
    readCells(s, ls, a);
    readEvents(s, ls, a);
    readSeams(s, ls);
    readFamilies(s, a);
    readBoundaries(s, a);
    readLines(s, a);
    readMerges(s, a);
    return out;
}

} // namespace

template <class Real>
void writeLandscape(const std::string& path, const Landscape<Real>& landscape,
                    const LandscapeAnalysis& analysis) {
    std::string image;
    {
        const hdf5::QuietErrors quiet;
        try {
            image = fileImage("in-memory image of " + path, landscape, analysis);
        } catch (const hdf5::Error& e) {
            throw IoError("cannot write '" + path + "': " + e.what());
        }
    }
    writeFileAtomically(path, image);
}

Precision landscapePrecision(const std::string& path) {
    return h5md::reading(path, [](const Source& s) {
        checkLandscape(s);
        return h5md::readPrecision(s, kKind);
    });
}

template <class Real>
LandscapeFileContents<Real> readLandscape(const std::string& path) {
    return h5md::reading(path, [](const Source& s) {
        checkLandscape(s);
        const Precision stored = h5md::readPrecision(s, kKind);
        if (stored != precisionOf<Real>())
            bad(s.path, "the landscape is stored in " + toString(stored) +
                            " precision; read it in that precision");
        return readContents<Real>(s);
    });
}

template void writeLandscape(const std::string&, const Landscape<double>&,
                             const LandscapeAnalysis&);
template void writeLandscape(const std::string&, const Landscape<long double>&,
                             const LandscapeAnalysis&);
template LandscapeFileContents<double> readLandscape(const std::string&);
template LandscapeFileContents<long double> readLandscape(const std::string&);

} // namespace jamscope
