#pragma once
// What a phi-strain landscape computes (paper Sec. III C): the source packing is brought to the
// packing fraction `below` (below jamming), strained quasistatically at that fixed phi through the
// strain axis (simple shear gamma or polydispersity eta, one column start per strain value), and
// each column start is compressed quasistatically through the phi axis. Every (strain, phi) pair
// of the two axes is a grid cell.
//
// A cell is jammed when its pressure is above jammedPressure (default 1e-12): a minimized unjammed
// packing keeps overlaps of the order of the force-balance tolerance (1e-14), so its pressure is
// at most ~1e-14, while one compression step of 1e-5 past jamming already gives p ~ 1e-6.
#include "protocols/Protocol.hpp"
#include <string>

namespace jamscope {

/// Uniformly spaced values start + k step, k = 0 .. count - 1.
struct Axis {
    double start = 0;
    double step = 1;
    int count = 1;
    double value(int k) const { return start + k * step; }
    double last() const { return value(count - 1); }
    bool operator==(const Axis& o) const {
        return start == o.start && step == o.step && count == o.count;
    }
};

/// "A:B:D": the values A, A + D, ... up to B (included when (B - A) / D is an integer to 1e-9).
/// BadInput naming `what` for a malformed range, D <= 0, B < A or more than maxCount values.
Axis parseAxis(const std::string& text, const std::string& what, int maxCount = 1000000);
/// "A:B:D" again (12 significant digits, for messages and reports).
std::string toString(const Axis& axis);

struct LandscapeSpec {
    Protocol strain = Protocol::Shear; ///< Shear (phi-gamma) or Polydispersity (phi-eta)
    Axis strainAxis;                   ///< gamma or eta
    Axis phiAxis;
    double below = 0;              ///< phi of the strain chain, <= phiAxis.start
    double jammedPressure = 1e-12; ///< p above this: jammed
    double tolerance = 1e-14;      ///< force balance of every minimization (sum |f_i|)
    double refine = 1e-9;          ///< bracket width of the located changes in phi
    double approachStep = 1e-3;    ///< phi step that brings the source to `below`
    int maxCells = 20000000;       ///< the largest grid accepted

    /// BadInput naming the parameter for anything out of range.
    void validate() const;
    long cellCount() const { return long(strainAxis.count) * phiAxis.count; }
    bool operator==(const LandscapeSpec& o) const;
    bool operator!=(const LandscapeSpec& o) const { return !(*this == o); }
};

/// "shear" or "poly"; BadInput otherwise (compression is the columns' own protocol).
Protocol parseLandscapeKind(const std::string& name);

/// The protocol that strains the chain at fixed phi (spec.strain) and the one that compresses the
/// columns, with the spec's tolerance and the given cancel flag.
ProtocolSpec strainProtocolSpec(const LandscapeSpec& spec, const std::atomic<bool>* cancel);
ProtocolSpec compressionProtocolSpec(const LandscapeSpec& spec, const std::atomic<bool>* cancel);

} // namespace jamscope
