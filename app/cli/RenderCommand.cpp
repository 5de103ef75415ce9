#include "Arguments.hpp"
#include "Commands.hpp"
#include "Error.hpp"
#include "ImageExport.hpp"
#include "OutputFiles.hpp"
#include "PictureOptions.hpp"
#include "ScenePainter.hpp"
#include "SceneView.hpp"
#include "session/RunFrames.hpp"
#include <QFileInfo>
#include <algorithm>
#include <iostream>

namespace jamscope::cli {

namespace {

const char* help =
    R"(Usage: jamscope-cli render IN [--frame K] -o OUT.png|OUT.svg|OUT.pdf [--size WxH]
                           [--scale S] [--color uniform|size|pressure|contacts] [--contacts]
                           [--arrows] [--images]

Draws the packing in IN (H5MD .h5 or extended XYZ .xyz), or frame K of a trajectory (H5MD, from
'strain -o' or the app's Save session; 0 is the first, -1 the last and the default), as the app's
packing view draws it: the disks to scale in the sheared periodic cell, rattlers grey, and what
the options below add. The contacts added and removed in the step that reached a trajectory frame
are marked (green, red dashed), with a legend. A packing's dr/dq is dr/dgamma under simple shear
at fixed phi; a trajectory's is along its own strain. Nothing the app has saved (its display
choices) changes the picture: only these options do.

--size WxH        the picture's size in pixels (PNG) or user units / points (SVG / PDF);
                  default 1200x900
--scale S         device pixels per pixel of a PNG, for a high-DPI picture (in [0.1, 16],
                  default 1; a PNG's DPI is 96 S); SVG and PDF are vector drawings
)";

} // namespace

int renderCommand(const std::vector<std::string>& args) {
    std::vector<std::string> flags = pictureFlags;
    flags.insert(flags.end(), {"help", "h"});
    Arguments a("render", args, flags);
    if (a.flag("help") || a.flag("h")) {
        std::cout << help << pictureOptionsHelp;
        return Ok;
    }
    const auto out = a.text("o");
    const long frameOption = a.integer("frame", -1000000000L, 1000000000L).value_or(-1);
    render::ImageRequest request;
    request.size = sizeOption(a, "size", QSize(1200, 900), render::maxImageSide);
    request.scale = a.real("scale", Range::closed(0.1, 16)).value_or(1);
    const scene::SceneOptions options = sceneOptions(a);
    a.finish();
    if (a.positional().size() != 1 || !out)
        throw UsageError("render: give one input IN and -o OUT.png|OUT.svg|OUT.pdf (see --help)");
    const std::string in = a.positional()[0];
    OutputFiles outputs("render");
    outputs.input("the input IN", in);
    outputs.add("-o", *out, OutputFiles::Kind::Picture);
    const render::ImageFormat format = *render::imageFormatOf(*out);
    try {
        render::checkImageRequest(request);
    } catch (const BadInput& e) {
        throw UsageError(std::string("render: --size and --scale: ") + e.what());
    }

    const auto run = RunFrames::open(in);
    const long k = frameIndex(in, frameOption, run->size());
    scene::SceneInput input;
    input.frame = run->frame(k, options.motion);
    input.options = options;
    const std::vector<long> changes = run->changeFrames();
    if (std::binary_search(changes.begin(), changes.end(), k)) {
        input.previous = run->frame(k - 1, false);
        if (input.frame->events.empty())
            input.changed = scene::contactDifference(*input.previous, *input.frame);
    }
    const PaintingContext context;
    const scene::PackingScene s = scene::buildScene(input);
    const scene::ViewState view =
        scene::fitView(s, double(request.size.width()) / request.size.height());
    request.title =
        QStringLiteral("Jamscope: %1").arg(QFileInfo(QString::fromStdString(in)).fileName());
    request.description = QStringLiteral("%1 disks, frame %2").arg(input.frame->size()).arg(k);
    outputs.write(*out, [&](const std::string& file) {
        render::writeImage(file, format, request,
                           [&](QPainter& p, QSizeF area) { render::paintScene(p, s, view, area); });
    });
    outputs.commit();
    std::cout << "render: wrote " << *out << " (" << request.size.width() << "x"
              << request.size.height();
    if (format == render::ImageFormat::Png && request.scale != 1)
        std::cout << " at scale " << numberText(request.scale);
    std::cout << "): " << input.frame->size() << " disks, " << s.contacts.size() << " contacts, "
              << s.arrows.size() << " arrows";
    if (run->isTrajectory())
        std::cout << ", frame " << k << " of " << run->size();
    std::cout << '\n';
    return Ok;
}

} // namespace jamscope::cli
