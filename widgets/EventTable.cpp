#include "EventTable.hpp"
#include "PlotPanelStyle.hpp"

#include <QHeaderView>
#include <QItemSelectionModel>
#include <QScrollBar>
#include <QStringList>
#include <algorithm>

namespace jamscope {

EventTableModel::EventTableModel(QObject* parent) : QAbstractTableModel(parent) {}

int EventTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int EventTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QString EventTableModel::pairsText(const std::vector<PairImage>& pairs) {
    if (pairs.empty())
        return QStringLiteral("—");
    QStringList parts;
    parts.reserve(static_cast<int>(pairs.size()));
    for (const PairImage& p : pairs)
        parts << QStringLiteral("%1–%2").arg(p.i).arg(p.j);
    return parts.join(QStringLiteral(", "));
}

namespace {

QString imagesText(const std::vector<PairImage>& pairs) {
    QStringList parts;
    for (const PairImage& p : pairs)
        parts
            << QStringLiteral("%1–%2 through image (%3, %4)").arg(p.i).arg(p.j).arg(p.n1).arg(p.n2);
    return parts.join(QStringLiteral("\n"));
}

} // namespace

QVariant EventTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() < 0 || index.row() >= rowCount())
        return {};
    const Row& r = rows_[index.row()];
    const ContactChange& c = r.change;
    switch (role) {
    case Qt::DisplayRole:
        switch (index.column()) {
        case StrainColumn:
            return QString::number(c.strain, 'g', 10);
        case TypeColumn:
            return QString::fromStdString(typeLabel(c));
        case AddedColumn:
            return pairsText(c.added);
        case RemovedColumn:
            return pairsText(c.removed);
        case EnergyColumn:
            return QString::number(c.dEnergy, 'g', 4);
        case ModulusColumn:
            return QString::number(c.dModulus, 'g', 4);
        case ExcessColumn:
            return QString::number(c.displacementExcess, 'g', 3);
        }
        break;
    case Qt::UserRole: // the raw values
        switch (index.column()) {
        case StrainColumn:
            return c.strain;
        case TypeColumn:
            return static_cast<int>(c.type);
        case AddedColumn:
            return static_cast<int>(c.added.size());
        case RemovedColumn:
            return static_cast<int>(c.removed.size());
        case EnergyColumn:
            return c.dEnergy;
        case ModulusColumn:
            return c.dModulus;
        case ExcessColumn:
            return c.displacementExcess;
        }
        break;
    case Qt::ToolTipRole:
        switch (index.column()) {
        case StrainColumn:
            return tr("bracket [%1, %2], reported in frame %3")
                .arg(QString::number(c.bracketLow, 'g', 15),
                     QString::number(c.bracketHigh, 'g', 15))
                .arg(r.frame);
        case AddedColumn:
            return imagesText(c.added);
        case RemovedColumn:
            return imagesText(c.removed);
        case ExcessColumn:
            return tr("largest per-disk departure from a continuous path; a jump above %1")
                .arg(jumpThreshold);
        }
        break;
    case Qt::BackgroundRole: {
        QColor tint = eventColor(c.type);
        tint.setAlpha(40);
        return tint;
    }
    case Qt::ForegroundRole:
        if (index.column() == TypeColumn)
            return eventColor(c.type).darker(120);
        break;
    case Qt::TextAlignmentRole:
        if (index.column() == StrainColumn || index.column() >= EnergyColumn)
            return int(Qt::AlignRight | Qt::AlignVCenter);
        break;
    }
    return {};
}

