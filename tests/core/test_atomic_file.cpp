// All-or-nothing output (io/AtomicFile.hpp): the temporaries a killed writer leaves are removed by
// the next write of the same file, and an OutputBatch puts several files in place together or not
// at all (issue 11, items 13, 18 and 19).
#include "DeadProcess.hpp"
#include "Error.hpp"
#include "io/AtomicFile.hpp"
#include <QDir>
#include <QTemporaryDir>
#include <QtTest>
#include <fstream>
#include <unistd.h>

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

    // Only temporaries of the target whose process is gone go: not those of a running process
    // (this one; init, PID 1), of another file, or names that only look alike.
    void staleTemporariesOfTheTargetAreRemoved() {
        const QString dead = QString::number(testing::deadPid());
        const QString mine = QString::number(::getpid());
        const QStringList stale{".p.h5.tmp-" + dead + "-0-1", ".p.h5.tmp-" + dead + "-3-77"};
        const QStringList kept{".p.h5.tmp-" + mine + "-0-1", ".p.h5.tmp-1-0-1",
                               ".q.h5.tmp-" + dead + "-0-1", ".p.h5.tmp-x" + dead + "-0-1",
                               ".p.h5.tmp-" + dead,          "p.h5.tmp-" + dead + "-0-1"};
        for (const QString& name : stale + kept)
            writeText(file(name), "half a file");
        QVERIFY(QDir(dir_.path()).mkdir(".p.h5.tmp-" + dead + "-9-9")); // a staging folder
        writeText(file(".p.h5.tmp-" + dead + "-9-9/p.h5"), "staged");
        writeFileAtomically(file("p.h5"), "new");
        QStringList expected = kept + QStringList{"p.h5"};
        expected.sort();
        QCOMPARE(entries(), expected);
        QCOMPARE(readText(file("p.h5")), std::string("new"));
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
