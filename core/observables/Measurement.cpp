#include "observables/Measurement.hpp"
#include "minimization/LinearResponse.hpp"
#include "packing/Interaction.hpp"
#include <memory>

namespace jamscope {

template <class Real>
Measurement<Real> measure(const Packing<Real>& p) {
    p.validate();
    Interaction<Real> interaction;
    return measure(StateObservation<Real>(p, Ensemble::FixedPhi, interaction));
}

template <class Real>
Measurement<Real> measure(const StateObservation<Real>& o) {
    const Packing<Real>& p = o.packing();
    const ContactNetwork<Real>& network = o.network();
    Measurement<Real> m;
    m.N = p.size();
    m.phi = p.packingFraction();
    m.alpha = p.alpha;
    m.eta = p.eta;
    m.gamma = p.box.gamma;
    m.Lx = p.box.Lx;
    m.Ly = p.box.Ly;
    m.meanDiameter = p.meanDiameter;

    Vector<Real> f;
    m.energy = forcesOf(network.contacts(), p.alpha, p.size(), f);
    m.forceBalance = forceBalance(f);

    const Real A = p.box.area();
    const PowerLawRepulsion<Real> v(p.alpha);
    for (const auto& c : network.contacts()) {
        const Vec2<Real> g = (v.evaluate(c.r, c.sigma).ur / c.r) * c.d;
        m.stress -= g * c.d.transpose() / A;
    }
    m.pressure = m.stress.trace() / Real(2);
    m.enthalpy = m.energy + m.pressure * A;

    // The moduli are those at fixed box: an observation at fixed pressure is factored again
    // without its box row (its contacts are not searched again).
    std::unique_ptr<const LinearResponse<Real>> fixedBox;
    if (o.ensemble() != Ensemble::FixedPhi)
        fixedBox = std::make_unique<const LinearResponse<Real>>(p, network, Ensemble::FixedPhi);
    const LinearResponse<Real>& response = fixedBox ? *fixedBox : o.response();
    m.stable = response.stable();
    const auto shear = response.respond(Strain::Shear);
    m.shearStress = -shear.first / A;
    m.shearModulusAffine = shear.affine / A;
    m.shearModulus = shear.total / A;
    const auto bulk = response.respond(Strain::Compression);
    m.bulkModulusAffine = A * bulk.affine;
    m.bulkModulus = A * bulk.total;
    const auto poly = response.respond(Strain::Polydispersity);
    m.polyStress = -poly.first / A;
    m.polyModulusAffine = poly.affine / A;
    m.polyModulus = poly.total / A;
    const auto polyPhi = response.respond(Strain::PolydispersityFixedPhi);
    m.polyStressFixedPhi = -polyPhi.first / A;
    m.polyModulusFixedPhiAffine = polyPhi.affine / A;
    m.polyModulusFixedPhi = polyPhi.total / A;

    m.contacts = network.contactCount();
    m.contactsIso = network.isostaticContactCount();
    m.rattlers = network.rattlerCount();
    m.z = network.coordination();
    m.jamming = network.jamming();
    m.network = network.identity();
    return m;
}

template Measurement<double> measure(const Packing<double>&);
template Measurement<long double> measure(const Packing<long double>&);
template Measurement<double> measure(const StateObservation<double>&);
template Measurement<long double> measure(const StateObservation<long double>&);

} // namespace jamscope
