#pragma once
// Internal to the landscape file (io/LandscapeFile.hpp): the located changes, /landscape/events
// (the changes along the columns, in phi) and /landscape/seams (the strain runs across the seams
// between columns, their crossings and changes, in the strain). Both store their changes as the
// same change table. Include only from .cpp files.
#include "io/LandscapeFileTables.hpp"
#include "landscape/LandscapeAnalysis.hpp"

namespace jamscope::landscapefile {

template <class Real>
void writeEvents(hid_t root, const Landscape<Real>& ls, const LandscapeAnalysis& a);
template <class Real>
void writeSeams(hid_t root, const Landscape<Real>& ls);

/// The events of the finished columns (the columns and networks read).
template <class Real>
void readEvents(const Source& s, Landscape<Real>& ls, const LandscapeAnalysis& a);
/// The seams (the columns read).
template <class Real>
void readSeams(const Source& s, Landscape<Real>& ls);

} // namespace jamscope::landscapefile
