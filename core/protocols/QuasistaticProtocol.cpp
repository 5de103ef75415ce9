#include "protocols/QuasistaticProtocol.hpp"
#include "Error.hpp"
#include "minimization/LinearResponse.hpp"
#include "minimization/Minimizer.hpp"
#include "minimization/NewtonPolish.hpp"

namespace jamscope {

template <class Real>
QuasistaticProtocol<Real>::QuasistaticProtocol(Packing<Real> initial, ProtocolSpec spec)
    : spec_(std::move(spec)), state_(std::move(initial)) {
    spec_.validate();
    spec_.minimizer.ensemble = spec_.ensemble;
    spec_.minimizer.targetPressure = spec_.targetPressure;
    state_.validate();
    Interaction<Real> interaction;
    const MinimizationReport r = minimize(state_, interaction, spec_.minimizer);
    record_ = analyze(state_, r);
}

template <class Real>
QuasistaticProtocol<Real>::QuasistaticProtocol(Packing<Real> state, StateRecord<Real> record,
                                               ProtocolSpec spec)
    : spec_(std::move(spec)), state_(std::move(state)), record_(std::move(record)) {
    spec_.validate();
    spec_.minimizer.ensemble = spec_.ensemble;
    spec_.minimizer.targetPressure = spec_.targetPressure;
}

template <class Real>
double QuasistaticProtocol<Real>::strainOf(const Packing<Real>& p) const {
    switch (spec_.protocol) {
    case Protocol::Shear:
        return static_cast<double>(p.box.gamma);
    case Protocol::Polydispersity:
        return static_cast<double>(p.eta);
    case Protocol::Compression:
        return static_cast<double>(p.packingFraction());
    }
    return 0;
}

template <class Real>
void QuasistaticProtocol<Real>::applyAffineStep(Packing<Real>& p, double dq) const {
    const Real d = Real(dq);
    switch (spec_.protocol) {
    case Protocol::Shear:
        applyAffineStrain(p, Strain::Shear, d);
        break;
    case Protocol::Polydispersity:
        applyAffineStrain(p, responseStrain(spec_), d);
        break;
    case Protocol::Compression: {
        // q = phi: the area that gives phi + dq.
        const Real phi = p.packingFraction();
        if (!(phi + d > 0))
            throw BadInput("compression step would make phi <= 0");
        applyAffineStrain(p, Strain::Compression, p.box.area() * (phi / (phi + d) - Real(1)));
        break;
    }
    }
}

template <class Real>
Packing<Real> QuasistaticProtocol<Real>::stepFrom(const Packing<Real>& from, double dq,
                                                  MinimizationReport* report,
                                                  const StateRecord<Real>* fromRecord) const {
    Packing<Real> p = from;
    if (fromRecord && fromRecord->stable)
        p = predict(from, *fromRecord, dq);
    else
        applyAffineStep(p, dq);
    p.validate();
    Interaction<Real> interaction;
    const MinimizationReport r = minimize(p, interaction, spec_.minimizer);
    if (report)
        *report = r;
    return p;
}

template <class Real>
void QuasistaticProtocol<Real>::accept(Packing<Real> state, StateRecord<Real> record) {
    state_ = std::move(state);
    record_ = std::move(record);
}

template <class Real>
const StateRecord<Real>& QuasistaticProtocol<Real>::step(double dq) {
    MinimizationReport r;
    Packing<Real> next = stepFrom(state_, dq, &r, &record_);
    StateRecord<Real> rec = analyze(next, r);
    accept(std::move(next), std::move(rec));
    return record_;
}

template <class Real>
StateRecord<Real> QuasistaticProtocol<Real>::analyze(const Packing<Real>& p,
                                                     const MinimizationReport& report) const {
    StateRecord<Real> r;
    r.strain = strainOf(p);
    r.status = report.status;
    const ContactNetwork<Real> network(p.size(),
                                       contactsAmong(p, findPairs(p, Real(0.05) * p.meanDiameter)));
    const Real A = p.box.area();
    r.area = A;
    r.phi = p.packingFraction();
    r.potentialEnergy = energyOf(network.contacts(), p.alpha);
    r.pressure = virialPressure(network.contacts(), p.alpha, A);
    r.energy =
        r.potentialEnergy +
        (spec_.ensemble == Ensemble::FixedPressure ? Real(spec_.targetPressure) * A : Real(0));
    r.gradient = gradientMeasure(p, network.contacts(), spec_.ensemble, spec_.targetPressure);
    const LinearResponse<Real> response(p, network, spec_.ensemble);
    r.stable = response.stable();
    const StrainResponse<Real> s = response.respond(responseStrain(spec_));
    if (spec_.protocol == Protocol::Compression) {
        // q = phi, dA/dphi = -A/phi.
        r.stress = r.pressure;
        r.modulus = A * s.total;
        r.modulusAffine = A * s.affine;
        r.motion = s.motion * (-A / r.phi);
    } else {
        r.stress = -s.first / A;
        r.modulus = s.total / A;
        r.modulusAffine = s.affine / A;
        r.motion = s.motion;
        r.boxRate = s.boxRate;
    }
    r.contacts = network.contactCount();
    r.contactsIso = network.isostaticContactCount();
    r.rattlers = network.rattlerCount();
    r.z = network.coordination();
    r.jamming = network.jamming();
    r.contactSet = network.pairs();
    r.network = networkIdentity(r.contactSet);
    r.rattler.resize(p.size());
    for (int i = 0; i < p.size(); ++i)
        r.rattler[i] = network.isRattler(i);
    return r;
}

template <class Real>
Packing<Real> QuasistaticProtocol<Real>::predict(const Packing<Real>& p, const StateRecord<Real>& r,
                                                 double dq) const {
    Packing<Real> q = p;
    applyAffineStep(q, dq);
    if (spec_.ensemble == Ensemble::FixedPressure)
        applyAffineStrain(q, Strain::Compression, Real(dq) * r.boxRate);
    q.positions += Real(dq) * r.motion;
    return q;
}

template class QuasistaticProtocol<double>;
template class QuasistaticProtocol<long double>;

} // namespace jamscope