QVariant EventTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation == Qt::Vertical) {
        if (role == Qt::DisplayRole)
            return section;
        return {};
    }
    if (role == Qt::DisplayRole) {
        switch (section) {
        case StrainColumn:
            return tr("strain");
        case TypeColumn:
            return tr("type");
        case AddedColumn:
            return tr("added");
        case RemovedColumn:
            return tr("removed");
        case EnergyColumn:
            return QStringLiteral("Δ") + energySymbol_;
        case ModulusColumn:
            return QStringLiteral("Δ") + modulusSymbol_;
        case ExcessColumn:
            return tr("excess");
        }
    } else if (role == Qt::ToolTipRole) {
        switch (section) {
        case StrainColumn:
            return tr("midpoint of the bracket that holds the change");
        case EnergyColumn:
            return tr("%1 after minus %1 before the change").arg(energySymbol_);
        case ModulusColumn:
            return tr("%1 after minus %1 before the change").arg(modulusSymbol_) +
                   (modulusDetails_.isEmpty() ? QString() : QStringLiteral("\n") + modulusDetails_);
        case ExcessColumn:
            return tr("displacement excess in units of <σ>");
        }
    }
    return {};
}

void EventTableModel::addEvents(const std::vector<ContactChange>& events, long frameIndex) {
    if (events.empty())
        return;
    const int first = rowCount();
    beginInsertRows(QModelIndex(), first, first + static_cast<int>(events.size()) - 1);
    for (const ContactChange& c : events)
        rows_.push_back(Row{c, frameIndex});
    endInsertRows();
}

void EventTableModel::truncate(long frameCount) {
    // Rows are in frame order: the first row of a frame at or past the cut starts the tail.
    const auto tail = std::find_if(rows_.begin(), rows_.end(),
                                   [&](const Row& r) { return r.frame >= frameCount; });
    if (tail == rows_.end())
        return;
    const int first = static_cast<int>(tail - rows_.begin());
    beginRemoveRows(QModelIndex(), first, rowCount() - 1);
    rows_.erase(tail, rows_.end());
    endRemoveRows();
}

void EventTableModel::clear() {
    beginResetModel();
    rows_.clear();
    endResetModel();
}

void EventTableModel::setSymbols(const QString& energy, const QString& modulus,
                                 const QString& modulusDetails) {
    if (energy == energySymbol_ && modulus == modulusSymbol_ && modulusDetails == modulusDetails_)
        return;
    energySymbol_ = energy;
    modulusSymbol_ = modulus;
    modulusDetails_ = modulusDetails;
    emit headerDataChanged(Qt::Horizontal, EnergyColumn, ModulusColumn);
}

EventTable::EventTable(QWidget* parent) : QTableView(parent), model_(new EventTableModel(this)) {
    setModel(model_);
    setSelectionBehavior(QAbstractItemView::SelectRows);
    setSelectionMode(QAbstractItemView::SingleSelection);
    setEditTriggers(QAbstractItemView::NoEditTriggers);
    setAlternatingRowColors(false);
    setWordWrap(false);
    horizontalHeader()->setStretchLastSection(true);
    horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    horizontalHeader()->setResizeContentsPrecision(200);
    verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 6);
    connect(selectionModel(), &QItemSelectionModel::selectionChanged, this,
            [this](const QItemSelection& selected, const QItemSelection&) {
                onSelectionChanged(selected);
            });
}

void EventTable::addEvents(const std::vector<ContactChange>& events, long frameIndex) {
    if (events.empty())
        return;
    const QScrollBar* bar = verticalScrollBar();
    const bool follow = bar->value() == bar->maximum();
    model_->addEvents(events, frameIndex);
    // The header sizes its sections to their contents only when the columns change, not when
    // rows arrive: a wider value in a later row was elided ("-0.004..." under ΔG).
    resizeColumnsToContents();
    if (follow)
        scrollToBottom();
}

void EventTable::clear() {
    model_->clear();
}

void EventTable::onSelectionChanged(const QItemSelection& selected) {
    const QModelIndexList rows = selected.indexes();
    if (rows.isEmpty())
        return;
    const int row = rows.first().row();
    if (row < 0 || row >= model_->rowCount())
        return;
    const long after = model_->frameAfter(row);
    emit eventSelected(row, after - 1, after);
}

} // namespace jamscope
