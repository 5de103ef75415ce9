#pragma once
// Checks shared by the file-format tests: packings compared bit for bit, and exceptions expected
// with the words their message must contain.
#include "packing/Packing.hpp"
#include <QDir>
#include <QString>
#include <QStringList>
#include <QTemporaryDir>
#include <QtTest>
#include <charconv>
#include <cmath>
#include <exception>
#include <fstream>
#include <limits>
#include <string>

namespace checks {

/// x with enough digits to round-trip, independent of the locale.
template <class Real>
std::string digits(Real x) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general,
                                 std::numeric_limits<Real>::max_digits10);
    return std::string(buf, r.ptr);
}

template <class Real>
QString text(Real x) {
    return QString::fromStdString(digits(x));
}

/// The first difference between a and b (every value compared with == and its sign bit), or "".
template <class Real>
QString difference(const jamscope::Packing<Real>& a, const jamscope::Packing<Real>& b) {
    auto same = [](Real x, Real y) { return x == y && std::signbit(x) == std::signbit(y); };
    const std::pair<const char*, std::pair<Real, Real>> scalars[] = {
        {"Lx", {a.box.Lx, b.box.Lx}},
        {"Ly", {a.box.Ly, b.box.Ly}},
        {"gamma", {a.box.gamma, b.box.gamma}},
        {"eta", {a.eta, b.eta}},
        {"meanDiameter", {a.meanDiameter, b.meanDiameter}},
        {"alpha", {a.alpha, b.alpha}}};
    for (const auto& [name, v] : scalars)
        if (!same(v.first, v.second))
            return QString("%1: %2 vs %3").arg(name, text(v.first), text(v.second));
    if (a.seed != b.seed)
        return QString("seed: %1 vs %2").arg(a.seed).arg(b.seed);
    if (a.positions.size() != b.positions.size() || a.delta.size() != b.delta.size())
        return "sizes differ";
    for (Eigen::Index k = 0; k < a.positions.size(); ++k)
        if (!same(a.positions[k], b.positions[k]))
            return QString("position %1: %2 vs %3")
                .arg(k)
                .arg(text(a.positions[k]), text(b.positions[k]));
    for (Eigen::Index k = 0; k < a.delta.size(); ++k)
        if (!same(a.delta[k], b.delta[k]))
            return QString("delta %1: %2 vs %3").arg(k).arg(text(a.delta[k]), text(b.delta[k]));
    return {};
}

/// The message of the E that f throws; another exception or none gives a message starting '<'.
template <class E, class F>
QString messageOf(F&& f) {
    try {
        f();
    } catch (const E& e) {
        return QString::fromStdString(e.what());
    } catch (const std::exception& e) {
        return QString("<wrong exception type: %1>").arg(e.what());
    }
    return "<no exception>";
}

inline void writeText(const std::string& path, const std::string& contents) {
    std::ofstream out(path, std::ios::binary);
    out << contents;
}

inline std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

/// The file names in dir, to check that nothing (no temporary) is left behind.
inline QStringList entries(const QTemporaryDir& dir) {
    return QDir(dir.path()).entryList(QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot);
}

} // namespace checks

#define COMPARE_PACKINGS(a, b)                                                                     \
    do {                                                                                           \
        const QString diff_ = checks::difference(a, b);                                            \
        QVERIFY2(diff_.isEmpty(), qPrintable(diff_));                                              \
    } while (false)

/// Expects expr to throw E with a message containing every one of the words.
#define EXPECT_THROW_WITH(E, expr, ...)                                                            \
    do {                                                                                           \
        const QString msg_ = checks::messageOf<E>([&] { expr; });                                  \
        QVERIFY2(!msg_.startsWith('<'), qPrintable(#expr + QString(": ") + msg_));                 \
        for (const QString& word_ : QStringList{__VA_ARGS__})                                      \
            QVERIFY2(msg_.contains(word_, Qt::CaseInsensitive),                                    \
                     qPrintable(QString("'%1' not in: %2").arg(word_, msg_)));                     \
    } while (false)
