#include "io/EventsFile.hpp"
#include "io/AtomicFile.hpp"
#include "io/Json.hpp"

namespace jamscope {

namespace {

std::string pairs(const std::vector<PairImage>& list, bool images) {
    std::string out = "[";
    for (std::size_t k = 0; k < list.size(); ++k) {
        const PairImage& q = list[k];
        out += images ? "[" + std::to_string(q.n1) + ", " + std::to_string(q.n2) + "]"
                      : "[" + std::to_string(q.i) + ", " + std::to_string(q.j) + "]";
        if (k + 1 < list.size())
            out += ", ";
    }
    return out + "]";
}

} // namespace

std::string eventsJson(const std::vector<ContactChange>& events) {
    std::string out = "[";
    for (std::size_t k = 0; k < events.size(); ++k) {
        const ContactChange& e = events[k];
        JsonObject o;
        o.number("strain", e.strain)
            .raw("bracket", "[" + jsonNumber(e.bracketLow) + ", " + jsonNumber(e.bracketHigh) + "]")
            .text("type", toString(e.type))
            .text("jamming", toString(e.jamming))
            .raw("added", pairs(e.added, false))
            .raw("removed", pairs(e.removed, false))
            .raw("added_images", pairs(e.added, true))
            .raw("removed_images", pairs(e.removed, true))
            .number("dU", e.dEnergy)
            .number("dG", e.dModulus)
            .number("displacement_excess", e.displacementExcess)
            .number("overlap_excess", e.overlapExcess)
            .number("overlap_scale", e.overlapScale)
            .number("step", e.stepIndex);
        out += (k ? ",\n" : "\n") + o.str(false);
    }
    return out + (events.empty() ? "]\n" : "\n]\n");
}

void writeEvents(const std::string& path, const std::vector<ContactChange>& events) {
    writeFileAtomically(path, eventsJson(events));
}

} // namespace jamscope
