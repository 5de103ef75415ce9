#pragma once
// One state observed once (issue 8, "one observables step per state"): its contacts found once
// (rattlers' included), its contact network, and its linear response in one ensemble, i.e. the
// factorization of its Hessian, done once. The protocol's StateRecord, the Measurement and the
// Frame of a state are all filled from it; a quasistatic step hands over the observation its
// minimization ended with, so a state costs one contact search and one factorization.
#include "minimization/LinearResponse.hpp"
#include <memory>
#include <utility>

namespace jamscope {

template <class Real>
class StateObservation {
public:
    /// Finds the contacts of p (with the interaction's neighbour list) and factors its Hessian.
    StateObservation(const Packing<Real>& p, Ensemble ensemble, Interaction<Real>& interaction)
        : response_(std::make_shared<const LinearResponse<Real>>(
              p, ContactNetwork<Real>(p.size(), interaction.contacts(p)), ensemble)) {}
    /// The observation of the state a response was computed for.
    explicit StateObservation(std::shared_ptr<const LinearResponse<Real>> response)
        : response_(std::move(response)) {}

    const Packing<Real>& packing() const { return response_->packing(); }
    /// Every contact (rattlers' included), the backbone and the rattlers.
    const ContactNetwork<Real>& network() const { return response_->network(); }
    const LinearResponse<Real>& response() const { return *response_; }
    Ensemble ensemble() const { return response_->ensemble(); }

private:
    std::shared_ptr<const LinearResponse<Real>> response_;
};

} // namespace jamscope
