#pragma once
// Frames (session/Frame.hpp) of states read from files: what the exporters (VTK, LAMMPS) and the
// app's timeline of a re-opened trajectory draw. A stored state is described as it is, never
// minimized: its contacts, forces, rattlers and the observables of the protocol it was run with.
#include "io/TrajectoryFile.hpp"
#include "session/Frame.hpp"

namespace jamscope {

/// The frame of p as it is, with the observables of spec's protocol and ensemble (stress and
/// modulus of its strain, H at fixed pressure). Files do not store how a state's minimization
/// ended: the frame's status says Converged, and its gradient is the force balance p has. The
/// motion field is copied only if withMotion is set.
template <class Real>
Frame stateFrame(const Packing<Real>& p, const ProtocolSpec& spec, long index,
                 bool withMotion = false);

/// The whole record of state k of a trajectory, to continue a run from it: what the protocol's
/// analysis finds (the contact set, the rattlers, the motion field), with the scalar observables
/// the file stores put back, so that the run written again stores them unchanged.
template <class Real>
StateRecord<Real> storedRecord(const QuasistaticProtocol<Real>& protocol, const Trajectory<Real>& t,
                               std::size_t k);

/// Frame k of a trajectory (0 <= k < frames), with the contact changes found in the step that
/// reached it (those whose stepIndex is k).
template <class Real>
Frame trajectoryFrame(const Trajectory<Real>& t, std::size_t k, bool withMotion = false);

/// The protocol, ensemble and target pressure a trajectory was run with.
template <class Real>
ProtocolSpec trajectorySpec(const Trajectory<Real>& t);

} // namespace jamscope
