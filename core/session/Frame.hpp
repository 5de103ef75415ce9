#pragma once
// One immutable snapshot of a session for display and export: what the packing view, the plots,
// the event table and the exporters all consume (DESIGN.md section 6). Plain doubles: a frame is
// for drawing, the engine keeps its own precision. Built by the engine thread, shared read-only.
#include "protocols/ContactChange.hpp"
#include "protocols/QuasistaticProtocol.hpp"
#include "session/FrameContent.hpp"
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace jamscope {

struct FrameContact {
    int i = 0, j = 0;      ///< disk indices
    int n1 = 0, n2 = 0;    ///< image offset of j
    double x0 = 0, y0 = 0; ///< centre of disk i (as stored, not wrapped)
    double dx = 0, dy = 0; ///< separation to the image of j
    double force = 0;      ///< magnitude of the contact force
    double overlap = 0;    ///< 1 - r / sigma_ij
    bool backbone = true;  ///< between non-rattlers
};

struct Frame {
    long index = 0; ///< position in the session (0 = first state)
    Protocol protocol = Protocol::Shear;
    Ensemble ensemble = Ensemble::FixedPhi;
    std::string strainName = "gamma";
    double strain = 0;
    double targetPressure = 0;
    std::string precision = "long";

    double Lx = 1, Ly = 1, gamma = 0, alpha = 2, eta = 0;
    std::vector<double> x, y, diameter, delta;
    std::vector<char> rattler;
    std::vector<int> contactNumber;
    /// Per-disk virial pressure -(1/2a_i) sum_j f_ij . r_ij (empty when not asked for: see
    /// diskPressures).
    std::vector<double> diskPressure;
    std::vector<FrameContact> contacts;
    std::vector<double> motionX, motionY; ///< dr/dq per disk (empty when not computed)

    double energy = 0, potentialEnergy = 0, pressure = 0, phi = 0;
    double stress = 0, modulus = 0, modulusAffine = 0;
    int contactCount = 0, contactsIso = 0, rattlers = 0;
    double z = 0, zIso = 0;
    Jamming jamming = Jamming::Unjammed;
    bool stable = true;
    double gradient = 0;
    MinimizationStatus status = MinimizationStatus::Converged;

    /// Contact changes found in the step that led to this frame.
    std::vector<ContactChange> events;

    int size() const { return static_cast<int>(x.size()); }
};

using FramePtr = std::shared_ptr<const Frame>;

/// An estimate of the heap a frame occupies: the struct, every vector's capacity (contacts and
/// events included), strings longer than the small-string buffer and the shared_ptr's control
/// block. Allocator overhead (about 16 bytes per allocation) is left out.
std::size_t frameBytes(const Frame& frame);

/// Builds the frame of a minimized state, with what `content` asks for (what is hidden is neither
/// computed nor copied).
template <class Real>
Frame makeFrame(const QuasistaticProtocol<Real>& protocol, const Packing<Real>& state,
                const StateRecord<Real>& record, long index, const FrameContent& content);
/// The same from the state's observation (its contacts as found once).
template <class Real>
Frame makeFrame(const QuasistaticProtocol<Real>& protocol, const StateObservation<Real>& state,
                const StateRecord<Real>& record, long index, const FrameContent& content);
/// The same with the per-disk pressure, and the motion field only if withMotion is set.
template <class Real, class State>
Frame makeFrame(const QuasistaticProtocol<Real>& protocol, const State& state,
                const StateRecord<Real>& record, long index, bool withMotion) {
    return makeFrame(protocol, state, record, index, FrameContent{withMotion, true});
}

/// The per-disk pressure of a frame: its own if it carries it, else found from its contacts (each
/// contact's virial f r / 2 shared between its two disks, over each disk's area pi a_i^2).
std::vector<double> diskPressures(const Frame& frame);
/// The same for disk i alone.
double diskPressureOf(const Frame& frame, int i);

} // namespace jamscope
