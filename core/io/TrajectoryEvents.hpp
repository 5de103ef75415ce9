#pragma once
// Internal: the contact-change events of a strain run inside its trajectory file (io/
// TrajectoryFile.hpp), so that a re-opened trajectory has its events. One column per field, so any
// HDF5 tool reads them without compound types:
//
//   /events                    count (int attribute): E, the number of events (0: none happened)
//     strain                   [E] double, the midpoint of the bracket
//     bracket                  [E][2] double, [low, high]
//     type                     [E] string, "point" | "jump"
//     d_energy                 [E] double, the change of U (fixed phi) or H (fixed pressure)
//     d_modulus                [E] double, the change of the protocol's modulus
//     displacement_excess      [E] double (docs/events.md)
//     step                     [E] int, the frame reached by the step in which it happened
//     added_count, removed_count  [E] int, how many pairs each event adds and removes
//     jamming                  [E] int, 0 none, 1 jamming onset, 2 unjamming (a change from or
//                              to an unjammed state); absent in older files (read as 0)
//     added, removed           [A][4], [R][4] int (i, j, n1, n2): the pairs of every event one
//                              after the other, in event order (absent when A or R is 0)
//
// Files written before events were stored have no /events group: they read with no events.
// Include only from .cpp files (hdf5.h).
#include "io/H5mdCommon.hpp"
#include "protocols/ContactChange.hpp"
#include <optional>
#include <vector>

namespace jamscope::h5md {

void writeEvents(hid_t file, const std::vector<ContactChange>& events);

/// The events of a trajectory of `frames` frames of `disks` disks, checked against both; nothing
/// if the file has no /events group. BadInput naming the file and the item otherwise.
std::optional<std::vector<ContactChange>> readEvents(const Source& s, std::size_t frames,
                                                     std::size_t disks);

} // namespace jamscope::h5md
