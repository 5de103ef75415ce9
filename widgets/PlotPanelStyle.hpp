#pragma once
// Colours and symbols shared by the plots, the event table and the timeline, so that a point change
// and a jump change look the same everywhere.
#include "protocols/ContactChange.hpp"
#include <QColor>
#include <QString>
#include <string>

namespace jamscope {

/// Point change: blue; jump change: red.
inline QColor eventColor(ChangeType type) {
    return type == ChangeType::Point ? QColor(31, 119, 180) : QColor(214, 39, 40);
}

/// "point change" or "jump change".
inline QString eventTypeName(ChangeType type) {
    return QString::fromStdString(toString(type)) + QStringLiteral(" change");
}

/// The display symbol of a strain variable: gamma -> γ, eta -> η, phi -> φ (other names as given).
inline QString strainSymbol(const std::string& name) {
    if (name == "gamma")
        return QStringLiteral("γ");
    if (name == "eta")
        return QStringLiteral("η");
    if (name == "phi")
        return QStringLiteral("φ");
    return QString::fromStdString(name);
}

} // namespace jamscope
