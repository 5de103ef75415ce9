#pragma once
// One quasistatic deformation of one packing: it owns the current minimized state, takes strain
// steps (affine map, then minimization in the protocol's ensemble; steps may be negative), and
// describes each state by a StateRecord: the protocol's energy (U at fixed phi, H = U + p_t A at
// fixed pressure), stress and modulus for its own strain (total along the path and affine), the
// contact network and the motion field dr/dq. The record also predicts the next state by linear
// response, which event classification and the adaptive stepper compare against.
#include "minimization/ResponseCache.hpp"
#include "observables/StateObservation.hpp"
#include "packing/ContactNetwork.hpp"
#include "packing/Interaction.hpp"
#include "protocols/Protocol.hpp"
#include <utility>
#include <vector>

namespace jamscope {

template <class Real>
struct StateRecord {
    double strain = 0; ///< gamma, eta or phi
    Real energy = 0;   ///< U (fixed phi) or H = U + p_t A (fixed pressure)
    Real potentialEnergy = 0;
    Real pressure = 0, phi = 0, area = 0;
    Real stress = 0;        ///< -(1/A) dE/dq for shear and polydispersity; p for compression
    Real modulus = 0;       ///< (1/A) d2E/dq2 along the path; B = A d2U/dA2 for compression
    Real modulusAffine = 0; ///< the affine part of the same
    int contacts = 0, contactsIso = 0, rattlers = 0;
    double z = 0;
    Jamming jamming = Jamming::Unjammed;
    bool stable = false;
    std::string network;
    std::vector<PairImage> contactSet; ///< backbone contacts with their image offsets
    std::vector<char> rattler;
    Real gradient = 0; ///< the stopping measure reached (sum |f|, plus |dH/dLx| at fixed p)
    MinimizationStatus status = MinimizationStatus::Converged;
    Vector<Real> motion; ///< non-affine dr/dq (2N), zero on rattlers
    Real boxRate = 0;    ///< dA/dq (fixed pressure)
};

template <class Real>
class QuasistaticProtocol {
public:
    /// Minimizes the initial packing in the protocol's ensemble. Throws BadInput for invalid
    /// input.
    QuasistaticProtocol(Packing<Real> initial, ProtocolSpec spec);
    /// Continues from an already minimized state and its record (no minimization), with new
    /// settings of the same protocol and ensemble (e.g. another cancel flag).
    QuasistaticProtocol(Packing<Real> state, StateRecord<Real> record, ProtocolSpec spec);

    const ProtocolSpec& spec() const { return spec_; }
    const Packing<Real>& state() const { return state_; }
    const StateRecord<Real>& record() const { return record_; }
    double strain() const { return strainOf(state_); }
    double strainOf(const Packing<Real>& p) const;

    /// The minimized state at strain q + dq starting from `from` (not changing this protocol).
    /// The minimization starts from the linear-response prediction when the record of `from` is
    /// given: its residual forces are O(dq^2), so the minimizer gathers no momentum and cannot
    /// carry the state over a barrier that still exists (which would misplace a jump change).
    /// The chord steps of the minimization use the factorization of `chord` if it is given (the
    /// response of a state on the branch the step is expected to end on: across a contact
    /// change that is not `from`'s), else `from`'s if this protocol has it at hand; either way
    /// the minimum is the same.
    /// Throws BadInput if the step makes the packing invalid (e.g. a diameter <= 0).
    Packing<Real> stepFrom(const Packing<Real>& from, double dq, MinimizationReport* report,
                           const StateRecord<Real>* fromRecord = nullptr,
                           std::shared_ptr<const LinearResponse<Real>> chord = nullptr) const;
    /// Replaces the current state by an already minimized one and its record; `response` (if
    /// given, the state's own, e.g. knownResponse() when it was computed) is kept at hand for the
    /// next step.
    void accept(Packing<Real> state, StateRecord<Real> record,
                std::shared_ptr<const LinearResponse<Real>> response = nullptr);
    /// Takes a step from the current state and accepts it.
    const StateRecord<Real>& step(double dq);

    /// Describes a minimized state.
    StateRecord<Real> analyze(const Packing<Real>& p, const MinimizationReport& report) const;
    /// The same from the state's observation (its contacts, network and response, computed once).
    StateRecord<Real> analyze(const StateObservation<Real>& o,
                              const MinimizationReport& report) const;
    /// The observation of a state in the protocol's ensemble: the one its minimization ended with
    /// if the state was reached by a step of this protocol (no new contact search or
    /// factorization), else computed now.
    StateObservation<Real> observe(const Packing<Real>& p) const;
    /// The response of exactly this state if this protocol has it at hand, else null (nothing is
    /// computed).
    std::shared_ptr<const LinearResponse<Real>> knownResponse(const Packing<Real>& p) const;
    /// The linear-response prediction of the state at q + dq: affine map plus dq * dr/dq (and the
    /// box change dq * dA/dq at fixed pressure).
    Packing<Real> predict(const Packing<Real>& p, const StateRecord<Real>& r, double dq) const;
    /// The affine map of a step dq (no minimization).
    void applyAffineStep(Packing<Real>& p, double dq) const;
    /// The overlap g = 1 - r/sigma_ij of a pair image at state p and its derivative dg/dq along
    /// the path from p as its record predicts it (the derivative of predict(): the affine map,
    /// the motion field, and the box rate at fixed pressure). A contact forms or opens where g
    /// crosses zero, so -g / (dg/dq) predicts that strain to O(dq^2).
    std::pair<Real, Real> overlapRate(const Packing<Real>& p, const StateRecord<Real>& r,
                                      const PairImage& q) const;

private:
    ProtocolSpec spec_;
    Packing<Real> state_;
    StateRecord<Real> record_;
    ResponseCache<Real> reuse_; // factorizations and neighbour list from one state to the next
};

} // namespace jamscope
