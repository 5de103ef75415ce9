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
    for (const auto& r : store_->responses)
        if (r->ensemble() == ensemble && sameState(r->packing(), p))
            return r;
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
