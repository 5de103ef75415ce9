#pragma once
// The names and values of a state's observables as the text exports write them (CSV columns,
// extended XYZ comment keys, VTK field data), named for what they are so that a reader never has
// to guess which energy a column holds:
//
//   STRAIN               the protocol's strain coordinate, named gamma, eta or phi
//   potential_energy_U   U, the sum of the pair energies
//   enthalpy_H           H = U + p_t A, the energy minimized at fixed pressure (only then)
//   pressure, phi, area  p = -dU/dA, the packing fraction, the box area A (phi omitted when it is
//                        the strain, for compression)
//   STRESS, MODULUS, MODULUS_affine
//                        the protocol's own stress and modulus (total along the quasistatic path,
//                        and its affine part), with the names of `jamscope-cli measure --json`:
//                        shear_stress, shear_modulus, shear_modulus_affine (shear);
//                        poly_stress, poly_modulus, poly_modulus_affine (polydispersity);
//                        bulk_modulus, bulk_modulus_affine (compression: the stress is p)
//                        At fixed pressure they are derivatives of H.
//   contacts, contacts_iso, rattlers, z, force_balance
//                        N_c, N_c^iso = 2N' - 1, the rattlers, z = 2N_c/N', the stopping measure
//   network              the 16-digit identity of the contact network (text)
#include "protocols/QuasistaticProtocol.hpp"
#include <string>
#include <utility>
#include <vector>

namespace jamscope {

/// The prefix of the protocol's own stress and modulus in these names and in `measure --json`:
/// "shear", "poly" or "bulk" (compression).
std::string measureName(Protocol p);

/// (name, value as text) for every observable of r, numbers with every digit of Real.
template <class Real>
std::vector<std::pair<std::string, std::string>>
observableFields(Protocol protocol, Ensemble ensemble, const StateRecord<Real>& r);

} // namespace jamscope
