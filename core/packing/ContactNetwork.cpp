#include "packing/ContactNetwork.hpp"
#include <algorithm>
#include <cstdint>
#include <cstdio>

namespace jamscope {

std::string toString(Jamming j) {
    switch (j) {
    case Jamming::Unjammed:
        return "unjammed";
    case Jamming::Isostatic:
        return "isostatic";
    case Jamming::Hyperstatic:
        return "hyperstatic";
    }
    return "unknown";
}

template <class Real>
ContactNetwork<Real>::ContactNetwork(int n, std::vector<Contact<Real>> contacts)
    : contacts_(std::move(contacts)), rattler_(n, 0) {
    std::vector<int> count(n, 0);
    for (const auto& c : contacts_) {
        ++count[c.pair.i];
        ++count[c.pair.j];
    }
    // Iterative removal: removing a rattler lowers its neighbours' counts.
    std::vector<char> removedContact(contacts_.size(), 0);
    bool changed = true;
    while (changed) {
        changed = false;
        for (int i = 0; i < n; ++i)
            if (!rattler_[i] && count[i] < 3) {
                rattler_[i] = 1;
                changed = true;
            }
        for (std::size_t k = 0; k < contacts_.size(); ++k) {
            const auto& c = contacts_[k];
            if (!removedContact[k] && (rattler_[c.pair.i] || rattler_[c.pair.j])) {
                removedContact[k] = 1;
                --count[c.pair.i];
                --count[c.pair.j];
            }
        }
    }
    for (std::size_t k = 0; k < contacts_.size(); ++k)
        if (!removedContact[k])
            backbone_.push_back(contacts_[k]);
    nonRattlers_ = static_cast<int>(std::count(rattler_.begin(), rattler_.end(), 0));
}

template <class Real>
double ContactNetwork<Real>::coordination() const {
    return nonRattlers_ > 0 ? 2.0 * contactCount() / nonRattlers_ : 0.0;
}

template <class Real>
Jamming ContactNetwork<Real>::jamming() const {
    if (nonRattlers_ == 0 || contactCount() < isostaticContactCount())
        return Jamming::Unjammed;
    return contactCount() == isostaticContactCount() ? Jamming::Isostatic : Jamming::Hyperstatic;
}

template <class Real>
std::vector<PairImage> ContactNetwork<Real>::pairs() const {
    std::vector<PairImage> out;
    out.reserve(backbone_.size());
    for (const auto& c : backbone_)
        out.push_back(c.pair);
    std::sort(out.begin(), out.end());
    return out;
}

template <class Real>
std::string ContactNetwork<Real>::identity() const {
    return networkIdentity(pairs());
}

std::string networkIdentity(const std::vector<PairImage>& pairs) {
    std::uint64_t h = 1469598103934665603ull; // FNV-1a offset basis
    auto mix = [&h](std::int32_t v) {
        const auto u = static_cast<std::uint32_t>(v);
        for (int b = 0; b < 4; ++b) {
            h ^= (u >> (8 * b)) & 0xffu;
            h *= 1099511628211ull;
        }
    };
    for (const PairImage& q : pairs) {
        mix(q.i);
        mix(q.j);
        mix(q.n1);
        mix(q.n2);
    }
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

template class ContactNetwork<double>;
template class ContactNetwork<long double>;

} // namespace jamscope
