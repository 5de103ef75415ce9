#pragma once
// Candidate pairs for the interaction: every pair (i, j) and every periodic image (n1, n2) with
// |r_j - r_i + n1 a1 + n2 a2| < sigma_ij + skin. In small boxes (the paper's N = 6, 8) a pair can
// touch through more than one image, so images are enumerated, never only the nearest one.
//
// Cell lists on the sheared (Lees-Edwards) cell give O(N) work when the box is at least three cells
// wide in both directions; smaller boxes fall back to enumerating all images of all pairs.
//
// A Verlet skin lets the list be reused across many small steps, box changes included (a strain
// step shears or rescales the cell). Let F = B B_ref^-1 be the affine map that carries the cell of
// the last build onto the current one (B = [a1 a2]). It carries every lattice vector exactly, so
// the separation of every pair image is d = F d_ref + u_j - u_i, with u_i = r_i - F r_i,ref the
// non-affine displacement. A pair image left out of the list had |d_ref| >= sigma_ref + skin, so
// now |d| >= s_min(F) (sigma_ref + skin) - 2 max|u|, where s_min is the smallest singular value of
// F. The list still holds every contact while that bound stays above sigma_ref plus the growth of
// the diameters, for every pair diameter up to the largest: with the box unchanged, the familiar
// rule that no disk has moved by skin/2.
#include "packing/Packing.hpp"
#include <vector>

namespace jamscope {

/// A pair through one periodic image: separation d = r_j - r_i + n1 a1 + n2 a2, with i < j.
struct PairImage {
    int i = 0, j = 0;
    int n1 = 0, n2 = 0;
    bool operator==(const PairImage& o) const {
        return i == o.i && j == o.j && n1 == o.n1 && n2 == o.n2;
    }
    bool operator<(const PairImage& o) const;
};

enum class NeighborMethod { Auto, CellList, AllImages };

/// Every pair image closer than sigma_ij + range. Self-images (i == j) are never returned: a disk
/// that reaches its own image is rejected by Packing::validate().
template <class Real>
std::vector<PairImage> findPairs(const Packing<Real>& p, Real range,
                                 NeighborMethod method = NeighborMethod::Auto);

/// True when findPairs(..., Auto) would use cell lists for this box and range.
template <class Real>
bool cellListApplies(const Packing<Real>& p, Real range);

template <class Real>
class NeighborList {
public:
    explicit NeighborList(Real skin = Real(0.1)) : skin_(skin) {}

    /// Rebuilds the list if it is not valid for p any more.
    const std::vector<PairImage>& update(const Packing<Real>& p);
    void invalidate() { built_ = false; }
    const std::vector<PairImage>& pairs() const { return pairs_; }
    int rebuilds() const { return rebuilds_; }

private:
    bool valid(const Packing<Real>& p) const;

    Real skin_;
    bool built_ = false;
    int rebuilds_ = 0;
    std::vector<PairImage> pairs_;
    Box<Real> box_;
    Real eta_ = 0, meanDiameter_ = 0, maxDiameter_ = 0;
    Vector<Real> reference_, delta_;
};

} // namespace jamscope
