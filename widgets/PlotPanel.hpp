#pragma once
// The live plots of a session against the protocol's strain: the energy (U at fixed phi, H at fixed
// pressure), the protocol's stress (Sigma, or p for compression), its modulus total and affine (G,
// or B for compression) and z - z_iso. Every contact change of a frame is marked on each plot's
// main curve (blue: point change, red: jump change), a cursor line shows the current strain, and
// hovering a curve shows its values. The plots export as PNG (any size), SVG, PDF and CSV.
//
// The panel keeps every appended frame's values (the CSV has them all); the curves draw at most
// maxDrawnPoints points each: beyond that every stride-th frame is drawn (the stride doubles as
// needed), plus always the latest one. Appending is cheap: Qt Charts maps every point of a series
// again whenever it changes, so the points appended are handed to the charts together, at most
// every flushInterval ms (or at once by flush(); the inspection accessors below flush first).
#include "ImageExport.hpp"
#include "session/Frame.hpp"
#include <QList>
#include <QPointF>
#include <QSize>
#include <QString>
#include <QWidget>
#include <array>
#include <vector>

class QCategoryAxis;
class QChart;
class QLabel;
class QChartView;
class QLineSeries;
class QScatterSeries;
class QValueAxis;
class QPainter;
class QTimer;
class QRectF;

namespace jamscope {

class PlotPanel : public QWidget {
    Q_OBJECT
public:
    enum Plot { EnergyPlot = 0, StressPlot, ModulusPlot, ContactPlot };
    static constexpr int plotCount = 4;
    /// The curves: one per plot, plus the affine modulus on the modulus plot.
    enum Curve { EnergyCurve = 0, StressCurve, ModulusCurve, ModulusAffineCurve, ContactCurve };
    static constexpr int curveCount = 5;
    static constexpr int maxDrawnPoints = 20000;
    static constexpr int flushInterval = 40; ///< ms

    explicit PlotPanel(QWidget* parent = nullptr);
    ~PlotPanel() override;

    /// Adds the frame's values to every curve and marks its events (null frames are ignored).
    void appendFrame(FramePtr frame);
    /// Removes every point, marker and the cursor.
    void clear();
    /// Replaces the contents by these frames (after scrubbing or loading a session).
    void setFrames(const std::vector<FramePtr>& frames);
    /// Keeps the first count frames and the markers of their events (after a step back cut the
    /// session's history): the rest goes, and the decimation is recomputed for what is left.
    void truncate(long count);
    /// Draws the cursor line at this strain on every plot.
    void setCurrentStrain(double strain);
    /// Hands the frames appended since the last flush to the charts now.
    void flush();

    /// The four plots in a 2 x 2 grid, as a PNG of this size (logical pixels) at scale device
    /// pixels each. Written atomically (render/ImageExport.hpp); false (see errorString()) on
    /// failure, leaving no file.
    bool exportPng(const QString& path, QSize size, double scale = 1);
    /// The same as SVG or PDF, of this size (empty: the widget's size when shown, else 1200 x 900).
    bool exportSvg(const QString& path, QSize size = {});
    bool exportPdf(const QString& path, QSize size = {});
    /// In the format of its extension (.png, .svg, .pdf).
    bool exportImage(const QString& path, render::ImageFormat format, QSize size, double scale);
    /// One row per frame: strain, energy, stress, modulus, modulus_affine, z_minus_ziso, with 17
    /// significant digits.
    bool exportCsv(const QString& path);
    /// Why the last export failed (empty after a success).
    QString errorString() const { return error_; }

    // Inspection (tests, status bar). The chart accessors flush first.
    long frameCount() const { return static_cast<long>(rows_.size()); }
    int decimationStride() const { return stride_; }
    QChart* chart(Plot plot);
    QChartView* chartView(Plot plot);
    QLineSeries* series(Curve curve);
    QScatterSeries* eventSeries(Plot plot, ChangeType type);
    QLineSeries* cursorSeries(Plot plot);
    QValueAxis* axisX(Plot plot);
    QValueAxis* axisY(Plot plot);
    /// Number of events marked (each is marked once on every plot).
    int eventMarkerCount(ChangeType type) const;
    int eventMarkerCount() const { return static_cast<int>(markers_.size()); }
    /// What hovering the curve at this point shows.
    QString hoverText(Curve curve, const QPointF& point) const;
    /// The legend line shown above the plots.
    QString legendText() const;
    /// The strain's display symbol (γ, η or φ) and the curves' names, set by the first frame.
    QString strainLabel() const { return strainLabel_; }
    QString curveName(Curve curve) const { return curveNames_[curve]; }

private:
    using Row = std::array<double, 1 + curveCount>; ///< strain, then each curve's value
    struct Marker {
        long frame = 0; ///< the frame (row) whose step it happened in
        double strain = 0;
        ChangeType type = ChangeType::Point;
        std::array<double, plotCount> y{};
    };
    struct Range {
        double lo = 0, hi = 0;
        bool empty = true;
        void add(double v);
    };
    struct PlotItems {
        QChartView* view = nullptr;
        QChart* chart = nullptr;
        QCategoryAxis* x = nullptr; ///< value axes labelled at round ticks (AxisTicks.hpp)
        QCategoryAxis* y = nullptr;
        QScatterSeries* events[2] = {nullptr, nullptr};
        QLineSeries* cursor = nullptr;
    };

    void applyLabels(const Frame& f);
    void addRow(const Frame& f);
    /// A row's value as drawn for this curve (U or H relative to the first frame's).
    double plotted(const Row& row, int curve) const;
    void drawLastRow();
    void redrawAll();
    void scheduleFlush();
    void updateRanges();
    void updateCursor(int plot);
    void renderPlots(QPainter& painter, const QRectF& target);
    void showHover(int curve, const QPointF& point, bool state);
    bool fail(const QString& message);
    QSize vectorSize() const;

    std::array<PlotItems, plotCount> plots_;
    QLabel* legend_ = nullptr; ///< one line for the four plots
    std::array<QLineSeries*, curveCount> curves_{};
    std::array<QList<QPointF>, curveCount> drawn_;               ///< what the curves show
    std::array<std::array<QList<QPointF>, 2>, plotCount> marks_; ///< point, jump markers
    bool dirty_ = false;
    QTimer* flushTimer_ = nullptr;
    std::array<QString, curveCount> curveNames_;
    QString strainLabel_;
    std::vector<Row> rows_;
    double energyOrigin_ = 0; ///< U or H of the first frame, subtracted where drawn
    std::vector<Marker> markers_;
    int stride_ = 1;
    bool tail_ = false; ///< the last drawn point is the latest frame, off the stride grid
    Range xRange_;
    std::array<Range, plotCount> yRange_;
    std::array<std::array<double, 2>, plotCount> yShown_{}; ///< the range last asked for
    bool hasCursor_ = false;
    double cursor_ = 0;
    QString error_;
};

} // namespace jamscope
