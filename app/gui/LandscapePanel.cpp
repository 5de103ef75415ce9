#include "LandscapePanel.hpp"
#include "packing/ContactNetwork.hpp"
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace jamscope {

namespace {

QTableWidget* table(QWidget* parent, const QStringList& headers, const QString& name) {
    auto* t = new QTableWidget(0, headers.size(), parent);
    t->setObjectName(name);
    t->setHorizontalHeaderLabels(headers);
    t->verticalHeader()->hide();
    t->setEditTriggers(QAbstractItemView::NoEditTriggers);
    t->setSelectionBehavior(QAbstractItemView::SelectRows);
    t->setSelectionMode(QAbstractItemView::SingleSelection);
    t->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    t->horizontalHeader()->setStretchLastSection(true);
    return t;
}

void setRow(QTableWidget* t, int row, const QStringList& cells) {
    for (int c = 0; c < cells.size(); ++c)
        t->setItem(row, c, new QTableWidgetItem(cells[c]));
}

QString kindOf(const Family* f) {
    if (!f)
        return QObject::tr("unjammed");
    return f->excess() == 0  ? QObject::tr("isostatic")
           : f->excess() > 0 ? QObject::tr("hyperstatic")
                             : QObject::tr("hypostatic");
}

QString boundaryType(const FamilyNeighbor& n) {
    if (n.jumpEdges == 0)
        return QObject::tr("point (%1 edges)").arg(n.pointEdges);
    if (n.pointEdges == 0)
        return QObject::tr("jump (%1 edges)").arg(n.jumpEdges);
    return QObject::tr("point (%1) and jump (%2)").arg(n.pointEdges).arg(n.jumpEdges);
}

} // namespace

LandscapePanel::LandscapePanel(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    summary_ = new QLabel(this);
    summary_->setObjectName("familySummary");
    summary_->setWordWrap(true);
    summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(summary_);
    auto* buttons = new QHBoxLayout;
    alongStrain_ = new QPushButton(tr("Step along the strain"), this);
    alongStrain_->setObjectName("alongStrain");
    alongStrain_->setToolTip(tr("Step/Run strain the packing at fixed φ: across the landscape"));
    alongPhi_ = new QPushButton(tr("Step along φ"), this);
    alongPhi_->setObjectName("alongPhi");
    alongPhi_->setToolTip(tr("Step/Run compress the packing: up the landscape"));
    buttons->addWidget(alongStrain_);
    buttons->addWidget(alongPhi_);
    layout->addLayout(buttons);
    connect(alongStrain_, &QPushButton::clicked, this, &LandscapePanel::stepAlongStrain);
    connect(alongPhi_, &QPushButton::clicked, this, &LandscapePanel::stepAlongPhi);
    layout->addWidget(new QLabel(tr("Neighbouring families (click to highlight):"), this));
    neighbors_ = table(this, {tr("family"), tr("kind"), tr("z"), tr("boundary")}, "neighbors");
    layout->addWidget(neighbors_, 1);
    layout->addWidget(new QLabel(tr("Contacts of the network:"), this));
    contacts_ = table(this, {tr("i"), tr("j"), tr("image")}, "contacts");
    layout->addWidget(contacts_, 1);
    connect(neighbors_, &QTableWidget::itemSelectionChanged, this, [this] {
        const auto rows = neighbors_->selectionModel()->selectedRows();
        emit neighborSelected(rows.isEmpty() ? -1 : neighborFamilies_[rows.first().row()]);
    });
    clear();
}

void LandscapePanel::clear() {
    family_ = -1;
    neighborFamilies_.clear();
    summary_->setText(tr("Click a cell of the landscape to open its packing and see its family."));
    neighbors_->setRowCount(0);
    contacts_->setRowCount(0);
    alongStrain_->setEnabled(false);
    alongPhi_->setEnabled(false);
}

QString LandscapePanel::summary() const {
    return summary_->text();
}

void LandscapePanel::selectNeighbor(int row) {
    neighbors_->selectRow(row);
}

void LandscapePanel::showCell(const LandscapeMap& m, int column, int row) {
    const QSignalBlocker block(neighbors_);
    clear();
    alongStrain_->setEnabled(true);
    alongPhi_->setEnabled(true);
    const QString q = m.spec.strain == Protocol::Polydispersity ? "η" : "γ";
    alongStrain_->setText(tr("Step along %1").arg(q));
    const QString where = tr("cell (%1, %2): %3 = %4, φ = %5, p = %6")
                              .arg(column)
                              .arg(row)
                              .arg(q)
                              .arg(m.strainValue(column), 0, 'g', 8)
                              .arg(m.phiValue(row), 0, 'g', 8)
                              .arg(m.pressure[m.cell(column, row)], 0, 'g', 4);
    const int c = m.cellClass(column, row);
    const Family* f = m.family(c);
    if (!f) {
        summary_->setText(c == kUnjammed ? tr("<b>Unjammed</b> (p ≤ %1) — %2")
                                               .arg(m.spec.jammedPressure, 0, 'g', 3)
                                               .arg(where)
                                         : tr("Not computed yet — %1").arg(where));
        return;
    }
    family_ = c;
    const std::vector<PairImage>& network = m.analysis.networks[f->network];
    summary_->setText(
        tr("<b>Family %1</b>, %2: N<sub>c</sub> = %3, N<sub>c</sub><sup>iso</sup> = %4, "
           "N<sub>c</sub> − N<sub>c</sub><sup>iso</sup> = %5, z = %6<br>network %7 "
           "(identity %8)<br>%9 cells, area %10, %11 %12 … %13, φ %14 … %15, p %16 … %17<br>"
           "Clicked: %18")
            .arg(c)
            .arg(kindOf(f))
            .arg(f->contacts)
            .arg(f->contactsIso)
            .arg(f->excess())
            .arg(f->z, 0, 'g', 5)
            .arg(f->network)
            .arg(QString::fromStdString(networkIdentity(network)))
            .arg(f->cells)
            .arg(f->area, 0, 'g', 3)
            .arg(q)
            .arg(m.strainValue(f->columnMin), 0, 'g', 6)
            .arg(m.strainValue(f->columnMax), 0, 'g', 6)
            .arg(m.phiValue(f->rowMin), 0, 'g', 6)
            .arg(m.phiValue(f->rowMax), 0, 'g', 6)
            .arg(f->pressureMin, 0, 'g', 3)
            .arg(f->pressureMax, 0, 'g', 3)
            .arg(where));
    contacts_->setRowCount(static_cast<int>(network.size()));
    for (int k = 0; k < static_cast<int>(network.size()); ++k) {
        const PairImage& pair = network[k];
        setRow(contacts_, k,
               {QString::number(pair.i), QString::number(pair.j),
                QStringLiteral("(%1, %2)").arg(pair.n1).arg(pair.n2)});
    }
    neighbors_->setRowCount(static_cast<int>(f->neighbors.size()));
    for (int k = 0; k < static_cast<int>(f->neighbors.size()); ++k) {
        const FamilyNeighbor& n = f->neighbors[k];
        const Family* other = m.family(n.family);
        neighborFamilies_.push_back(n.family);
        setRow(neighbors_, k,
               {n.family >= 0 ? QString::number(n.family) : tr("—"), kindOf(other),
                other ? QString::number(other->z, 'g', 5) : QString(), boundaryType(n)});
    }
}

} // namespace jamscope
