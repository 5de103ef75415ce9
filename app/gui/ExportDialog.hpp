#pragma once
// The choices of an export from the app: a picture's size and scale (PNG; SVG and PDF take the
// size as user units / points), or a movie's size, frame rate, event holds, overlay and plots.
// The ranges are the CLI's (render, movie), so that the app offers nothing the writers refuse.
#include "MovieWriter.hpp"
#include <QDialog>
#include <QSize>

class QCheckBox;
class QDoubleSpinBox;
class QSpinBox;

namespace jamscope {

class ExportDialog : public QDialog {
    Q_OBJECT
public:
    enum class Kind { Picture, Movie };
    /// Starts on `size`; a movie also on `movie`'s frame rate, holds, overlay and plots.
    ExportDialog(Kind kind, QSize size, const render::MovieSettings& movie, QWidget* parent);

    QSize size() const;
    double scale() const; ///< a picture's device pixels per pixel (PNG)
    /// `base` with the dialog's size, frame rate, holds, overlay and plots.
    render::MovieSettings movieSettings(render::MovieSettings base) const;

private:
    QSpinBox* width_;
    QSpinBox* height_;
    QDoubleSpinBox* scale_ = nullptr;
    QDoubleSpinBox* fps_ = nullptr;
    QDoubleSpinBox* hold_ = nullptr;
    QCheckBox* overlay_ = nullptr;
    QCheckBox* plots_ = nullptr;
};

} // namespace jamscope
