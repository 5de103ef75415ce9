#include "session/StoredFrame.hpp"
#include "Error.hpp"

namespace jamscope {

template <class Real>
Frame stateFrame(const Packing<Real>& p, const ProtocolSpec& spec, long index, bool withMotion) {
    // The protocol only describes p (analyze does not minimize); it is built from p's own record.
    const QuasistaticProtocol<Real> protocol(p, StateRecord<Real>{}, spec);
    MinimizationReport report;
    report.status = MinimizationStatus::Converged;
    const StateRecord<Real> record = protocol.analyze(p, report);
    return makeFrame(protocol, p, record, index, withMotion);
}

template <class Real>
StateRecord<Real> storedRecord(const QuasistaticProtocol<Real>& protocol, const Trajectory<Real>& t,
                               std::size_t k) {
    MinimizationReport report;
    report.status = MinimizationStatus::Converged;
    StateRecord<Real> r = protocol.analyze(t.frames.at(k), report);
    const StateRecord<Real>& kept = t.observables.at(k);
    r.strain = kept.strain;
    r.energy = kept.energy;
    r.potentialEnergy = kept.potentialEnergy;
    r.pressure = kept.pressure;
    r.phi = kept.phi;
    r.area = kept.area;
    r.stress = kept.stress;
    r.modulus = kept.modulus;
    r.modulusAffine = kept.modulusAffine;
    r.contacts = kept.contacts;
    r.contactsIso = kept.contactsIso;
    r.rattlers = kept.rattlers;
    r.z = kept.z;
    r.gradient = kept.gradient;
    r.network = kept.network;
    return r;
}

template <class Real>
ProtocolSpec trajectorySpec(const Trajectory<Real>& t) {
    ProtocolSpec spec;
    spec.protocol = t.protocol;
    spec.ensemble = t.ensemble;
    spec.targetPressure = t.targetPressure;
    return spec;
}

template <class Real>
Frame trajectoryFrame(const Trajectory<Real>& t, std::size_t k, bool withMotion) {
    if (k >= t.frames.size())
        throw BadInput("no frame " + std::to_string(k) + " in a trajectory of " +
                       std::to_string(t.frames.size()) + " frames");
    Frame f = stateFrame(t.frames[k], trajectorySpec(t), static_cast<long>(k), withMotion);
    for (const ContactChange& e : t.events)
        if (e.stepIndex == static_cast<int>(k))
            f.events.push_back(e);
    return f;
}

template Frame stateFrame(const Packing<double>&, const ProtocolSpec&, long, bool);
template Frame stateFrame(const Packing<long double>&, const ProtocolSpec&, long, bool);
template Frame trajectoryFrame(const Trajectory<double>&, std::size_t, bool);
template Frame trajectoryFrame(const Trajectory<long double>&, std::size_t, bool);
template StateRecord<double> storedRecord(const QuasistaticProtocol<double>&,
                                          const Trajectory<double>&, std::size_t);
template StateRecord<long double> storedRecord(const QuasistaticProtocol<long double>&,
                                               const Trajectory<long double>&, std::size_t);
template ProtocolSpec trajectorySpec(const Trajectory<double>&);
template ProtocolSpec trajectorySpec(const Trajectory<long double>&);

} // namespace jamscope
