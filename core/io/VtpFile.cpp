#include "io/VtpFile.hpp"
#include "io/AtomicFile.hpp"
#include "io/ObservableFields.hpp"
#include "io/TextFile.hpp"
#include "packing/Box.hpp"
#include <cmath>
#include <map>
#include <tuple>
#include <type_traits>

namespace jamscope {

namespace {

using text::appendNumber;

/// A `<DataArray>` of one numeric type with its values, written as they come.
class DataArray {
public:
    DataArray(std::string& out, const char* type, const std::string& name, int components = 1,
              long tuples = -1)
        : out_(out) {
        out_ += "<DataArray type=\"";
        out_ += type;
        out_ += "\" Name=\"" + name + "\"";
        if (components != 1)
            out_ += " NumberOfComponents=\"" + std::to_string(components) + "\"";
        if (tuples >= 0)
            out_ += " NumberOfTuples=\"" + std::to_string(tuples) + "\"";
        out_ += " format=\"ascii\">\n";
    }
    ~DataArray() { out_ += "\n</DataArray>\n"; }
    DataArray(const DataArray&) = delete;
    DataArray& operator=(const DataArray&) = delete;

    template <class T>
    DataArray& operator<<(T v) {
        if (count_ > 0)
            out_ += count_ % 6 == 0 ? '\n' : ' ';
        ++count_;
        if constexpr (std::is_floating_point_v<T>)
            appendNumber(out_, static_cast<double>(v));
        else
            out_ += std::to_string(v);
        return *this;
    }

private:
    std::string& out_;
    long count_ = 0;
};

/// The disk centres wrapped into the primary cell, and the extra image points the contacts reach.
struct Geometry {
    std::vector<double> x, y; ///< every point
    std::vector<int> disk;    ///< the disk each point is (or copies)
    std::vector<int> lineEnd; ///< per contact: the point where its line ends
};

Geometry geometry(const Frame& f) {
    const Box<double> box{f.Lx, f.Ly, f.gamma};
    Geometry g;
    const int n = f.size();
    for (int i = 0; i < n; ++i) {
        Vec2<double> s = box.fractional({f.x[i], f.y[i]});
        s.x() -= std::floor(s.x());
        s.y() -= std::floor(s.y());
        const Vec2<double> r = box.cartesian(s);
        g.x.push_back(r.x());
        g.y.push_back(r.y());
        g.disk.push_back(i);
    }
    std::map<std::tuple<int, long, long>, int> images; // (disk, m1, m2) -> point
    for (const FrameContact& c : f.contacts) {
        // The lattice vector from the wrapped j to the end of the contact, rounded: the end is
        // j's wrapped centre plus a whole image offset, up to rounding.
        const double ex = g.x[c.i] + c.dx, ey = g.y[c.i] + c.dy;
        const long m2 = std::lround((ey - g.y[c.j]) / f.Ly);
        const long m1 = std::lround((ex - g.x[c.j] - double(m2) * f.gamma * f.Lx) / f.Lx);
        if (m1 == 0 && m2 == 0) {
            g.lineEnd.push_back(c.j);
            continue;
        }
        const auto key = std::make_tuple(c.j, m1, m2);
        auto it = images.find(key);
        if (it == images.end()) {
            const Vec2<double> shift = box.image(static_cast<int>(m1), static_cast<int>(m2));
            it = images.emplace(key, static_cast<int>(g.x.size())).first;
            g.x.push_back(g.x[c.j] + shift.x());
            g.y.push_back(g.y[c.j] + shift.y());
            g.disk.push_back(c.j);
        }
        g.lineEnd.push_back(it->second);
    }
    return g;
}

/// The frame's scalars as a record, to name them as every text export does.
StateRecord<double> recordOf(const Frame& f) {
    StateRecord<double> r;
    r.strain = f.strain;
    r.energy = f.energy;
    r.potentialEnergy = f.potentialEnergy;
    r.pressure = f.pressure;
    r.phi = f.phi;
    r.area = f.Lx * f.Ly;
    r.stress = f.stress;
    r.modulus = f.modulus;
    r.modulusAffine = f.modulusAffine;
    r.contacts = f.contactCount;
    r.contactsIso = f.contactsIso;
    r.rattlers = f.rattlers;
    r.z = f.z;
    r.gradient = f.gradient;
    return r;
}

void fieldData(std::string& out, const Frame& f) {
    out += "<FieldData>\n";
    auto scalar = [&](const std::string& name, double v) {
        DataArray(out, "Float64", name, 1, 1) << v;
    };
    scalar("TimeValue", f.strain);
    {
        DataArray cell(out, "Float64", "cell", 3, 2);
        cell << f.Lx << 0.0 << 0.0 << f.gamma * f.Lx << f.Ly << 0.0;
    }
    scalar("Lx", f.Lx);
    scalar("Ly", f.Ly);
    scalar("gamma", f.gamma);
    scalar("alpha", f.alpha);
    scalar("eta", f.eta);
    DataArray(out, "Int32", "N", 1, 1) << f.size();
    for (const auto& [name, value] : observableFields(f.protocol, f.ensemble, recordOf(f)))
        if (name != "network") {
            DataArray a(out, "Float64", name, 1, 1);
            out += value;
        }
    out += "</FieldData>\n";
}

void pointData(std::string& out, const Frame& f, const Geometry& g) {
    out += "<PointData Scalars=\"radius\">\n";
    auto perPoint = [&](const char* type, const char* name, auto value) {
        DataArray a(out, type, name);
        for (int d : g.disk)
            a << value(d);
    };
    perPoint("Float64", "radius", [&](int d) { return f.diameter[d] / 2; });
    perPoint("Float64", "diameter", [&](int d) { return f.diameter[d]; });
    perPoint("Float64", "delta", [&](int d) { return f.delta[d]; });
    const std::vector<double> pressure = diskPressures(f); // the frame's, or from its contacts
    perPoint("Float64", "pressure", [&](int d) { return pressure[d]; });
    perPoint("Int32", "contact_number", [&](int d) { return f.contactNumber[d]; });
    perPoint("UInt8", "rattler", [&](int d) { return int(f.rattler[d] != 0); });
    perPoint("Int32", "disk", [&](int d) { return d; });
    {
        DataArray a(out, "UInt8", "image");
        for (std::size_t k = 0; k < g.disk.size(); ++k)
            a << int(k >= static_cast<std::size_t>(f.size()));
    }
    if (f.motionX.size() == static_cast<std::size_t>(f.size())) {
        DataArray a(out, "Float64", "motion", 3);
        for (int d : g.disk)
            a << f.motionX[d] << f.motionY[d] << 0.0;
    }
    out += "</PointData>\n";
}

void cellData(std::string& out, const Frame& f) {
    out += "<CellData Scalars=\"force\">\n";
    auto perContact = [&](const char* type, const char* name, auto value) {
        DataArray a(out, type, name);
        for (const FrameContact& c : f.contacts)
            a << value(c);
    };
    perContact("Float64", "force", [](const FrameContact& c) { return c.force; });
    perContact("Float64", "overlap", [](const FrameContact& c) { return c.overlap; });
    perContact("Int32", "i", [](const FrameContact& c) { return c.i; });
    perContact("Int32", "j", [](const FrameContact& c) { return c.j; });
    perContact("Int32", "n1", [](const FrameContact& c) { return c.n1; });
    perContact("Int32", "n2", [](const FrameContact& c) { return c.n2; });
    perContact("UInt8", "backbone", [](const FrameContact& c) { return int(c.backbone); });
    out += "</CellData>\n";
}

} // namespace

std::string vtpText(const Frame& f) {
    const Geometry g = geometry(f);
    std::string out;
    out.reserve(g.x.size() * 200 + f.contacts.size() * 150 + 4096);
    out += "<?xml version=\"1.0\"?>\n"
           "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
           "header_type=\"UInt64\">\n<PolyData>\n";
    fieldData(out, f);
    out += "<Piece NumberOfPoints=\"" + std::to_string(g.x.size()) +
           "\" NumberOfVerts=\"0\" NumberOfLines=\"" + std::to_string(f.contacts.size()) +
           "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
    pointData(out, f, g);
    cellData(out, f);
    out += "<Points>\n";
    {
        DataArray a(out, "Float64", "Points", 3);
        for (std::size_t k = 0; k < g.x.size(); ++k)
            a << g.x[k] << g.y[k] << 0.0;
    }
    out += "</Points>\n<Lines>\n";
    {
        DataArray a(out, "Int64", "connectivity");
        for (std::size_t k = 0; k < f.contacts.size(); ++k)
            a << static_cast<long long>(f.contacts[k].i) << static_cast<long long>(g.lineEnd[k]);
    }
    {
        DataArray a(out, "Int64", "offsets");
        for (std::size_t k = 0; k < f.contacts.size(); ++k)
            a << static_cast<long long>(2 * (k + 1));
    }
    out += "</Lines>\n</Piece>\n</PolyData>\n</VTKFile>\n";
    return out;
}

void writeVtp(const std::string& path, const Frame& frame) {
    writeFileAtomically(path, vtpText(frame));
}

} // namespace jamscope
