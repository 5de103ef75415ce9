#pragma once
// One Frame as the bytes of a self-contained HDF5 file, built and read in memory (HDF5's core
// driver): the records of the session's spill file (FrameHistory). Every field is stored, with
// its own type, so a frame read back equals the one written field by field, bit for bit.
//
// Layout (version 1):
//   / attributes   format = "jamscope-frame", version = 1
//                  index (int64); strain_name, precision (strings); protocol, ensemble, jamming,
//                  status (int: the enumerator's position), stable (int 0/1)
//                  strain, target_pressure, Lx, Ly, gamma, alpha, eta, energy, potential_energy,
//                  pressure, phi, stress, modulus, modulus_affine, z, z_iso, gradient (double)
//                  contact_count, contacts_iso, rattlers (int)
//   / datasets     (1-D, any length, empty ones included)
//                  x, y, diameter, delta, disk_pressure, motion_x, motion_y (double)
//                  rattler (char), contact_number (int)
//                  contacts: compound {i, j, n1, n2, x0, y0, dx, dy, force, overlap, backbone}
//                  events: compound {strain, bracket_low, bracket_high, type, d_energy, d_modulus,
//                          displacement_excess, step_index, added, removed}, where added and
//                          removed count the event's pairs in
//                  event_added, event_removed: compound {i, j, n1, n2}, the events' pair lists
//                          one after the other, in event order
//
// Thread-safe: HDF5 calls from here hold one process-wide mutex.
#include "session/Frame.hpp"
#include <string>
#include <string_view>

namespace jamscope {

/// The HDF5 file image of the frame. IoError if HDF5 fails (out of memory).
std::string frameImage(const Frame& frame);

/// The frame in an image made by frameImage. BadInput naming the item if the image is not one
/// (unreadable, a missing or mistyped item, inconsistent event lists).
Frame readFrameImage(std::string_view image);

} // namespace jamscope
