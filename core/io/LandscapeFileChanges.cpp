#include "io/LandscapeFileChanges.hpp"
#include "io/LandscapeFileCells.hpp"
#include <memory>

namespace jamscope::landscapefile {

namespace {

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
    putRows(group, "bracket", bracket, 2);
    put(group, "d_energy", dEnergy);
    put(group, "d_modulus", dModulus);
    put(group, "displacement_excess", excess);
    putPairLists(group, "added_offset", "added", added);
    putPairLists(group, "removed_offset", "removed", removed);
}

/// Reads a table written by putChanges with n rows (N disks).
std::vector<ContactChange> getChanges(const Source& s, const std::string& g, const std::string& at,
                                      hsize_t n, int disks) {
    const Table t{s, g, n};
    const auto type = t.get<int>("type");
    const auto where = t.get<double>(at);
    const auto bracket = t.get<double>("bracket", 2);
    const auto dEnergy = t.get<double>("d_energy");
    const auto dModulus = t.get<double>("d_modulus");
    const auto excess = t.get<double>("displacement_excess");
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

} // namespace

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
    putRows(seams, "residuals", residuals, 3);
    put(seams, "change_offset", changeOffset);
    const Group g = hdf5::createGroup(seams, "changes");
    putChanges(g, "strain", changes);
}

template <class Real>
void readEvents(const Source& s, Landscape<Real>& ls, const LandscapeAnalysis& a) {
    const Table t = table(s, "events", "column");
    const hsize_t E = t.rows;
    const auto column = t.get<int>("column");
    const auto cell = t.get<int>("cell");
    const auto before = t.get<int>("network_before");
    const auto after = t.get<int>("network_after");
    const auto pressure = t.get<double>("pressure");
    std::vector<ContactChange> changes = getChanges(s, t.group, "phi", E, ls.source.size());
    const std::vector<NetworkPtr> shared = sharedNetworks(a);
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
    const Table seams{s, g, hsize_t(ls.spec.strainAxis.count - 1)};
    const hsize_t S = seams.rows;
    const auto finished = seams.get<int>("finished");
    const auto minimizations = seams.get<std::uint64_t>("minimizations");
    const auto crossingOffset = get<int>(s, g + "crossing_offset", {S + 1});
    const Table crossings{s, g, checkOffsets(s, crossingOffset, g + "crossing_offset")};
    const hsize_t X = crossings.rows;
    const auto row = crossings.get<int>("row");
    const auto fromRight = crossings.get<int>("from_right");
    const auto reaches = crossings.get<int>("reaches");
    const auto reason = crossings.strings("stop_reason");
    const auto residuals = crossings.get<double>("residuals", 3);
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

template void writeEvents(hid_t, const Landscape<double>&, const LandscapeAnalysis&);
template void writeSeams(hid_t, const Landscape<double>&);
template void readEvents(const Source&, Landscape<double>&, const LandscapeAnalysis&);
template void readSeams(const Source&, Landscape<double>&);
template void writeEvents(hid_t, const Landscape<long double>&, const LandscapeAnalysis&);
template void writeSeams(hid_t, const Landscape<long double>&);
template void readEvents(const Source&, Landscape<long double>&, const LandscapeAnalysis&);
template void readSeams(const Source&, Landscape<long double>&);

} // namespace jamscope::landscapefile
