#include "ScenePicking.hpp"
#include <algorithm>
#include <cmath>
#include <limits>

namespace jamscope::scene {

namespace {

/// The copies a point may hit: the cell's own (0, 0) and, when images are shown, the 8 around it.
std::vector<Point> copiesOf(const PackingScene& s) {
    std::vector<Point> out{{0, 0}};
    if (s.images)
        for (const Point& a : s.imageOffsets())
            out.push_back(a);
    return out;
}

} // namespace

int diskAt(const PackingScene& s, double x, double y) {
    int best = -1;
    double bestD2 = std::numeric_limits<double>::infinity();
    const std::vector<Point> copies = copiesOf(s);
    for (int i = 0; i < int(s.disks.size()); ++i) {
        const Disk& d = s.disks[i];
        for (const Point& a : copies) {
            const double dx = x - d.x - a.x, dy = y - d.y - a.y;
            const double d2 = dx * dx + dy * dy;
            if (d2 <= d.r * d.r && d2 < bestD2) {
                bestD2 = d2;
                best = i;
            }
        }
    }
    return best;
}

int contactAt(const PackingScene& s, double x, double y, double tolerance) {
    int best = -1;
    double bestD = std::numeric_limits<double>::infinity();
    const std::vector<Point> copies = copiesOf(s);
    for (int k = 0; k < int(s.contacts.size()); ++k) {
        const ContactLine& c = s.contacts[k];
        const double reach = std::max(tolerance, c.halfWidth);
        for (const Point& a : copies) {
            const double dist = std::sqrt(packing::distanceToSegmentSquared(
                x, y, c.s.ax + a.x, c.s.ay + a.y, c.s.bx + a.x, c.s.by + a.y));
            if (dist <= reach && dist < bestD) {
                bestD = dist;
                best = k;
            }
        }
    }
    return best;
}

std::pair<int, int> pickAt(const PackingScene& s, double x, double y, double tolerance) {
    const int disk = diskAt(s, x, y);
    const int contact = contactAt(s, x, y, tolerance);
    if (contact < 0)
        return {disk, -1};
    if (disk >= 0) {
        // Near a disk centre, where all its contacts meet, the disk wins.
        const Disk& d = s.disks[disk];
        double nearest = std::numeric_limits<double>::infinity();
        for (const Point& a : copiesOf(s))
            nearest = std::min(nearest, std::hypot(x - d.x - a.x, y - d.y - a.y));
        if (nearest < 0.3 * d.r)
            return {disk, -1};
    }
    return {-1, contact};
}

} // namespace jamscope::scene
