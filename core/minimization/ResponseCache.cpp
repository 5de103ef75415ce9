#include "minimization/ResponseCache.hpp"
#include <algorithm>

namespace jamscope {

template <class Real>
bool sameState(const Packing<Real>& a, const Packing<Real>& b) {
    return a.box == b.box && a.eta == b.eta && a.meanDiameter == b.meanDiameter &&
           a.alpha == b.alpha && a.positions.size() == b.positions.size() &&
           a.delta.size() == b.delta.size() && a.positions == b.positions && a.delta == b.delta;
}

template <class Real>
std::shared_ptr<const LinearResponse<Real>>
ResponseCache<Real>::Lease::find(const Packing<Real>& p, Ensemble ensemble) const {
    auto& list = store_->responses;
    for (auto it = list.begin(); it != list.end(); ++it)
        if ((*it)->ensemble() == ensemble && sameState((*it)->packing(), p)) {
            // The most recently used first: the state a run goes on from (the end of a step
            // whose changes were located by many trials after it) stays at hand.
            std::rotate(list.begin(), it, std::next(it));
            return list.front();
        }
    return nullptr;
}

template <class Real>
const LinearResponse<Real>* ResponseCache<Real>::Lease::like(const ContactNetwork<Real>& network,
                                                             Ensemble ensemble) const {
    const std::vector<PairImage> pairs = network.pairs();
    for (const auto& r : store_->responses)
        if (r->ensemble() == ensemble && r->sameCoordinates(network) &&
            r->network().contactCount() == network.contactCount() && r->network().pairs() == pairs)
            return r.get();
    return nullptr;
}

template <class Real>
void ResponseCache<Real>::Lease::remember(std::shared_ptr<const LinearResponse<Real>> response) {
    auto& list = store_->responses;
    list.erase(std::remove(list.begin(), list.end(), response), list.end());
    list.push_front(std::move(response));
    while (list.size() > capacity)
        list.pop_back();
}

template bool sameState(const Packing<double>&, const Packing<double>&);
template bool sameState(const Packing<long double>&, const Packing<long double>&);
template class ResponseCache<double>;
template class ResponseCache<long double>;

} // namespace jamscope
