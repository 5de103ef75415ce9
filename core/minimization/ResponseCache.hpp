#pragma once
// What a quasistatic run reuses from one minimized state to the next (issue 10): the linear
// responses of the last few states, each holding the factorization of its Hessian, and the
// neighbour list they share. A step from a state starts with chord steps on that state's
// factorization; a state's observables come from the factorization its minimization ended with;
// a new factorization of a network seen before takes over its fill-reducing ordering; the
// neighbour list survives the small strain steps (NeighborList).
//
// A response is found again only for the very same state (positions, box and diameters equal), so
// what it gives is exactly what a new computation would give. One user at a time: lease() hands
// the cache to one thread and an empty one to any other, so a protocol shared between threads
// stays correct (only slower). A copy of the cache starts empty.
#include "minimization/LinearResponse.hpp"
#include <deque>
#include <memory>
#include <mutex>

namespace jamscope {

template <class Real>
class ResponseCache {
    struct Store {
        Interaction<Real> interaction;
        std::deque<std::shared_ptr<const LinearResponse<Real>>> responses; // last used first
    };

public:
    /// How many responses are kept (their factorizations dominate the memory: about 4 MB each at
    /// N = 1024 in long double).
    static constexpr std::size_t capacity = 4;

    ResponseCache() = default;
    ResponseCache(const ResponseCache&) {}
    ResponseCache& operator=(const ResponseCache&) {
        const std::lock_guard<std::mutex> lock(mutex_);
        store_ = Store();
        return *this;
    }

    class Lease {
    public:
        explicit Lease(const ResponseCache& cache) : lock_(cache.mutex_, std::try_to_lock) {
            store_ = lock_.owns_lock() ? &cache.store_ : &own_;
        }
        Lease(const Lease&) = delete; // store_ may point into this lease
        Lease& operator=(const Lease&) = delete;
        Interaction<Real>& interaction() { return store_->interaction; }
        /// The response computed for exactly this state in this ensemble, or null; found, it
        /// becomes the most recently used (the last to be dropped).
        std::shared_ptr<const LinearResponse<Real>> find(const Packing<Real>& p,
                                                         Ensemble ensemble) const;
        /// A response whose Hessian has the pattern of this network's (for its ordering), or
        /// null.
        const LinearResponse<Real>* like(const ContactNetwork<Real>& network,
                                         Ensemble ensemble) const;
        void remember(std::shared_ptr<const LinearResponse<Real>> response);

    private:
        std::unique_lock<std::mutex> lock_;
        Store own_;
        Store* store_ = nullptr;
    };

    Lease lease() const { return Lease(*this); }

private:
    mutable std::mutex mutex_;
    mutable Store store_;
};

/// Whether two packings are the same state: positions, box, diameters and potential all equal.
template <class Real>
bool sameState(const Packing<Real>& a, const Packing<Real>& b);

} // namespace jamscope
