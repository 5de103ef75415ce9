#include "protocols/QuasistaticProtocol.hpp"
#include "Error.hpp"
#include "minimization/LinearResponse.hpp"
#include "minimization/Minimizer.hpp"
#include "minimization/NewtonPolish.hpp"
#include <memory>

namespace jamscope {

template <class Real>
QuasistaticProtocol<Real>::QuasistaticProtocol(Packing<Real> initial, ProtocolSpec spec)
    : spec_(std::move(spec)), state_(std::move(initial)) {
    spec_.validate();
    spec_.minimizer.ensemble = spec_.ensemble;
    spec_.minimizer.targetPressure = spec_.targetPressure;
    state_.validate();
    MinimizationReport r;
    {
        auto lease = reuse_.lease();
        r = minimize(state_, lease.interaction(), spec_.minimizer);
    }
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
Packing<Real>
QuasistaticProtocol<Real>::stepFrom(const Packing<Real>& from, double dq,
                                    MinimizationReport* report, const StateRecord<Real>* fromRecord,
                                    std::shared_ptr<const LinearResponse<Real>> chord) const {
    Packing<Real> p = from;
    if (fromRecord && fromRecord->stable)
        p = predict(from, *fromRecord, dq);
    else
        applyAffineStep(p, dq);
    p.validate();
    auto lease = reuse_.lease();
    // From the factorization of the start (if it is known), or of the state the step is expected
    // to end near, one or two chord steps usually reach the minimum; its response (one
    // factorization) then serves for its record and the next step.
    const auto nearby = chord ? std::move(chord) : lease.find(from, spec_.ensemble);
    std::shared_ptr<const LinearResponse<Real>> response;
    const MinimizationReport r =
        minimizeNear(p, lease.interaction(), spec_.minimizer, nearby.get(), response);
    if (response)
        lease.remember(std::move(response));
    if (report)
        *report = r;
    return p;
}

template <class Real>
void QuasistaticProtocol<Real>::accept(Packing<Real> state, StateRecord<Real> record,
                                       std::shared_ptr<const LinearResponse<Real>> response) {
    state_ = std::move(state);
    record_ = std::move(record);
    if (response && sameState(response->packing(), state_))
        reuse_.lease().remember(std::move(response));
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
StateObservation<Real> QuasistaticProtocol<Real>::observe(const Packing<Real>& p) const {
    auto lease = reuse_.lease();
    if (auto known = lease.find(p, spec_.ensemble))
        return StateObservation<Real>(std::move(known));
    const ContactNetwork<Real> network(p.size(), lease.interaction().contacts(p));
    auto response = std::make_shared<const LinearResponse<Real>>(
        p, network, spec_.ensemble, lease.like(network, spec_.ensemble));
    lease.remember(response);
    return StateObservation<Real>(std::move(response));
}

template <class Real>
std::shared_ptr<const LinearResponse<Real>>
QuasistaticProtocol<Real>::knownResponse(const Packing<Real>& p) const {
    return reuse_.lease().find(p, spec_.ensemble);
}

template <class Real>
StateRecord<Real> QuasistaticProtocol<Real>::analyze(const Packing<Real>& p,
                                                     const MinimizationReport& report) const {
    return analyze(observe(p), report);
}

template <class Real>
StateRecord<Real> QuasistaticProtocol<Real>::analyze(const StateObservation<Real>& o,
                                                     const MinimizationReport& report) const {
    const Packing<Real>& p = o.packing();
    const ContactNetwork<Real>& network = o.network();
    StateRecord<Real> r;
    r.strain = strainOf(p);
    r.status = report.status;
    const Real A = p.box.area();
    r.area = A;
    r.phi = p.packingFraction();
    r.potentialEnergy = energyOf(network.contacts(), p.alpha);
    r.pressure = virialPressure(network.contacts(), p.alpha, A);
    r.energy =
        r.potentialEnergy +
        (spec_.ensemble == Ensemble::FixedPressure ? Real(spec_.targetPressure) * A : Real(0));
    r.gradient = gradientMeasure(p, network.contacts(), spec_.ensemble, spec_.targetPressure);
    const LinearResponse<Real>& response = o.response();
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

template <class Real>
std::pair<Real, Real> QuasistaticProtocol<Real>::overlapRate(const Packing<Real>& p,
                                                             const StateRecord<Real>& r,
                                                             const PairImage& q) const {
    // The affine rate of the step: d' = M d, sigma_i' per disk (Strain.hpp).
    const StrainRates<Real> rates = strainRates(p, responseStrain(spec_));
    Mat2<Real> M = rates.M1;
    if (spec_.protocol == Protocol::Compression)
        M *= -p.box.area() / p.packingFraction(); // q = phi: dA/dphi = -A / phi
    if (spec_.ensemble == Ensemble::FixedPressure)
        M += r.boxRate * strainRates(p, Strain::Compression).M1;
    const Vec2<Real> d = separation(p, q);
    const Real dist = d.norm(), sigma = p.pairDiameter(q.i, q.j);
    Vec2<Real> rate = M * d;
    if (r.motion.size() == p.positions.size() && r.motion.allFinite())
        rate += r.motion.template segment<2>(2 * q.j) - r.motion.template segment<2>(2 * q.i);
    const Real sigmaRate = (rates.sigma1[q.i] + rates.sigma1[q.j]) / Real(2);
    const Real distRate = d.dot(rate) / dist;
    return {Real(1) - dist / sigma, -distRate / sigma + dist * sigmaRate / (sigma * sigma)};
}

template class QuasistaticProtocol<double>;
template class QuasistaticProtocol<long double>;

} // namespace jamscope
