#pragma once
// The live plots of a run drawn with QPainter, for a movie's frames beside the packing (the
// app's plot panel is Qt Charts, which draws only in the GUI thread): energy (U, or H at fixed
// pressure, from the first frame's), stress, modulus with its affine part (grey), and z - z_iso
// against the strain, stacked. The axes span the whole run; the curves are drawn up to the
// current frame, a cursor marks it, and each contact change so far is a red tick on the strain
// axis.
#include "session/RunFrames.hpp"
#include <QRectF>
#include <vector>

class QPainter;

namespace jamscope::render {

struct PlotsInput {
    std::vector<FrameObservables> points; ///< one per frame of the run
    std::vector<long> changes;            ///< the frames reached by a contact change
    Protocol protocol = Protocol::Shear;
    Ensemble ensemble = Ensemble::FixedPhi;
    std::string strainName = "gamma";
};

/// Draws the four plots into area, the curves up to frame `current`.
void paintPlots(QPainter& painter, const PlotsInput& plots, long current, const QRectF& area,
                double textPixels);

} // namespace jamscope::render
