#pragma once
// The periodic simulation cell: a rectangle Lx x Ly under Lees-Edwards simple shear strain gamma,
// i.e. the paper's map x -> x + gamma (Lx/Ly) y (Sec. II A). Equivalently a triclinic cell with
// edge vectors a1 = (Lx, 0) and a2 = (gamma Lx, Ly); the image of a point across the top boundary
// is shifted by gamma Lx. Image offsets (n1, n2) always refer to this (a1, a2) basis.
#include "Real.hpp"

namespace jamscope {

template <class Real>
struct Box {
    Real Lx = 1;
    Real Ly = 1;
    Real gamma = 0;

    Real area() const { return Lx * Ly; }
    Vec2<Real> edge1() const { return {Lx, Real(0)}; }
    Vec2<Real> edge2() const { return {gamma * Lx, Ly}; }
    /// The lattice vector n1 a1 + n2 a2.
    Vec2<Real> image(int n1, int n2) const {
        return {Real(n1) * Lx + Real(n2) * gamma * Lx, Real(n2) * Ly};
    }
    /// Cartesian position -> fractional coordinates in the (a1, a2) basis.
    Vec2<Real> fractional(const Vec2<Real>& r) const {
        const Real s2 = r.y() / Ly;
        return {(r.x() - gamma * Lx * s2) / Lx, s2};
    }
    Vec2<Real> cartesian(const Vec2<Real>& s) const {
        return {Lx * (s.x() + gamma * s.y()), Ly * s.y()};
    }
    /// Length of the shortest non-zero lattice vector: a disk of diameter >= this overlaps itself.
    Real shortestImage() const;
    bool operator==(const Box& o) const { return Lx == o.Lx && Ly == o.Ly && gamma == o.gamma; }
    bool operator!=(const Box& o) const { return !(*this == o); }
};

} // namespace jamscope
