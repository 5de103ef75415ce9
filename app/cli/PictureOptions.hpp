#pragma once
// What render and movie share: the options that choose what is drawn (the same as the app's
// display controls), the picture size, and the Qt application their painters need, on Qt's
// offscreen platform so that they need no display (the other commands never create one).
#include "Arguments.hpp"
#include "PackingScene.hpp"
#include <QSize>
#include <memory>

class QGuiApplication;

namespace jamscope::cli {

/// The help text of the options below.
extern const char* const pictureOptionsHelp;

/// --color uniform|size|pressure|contacts, --contacts, --arrows, --images.
scene::SceneOptions sceneOptions(Arguments& a);

/// --NAME WxH, each side in [16, most]; `fallback` if the option is not given.
QSize sizeOption(Arguments& a, const std::string& name, QSize fallback, int most);

/// The flags the options above use (for Arguments' flag list).
inline const std::vector<std::string> pictureFlags{"contacts", "arrows", "images"};

/// A QGuiApplication on the offscreen platform for the lifetime of the object (fonts and
/// painters need one; no display is opened).
class PaintingContext {
public:
    PaintingContext();
    ~PaintingContext();

private:
    std::unique_ptr<QGuiApplication> app_;
};

} // namespace jamscope::cli
