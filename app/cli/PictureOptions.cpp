#include "PictureOptions.hpp"
#include <QGuiApplication>
#include <cerrno>
#include <cstdlib>

namespace jamscope::cli {

const char* const pictureOptionsHelp =
    R"(--color C         the disks' colouring, as in the app: uniform (default), size (diameter),
                  pressure (each disk's share of the virial) or contacts (contact number),
                  with a colour bar; rattlers are grey
--contacts        the contact network, each contact as wide as its force
--arrows          the motion field dr/dq as arrows (computed by linear response for the frame)
--images          the periodic images around the cell
)";

scene::SceneOptions sceneOptions(Arguments& a) {
    scene::SceneOptions o;
    if (const auto c = a.text("color")) {
        const auto coloring = parseColoring(*c);
        if (!coloring)
            throw UsageError(a.command() +
                             ": --color must be uniform, size, pressure or contacts, got '" + *c +
                             "'");
        o.coloring = *coloring;
    }
    o.contacts = a.flag("contacts");
    o.motion = a.flag("arrows");
    o.images = a.flag("images");
    o.changes = true;
    return o;
}

QSize sizeOption(Arguments& a, const std::string& name, QSize fallback, int most) {
    const auto text = a.text(name);
    if (!text)
        return fallback;
    const auto x = text->find('x');
    auto side = [&](const std::string& s) {
        errno = 0;
        char* end = nullptr;
        const long v = std::strtol(s.c_str(), &end, 10);
        return s.empty() || *end != '\0' || errno == ERANGE ? -1L : v;
    };
    const long w = x == std::string::npos ? -1 : side(text->substr(0, x));
    const long h = x == std::string::npos ? -1 : side(text->substr(x + 1));
    if (w < 16 || h < 16 || w > most || h > most)
        throw UsageError(a.command() + ": --" + name + " must be WxH with each side in [16, " +
                         std::to_string(most) + "], got '" + *text + "'");
    return QSize(static_cast<int>(w), static_cast<int>(h));
}

PaintingContext::PaintingContext() {
    // The offscreen platform whatever the environment says: a picture needs fonts and a
    // painter, not a display.
    static int argc = 3;
    static char name[] = "jamscope-cli", platform[] = "-platform", offscreen[] = "offscreen";
    static char* argv[] = {name, platform, offscreen, nullptr};
    app_ = std::make_unique<QGuiApplication>(argc, argv);
}

PaintingContext::~PaintingContext() = default;

} // namespace jamscope::cli
