#pragma once
// A packing as an H5MD 1.1 file (https://www.nongnu.org/h5md/), Jamscope's native format.
//
//   /h5md                      version = [1, 1]
//     author                   name
//     creator                  name = "Jamscope", version
//   /particles/all
//     box                      dimension = 2, boundary = ["periodic", "periodic"]
//       edges      [2][2]      rows a1 = (Lx, 0) and a2 = (gamma Lx, Ly) (Lees-Edwards cell)
//     position     [N][2]      not wrapped into the cell
//     diameter     [N]         sigma_i, for other tools (derived, checked on reading)
//     delta        [N]         the fixed delta_i
//   /parameters                alpha, eta, mean_diameter, gamma, Lx, Ly, seed (uint64),
//                              precision = "double" | "long"
//
// All elements are time-independent datasets. Every Real is stored with the native type of the
// precision it was computed in (H5T_NATIVE_DOUBLE or H5T_NATIVE_LDOUBLE), so values round-trip bit
// for bit; the box is read from the parameters, which keep gamma exact, and the edges must agree.
#include "packing/Packing.hpp"
#include "Real.hpp"
#include <string>

namespace jamscope {

/// Writes p atomically (io/AtomicFile.hpp). Throws BadInput if p is not valid (a file every reader
/// would reject is never written) and IoError if the file cannot be written.
template <class Real>
void writeH5md(const std::string& path, const Packing<Real>& p);

/// The precision the file's values are stored in (its parameters/precision).
Precision h5mdPrecision(const std::string& path);

/// Reads and validates a packing, rounding or widening if the file's precision differs from Real.
/// Throws BadInput naming the file and the missing or bad item.
template <class Real>
Packing<Real> readH5md(const std::string& path);

} // namespace jamscope
