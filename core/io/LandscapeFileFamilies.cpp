#include "io/LandscapeFileFamilies.hpp"

namespace jamscope::landscapefile {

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
    put(families, "network", network);
    put(families, "contacts", contacts);
    put(families, "contacts_iso", iso);
    put(families, "cells", cells);
    put(families, "z", z);
    put(families, "area", area);
    putRows(families, "bounds", bounds, 4);
    putRows(families, "pressure_range", pressure, 2);
    put(families, "neighbor_offset", offset);
    putRows(families, "neighbors", neighbors, 3);
}

void readFamilies(const Source& s, LandscapeAnalysis& a) {
    const Table t = table(s, "families", "network");
    const hsize_t F = t.rows;
    const auto network = t.get<int>("network");
    const auto contacts = t.get<int>("contacts");
    const auto iso = t.get<int>("contacts_iso");
    const auto cells = t.get<int>("cells");
    const auto z = t.get<double>("z");
    const auto area = t.get<double>("area");
    const auto bounds = t.get<int>("bounds", 4);
    const auto pressure = t.get<double>("pressure_range", 2);
    const auto offset = get<int>(s, t.group + "neighbor_offset", {F + 1});
    const hsize_t K = checkOffsets(s, offset, t.group + "neighbor_offset");
    const auto neighbors = get<int>(s, t.group + "neighbors", {K, 3});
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

} // namespace jamscope::landscapefile
