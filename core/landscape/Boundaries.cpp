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

} // namespace

template <class Real>
StrainContinuity strainContinuity(const Packing<Real>& pa, const Packing<Real>& pb, bool aJammed,
                                  bool bJammed, Protocol strain) {
    const StrainSensitivity<Real> sa = strainSensitivity(pa, strain);
    const StrainSensitivity<Real> sb = strainSensitivity(pb, strain);
    auto q = [&](const Packing<Real>& p) {
        return static_cast<double>(strain == Protocol::Shear ? p.box.gamma : p.eta);
    };
    const double qa = q(pa), qb = q(pb), w = qb - qa;
    auto d = [](Real x) { return static_cast<double>(x); };
    StrainContinuity c;
    c.stress = kinkResidual(d(sa.stress), d(sb.stress), d(sa.stressRate), d(sb.stressRate), w);
    c.pressure =
        kinkResidual(d(sa.pressure), d(sb.pressure), d(sa.pressureRate), d(sb.pressureRate), w);
    if (!aJammed || !bJammed)
        return c;
    ProtocolSpec spec;
    spec.protocol = strain;
    const QuasistaticProtocol<Real> view(pa, StateRecord<Real>{}, spec);
    const double excess = displacementExcess(view, pa, recordOf(sa, qa), pb, recordOf(sb, qb));
    const double scale =
        w * std::max(largestMotion(sa), largestMotion(sb)) / static_cast<double>(pa.meanDiameter);
    // Below 1e-12 <sigma> the positions are not resolved beyond the minimizer's tolerance.
    c.displacement = excess / std::max(scale, 1e-12);
    return c;
}

namespace {

/// The column's located changes between rows k and k + 1: their number, the first one's phi,
/// and whether one is a jump.
template <class Real>
void phiBoundary(const ColumnResult<Real>& column, int k, Boundary& b) {
    for (const ColumnEvent& e : column.events)
        if (e.cell == k + 1) {
            if (b.events++ == 0)
                b.position = e.change.strain;
            if (e.change.type == ChangeType::Jump)
                b.type = ChangeType::Jump;
        }
}

void strainBoundary(const SeamCrossing& c, Boundary& b) {
    b.type = c.type();
    b.events = static_cast<int>(c.changes.size());
    if (!c.changes.empty())
        b.position = c.changes.front().strain;
    b.stressResidual = c.stressResidual;
    b.pressureResidual = c.pressureResidual;
    b.displacementResidual = c.displacementResidual;
}

} // namespace

template <class Real>
void findBoundaries(const Landscape<Real>& ls, LandscapeAnalysis& a) {
    a.boundaries.clear();
    const Axis& qs = ls.spec.strainAxis;
    const Axis& phis = ls.spec.phiAxis;
    for (int j = 0; j < a.columns; ++j) {
        // The crossings of the seam to the right, by row.
        std::vector<const SeamCrossing*> crossing(a.rows, nullptr);
        if (j + 1 < a.columns && ls.seams[j].finished)
            for (const SeamCrossing& c : ls.seams[j].crossings)
                crossing[c.row] = &c;
        for (int k = 0; k < a.rows; ++k) {
            const int here = a.family(j, k);
            if (here == kNotComputed)
                continue;
            if (j + 1 < a.columns && crossing[k]) {
                Boundary b{j, k, EdgeDirection::Strain, here, a.family(j + 1, k)};
                b.position = qs.value(j) + qs.step / 2;
                strainBoundary(*crossing[k], b);
                a.boundaries.push_back(b);
            }
            if (k + 1 < a.rows) {
                const int up = a.family(j, k + 1);
                if (up != kNotComputed && up != here) {
                    Boundary b{j, k, EdgeDirection::Phi, here, up};
                    b.position = phis.value(k) + phis.step / 2;
                    phiBoundary(ls.columns[j], k, b);
                    // Compressed from an unjammed cell into a jammed one, the column crosses the
                    // jamming onset: p rises continuously from zero, and the edge is the jamming
                    // line. The classifier types most onsets point (docs/events.md), but not all:
                    // in the gamma-phi preset the onset comes out a jump on 181 of the 700 such
                    // edges, where the first jammed network changes again at the same phi
                    // (0 -> 5 -> 1, U ~ 1e-21), and 140 of them hold a jump after it.
                    if (here == kUnjammed && up != kUnjammed)
                        b.type = ChangeType::Point;
                    a.boundaries.push_back(b);
                }
            }
        }
    }
}

template StrainContinuity strainContinuity(const Packing<double>&, const Packing<double>&, bool,
                                           bool, Protocol);
template StrainContinuity strainContinuity(const Packing<long double>&, const Packing<long double>&,
                                           bool, bool, Protocol);
template void findBoundaries(const Landscape<double>&, LandscapeAnalysis&);
template void findBoundaries(const Landscape<long double>&, LandscapeAnalysis&);

} // namespace jamscope
