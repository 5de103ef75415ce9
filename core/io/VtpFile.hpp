#pragma once
// One state as a VTK XML PolyData file (.vtp, https://docs.vtk.org/en/latest/design_documents/
// VTKFileFormats.html), for ParaView: ASCII, read by VTK's vtkXMLPolyDataReader.
//
// Points: the N disk centres first (point i is disk i), wrapped into the primary cell, z = 0; then
// one point per periodic image of a disk that a contact reaches outside the cell. A contact from
// disk i to an image of j ends at that image, as in the packing: a line across the cell would be
// wrong, and a line cut at the boundary would hide which disks touch. Image points carry the data
// of the disk they copy and image = 1, so a Glyph of every point also draws those neighbours, and
// Threshold image = 0 keeps the disks alone.
//   PointData  radius, diameter, delta, pressure (the disk's share of the virial, -(1/2a_i)
//              sum_j f_ij . r_ij), contact_number (Int32), rattler (UInt8), disk (Int32, the disk
//              a point is), image (UInt8), motion (3 components, dr/dq; when the frame has it)
// Lines: one VTK_LINE per contact, in the frame's order, from disk i to the image of disk j.
//   CellData   force (|f|), overlap (1 - r/sigma_ij), i, j, n1, n2 (Int32; n1 a1 + n2 a2 is the
//              image offset of j in the unwrapped positions), backbone (UInt8: between
//              non-rattlers)
// FieldData: TimeValue (the strain; ParaView's time), cell (two 3-vectors a1 = (Lx, 0, 0) and
// a2 = (gamma Lx, Ly, 0)), Lx, Ly, gamma, alpha, eta, N, and the observables of
// io/ObservableFields.hpp (the network identity, text, is left out).
#include "session/Frame.hpp"
#include <string>

namespace jamscope {

/// The file's text. Numbers have 17 significant digits (the frame's doubles exactly).
std::string vtpText(const Frame& frame);

/// Writes vtpText(frame) atomically (io/AtomicFile.hpp); IoError if the file cannot be written.
void writeVtp(const std::string& path, const Frame& frame);

} // namespace jamscope
