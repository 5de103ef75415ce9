#pragma once
// A trajectory's per-step observables and its events as CSV (RFC 4180: comma-separated, one header
// line, no comments, '.' as the decimal point whatever the locale), for spreadsheets, pandas and
// gnuplot. Numbers carry every digit of the precision they were computed in.
//
// Observables, one row per frame:
//   step, then the fields of io/ObservableFields.hpp in that order: the strain under its own name
//   (gamma, eta or phi), potential_energy_U, enthalpy_H (fixed pressure only), pressure, phi, area,
//   the protocol's stress and moduli, contacts, contacts_iso, rattlers, z, force_balance, network
//
// Events, one row per contact change:
//   step, strain, bracket_low, bracket_high, type (point | jump), delta_potential_energy_U or (at
//   fixed pressure) delta_enthalpy_H, delta_MODULUS (the protocol's modulus, e.g.
//   delta_shear_modulus), displacement_excess, added, removed (how many pairs), added_pairs,
//   removed_pairs (each pair as i:j:n1:n2, pairs separated by spaces)
#include "io/TrajectoryFile.hpp"
#include <string>
#include <vector>

namespace jamscope {

template <class Real>
std::string observablesCsv(const Trajectory<Real>& t);

std::string eventsCsv(Protocol protocol, Ensemble ensemble,
                      const std::vector<ContactChange>& events);

/// Written atomically; IoError if the file cannot be written.
template <class Real>
void writeObservablesCsv(const std::string& path, const Trajectory<Real>& t);
void writeEventsCsv(const std::string& path, Protocol protocol, Ensemble ensemble,
                    const std::vector<ContactChange>& events);

} // namespace jamscope
