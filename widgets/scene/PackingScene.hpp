#pragma once
// The picture of one Frame as render primitives, apart from how it is drawn (OVITO's data/vis
// split, STYLE.md): the disks wrapped into the sheared periodic cell with their fills, the cell,
// the contact network as segments as wide as their forces, the motion field dr/dq as arrows, the
// contacts added and removed at the frame's last event, a second state as dashed outlines (the
// states on either side of an event, as in the paper's figures Jump and Point, panel (b)), the
// rings of the disks picked, and the colour scale and legend entries. The on-screen VTK view, the
// raster PNG and the SVG/PDF writers all draw a PackingScene, so they show the same picture.
//
// Plain C++ (no Qt, no VTK). Coordinates are world units (those of the frame); what depends on the
// pixel size (a one-pixel floor of the contact widths, the gap of a ring) is the drawer's. What is
// hidden is not built. The scene is built in parts, so that a change of one display option
// rebuilds only what it changes.
#include "DiskColors.hpp"
#include "PackingGeometry.hpp"
#include "session/Frame.hpp"
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace jamscope::scene {

struct Point {
    double x = 0, y = 0;
};

struct Segment {
    double ax = 0, ay = 0, bx = 0, by = 0;
    double length() const;
};

/// A disk at its drawn centre (wrapped into the cell), with the lattice vector n1 a1 + n2 a2 that
/// the wrap subtracted.
struct Disk {
    double x = 0, y = 0, r = 0;
    int n1 = 0, n2 = 0;
};

/// A contact from the drawn centre of disk i to the image of j it touches. halfWidth follows the
/// force (kContactMaxWidth at the largest), floored at kContactMinWidth / 2; rattler contacts have
/// the floor.
struct ContactLine {
    Segment s;
    double halfWidth = 0;
    bool backbone = true;
};

/// A segment drawn as `dashes` dashes, each `duty` of its period long, the first at its start.
struct DashedSegment {
    Segment s;
    int dashes = 1;
    double duty = 1;
};

struct Circle {
    double x = 0, y = 0, r = 0;
};

/// An arrow from the disk centre (x, y) to its tip: a needle narrowing to the centre and a head.
struct Arrow {
    double x = 0, y = 0, tx = 0, ty = 0;
    double head = 0, headHalf = 0, shaftHalf = 0; ///< head length, half widths of head and shaft
};
/// The arrow as two triangles: the needle (centre, shaft base left, right) and the head (left,
/// tip, right).
std::array<Point, 6> arrowTriangles(const Arrow& a);
/// The same as one closed outline (centre, shaft left, head left, tip, head right, shaft right).
std::array<Point, 6> arrowOutline(const Arrow& a);

/// A legend line for what a reader cannot tell from the picture alone.
struct LegendEntry {
    enum class Symbol { Line, DashedLine, DashedCircle };
    Symbol symbol = Symbol::Line;
    Rgb color;
    std::string label;
    bool operator==(const LegendEntry& o) const {
        return symbol == o.symbol && color == o.color && label == o.label;
    }
};

/// What is drawn; the same choices in the app's controls and the CLI's options.
struct SceneOptions {
    DiskColoring coloring = DiskColoring::Uniform;
    bool contacts = true; ///< the contact network
    bool motion = false;  ///< dr/dq as arrows (when the frame has it)
    bool images = false;  ///< the periodic images around the cell
    bool changes = true;  ///< the contacts added and removed at the frame's last event
};

/// Contacts marked as added and removed (pairs with the image offset of j).
struct ContactDifference {
    std::vector<PairImage> added, removed;
};

/// The backbone contacts of after that before lacks, and those of before that after lacks: the
/// net change of a step (exactly the events' added and removed contacts when the step held one
/// change).
ContactDifference contactDifference(const Frame& before, const Frame& after);

struct SceneInput {
    FramePtr frame;
    FramePtr previous; ///< the frame before it: where the contacts removed at its event were
    FramePtr overlay;  ///< a second state drawn dashed (nullptr: none)
    std::vector<int> highlighted;
    SceneOptions options;
    /// The contacts to mark as changed; those of the frame's last event when not given (a run
    /// read back without its events gives the difference of its frames).
    std::optional<ContactDifference> changed;
};

/// The parts a scene is built in.
enum ScenePart : unsigned {
    DisksPart = 1,  ///< disks, cell, sizes (everything else depends on them)
    ColorsPart = 2, ///< fills and the colour scale
    ContactsPart = 4,
    ArrowsPart = 8,
    ChangesPart = 16,
    OverlayPart = 32,
    HighlightPart = 64,
    AllParts = 127
};

struct PackingScene {
    bool empty = true; ///< no frame, or a frame without disks
    packing::Cell cell;
    std::array<Point, 4> cellCorners{};
    double meanDiameter = 1, maxRadius = 0.5;
    bool images = false;

    std::vector<Disk> disks;
    std::vector<Rgb> fills;
    ColorScale colorScale;
    std::vector<ContactLine> contacts; ///< contacts[k] is the frame's contacts[k] (when shown)
    std::vector<Arrow> arrows;
    std::vector<Segment> added;         ///< contacts added at the frame's last event
    std::vector<DashedSegment> removed; ///< one per contact removed, where it was
    std::vector<Circle> overlayDisks;   ///< dashed, kCircleDashes dashes each
    std::vector<DashedSegment> overlayContacts;
    std::vector<Circle> highlights; ///< the disks picked (drawn kHighlightGapPixels outside)

    /// The lattice vectors of the 8 neighbouring images (packing::neighbourImages order).
    std::array<Point, 8> imageOffsets() const;
    /// The legend entries for what is drawn: contacts added, removed, the dashed state.
    std::vector<LegendEntry> legend() const;
    /// Whether the view keeps a strip of kLegendFraction of its width for the colour bar.
    bool hasColorBar() const { return colorScale.shown(); }
};

/// Builds (or rebuilds) the given parts of scene from input; DisksPart must have been built for
/// the frame before any other part.
void buildScene(const SceneInput& input, PackingScene& scene, unsigned parts = AllParts);
PackingScene buildScene(const SceneInput& input);

} // namespace jamscope::scene
