#pragma once
// The family panel: what the landscape cell clicked belongs to. For a family: its network
// (identity, N_c, N_c^iso, N_c - N_c^iso, z), its size in the plane and its pressure range, its
// contacts (the backbone pairs with their periodic images), and its neighbouring families with the
// type of each shared boundary (point or jump edges; a click on one highlights it on the
// landscape). For an unjammed cell: that it is unjammed and its neighbours are not listed. Two
// buttons set the session's protocol to step along either axis of the landscape: the landscape's
// strain at fixed phi (across the plane), or compression (up it).
#include "LandscapeMap.hpp"
#include <QWidget>

class QLabel;
class QPushButton;
class QTableWidget;

namespace jamscope {

class LandscapePanel : public QWidget {
    Q_OBJECT
public:
    explicit LandscapePanel(QWidget* parent = nullptr);

    /// Describes the class of the cell (column, row) of the map.
    void showCell(const LandscapeMap& map, int column, int row);
    void clear();
    /// The family shown (-1: none, an unjammed cell, or nothing clicked).
    int family() const { return family_; }
    QString summary() const;
    QTableWidget* contacts() const { return contacts_; }
    QTableWidget* neighbors() const { return neighbors_; }
    /// Selects the neighbour in this row of the table (as a click does).
    void selectNeighbor(int row);

signals:
    /// A neighbour was selected (-1: the selection was cleared).
    void neighborSelected(int family);
    void stepAlongStrain();
    void stepAlongPhi();

private:
    QLabel* summary_;
    QTableWidget* contacts_;
    QTableWidget* neighbors_;
    QPushButton* alongStrain_;
    QPushButton* alongPhi_;
    int family_ = -1;
    std::vector<int> neighborFamilies_;
};

} // namespace jamscope
