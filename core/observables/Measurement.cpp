#include "observables/Measurement.hpp"
#include "packing/Interaction.hpp"
#include "minimization/LinearResponse.hpp"

namespace jamscope {

template <class Real>
Measurement<Real> measure(const Packing<Real>& p) {
    p.validate();
    Measurement<Real> m;
    m.N = p.size();
    m.phi = p.packingFraction();
    m.alpha = p.alpha;
    m.eta = p.eta;
    m.gamma = p.box.gamma;
    m.Lx = p.box.Lx;
    m.Ly = p.box.Ly;
    m.meanDiameter = p.meanDiameter;

    const std::vector<PairImage> candidates = findPairs(p, Real(0.05) * p.meanDiameter);
    ContactNetwork<Real> network(p.size(), contactsAmong(p, candidates));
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

    const LinearResponse<Real> response(p, network);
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

} // namespace jamscope
