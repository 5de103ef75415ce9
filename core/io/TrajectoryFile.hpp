#pragma once
// The trajectory of a quasistatic strain run (core/protocols/StrainRun.hpp) as an H5MD 1.1 file
// (https://www.nongnu.org/h5md/), the output of `jamscope-cli strain ... -o TRAJ.h5`.
//
// F frames (the run's accepted states, the initial one first) of N disks. Every element marked
// "(time)" is an H5MD time-dependent group holding
//     step   int  [F]      the frame index 0, 1, ..., F - 1
//     time   Real [F]      the frame's strain coordinate (gamma, eta or phi)
//     value       [F][...] the data
// where step and time are written once, in particles/all/position, and hard-linked everywhere
// else (as H5MD allows for elements sampled together). Every dataset is chunked with a Fletcher-32
// checksum (damaged data is reported, not read), and those of time-dependent elements are
// extensible (unlimited) in their first dimension.
//
//   /h5md                      version = [1, 1], author/name, creator/name = "Jamscope", version
//   /particles/all
//     box                      dimension = 2, boundary = ["periodic", "periodic"]
//       edges       (time)     value [F][2][2]: rows a1 = (Lx, 0), a2 = (gamma Lx, Ly) (shear and
//                              the fixed-pressure box change them)
//     position      (time)     value [F][N][2], not wrapped into the cell
//     diameter      (time)     value [F][N], sigma_i = <sigma> (1 + eta delta_i) (derived, checked)
//     delta         [N]        the fixed delta_i (time-independent dataset)
//   /observables               (time) scalars, value [F]:
//     strain (double), energy (U at fixed phi, H = U + p_t A at fixed pressure), potential_energy,
//     pressure, phi, area, stress, modulus, modulus_affine, force_balance (the stopping measure),
//     eta, gamma (Real); z (double); contacts, contacts_iso, rattlers (int); network (string, the
//     16-digit identity of the contact network)
//   /events                    the run's contact changes, one column per field (io/
//                              TrajectoryEvents.hpp), those of the steps it holds (an interrupted
//                              run's event in its unfinished step reached no frame); files
//                              written before events were stored have none and read without
//   /parameters                protocol = "shear" | "poly" | "compress", ensemble = "phi" |
//                              "pressure", target_pressure (double), strain_name = "gamma" | "eta"
//                              | "phi", alpha, mean_diameter (Real), seed (uint64), precision =
//                              "double" | "long"
//
// Every Real is stored with the native type of its precision (H5T_NATIVE_DOUBLE or
// H5T_NATIVE_LDOUBLE), as in packing files, so everything round-trips bit for bit. A frame's box is
// read from its edges (Lx, Ly) and observables/gamma (exact), its eta from observables/eta.
#include "Real.hpp"
#include "packing/Packing.hpp"
#include "protocols/QuasistaticProtocol.hpp"
#include "protocols/StrainRun.hpp"
#include <string>
#include <vector>

namespace jamscope {

template <class Real>
struct Trajectory {
    Protocol protocol = Protocol::Shear;
    Ensemble ensemble = Ensemble::FixedPhi;
    double targetPressure = 0;
    std::vector<Packing<Real>> frames;
    /// One per frame, with only the scalar fields filled: strain, energy, potentialEnergy,
    /// pressure, phi, area, stress, modulus, modulusAffine, contacts, contactsIso, rattlers, z,
    /// gradient and network.
    std::vector<StateRecord<Real>> observables;
    /// The contact changes of the run, in order; each one's stepIndex is the frame that the step
    /// in which it happened reached (1 to F - 1).
    std::vector<ContactChange> events;
    /// Whether the file stores the events (files written before they were stored do not: their
    /// events are unknown, not absent).
    bool hasEvents = false;
};

/// Writes the run's states, records and events atomically (io/AtomicFile.hpp). Throws BadInput if
/// the run cannot be a trajectory (no states, records and states of different counts, frames of
/// different N, delta, alpha, mean diameter or seed, an invalid packing, or an event before the
/// first step or naming a disk the run does not have) and IoError if the file cannot be written.
template <class Real>
void writeTrajectory(const std::string& path, const ProtocolSpec& spec, const RunResult<Real>& run);

/// The precision the file's values are stored in (its parameters/precision).
Precision trajectoryPrecision(const std::string& path);

/// Reads and validates a trajectory, rounding or widening if the file's precision differs from
/// Real. Throws BadInput naming the file and the missing or bad item (a packing file given here is
/// reported as such).
template <class Real>
Trajectory<Real> readTrajectory(const std::string& path);

/// Whether the H5MD file at path is a trajectory (its positions are time-dependent) rather than a
/// packing. BadInput if it is not a readable HDF5 file.
bool isTrajectoryFile(const std::string& path);

/// Frame `frame` of the trajectory (negative counts from the end: -1 is the last), validated as
/// readTrajectory does. BadInput naming the valid range if there is no such frame.
template <class Real>
Packing<Real> readTrajectoryFrame(const std::string& path, long frame);

} // namespace jamscope
