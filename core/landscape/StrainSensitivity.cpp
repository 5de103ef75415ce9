#include "landscape/StrainSensitivity.hpp"
#include "minimization/LinearResponse.hpp"
#include "packing/Interaction.hpp"

namespace jamscope {

template <class Real>
StrainSensitivity<Real> strainSensitivity(const Packing<Real>& p, Protocol strain) {
    ProtocolSpec spec;
    spec.protocol = strain;
    spec.ensemble = Ensemble::FixedPhi;
    const Strain q = responseStrain(spec);
    const ContactNetwork<Real> network(p.size(),
                                       contactsAmong(p, findPairs(p, Real(0.05) * p.meanDiameter)));
    const Real A = p.box.area();
    const LinearResponse<Real> response(p, network, Ensemble::FixedPhi);
    const StrainResponse<Real> s = response.respond(q);
    StrainSensitivity<Real> out;
    out.stable = response.stable();
    out.stress = -s.first / A;
    out.modulus = s.total / A;
    out.motion = s.motion;
    out.pressure = virialPressure(network.contacts(), p.alpha, A);
    const StrainRates<Real> area = strainRates(p, Strain::Compression);
    const StrainRates<Real> rates = strainRates(p, q);
    const Real mixed = mixedAffineSecond(network.contacts(), area, rates, p.alpha);
    const AffineDerivatives<Real> xiA =
        affineDerivatives(network.contacts(), area, p.alpha, p.size());
    // p = -(1/2A) sum g.d: the prefactor changes with the area too, d ln A / dq = tr M1 (zero
    // for shear, the box rescaling of polydispersity strain at fixed phi).
    out.pressureRate = -(mixed + xiA.xi.dot(s.motion)) - out.pressure * rates.M1.trace();
    out.stressRate = -out.modulus - out.stress * rates.M1.trace();
    out.network = network.pairs();
    out.rattler.resize(p.size());
    for (int i = 0; i < p.size(); ++i)
        out.rattler[i] = network.isRattler(i);
    return out;
}

template StrainSensitivity<double> strainSensitivity(const Packing<double>&, Protocol);
template StrainSensitivity<long double> strainSensitivity(const Packing<long double>&, Protocol);

} // namespace jamscope
