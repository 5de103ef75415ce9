#pragma once
// A change of the contact network between two minimized states, classified as the paper's point
// change or jump change (Secs. III A-B).
//
// Criterion (sharper than the paper's |dU| vs |dG|, which is also reported; docs/events.md):
// positions are continuous across a point change but not across a jump change. Between the states
// a and b that bracket the change (width w = q_b - q_a), the non-affine displacement
// u = r_b - affine(r_a) of a continuous path with one kink is u = w (t v_a + (1 - t) v_b) + O(w^2)
// for some t in [0, 1], where v = dr/dq from linear response on each side. The fit uses the disks
// that are non-rattlers on both sides (a rattler sits anywhere in its cage, so a disk captured or
// released at the change moves arbitrarily), all disks loaded on either side only if there are
// none. displacementExcess is the largest per-disk residual of the best t (global translation
// removed). The classification compares contact overlaps instead of positions, so that a disk that
// moves without load does not count: overlapExcess is the largest change of a backbone contact's
// overlap max(sigma_ij - r_ij, 0) between b and its kink prediction, and the change is a jump when
// it exceeds jumpFraction = 2e-2 of the mean backbone overlap (overlapScale), which follows the
// pressure (p^(1/(alpha-1))). A rearrangement redistributes the contact forces by a finite
// fraction; a point change changes the overlaps by O(w^2). Brackets are no wider than
// classificationWidth = 1e-7.
//
// A change to or from an unjammed state (no backbone on one side) has no disk loaded on both
// sides, and the unjammed side's positions are arbitrary (every disk is a rattler), so the kink
// fit says nothing. There the jammed side J alone decides: at a continuous jamming onset (or
// unjamming) its overlaps grow from zero at a strain q* inside the bracket, h_c(q) = (q - q*)
// dh_c/dq + O(w^2), so they (and U, p) are bounded by their rate (the linear response's dh_c/dq)
// times the bracket width. A jammed state with finite stress that unjams (or the reverse) is a
// discontinuity of Sigma: its overlaps are finite however narrow the bracket. overlapExcess is
// then max_c max(h_c - w |dh_c/dq|, 0), against the same jumpFraction of the mean overlap of J.
#include "protocols/QuasistaticProtocol.hpp"
#include <string>
#include <vector>

namespace jamscope {

enum class ChangeType { Point, Jump };
std::string toString(ChangeType t);

/// Whether a change leaves or enters an unjammed state (no backbone contact on one side), in the
/// direction of the run: Onset, unjammed -> jammed (the landscape's "jamming onset" line);
/// Unjamming, jammed -> unjammed. The type (point or jump) is classified as for any change.
enum class JammingChange { None, Onset, Unjamming };
/// "none", "onset" or "unjamming" (the events file's `jamming` key).
std::string toString(JammingChange j);

/// Backbone positions closer than this (in <sigma>) are the same state for the landscape's seams
/// (core/landscape/Seam.cpp).
constexpr double jumpThreshold = 1e-6;
constexpr double jumpFraction = 2e-2;        ///< of the mean backbone overlap (see above)
constexpr double classificationWidth = 1e-7; ///< widest bracket the classification uses

struct ContactChange {
    double strain = 0; ///< midpoint of the bracket
    double bracketLow = 0, bracketHigh = 0;
    ChangeType type = ChangeType::Point;
    JammingChange jamming = JammingChange::None;
    std::vector<PairImage> added, removed;
    double dEnergy = 0;            ///< E(b) - E(a): U at fixed phi, H at fixed pressure
    double dModulus = 0;           ///< G(b) - G(a) for the protocol's own modulus
    double displacementExcess = 0; ///< in units of <sigma>
    double overlapExcess = 0;      ///< in units of <sigma>
    double overlapScale = 0;       ///< mean backbone overlap of a and b, in units of <sigma>
    int stepIndex = 0;             ///< the trajectory step after which the change happened
};

/// The type as shown to users: "point" or "jump", followed by " (jamming onset)" or
/// " (unjamming)" for a change to or from an unjammed state.
std::string typeLabel(const ContactChange& c);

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
