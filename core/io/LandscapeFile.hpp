#pragma once
// A phi-strain landscape (core/landscape) as one HDF5 file following H5MD 1.1 conventions: the
// run's parameters, the source packing, the column starts, every cell's fields and minimized state,
// the located changes, the networks, and the analysis (families, boundaries, lines, merges).
// Written by `jamscope-cli landscape`; read back bit for bit. Each section below is written and
// read in its own file: io/LandscapeFileGrid (parameters, source, columns), LandscapeFileCells
// (cells, networks), LandscapeFileChanges (events, seams), LandscapeFileFamilies and
// LandscapeFileLines (boundaries, lines, merges), with the dataset checks of LandscapeFileTables.
//
// C columns (strain values), R rows (phi values), N disks; a cell is [column][row]. Reals are
// stored with the native type of the precision they were computed in (H5T_NATIVE_DOUBLE or
// H5T_NATIVE_LDOUBLE). Every non-empty dataset is chunked with a Fletcher-32 checksum.
//
//   /h5md                    version = [1, 1], author/name, creator/name = "Jamscope", version
//   /particles/source        the source packing as in a packing file: box (dimension = 2,
//                            boundary = ["periodic", "periodic"], edges [2][2]), position [N][2],
//                            diameter [N], delta [N]
//   /parameters              attributes: landscape_version = 1, protocol = "shear" | "poly",
//                            strain_name = "gamma" | "eta", strain_axis and phi_axis [3] (start,
//                            step, count), below, jammed_pressure, tolerance, refine,
//                            approach_step (double); alpha, eta, mean_diameter, gamma, Lx, Ly of
//                            the source (Real); seed (uint64); precision = "double" | "long"
//   /landscape/columns       finished [C] int (1: computed), stop_reason [C] string,
//                            minimizations [C] uint64, start_position [C][N][2], start_Lx,
//                            start_Ly, start_gamma, start_eta [C] (Real): the chain state at the
//                            column's strain and phi = below
//   /landscape/cells         [C][R]: network (int, into networks; -1 not computed), family (int:
//                            a family, -1 unjammed, -2 not computed), jammed, contacts,
//                            contacts_iso, rattlers, status (int: 0 converged, 1 precision floor,
//                            2 iteration limit, 3 cancelled, 4 unstable), z (double), energy,
//                            pressure, stress (Sigma_gamma or Sigma_eta), modulus (G along the
//                            strain at fixed phi), stress_rate (dSigma/dq), pressure_rate (dp/dq),
//                            phi, force_balance, Lx,
//                            Ly, gamma, eta (Real); position [C][R][N][2] (Real, not wrapped)
//   /landscape/networks      [M]: identity (string, 16 hex digits), contact_count (int),
//                            offset [M + 1] (int) into contacts [K][4] (int: i, j, n1, n2)
//   /landscape/events        [E], the located changes of every column in column order: column,
//                            cell (int: between rows cell - 1 and cell), network_before,
//                            network_after (int), pressure (double: p just past the change), and
//                            the change table: type (int: 0 point, 1 jump), phi (midpoint of the
//                            bracket), bracket [E][2], d_energy, d_modulus, displacement_excess
//                            (double); added_offset, removed_offset [E + 1] (int) into added,
//                            removed [K][4] (int: i, j, n1, n2)
//   /landscape/seams         [S = C - 1], between columns j and j + 1: finished (int),
//                            minimizations (uint64), crossing_offset [S + 1] into the crossings
//                            [X]: row, from_right, reaches (int), stop_reason (string),
//                            residuals [X][3] (double: stress, pressure, displacement),
//                            change_offset [X + 1] into changes/, a change table as in events with
//                            `strain` in place of `phi`
//   /landscape/families      [F]: network, contacts, contacts_iso, cells (int), z, area
//                            (double), bounds [F][4] (int: column min, max, row min, max),
//                            pressure_range [F][2] (double); neighbor_offset [F + 1] (int) into
//                            neighbors [K][3] (int: family (-1 unjammed), point edges, jump edges)
//   /landscape/boundaries    [B]: cell [B][2] (int: column, row of the first cell), direction
//                            (int: 0 strain, 1 phi), families [B][2], type, events (int),
//                            position (double: the strain or phi of the first located change),
//                            residuals [B][3] (double: stress, pressure, displacement)
//   /landscape/lines         [L]: families [L][2], type (int), edges [L][3] (int: strain edges,
//                            phi edges, events), extent [L][4] (double: strain min, max, phi min,
//                            max), pressure_min (double)
//   /landscape/merges        [G]: families [G][3] (int: the hyperstatic family, its two isostatic
//                            neighbours), tip [G][3] (double: strain, phi, p), rows (int),
//                            width [G][4] (double: the narrowest width and its p, w0 and w1 of
//                            the fit w = w0 + w1 p)
//
// A cell's packing is the source's delta, mean diameter, alpha and seed with the cell's box
// (Lx, Ly, gamma), eta and positions.
#include "Real.hpp"
#include "landscape/LandscapeAnalysis.hpp"
#include <string>

namespace jamscope {

/// Writes the landscape and its analysis atomically (io/AtomicFile.hpp). IoError if the file
/// cannot be written.
template <class Real>
void writeLandscape(const std::string& path, const Landscape<Real>& landscape,
                    const LandscapeAnalysis& analysis);

/// The precision the file's values are stored in.
Precision landscapePrecision(const std::string& path);

template <class Real>
struct LandscapeFileContents {
    Landscape<Real> landscape;
    LandscapeAnalysis analysis;
};

/// Reads a landscape stored in Real's precision (landscapePrecision tells which). Throws BadInput
/// naming the file and the missing or bad item.
template <class Real>
LandscapeFileContents<Real> readLandscape(const std::string& path);

} // namespace jamscope
