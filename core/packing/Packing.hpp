#pragma once
// A packing of soft disks in a periodic box (paper Sec. II). Diameters follow DESIGN.md section 1:
// sigma_i = <sigma> (1 + eta delta_i), with the delta_i fixed per particle and eta the
// polydispersity (polydispersity strain changes eta with delta fixed).
#include "Real.hpp"
#include "packing/Box.hpp"
#include <cstdint>

namespace jamscope {

/// The most disks a packing may have. Far above what the engine's exact linear algebra handles in
/// reasonable time (a strain run at N = 65536 takes hours), far below what would exhaust memory
/// before a single step: readers and generators check a declared N against it before allocating.
inline constexpr long long kMaxDisks = 1LL << 22;

/// Lattice image offsets are ints (PairImage): |gamma|, and the spread of the disks' fractional
/// coordinates (in periods of the cell), may be at most this large, so that the offset between
/// any two disks in contact, about the spread plus |gamma| times the contact's height in periods,
/// fits an int.
inline constexpr double kMaxPeriods = double(1 << 30);

/// The largest box edge: its square, and the cell area, must not overflow (1e150^2 = 1e300).
inline constexpr double kMaxEdge = 1e150;

template <class Real>
struct Packing {
    Box<Real> box;
    /// Positions, interleaved (x0, y0, x1, y1, ...). Not wrapped into the cell: contact image
    /// offsets refer to these coordinates, so a network keeps its identity while disks move.
    Vector<Real> positions;
    Vector<Real> delta; ///< the fixed delta_i, sum zero for generated packings
    Real eta = 0;       ///< polydispersity
    Real meanDiameter = 1;
    Real alpha = 2; ///< exponent of the pair potential, > 1
    std::uint64_t seed = 0;

    int size() const { return static_cast<int>(delta.size()); }
    Real diameter(int i) const { return meanDiameter * (Real(1) + eta * delta[i]); }
    Real pairDiameter(int i, int j) const { return (diameter(i) + diameter(j)) / Real(2); }
    Real maxDiameter() const;
    Vec2<Real> position(int i) const { return {positions[2 * i], positions[2 * i + 1]}; }
    /// Packing fraction phi = sum pi sigma_i^2 / (4 A).
    Real packingFraction() const;
    /// Sum of disk areas.
    Real diskArea() const;

    /// Throws BadInput with a clear message if the packing is not a valid state: N = 0 or above
    /// kMaxDisks, a non-finite value, a diameter <= 0, alpha <= 1, a non-positive box or one
    /// beyond kMaxEdge, |gamma| or the disks' spread in periods of the cell beyond kMaxPeriods, two
    /// disks at the same position (their contact force has no direction), a disk that overlaps its
    /// own periodic image, or arrays of inconsistent length.
    void validate() const;
};

/// Moves every disk into the primary cell (fractional coordinates in [0, 1)).
template <class Real>
void wrapIntoCell(Packing<Real>& p);

/// The same packing in another floating-point type.
template <class To, class From>
Packing<To> convertPacking(const Packing<From>& p) {
    Packing<To> q;
    q.box = {static_cast<To>(p.box.Lx), static_cast<To>(p.box.Ly), static_cast<To>(p.box.gamma)};
    q.positions = p.positions.template cast<To>();
    q.delta = p.delta.template cast<To>();
    q.eta = static_cast<To>(p.eta);
    q.meanDiameter = static_cast<To>(p.meanDiameter);
    q.alpha = static_cast<To>(p.alpha);
    q.seed = p.seed;
    return q;
}

} // namespace jamscope
