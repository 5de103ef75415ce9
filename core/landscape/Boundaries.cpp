#include "landscape/Boundaries.hpp"
#include "landscape/StrainSensitivity.hpp"
#include <algorithm>
#include <cmath>
#include <limits>

namespace jamscope {

double kinkResidual(double xa, double xb, double sa, double sb, double w) {
    const double d = xb - xa;
    const double lo = w * std::min(sa, sb), hi = w * std::max(sa, sb);
    const double off = d < lo ? lo - d : (d > hi ? d - hi : 0.0);
    // The rounding of the values themselves is the finest change that can be seen.
    const double floor =
        64 * std::numeric_limits<double>::epsilon() * std::max(std::abs(xa), std::abs(xb)) +
        std::numeric_limits<double>::min();
    const double predicted = std::max(w * std::max(std::abs(sa), std::abs(sb)), floor);
    return std::isfinite(off) ? off / predicted : std::numeric_limits<double>::infinity();
}

namespace {

template <class Real>
StateRecord<Real> recordOf(const StrainSensitivity<Real>& s, double strain) {
    StateRecord<Real> r;
    r.strain = strain;
    r.motion = s.motion;
    r.rattler = s.rattler;
    return r;
}

template <class Real>
double largestMotion(const StrainSensitivity<Real>& s) {
    double m = 0;
    for (int i = 0; 2 * i < s.motion.size(); ++i)
        if (s.motion.template segment<2>(2 * i).allFinite())
            m = std::max(m, static_cast<double>(s.motion.template segment<2>(2 * i).norm()));
    return m;
}

template <class Real>
double strainOf(const Landscape<Real>& ls, const Packing<Real>& p) {
    return static_cast<double>(ls.spec.strain == Protocol::Shear ? p.box.gamma : p.eta);
}

} // namespace

template <class Real>
StrainContinuity strainContinuity(const Landscape<Real>& ls, int column, int row) {
    const Packing<Real> pa = ls.cellPacking(column, row), pb = ls.cellPacking(column + 1, row);
    const StrainSensitivity<Real> sa = strainSensitivity(pa, ls.spec.strain);
    const StrainSensitivity<Real> sb = strainSensitivity(pb, ls.spec.strain);
    const double qa = strainOf(ls, pa), qb = strainOf(ls, pb), w = qb - qa;
    auto d = [](Real x) { return static_cast<double>(x); };
    StrainContinuity c;
    c.stress = kinkResidual(d(sa.stress), d(sb.stress), -d(sa.modulus), -d(sb.modulus), w);
    c.pressure =
        kinkResidual(d(sa.pressure), d(sb.pressure), d(sa.pressureRate), d(sb.pressureRate), w);
    if (!ls.cell(column, row).jammed || !ls.cell(column + 1, row).jammed)
        return c;
    const QuasistaticProtocol<Real> view(pa, StateRecord<Real>{},
                                         strainProtocolSpec(ls.spec, nullptr));
    const double excess = displacementExcess(view, pa, recordOf(sa, qa), pb, recordOf(sb, qb));
    const double scale =
        w * std::max(largestMotion(sa), largestMotion(sb)) / static_cast<double>(pa.meanDiameter);
    // Below 1e-12 <sigma> the positions are not resolved beyond the minimizer's tolerance.
    c.displacement = excess / std::max(scale, 1e-12);
    return c;
}

namespace {

/// The column's located changes between rows k and k + 1, and whether one is a jump.
template <class Real>
void phiBoundary(const ColumnResult<Real>& column, int k, Boundary& b) {
    for (const ColumnEvent& e : column.events)
        if (e.cell == k + 1) {
            ++b.events;
            if (e.change.type == ChangeType::Jump)
                b.type = ChangeType::Jump;
        }
}

} // namespace

template <class Real>
void findBoundaries(const Landscape<Real>& ls, LandscapeAnalysis& a) {
    a.boundaries.clear();
    for (int j = 0; j < a.columns; ++j)
        for (int k = 0; k < a.rows; ++k) {
            const int here = a.family(j, k);
            if (here == kNotComputed)
                continue;
            if (j + 1 < a.columns) {
                const int right = a.family(j + 1, k);
                if (right != kNotComputed && right != here) {
                    Boundary b{j, k, EdgeDirection::Strain, here, right};
                    const StrainContinuity c = strainContinuity(ls, j, k);
                    b.stressResidual = c.stress;
                    b.pressureResidual = c.pressure;
                    b.displacementResidual = c.displacement;
                    b.type = c.jump() ? ChangeType::Jump : ChangeType::Point;
                    a.boundaries.push_back(b);
                }
            }
            if (k + 1 < a.rows) {
                const int up = a.family(j, k + 1);
                if (up != kNotComputed && up != here) {
                    Boundary b{j, k, EdgeDirection::Phi, here, up};
                    phiBoundary(ls.columns[j], k, b);
                    a.boundaries.push_back(b);
                }
            }
        }
}

template StrainContinuity strainContinuity(const Landscape<double>&, int, int);
template StrainContinuity strainContinuity(const Landscape<long double>&, int, int);
template void findBoundaries(const Landscape<double>&, LandscapeAnalysis&);
template void findBoundaries(const Landscape<long double>&, LandscapeAnalysis&);

} // namespace jamscope
