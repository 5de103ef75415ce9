#include "io/TrajectoryEvents.hpp"
#include <cmath>
#include <limits>
#include <type_traits>

namespace jamscope::h5md {

namespace {

const char* const kEvents = "events";

template <class T>
void writeColumn(hid_t group, const std::string& name, const std::vector<T>& values,
                 std::vector<hsize_t> dims) {
    if (!values.empty())
        hdf5::writeDataset<T>(group, name, values.data(), dims);
}

std::vector<int> pairTable(const std::vector<ContactChange>& events,
                           std::vector<PairImage> ContactChange::*list) {
    std::vector<int> out;
    for (const ContactChange& e : events)
        for (const PairImage& q : e.*list)
            out.insert(out.end(), {q.i, q.j, q.n1, q.n2});
    return out;
}

/// A dataset of the group with exactly `shape`, whose storage holds every element: a forged
/// shape cannot make the reader allocate more than the file has.
hdf5::Dataset column(const Source& s, const std::string& name, const std::vector<hsize_t>& shape,
                     H5T_class_t kind) {
    const std::string full = std::string(kEvents) + "/" + name;
    if (!hdf5::exists(s.file, full) || hdf5::objectType(s.file, full) != H5O_TYPE_DATASET)
        bad(s.path, "missing dataset '" + full + "'");
    hdf5::Dataset d = hdf5::openDataset(s.file, full);
    if (hdf5::typeClass(d, false) != kind)
        bad(s.path, "dataset '" + full + "' should be " +
                        (kind == H5T_STRING    ? "of strings"
                         : kind == H5T_INTEGER ? "of integers"
                                               : "numeric"));
    const auto actual = hdf5::datasetShape(d);
    if (actual != shape)
        bad(s.path, "dataset '" + full + "' has shape " + hdf5::shapeString(actual) +
                        ", expected " + hdf5::shapeString(shape));
    const hdf5::Datatype type(H5Dget_type(d), "cannot get the type of '" + full + "'");
    if (H5Dget_storage_size(d) < hdf5::elementCount(shape) * H5Tget_size(type))
        bad(s.path, "dataset '" + full + "' is shorter than its shape (truncated or forged)");
    return d;
}

template <class T>
std::vector<T> readColumn(const Source& s, const std::string& name,
                          const std::vector<hsize_t>& shape) {
    if (hdf5::elementCount(shape) == 0)
        return {};
    const H5T_class_t kind = std::is_integral_v<T> ? H5T_INTEGER : H5T_FLOAT;
    return hdf5::readDataset<T>(column(s, name, shape, kind), std::string(kEvents) + "/" + name);
}

std::vector<std::string> readTypes(const Source& s, hsize_t count) {
    if (count == 0)
        return {};
    const hdf5::Dataset d = column(s, "type", {count}, H5T_STRING);
    const hdf5::Datatype fileType(H5Dget_type(d), "cannot get the type of 'events/type'");
    if (H5Tis_variable_str(fileType) != 0)
        bad(s.path, "dataset 'events/type' should hold fixed-length strings");
    const std::size_t width = H5Tget_size(fileType);
    if (width == 0 || width > 16)
        bad(s.path, "dataset 'events/type' has strings of " + std::to_string(width) +
                        " bytes; expected \"point\" or \"jump\"");
    std::vector<char> buffer(width * count, '\0');
    hdf5::check(
        H5Dread(d, hdf5::fixedStringType(width), H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data()),
        "cannot read dataset 'events/type'");
    std::vector<std::string> out;
    for (hsize_t k = 0; k < count; ++k) {
        const char* p = buffer.data() + k * width;
        std::size_t len = 0;
        while (len < width && p[len] != '\0')
            ++len;
        out.emplace_back(p, len);
    }
    return out;
}

/// The pairs of one event from the table, checked against the number of disks.
std::vector<PairImage> pairsOf(const Source& s, const std::vector<int>& table, std::size_t& row,
                               int count, std::size_t disks, const char* name, std::size_t event) {
    std::vector<PairImage> out;
    for (int k = 0; k < count; ++k, ++row) {
        const int* v = table.data() + 4 * row;
        for (int c = 0; c < 2; ++c)
            if (v[c] < 0 || static_cast<std::size_t>(v[c]) >= disks)
                bad(s.path, "event " + std::to_string(event) + ": a pair in 'events/" + name +
                                "' names disk " + std::to_string(v[c]) + ", outside 0 to " +
                                std::to_string(disks - 1));
        out.push_back({v[0], v[1], v[2], v[3]});
    }
    return out;
}

} // namespace

void writeEvents(hid_t file, const std::vector<ContactChange>& events) {
    using namespace hdf5;
    const Group g = createGroup(file, kEvents);
    writeScalarAttribute<int>(g, "count", static_cast<int>(events.size()));
    if (events.empty())
        return;
    const hsize_t E = events.size();
    std::vector<double> strain, bracket, dEnergy, dModulus, excess;
    std::vector<int> step, added, removed, jamming;
    std::size_t width = 1;
    for (const ContactChange& e : events) {
        strain.push_back(e.strain);
        bracket.insert(bracket.end(), {e.bracketLow, e.bracketHigh});
        dEnergy.push_back(e.dEnergy);
        dModulus.push_back(e.dModulus);
        excess.push_back(e.displacementExcess);
        step.push_back(e.stepIndex);
        added.push_back(static_cast<int>(e.added.size()));
        removed.push_back(static_cast<int>(e.removed.size()));
        jamming.push_back(static_cast<int>(e.jamming));
        width = std::max(width, toString(e.type).size() + 1);
    }
    writeColumn(g, "strain", strain, {E});
    writeColumn(g, "bracket", bracket, {E, 2});
    writeColumn(g, "d_energy", dEnergy, {E});
    writeColumn(g, "d_modulus", dModulus, {E});
    writeColumn(g, "displacement_excess", excess, {E});
    writeColumn(g, "step", step, {E});
    writeColumn(g, "added_count", added, {E});
    writeColumn(g, "removed_count", removed, {E});
    writeColumn(g, "jamming", jamming, {E});
    const std::vector<int> addedPairs = pairTable(events, &ContactChange::added);
    const std::vector<int> removedPairs = pairTable(events, &ContactChange::removed);
    writeColumn(g, "added", addedPairs, {addedPairs.size() / 4, 4});
    writeColumn(g, "removed", removedPairs, {removedPairs.size() / 4, 4});

    std::vector<char> types(width * E, '\0');
    for (hsize_t k = 0; k < E; ++k) {
        const std::string t = toString(events[k].type);
        t.copy(types.data() + k * width, t.size());
    }
    const Datatype type = fixedStringType(width);
    const Dataspace space = makeSpace({E});
    const Dataset d(H5Dcreate2(g, "type", type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                    "cannot create dataset 'events/type'");
    check(H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, types.data()),
          "cannot write dataset 'events/type'");
}

std::optional<std::vector<ContactChange>> readEvents(const Source& s, std::size_t frames,
                                                     std::size_t disks) {
    if (!hdf5::exists(s.file, kEvents))
        return std::nullopt;
    requireGroup(s, kEvents, "trajectory");
    const int count = numericAttribute<int>(s, kEvents, "count", 1, true)[0];
    if (count < 0)
        bad(s.path, "attribute 'events/count' is negative");
    const hsize_t E = static_cast<hsize_t>(count);
    const auto strain = readColumn<double>(s, "strain", {E});
    const auto bracket = readColumn<double>(s, "bracket", {E, 2});
    const auto dEnergy = readColumn<double>(s, "d_energy", {E});
    const auto dModulus = readColumn<double>(s, "d_modulus", {E});
    const auto excess = readColumn<double>(s, "displacement_excess", {E});
    const auto step = readColumn<int>(s, "step", {E});
    const auto addedCount = readColumn<int>(s, "added_count", {E});
    const auto removedCount = readColumn<int>(s, "removed_count", {E});
    const auto types = readTypes(s, E);
    // Absent in files written before it was stored: no change to or from an unjammed state known.
    const auto jamming = hdf5::exists(s.file, std::string(kEvents) + "/jamming")
                             ? readColumn<int>(s, "jamming", {E})
                             : std::vector<int>(E, 0);
    // The pair tables' lengths follow from the counts, summed without overflow.
    hsize_t addedRows = 0, removedRows = 0;
    for (hsize_t k = 0; k < E; ++k) {
        if (addedCount[k] < 0 || removedCount[k] < 0)
            bad(s.path, "event " + std::to_string(k) + " has a negative pair count");
        addedRows += static_cast<hsize_t>(addedCount[k]);
        removedRows += static_cast<hsize_t>(removedCount[k]);
    }
    const auto added = readColumn<int>(s, "added", {addedRows, 4});
    const auto removed = readColumn<int>(s, "removed", {removedRows, 4});

    std::vector<ContactChange> events(E);
    std::size_t addedRow = 0, removedRow = 0;
    for (std::size_t k = 0; k < E; ++k) {
        ContactChange& e = events[k];
        const std::string event = "event " + std::to_string(k);
        e.strain = strain[k];
        e.bracketLow = bracket[2 * k];
        e.bracketHigh = bracket[2 * k + 1];
        e.dEnergy = dEnergy[k];
        e.dModulus = dModulus[k];
        e.displacementExcess = excess[k];
        for (double v : {e.strain, e.bracketLow, e.bracketHigh})
            if (!std::isfinite(v))
                bad(s.path, event + ": a strain or bracket end is not finite");
        if (types[k] == "point")
            e.type = ChangeType::Point;
        else if (types[k] == "jump")
            e.type = ChangeType::Jump;
        else
            bad(s.path, event + ": type '" + types[k] + "' is neither \"point\" nor \"jump\"");
        if (step[k] < 1 || static_cast<std::size_t>(step[k]) >= frames)
            bad(s.path, event + ": step " + std::to_string(step[k]) +
                            " is not a frame reached by a step (1 to " +
                            std::to_string(frames - 1) + ")");
        e.stepIndex = step[k];
        if (jamming[k] < 0 || jamming[k] > static_cast<int>(JammingChange::Unjamming))
            bad(s.path, event + ": jamming " + std::to_string(jamming[k]) +
                            " is not 0 (none), 1 (onset) or 2 (unjamming)");
        e.jamming = static_cast<JammingChange>(jamming[k]);
        e.added = pairsOf(s, added, addedRow, addedCount[k], disks, "added", k);
        e.removed = pairsOf(s, removed, removedRow, removedCount[k], disks, "removed", k);
    }
    return events;
}

} // namespace jamscope::h5md
