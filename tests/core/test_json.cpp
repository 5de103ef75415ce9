// JSON strings (io/Json.hpp): every string jamscope writes, whatever bytes it holds, is valid JSON
// that reads back as the same text (issue 11, item 21: file names with control characters).
#include "io/Json.hpp"
#include <QJsonArray>
#include <QJsonDocument>
#include <QtTest>

using namespace jamscope;

namespace {

/// The string as Qt's JSON parser reads jsonString(s) back; a null QString if it is not JSON.
QString parsed(const std::string& s) {
    QJsonParseError error{};
    const QJsonDocument doc =
        QJsonDocument::fromJson(QByteArray::fromStdString("[" + jsonString(s) + "]"), &error);
    return error.error == QJsonParseError::NoError ? doc.array().at(0).toString() : QString();
}

} // namespace

class TestJson : public QObject {
    Q_OBJECT
private slots:
    void controlCharactersAreEscaped() {
        std::string all;
        for (int c = 1; c < 0x20; ++c)
            all += static_cast<char>(c);
        all += std::string("\0", 1) + "\"\\/\x7f";
        const std::string json = jsonString(all);
        for (const char c : json)
            QVERIFY2(static_cast<unsigned char>(c) >= 0x20, json.c_str());
        QVERIFY(json.find("\\u0001") != std::string::npos &&
                json.find("\\u000a") != std::string::npos);
        QCOMPARE(parsed(all), QString::fromUtf8(all.data(), int(all.size())));
    }

    void utf8PassesThrough() {
        const std::string s = "\xc3\xa9 \xe6\x97\xa5\xe6\x9c\xac \xf0\x9f\x98\x80"; // é 日本 😀
        QCOMPARE(jsonString(s), "\"" + s + "\"");
        QCOMPARE(parsed(s), QString::fromUtf8(s.c_str()));
    }

    // Bytes that are not well-formed UTF-8 (a lone continuation byte, a truncated sequence, an
    // overlong form, a surrogate) become U+FFFD: the output stays valid JSON.
    void malformedUtf8BecomesReplacementCharacters() {
        const std::string s = "a\x80"
                              "b\xc3"
                              "c\xc0\xaf"
                              "d\xed\xa0\x80"
                              "e\xf5\x80\x80\x80";
        const QString back = parsed(s);
        QVERIFY(!back.isNull());
        QCOMPARE(back.count(QChar(0xFFFD)), 1 + 1 + 2 + 3 + 4);
        QCOMPARE(QString(back).remove(QChar(0xFFFD)), QString("abcde"));
    }
};

QTEST_APPLESS_MAIN(TestJson)
#include "test_json.moc"
