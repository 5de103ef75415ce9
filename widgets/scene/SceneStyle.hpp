#pragma once
// How a packing is drawn: the colours and sizes every drawer of a PackingScene uses (the VTK view,
// the raster PNG, the SVG and PDF writers), so that they all show the same picture. Widths are in
// units of the mean diameter unless they say pixels; a pixel is a logical pixel (an image drawn at
// scale S has S device pixels per logical one).
#include "PackingGeometry.hpp"

namespace jamscope::scene {

using packing::Rgb;

// ---- colours ----------------------------------------------------------------------------------
constexpr Rgb kBackground{255, 255, 255};
constexpr Rgb kDisk{240, 200, 120}; ///< uniform colouring
constexpr Rgb kRattler{185, 185, 185};
constexpr Rgb kOutline{90, 90, 90}; ///< the disks' one-pixel rim
constexpr Rgb kCell{0, 0, 0};
constexpr Rgb kContact{30, 30, 30};
constexpr Rgb kRattlerContact{160, 160, 160};
constexpr Rgb kAdded{0, 170, 60};
constexpr Rgb kRemoved{230, 20, 20};
constexpr Rgb kOverlay{110, 40, 170}; ///< the dashed "before" state
constexpr Rgb kArrow{20, 90, 220};
constexpr Rgb kHighlight{230, 0, 160}; ///< the ring around the disks picked
constexpr Rgb kText{0, 0, 0};
/// Periodic images are their originals blended this far towards white.
constexpr double kImageLightening = 0.6;

// ---- sizes ------------------------------------------------------------------------------------
constexpr double kContactMaxWidth = 0.15;  ///< at the largest force
constexpr double kContactMinWidth = 0.03;  ///< floor of the width, and rattler contacts
constexpr double kContactMinPixels = 1.0;  ///< floor of the width on screen
constexpr double kContactLinePixels = 1.5; ///< contacts drawn narrower than this are lines (VTK)
constexpr double kChangeWidth = 0.14;      ///< contacts added and removed at an event
constexpr double kArrowLongest = 0.8;      ///< the longest arrow of a frame
constexpr double kCellPixels = 2;          ///< the cell's outline
constexpr double kOverlayPixels = 2;       ///< dashed outlines and contacts of the "before" state
constexpr double kHighlightPixels = 3;     ///< the ring of a picked disk
constexpr double kHighlightGapPixels = 2;  ///< between a picked disk's rim and its ring
constexpr double kOutlinePixels = 1;       ///< a disk's rim
/// The strip at the right of the view kept for the colour bar, as a fraction of the view width.
constexpr double kLegendFraction = 0.17;
/// The margin around the cell in a fitted view, as a fraction of the cell's larger side (plus the
/// largest radius, so that disks sticking out of the cell are in view).
constexpr double kFitMargin = 0.03;

// ---- dashes -----------------------------------------------------------------------------------
constexpr double kRemovedDashLength =
    0.2; ///< period of a removed contact's dashes (mean diameters)
constexpr double kRemovedDashDuty = 0.6;
constexpr int kRemovedMinDashes = 3;
constexpr double kOverlayDashLength = 0.16; ///< period of an overlaid contact's dashes
constexpr double kOverlayDashDuty = 0.5;
constexpr int kOverlayMinDashes = 2;
/// A dashed circle (an overlaid disk): every other edge of a circleSides-gon.
constexpr int kCircleDashes = packing::circleSides / 2;

} // namespace jamscope::scene
