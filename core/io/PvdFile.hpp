#pragma once
// A trajectory as a ParaView collection (.pvd) of VTK XML PolyData files, one per frame
// (io/VtpFile.hpp), in a folder beside the collection named after it, as ParaView itself saves a
// time series:
//
//   OUT.pvd          <VTKFile type="Collection"> with one <DataSet timestep="T" part="0"
//                    file="OUT/OUT_000000.vtp"/> per frame
//   OUT/OUT_000000.vtp, OUT/OUT_000001.vtp, ...
//
// The timestep is the frame's strain (gamma, eta or phi) when the strain increases from frame to
// frame; otherwise (a reversed or decreasing run, which ParaView would play sorted by time) it is
// the frame index, and the strain stays in each file's field data.
#include "session/Frame.hpp"
#include <cstddef>
#include <functional>
#include <string>

namespace jamscope {

/// The folder of path's frames: "DIR/OUT" for "DIR/OUT.pvd".
std::string pvdFolder(const std::string& path);

/// BadInput unless folder is absent, or holds nothing but the frames of an earlier series
/// (NAME_<digits>.vtp, NAME the folder's name), which a new series may replace.
void checkPvdFolder(const std::string& folder);

/// Creates folder (which must not exist), writes frame(k) for k < count into it as
/// NAME_000000.vtp, ... and returns the text of the collection that lists them by their path
/// relative to the collection's folder. IoError if a file cannot be written.
std::string writePvdFrames(const std::string& folder, std::size_t count,
                           const std::function<Frame(std::size_t)>& frame);

/// All or nothing (io/AtomicFile.hpp, OutputBatch): the frames in pvdFolder(path), which may
/// replace an earlier series (checkPvdFolder), and the collection at path.
void writePvd(const std::string& path, std::size_t count,
              const std::function<Frame(std::size_t)>& frame);

} // namespace jamscope
