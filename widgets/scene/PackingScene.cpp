#include "PackingScene.hpp"
#include "SceneStyle.hpp"
#include <algorithm>
#include <cmath>

namespace jamscope::scene {

double Segment::length() const {
    const double dx = bx - ax, dy = by - ay;
    return std::sqrt(dx * dx + dy * dy); // not hypot: several times slower
}

std::array<Point, 6> arrowTriangles(const Arrow& a) {
    const double mx = a.tx - a.x, my = a.ty - a.y;
    const double len = std::sqrt(mx * mx + my * my);
    const double ux = len > 0 ? mx / len : 1, uy = len > 0 ? my / len : 0;
    const double bx = a.x + (len - a.head) * ux, by = a.y + (len - a.head) * uy;
    return {{{a.x, a.y},
             {bx - uy * a.shaftHalf, by + ux * a.shaftHalf},
             {bx + uy * a.shaftHalf, by - ux * a.shaftHalf},
             {bx - uy * a.headHalf, by + ux * a.headHalf},
             {a.tx, a.ty},
             {bx + uy * a.headHalf, by - ux * a.headHalf}}};
}

std::array<Point, 6> arrowOutline(const Arrow& a) {
    const auto t = arrowTriangles(a);
    return {{t[0], t[1], t[3], t[4], t[5], t[2]}};
}

namespace {

std::vector<PairImage> backbonePairs(const Frame& f) {
    std::vector<PairImage> out;
    for (const FrameContact& c : f.contacts)
        if (c.backbone)
            out.push_back({c.i, c.j, c.n1, c.n2});
    std::sort(out.begin(), out.end());
    return out;
}

} // namespace

ContactDifference contactDifference(const Frame& before, const Frame& after) {
    ContactDifference d;
    networkDifference(backbonePairs(before), backbonePairs(after), d.added, d.removed);
    return d;
}

std::array<Point, 8> PackingScene::imageOffsets() const {
    std::array<Point, 8> out{};
    for (std::size_t k = 0; k < out.size(); ++k) {
        const auto a = cell.image(packing::neighbourImages[k][0], packing::neighbourImages[k][1]);
        out[k] = {a[0], a[1]};
    }
    return out;
}

std::vector<LegendEntry> PackingScene::legend() const {
    std::vector<LegendEntry> out;
    if (!added.empty())
        out.push_back({LegendEntry::Symbol::Line, kAdded, "contact added"});
    if (!removed.empty())
        out.push_back({LegendEntry::Symbol::DashedLine, kRemoved, "contact removed"});
    if (!overlayDisks.empty())
        out.push_back({LegendEntry::Symbol::DashedCircle, kOverlay, "before the change"});
    return out;
}

namespace {

double meanDiameterOf(const Frame& f) {
    if (f.diameter.empty())
        return 1;
    double s = 0;
    for (double v : f.diameter)
        s += v;
    return s / f.diameter.size();
}

const FrameContact* findContact(const Frame& f, int i, int j, int n1, int n2, bool& reversed) {
    for (const auto& c : f.contacts) {
        if (c.i == i && c.j == j && c.n1 == n1 && c.n2 == n2) {
            reversed = false;
            return &c;
        }
        if (c.i == j && c.j == i && c.n1 == -n1 && c.n2 == -n2) {
            reversed = true;
            return &c;
        }
    }
    return nullptr;
}

/// Dashes of about `period` mean diameters, at least `least` of them.
int dashCount(double length, double period, int least) {
    return std::max(least, static_cast<int>(std::lround(length / period)));
}

void buildDisks(const Frame& f, const SceneOptions& o, PackingScene& s) {
    s.cell = packing::Cell{f.Lx, f.Ly, f.gamma};
    const double gx = f.gamma * f.Lx;
    s.cellCorners = {{{0, 0}, {f.Lx, 0}, {f.Lx + gx, f.Ly}, {gx, f.Ly}}};
    s.meanDiameter = meanDiameterOf(f);
    s.maxRadius =
        f.diameter.empty() ? 0.5 : *std::max_element(f.diameter.begin(), f.diameter.end()) / 2;
    s.images = o.images;
    const int n = f.size();
    s.disks.resize(n);
    for (int i = 0; i < n; ++i) {
        const packing::Wrapped w = packing::wrapIntoCell(s.cell, f.x[i], f.y[i]);
        s.disks[i] = {w.x, w.y, f.diameter[i] / 2, w.n1, w.n2};
    }
}

void buildContacts(const Frame& f, const SceneOptions& o, PackingScene& s) {
    s.contacts.clear();
    if (!o.contacts)
        return;
    double maxForce = 0;
    for (const auto& c : f.contacts)
        if (c.backbone)
            maxForce = std::max(maxForce, c.force);
    const double least = kContactMinWidth * s.meanDiameter / 2;
    s.contacts.reserve(f.contacts.size());
    for (const auto& c : f.contacts) {
        const Disk& a = s.disks[c.i];
        const double hw =
            c.backbone && maxForce > 0
                ? std::max(kContactMaxWidth * s.meanDiameter * c.force / maxForce / 2, least)
                : least;
        s.contacts.push_back({{a.x, a.y, a.x + c.dx, a.y + c.dy}, hw, c.backbone});
    }
}

void buildArrows(const Frame& f, const SceneOptions& o, PackingScene& s) {
    s.arrows.clear();
    const int n = f.size();
    if (!o.motion || int(f.motionX.size()) != n || int(f.motionY.size()) != n)
        return;
    auto norm2 = [&](int i) { return f.motionX[i] * f.motionX[i] + f.motionY[i] * f.motionY[i]; };
    double longest2 = 0;
    for (int i = 0; i < n; ++i)
        longest2 = std::max(longest2, norm2(i));
    const double longest = std::sqrt(longest2);
    // dr/dq is in units of <sigma> per unit strain; a field below 1e-9 is zero up to rounding
    // (e.g. a perfect crystal) and is not blown up to full-length arrows.
    if (!(longest > 1e-9))
        return;
    const double scale = kArrowLongest * s.meanDiameter / longest;
    const double d = s.meanDiameter;
    for (int i = 0; i < n; ++i) {
        if (!(norm2(i) > 1e-24 * longest2)) // |m| > 1e-12 |m|max
            continue;
        const Disk& c = s.disks[i];
        const double mx = f.motionX[i] * scale, my = f.motionY[i] * scale;
        const double len = std::sqrt(mx * mx + my * my);
        const double head = std::min(0.25 * d, 0.45 * len);
        const double headHalf = 0.5 * head;
        s.arrows.push_back(
            {c.x, c.y, c.x + mx, c.y + my, head, headHalf, std::min(0.035 * d, 0.5 * headHalf)});
    }
}

void buildChanges(const Frame& f, const FramePtr& previous, const SceneInput& in, PackingScene& s) {
    s.added.clear();
    s.removed.clear();
    if (!in.options.changes || (!in.changed && f.events.empty()))
        return;
    const ContactDifference e =
        in.changed ? *in.changed
                   : ContactDifference{f.events.back().added, f.events.back().removed};
    const int n = f.size();
    auto valid = [n](const PairImage& q) { return q.i >= 0 && q.j >= 0 && q.i < n && q.j < n; };
    // From the centres: the separation to the given image of j, at the drawn centre of i.
    auto fromCentres = [](const Frame& g, const PairImage& q, double ox, double oy) {
        const auto a = packing::Cell{g.Lx, g.Ly, g.gamma}.image(q.n1, q.n2);
        return Segment{ox, oy, ox + g.x[q.j] - g.x[q.i] + a[0], oy + g.y[q.j] - g.y[q.i] + a[1]};
    };
    auto fromContact = [](const FrameContact& c, bool reversed, double ox, double oy) {
        // A reversed match stores the separation from j to i: draw it from i all the same.
        return reversed ? Segment{ox, oy, ox - c.dx, oy - c.dy}
                        : Segment{ox, oy, ox + c.dx, oy + c.dy};
    };
    for (const PairImage& q : e.added) {
        if (!valid(q))
            continue;
        const Disk& w = s.disks[q.i];
        bool reversed = false;
        const FrameContact* c = findContact(f, q.i, q.j, q.n1, q.n2, reversed);
        s.added.push_back(c ? fromContact(*c, reversed, w.x, w.y) : fromCentres(f, q, w.x, w.y));
    }
    const bool havePrevious = previous && previous->size() == n;
    for (const PairImage& q : e.removed) {
        if (!valid(q))
            continue;
        const Disk& w = s.disks[q.i];
        Segment seg = fromCentres(f, q, w.x, w.y);
        if (havePrevious) {
            // Where the contact was: the previous centre of i, in the image of the drawn disk.
            const Frame& g = *previous;
            const double ox = w.x + g.x[q.i] - f.x[q.i], oy = w.y + g.y[q.i] - f.y[q.i];
            bool reversed = false;
            const FrameContact* c = findContact(g, q.i, q.j, q.n1, q.n2, reversed);
            seg = c ? fromContact(*c, reversed, ox, oy) : fromCentres(g, q, ox, oy);
        }
        s.removed.push_back(
            {seg, dashCount(seg.length(), kRemovedDashLength * s.meanDiameter, kRemovedMinDashes),
             kRemovedDashDuty});
    }
}

void buildOverlay(const Frame& f, const FramePtr& overlay, const SceneOptions& o, PackingScene& s) {
    s.overlayDisks.clear();
    s.overlayContacts.clear();
    if (!overlay)
        return;
    const Frame& g = *overlay;
    const int n = g.size();
    const packing::Cell other{g.Lx, g.Ly, g.gamma};
    // The overlaid disks are wrapped by the lattice vectors of the same disks in the frame, so
    // that the two states of one disk are drawn side by side.
    const bool same = n == f.size();
    std::vector<packing::Wrapped> w(n);
    for (int i = 0; i < n; ++i)
        w[i] = same ? packing::shiftByImage(other, g.x[i], g.y[i], s.disks[i].n1, s.disks[i].n2)
                    : packing::wrapIntoCell(other, g.x[i], g.y[i]);
    s.overlayDisks.reserve(n);
    for (int i = 0; i < n; ++i)
        s.overlayDisks.push_back({w[i].x, w[i].y, g.diameter[i] / 2});
    if (!o.contacts)
        return;
    for (const auto& c : g.contacts) {
        if (c.i < 0 || c.i >= n)
            continue;
        const Segment seg{w[c.i].x, w[c.i].y, w[c.i].x + c.dx, w[c.i].y + c.dy};
        s.overlayContacts.push_back(
            {seg, dashCount(seg.length(), kOverlayDashLength * s.meanDiameter, kOverlayMinDashes),
             kOverlayDashDuty});
    }
}

void buildHighlight(const Frame& f, const std::vector<int>& picked, PackingScene& s) {
    s.highlights.clear();
    for (const int i : picked)
        if (i >= 0 && i < f.size())
            s.highlights.push_back({s.disks[i].x, s.disks[i].y, s.disks[i].r});
}

void clear(PackingScene& s) {
    const bool images = s.images;
    s = PackingScene{};
    s.images = images;
}

} // namespace

void buildScene(const SceneInput& in, PackingScene& s, unsigned parts) {
    if (!in.frame || in.frame->size() == 0) {
        clear(s);
        s.images = in.options.images;
        return;
    }
    const Frame& f = *in.frame;
    s.empty = false;
    if (parts & DisksPart)
        buildDisks(f, in.options, s);
    s.images = in.options.images;
    if (parts & ColorsPart)
        s.colorScale = colorDisks(f, in.options.coloring, s.fills);
    if (parts & ContactsPart)
        buildContacts(f, in.options, s);
    if (parts & ArrowsPart)
        buildArrows(f, in.options, s);
    if (parts & ChangesPart)
        buildChanges(f, in.previous, in, s);
    if (parts & OverlayPart)
        buildOverlay(f, in.overlay, in.options, s);
    if (parts & HighlightPart)
        buildHighlight(f, in.highlighted, s);
}

PackingScene buildScene(const SceneInput& input) {
    PackingScene s;
    buildScene(input, s, AllParts);
    return s;
}

} // namespace jamscope::scene
