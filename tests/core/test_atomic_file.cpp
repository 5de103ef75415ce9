// All-or-nothing output (io/AtomicFile.hpp): an OutputBatch puts several files in place together
// or not at all (issue 11, item 13).
#include "Error.hpp"
#include "io/AtomicFile.hpp"
#include <QDir>
#include <QTemporaryDir>
#include <QtTest>
#include <fstream>

using namespace jamscope;

namespace {

void writeText(const std::string& path, const std::string& text) {
    std::ofstream(path) << text;
}

std::string readText(const std::string& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

} // namespace

class TestAtomicFile : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    std::string file(const QString& name) const { return dir_.filePath(name).toStdString(); }
    QStringList entries() const {
        return QDir(dir_.path())
            .entryList(QDir::AllEntries | QDir::Hidden | QDir::System | QDir::NoDotAndDotDot);
    }

private slots:
    void cleanup() {
        for (const QString& e : entries())
            QVERIFY(QFileInfo(dir_.filePath(e)).isDir() ? QDir(dir_.filePath(e)).removeRecursively()
                                                        : QFile::remove(dir_.filePath(e)));
    }

    void aFolderIsNotAFile() {
        QVERIFY(QDir(dir_.path()).mkdir("sub"));
        QVERIFY_THROWS_EXCEPTION(IoError, writeFileAtomically(file("sub"), "x"));
        OutputBatch batch;
        QVERIFY_THROWS_EXCEPTION(BadInput, batch.stage(file("sub")));
        QVERIFY_THROWS_EXCEPTION(BadInput, batch.stage(file("sub") + "/"));
        QCOMPARE(entries(), QStringList{"sub"});
    }

    // Staging finds a folder that cannot take the file at once, before anything is written.
    void stagingChecksTheFolder() {
        OutputBatch batch;
        try {
            batch.stage(file("missing/p.h5"));
            QFAIL("no error");
        } catch (const IoError& e) {
            QVERIFY2(QString(e.what()).contains("does not exist"), e.what());
        }
        writeText(file("plain"), "");
        QVERIFY_THROWS_EXCEPTION(IoError, batch.stage(file("plain/p.h5")));
        QCOMPARE(entries(), QStringList{"plain"});
    }

    void aBatchIsAllOrNothing() {
        writeText(file("a.h5"), "old a");
        writeText(file("b.json"), "old b");
        {
            OutputBatch batch;
            batch.stage(file("a.h5"));
            batch.stage(file("b.json"));
            batch.write(file("a.h5"), [](const std::string& f) {
                QVERIFY(QString::fromStdString(f).endsWith("/a.h5")); // the same extension
                writeFileAtomically(f, "new a");
            });
            // The second write fails: the message names the target, not the staged file.
            try {
                batch.write(file("b.json"), [](const std::string& f) {
                    throw IoError("cannot write '" + f + "': No space left on device");
                });
                QFAIL("no error");
            } catch (const IoError& e) {
                QCOMPARE(QString(e.what()), "cannot write '" +
                                                QString::fromStdString(file("b.json")) +
                                                "': No space left on device");
            }
            QCOMPARE(readText(file("a.h5")), std::string("old a"));
        } // destroyed without commit
        QCOMPARE(entries(), (QStringList{"a.h5", "b.json"}));
        QCOMPARE(readText(file("a.h5")), std::string("old a"));
        QCOMPARE(readText(file("b.json")), std::string("old b"));

        OutputBatch batch;
        batch.stage(file("a.h5"));
        batch.stage(file("c.xyz"));
        batch.write(file("a.h5"), [](const std::string& f) { writeFileAtomically(f, "new a"); });
        batch.write(file("c.xyz"), [](const std::string& f) { writeFileAtomically(f, "new c"); });
        QCOMPARE(entries().size(), 4); // two targets' staging folders beside a.h5 and b.json
        batch.commit();
        QCOMPARE(entries(), (QStringList{"a.h5", "b.json", "c.xyz"}));
        QCOMPARE(readText(file("a.h5")), std::string("new a"));
        QCOMPARE(readText(file("c.xyz")), std::string("new c"));
    }

    // A file staged but never written makes the commit fail, naming it.
    void anUnwrittenFileFailsTheCommit() {
        OutputBatch batch;
        batch.stage(file("never.h5"));
        try {
            batch.commit();
            QFAIL("no error");
        } catch (const IoError& e) {
            QVERIFY2(QString(e.what()).contains("never.h5"), e.what());
        }
    }
};

QTEST_APPLESS_MAIN(TestAtomicFile)
#include "test_atomic_file.moc"
