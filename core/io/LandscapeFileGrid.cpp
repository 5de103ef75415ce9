#include "io/LandscapeFileGrid.hpp"
#include <algorithm>
#include <cmath>

namespace jamscope::landscapefile {

namespace {

void writeAxis(hid_t group, const std::string& name, const Axis& a) {
    hdf5::writeAttribute<double>(group, name, {a.start, a.step, double(a.count)});
}

Axis readAxis(const Source& s, const std::string& name) {
    const auto v = h5md::numericAttribute<double>(s, kParameters, name, 3, false);
    if (!(v[2] >= 1 && v[2] <= 1e7 && v[2] == std::floor(v[2])))
        bad(s.path, "parameters/" + name + " has no valid count");
    return {v[0], v[1], static_cast<int>(v[2])};
}

} // namespace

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
    h5md::writePackingParameters(par, ls.source);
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
    const hsize_t C = ls.spec.strainAxis.count, n = ls.source.size();
    const Table t{s, std::string(kRoot) + "/columns/", C};
    const auto finished = t.get<int>("finished");
    const auto reason = t.strings("stop_reason");
    const auto minimizations = t.get<std::uint64_t>("minimizations");
    const auto position = get<Real>(s, t.group + "start_position", {C, n, 2});
    const auto Lx = t.get<Real>("start_Lx");
    const auto Ly = t.get<Real>("start_Ly");
    const auto gamma = t.get<Real>("start_gamma");
    const auto eta = t.get<Real>("start_eta");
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

template void writeSource(hid_t, const Packing<double>&);
template void writeParameters(hid_t, const Landscape<double>&);
template void writeColumns(hid_t, const Landscape<double>&);
template Packing<double> readSource(const Source&);
template void readColumns(const Source&, Landscape<double>&);
template void writeSource(hid_t, const Packing<long double>&);
template void writeParameters(hid_t, const Landscape<long double>&);
template void writeColumns(hid_t, const Landscape<long double>&);
template Packing<long double> readSource(const Source&);
template void readColumns(const Source&, Landscape<long double>&);

} // namespace jamscope::landscapefile
