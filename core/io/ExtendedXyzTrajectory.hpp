#pragma once
// A trajectory as multi-frame extended XYZ, which OVITO and ASE read as an animation: one frame
// block per state, one after the other, each exactly as a packing file (io/ExtendedXyzFile.hpp:
// Lattice, Properties=species:S:1:pos:R:3:radius:R:1:delta:R:1, gamma, alpha, eta, ...) with these
// keys added at the end of its comment line:
//
//   frame=K protocol=shear|poly|compress ensemble=phi|pressure target_pressure=P
//   strain_name=gamma|eta|phi strain=Q (every key is unique: gamma and eta already have theirs)
//   and the state's other observables named as in io/ObservableFields.hpp
//   (potential_energy_U=..., enthalpy_H=... at fixed pressure, pressure=..., ..., network=...)
//
// readExtendedXyzFrame (io/ExtendedXyzFile.hpp) reads any frame back as a packing, bit for bit.
#include "io/TrajectoryFile.hpp"
#include <string>

namespace jamscope {

/// The file's text.
template <class Real>
std::string extendedXyzTrajectoryText(const Trajectory<Real>& t);

/// Writes extendedXyzTrajectoryText(t) atomically. BadInput if t has no frames or an invalid one,
/// IoError if the file cannot be written.
template <class Real>
void writeExtendedXyzTrajectory(const std::string& path, const Trajectory<Real>& t);

} // namespace jamscope
