#include "packing/Strain.hpp"
#include "Error.hpp"
#include <cmath>

namespace jamscope {

std::string toString(Strain s) {
    switch (s) {
    case Strain::Shear:
        return "shear";
    case Strain::Compression:
        return "compression";
    case Strain::Polydispersity:
        return "polydispersity";
    case Strain::PolydispersityFixedPhi:
        return "polydispersity-fixed-phi";
    }
    return "unknown";
}

namespace {
// S(eta) = sum_i (1 + eta delta_i)^2 = sum sigma_i^2 / <sigma>^2, proportional to phi at fixed box.
template <class Real>
struct DiameterMoments {
    Real S = 0, S1 = 0, S2 = 0; // S(eta), dS/deta, d2S/deta2
    explicit DiameterMoments(const Packing<Real>& p) {
        for (int i = 0; i < p.size(); ++i) {
            const Real a = Real(1) + p.eta * p.delta[i];
            S += a * a;
            S1 += Real(2) * a * p.delta[i];
            S2 += Real(2) * p.delta[i] * p.delta[i];
        }
    }
};
} // namespace

template <class Real>
StrainRates<Real> strainRates(const Packing<Real>& p, Strain s) {
    StrainRates<Real> r;
    r.sigma1.setZero(p.size());
    r.sigma2.setZero(p.size());
    const Mat2<Real> I = Mat2<Real>::Identity();
    switch (s) {
    case Strain::Shear:
        r.M1(0, 1) = p.box.Lx / p.box.Ly;
        break;
    case Strain::Compression: {
        const Real A = p.box.area();
        r.M1 = I / (Real(2) * A);
        r.M2 = -I / (Real(4) * A * A);
        break;
    }
    case Strain::PolydispersityFixedPhi: {
        // Lengths scale by lambda(eta) = sqrt(S(eta) / S(eta0)).
        const DiameterMoments<Real> m(p);
        const Real l1 = m.S1 / (Real(2) * m.S);
        const Real l2 = m.S2 / (Real(2) * m.S) - m.S1 * m.S1 / (Real(4) * m.S * m.S);
        r.M1 = l1 * I;
        r.M2 = l2 * I;
        r.sigma1 = p.meanDiameter * p.delta;
        break;
    }
    case Strain::Polydispersity:
        r.sigma1 = p.meanDiameter * p.delta;
        break;
    }
    return r;
}

namespace {
template <class Real>
void scaleLengths(Packing<Real>& p, Real factor) {
    p.box.Lx *= factor;
    p.box.Ly *= factor;
    p.positions *= factor;
}
} // namespace

template <class Real>
void applyAffineStrain(Packing<Real>& p, Strain s, Real dq) {
    switch (s) {
    case Strain::Shear: {
        const Real k = dq * p.box.Lx / p.box.Ly;
        for (int i = 0; i < p.size(); ++i)
            p.positions[2 * i] += k * p.positions[2 * i + 1];
        p.box.gamma += dq;
        break;
    }
    case Strain::Compression: {
        const Real A = p.box.area();
        if (!(A + dq > 0))
            throw BadInput("compression step would make the box area non-positive");
        scaleLengths(p, std::sqrt((A + dq) / A));
        break;
    }
    case Strain::Polydispersity:
        p.eta += dq;
        break;
    case Strain::PolydispersityFixedPhi: {
        const Real before = DiameterMoments<Real>(p).S;
        p.eta += dq;
        scaleLengths(p, std::sqrt(DiameterMoments<Real>(p).S / before));
        break;
    }
    }
}

template StrainRates<double> strainRates(const Packing<double>&, Strain);
template StrainRates<long double> strainRates(const Packing<long double>&, Strain);
template void applyAffineStrain(Packing<double>&, Strain, double);
template void applyAffineStrain(Packing<long double>&, Strain, long double);

} // namespace jamscope
