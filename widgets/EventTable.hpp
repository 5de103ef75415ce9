#pragma once
// The contact changes of a session, one row per change: strain, type, contacts added and removed
// (as "i–j" pairs), the jumps of the energy and of the modulus across the change, and the
// displacement excess that classified it (core/protocols/ContactChange.hpp). Rows are tinted by
// type (point: blue, jump: red). Selecting a row reports the event and the frames that bracket it.
#include "protocols/ContactChange.hpp"
#include <QAbstractTableModel>
#include <QTableView>
#include <vector>

class QItemSelection;

namespace jamscope {

class EventTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column {
        StrainColumn = 0,
        TypeColumn,
        AddedColumn,
        RemovedColumn,
        EnergyColumn,
        ModulusColumn,
        ExcessColumn,
        ColumnCount
    };

    explicit EventTableModel(QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = QModelIndex()) const override;
    int columnCount(const QModelIndex& parent = QModelIndex()) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

    /// Appends these events, found in the step that led to frame frameIndex.
    void addEvents(const std::vector<ContactChange>& events, long frameIndex);
    /// Drops the events of frames at or beyond frameCount (the history was cut there).
    void truncate(long frameCount);
    void clear();

    const ContactChange& event(int row) const { return rows_[row].change; }
    /// The frame in which the event was reported (the first frame after it).
    long frameAfter(int row) const { return rows_[row].frame; }
    /// The names in the headers: "ΔU"/"ΔH" and "ΔG_γ", "ΔG_η" or "ΔB" (defaults U and G), and
    /// what the modulus is (the header's tooltip).
    void setSymbols(const QString& energy, const QString& modulus,
                    const QString& modulusDetails = {});

    /// "i–j" for each pair, separated by ", " ("—" when there is none).
    static QString pairsText(const std::vector<PairImage>& pairs);

private:
    struct Row {
        ContactChange change;
        long frame = 0;
    };
    std::vector<Row> rows_;
    QString energySymbol_ = QStringLiteral("U");
    QString modulusSymbol_ = QStringLiteral("G");
    QString modulusDetails_;
};

class EventTable : public QTableView {
    Q_OBJECT
public:
    explicit EventTable(QWidget* parent = nullptr);

    EventTableModel* eventModel() const { return model_; }
    /// Appends these events, found in the step that led to frame frameIndex. Follows the newest
    /// row when the view was scrolled to the bottom.
    void addEvents(const std::vector<ContactChange>& events, long frameIndex);
    /// Drops the events of frames at or beyond frameCount (the history was cut there).
    void truncate(long frameCount) { model_->truncate(frameCount); }
    void clear();
    int eventCount() const { return model_->rowCount(); }

signals:
    /// A row was selected: frameAfter is the frame in which the event was reported and
    /// frameBefore = frameAfter - 1 the one before it.
    void eventSelected(int eventIndex, long frameBefore, long frameAfter);

private:
    void onSelectionChanged(const QItemSelection& selected);

    EventTableModel* model_;
};

} // namespace jamscope
