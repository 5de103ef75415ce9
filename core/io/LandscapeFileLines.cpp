#include "io/LandscapeFileLines.hpp"

namespace jamscope::landscapefile {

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
    putRows(g, "cell", cell, 2);
    put(g, "direction", direction);
    putRows(g, "families", families, 2);
    put(g, "type", type);
    put(g, "events", events);
    put(g, "position", position);
    putRows(g, "residuals", residuals, 3);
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
    putRows(g, "families", families, 2);
    put(g, "type", type);
    putRows(g, "edges", edges, 3);
    putRows(g, "extent", extent, 4);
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
    putRows(g, "families", families, 3);
    putRows(g, "tip", tip, 3);
    put(g, "rows", rows);
    putRows(g, "width", width, 4);
}

void readBoundaries(const Source& s, LandscapeAnalysis& a) {
    const Table t = table(s, "boundaries", "direction");
    const hsize_t B = t.rows;
    const auto cell = t.get<int>("cell", 2);
    const auto direction = t.get<int>("direction");
    const auto families = t.get<int>("families", 2);
    const auto type = t.get<int>("type");
    const auto events = t.get<int>("events");
    const auto position = t.get<double>("position");
    const auto residuals = t.get<double>("residuals", 3);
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
    const Table t = table(s, "lines", "type");
    const hsize_t L = t.rows;
    const auto families = t.get<int>("families", 2);
    const auto type = t.get<int>("type");
    const auto edges = t.get<int>("edges", 3);
    const auto extent = t.get<double>("extent", 4);
    const auto pressure = t.get<double>("pressure_min");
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
    const Table t = table(s, "merges", "rows");
    const hsize_t G = t.rows;
    const auto families = t.get<int>("families", 3);
    const auto tip = t.get<double>("tip", 3);
    const auto rows = t.get<int>("rows");
    const auto width = t.get<double>("width", 4);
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

} // namespace jamscope::landscapefile
