#pragma once
// A change of the contact network between two minimized states, classified as the paper's point
// change or jump change (Secs. III A-B).
//
// Criterion (sharper than the paper's |dU| vs |dG|, which is also reported): positions are
// continuous across a point change but not across a jump change. Between the states a and b that
// bracket the change (width w = q_b - q_a), the non-affine displacement u = r_b - affine(r_a) of a
// continuous path with one kink is u = w (t v_a + (1 - t) v_b) + O(w^2) for some t in [0, 1], where
// v = dr/dq from linear response on each side. The displacement excess is the largest per-disk
// residual of the best such t (global translation removed, over disks that are non-rattlers on
// at least one side). A
// jump moves disks by a finite distance, so its excess does not shrink with w; a point change has
// an excess O(w^2). The change is a jump when the excess exceeds jumpThreshold = 1e-6 <sigma>,
// evaluated on brackets no wider than classificationWidth = 1e-7, where w^2 |d2r/dq2| is at most
// ~1e-12 for |d2r/dq2| up to 1e2.
#include "protocols/QuasistaticProtocol.hpp"
#include <string>
#include <vector>

namespace jamscope {

enum class ChangeType { Point, Jump };
std::string toString(ChangeType t);

constexpr double jumpThreshold = 1e-6;       ///< in units of <sigma>
constexpr double classificationWidth = 1e-7; ///< widest bracket the classification uses

struct ContactChange {
    double strain = 0; ///< midpoint of the bracket
    double bracketLow = 0, bracketHigh = 0;
    ChangeType type = ChangeType::Point;
    std::vector<PairImage> added, removed;
    double dEnergy = 0;  ///< E(b) - E(a): U at fixed phi, H at fixed pressure
    double dModulus = 0; ///< G(b) - G(a) for the protocol's own modulus
    double displacementExcess = 0;
    int stepIndex = 0; ///< the trajectory step after which the change happened
};

/// Contacts in b and not in a, and in a and not in b.
void networkDifference(const std::vector<PairImage>& a, const std::vector<PairImage>& b,
                       std::vector<PairImage>& added, std::vector<PairImage>& removed);

/// The displacement excess between two minimized states a -> b (see above).
template <class Real>
double displacementExcess(const QuasistaticProtocol<Real>& protocol, const Packing<Real>& a,
                          const StateRecord<Real>& ra, const Packing<Real>& b,
                          const StateRecord<Real>& rb);

/// Builds the event for the bracket (a, b), classification included.
template <class Real>
ContactChange describeChange(const QuasistaticProtocol<Real>& protocol, const Packing<Real>& a,
                             const StateRecord<Real>& ra, const Packing<Real>& b,
                             const StateRecord<Real>& rb);

} // namespace jamscope
