#include "LandscapeReport.hpp"
#include "io/Json.hpp"
#include <cstdio>
#include <sstream>

namespace jamscope::cli {

namespace {

std::string fixed(double v, int digits) {
    char b[48];
    std::snprintf(b, sizeof b, "%.*f", digits, v);
    return b;
}

std::string sci(double v) {
    char b[48];
    std::snprintf(b, sizeof b, "%.3g", v);
    return b;
}

std::string familyName(int f) {
    return f == kUnjammed ? "unjammed" : std::to_string(f);
}

std::string jamming(const Family& f) {
    return f.excess() == 0 ? "isostatic" : (f.excess() > 0 ? "hyperstatic" : "hypostatic");
}

std::string jsonArray(const std::vector<std::string>& items) {
    std::string out = "[";
    for (std::size_t k = 0; k < items.size(); ++k)
        out += (k ? ", " : "") + items[k];
    return out + "]";
}

std::string jsonFamily(int f) {
    return f == kUnjammed ? jsonString("unjammed") : jsonNumber(f);
}

} // namespace

std::string boundaryKind(int pointEdges, int jumpEdges) {
    if (pointEdges > 0 && jumpEdges > 0)
        return "point and jump";
    return jumpEdges > 0 ? "jump" : "point";
}

std::string familiesText(const LandscapeSummary& s, const LandscapeAnalysis& a) {
    const std::string q = strainName(s.spec.strain);
    std::ostringstream o;
    o << s.path << ": " << toString(s.spec.strain) << " landscape, " << q << " "
      << toString(s.spec.strainAxis) << " x phi " << toString(s.spec.phiAxis) << " (" << a.columns
      << " x " << a.rows << " cells), " << s.finishedColumns << " of " << a.columns
      << " columns computed\n";
    int iso = 0, hyper = 0;
    for (const Family& f : a.families)
        (f.excess() == 0 ? iso : hyper)++;
    o << a.families.size() << " families (" << iso << " isostatic, " << hyper << " other), "
      << s.unjammedCells << " unjammed cells, " << a.networks.size() << " networks; " << s.events
      << " located changes (" << s.pointEvents << " point, " << s.jumpEvents << " jump)\n\n";
    for (std::size_t f = 0; f < a.families.size(); ++f) {
        const Family& F = a.families[f];
        o << "family " << f << ": network " << networkIdentity(a.networks[F.network]) << " ("
          << F.network << "), " << jamming(F) << ", Nc - Nc_iso = " << F.excess()
          << ", z = " << fixed(F.z, 4) << ", " << F.cells << " cells, area " << sci(F.area)
          << "\n    " << q << " " << fixed(s.spec.strainAxis.value(F.columnMin), 5) << " to "
          << fixed(s.spec.strainAxis.value(F.columnMax), 5) << ", phi "
          << fixed(s.spec.phiAxis.value(F.rowMin), 5) << " to "
          << fixed(s.spec.phiAxis.value(F.rowMax), 5) << ", p " << sci(F.pressureMin) << " to "
          << sci(F.pressureMax) << "\n    neighbours:";
        for (const FamilyNeighbor& n : F.neighbors)
            o << " " << familyName(n.family) << " (" << boundaryKind(n.pointEdges, n.jumpEdges)
              << ": " << n.pointEdges << " point, " << n.jumpEdges << " jump edges);";
        o << "\n";
    }
    o << "\nlines:\n";
    for (const BoundaryLine& l : a.lines)
        o << "  " << familyName(l.familyA) << " | " << familyName(l.familyB) << ": "
          << toString(l.type) << ", " << l.strainEdges << " edges along " << q << ", " << l.phiEdges
          << " along phi (" << l.events << " located changes), " << q << " "
          << fixed(l.strainMin, 5) << " to " << fixed(l.strainMax, 5) << ", phi "
          << fixed(l.phiMin, 5) << " to " << fixed(l.phiMax, 5) << ", lowest p "
          << sci(l.pressureMin) << "\n";
    o << "\nmerges of two point-change lines:\n";
    for (const MergePoint& m : a.merges)
        o << "  family " << m.family << " between " << m.familyA << " and " << m.familyB
          << ": tip at " << q << " = " << fixed(m.strain, 5) << ", phi = " << fixed(m.phi, 5)
          << ", p = " << sci(m.pressure) << "; narrowest " << sci(m.lowestWidth)
          << " at p = " << sci(m.lowestPressure) << ", width " << sci(m.widthAtZeroPressure)
          << " + " << sci(m.widthPerPressure) << " p near p = 0 (" << m.rows << " rows)\n";
    return o.str();
}

std::string familiesJson(const LandscapeSummary& s, const LandscapeAnalysis& a) {
    std::vector<std::string> families, lines, merges;
    for (std::size_t f = 0; f < a.families.size(); ++f) {
        const Family& F = a.families[f];
        std::vector<std::string> neighbors;
        for (const FamilyNeighbor& n : F.neighbors)
            neighbors.push_back(JsonObject()
                                    .raw("family", jsonFamily(n.family))
                                    .text("type", boundaryKind(n.pointEdges, n.jumpEdges))
                                    .number("point_edges", n.pointEdges)
                                    .number("jump_edges", n.jumpEdges)
                                    .str(false));
        const Axis& qa = s.spec.strainAxis;
        const Axis& pa = s.spec.phiAxis;
        families.push_back(
            JsonObject()
                .number("family", static_cast<int>(f))
                .number("network", F.network)
                .text("identity", networkIdentity(a.networks[F.network]))
                .text("jamming", jamming(F))
                .number("contacts", F.contacts)
                .number("contacts_iso", F.contactsIso)
                .number("excess", F.excess())
                .number("z", F.z)
                .number("cells", F.cells)
                .number("area", F.area)
                .raw("strain_range", jsonArray({jsonNumber(qa.value(F.columnMin)),
                                                jsonNumber(qa.value(F.columnMax))}))
                .raw("phi_range",
                     jsonArray({jsonNumber(pa.value(F.rowMin)), jsonNumber(pa.value(F.rowMax))}))
                .raw("pressure_range",
                     jsonArray({jsonNumber(F.pressureMin), jsonNumber(F.pressureMax)}))
                .raw("neighbors", jsonArray(neighbors))
                .str(false));
    }
    for (const BoundaryLine& l : a.lines)
        lines.push_back(
            JsonObject()
                .raw("families", jsonArray({jsonFamily(l.familyA), jsonFamily(l.familyB)}))
                .text("type", toString(l.type))
                .number("strain_edges", l.strainEdges)
                .number("phi_edges", l.phiEdges)
                .number("events", l.events)
                .raw("strain_range", jsonArray({jsonNumber(l.strainMin), jsonNumber(l.strainMax)}))
                .raw("phi_range", jsonArray({jsonNumber(l.phiMin), jsonNumber(l.phiMax)}))
                .number("pressure_min", l.pressureMin)
                .str(false));
    for (const MergePoint& m : a.merges)
        merges.push_back(
            JsonObject()
                .number("family", m.family)
                .raw("between", jsonArray({jsonNumber(m.familyA), jsonNumber(m.familyB)}))
                .number("strain", m.strain)
                .number("phi", m.phi)
                .number("pressure", m.pressure)
                .number("rows", m.rows)
                .number("lowest_width", m.lowestWidth)
                .number("lowest_width_pressure", m.lowestPressure)
                .number("width_at_zero_pressure", m.widthAtZeroPressure)
                .number("width_per_pressure", m.widthPerPressure)
                .str(false));
    const Axis& q = s.spec.strainAxis;
    const Axis& p = s.spec.phiAxis;
    return JsonObject()
        .text("file", s.path)
        .text("protocol", toString(s.spec.strain))
        .text("strain_name", strainName(s.spec.strain))
        .raw("strain_axis",
             jsonArray({jsonNumber(q.start), jsonNumber(q.last()), jsonNumber(q.step)}))
        .raw("phi_axis", jsonArray({jsonNumber(p.start), jsonNumber(p.last()), jsonNumber(p.step)}))
        .number("below", s.spec.below)
        .number("columns", a.columns)
        .number("rows", a.rows)
        .number("finished_columns", s.finishedColumns)
        .number("networks", static_cast<int>(a.networks.size()))
        .number("unjammed_cells", s.unjammedCells)
        .number("events", s.events)
        .number("point_events", s.pointEvents)
        .number("jump_events", s.jumpEvents)
        .raw("families", jsonArray(families))
        .raw("lines", jsonArray(lines))
        .raw("merges", jsonArray(merges))
        .str();
}

} // namespace jamscope::cli
