// The session's frame history (core/FrameHistory): frames spilled to disk come back equal field by
// field and bit for bit; the frames in memory stay within the budget however many are appended;
// truncating across the spilled region and growing again gives the right frames; the spill file
// goes with the history; an unwritable spill folder keeps every frame in memory and says why; a
// damaged record is reported, not returned.
#include "Error.hpp"
#include "session/FrameHistory.hpp"

#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <future>
#include <limits>
#include <random>
#include <stdexcept>
#include <thread>

using namespace jamscope;
namespace fs = std::filesystem;

namespace {

/// A frame of n disks with every field set to something other than its default (seeded: the same
/// index and seed give the same frame).
Frame sampleFrame(long index, int n, unsigned seed = 1) {
    std::mt19937 rng(seed * 7919u + static_cast<unsigned>(index));
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    auto values = [&](double scale) {
        std::vector<double> v(static_cast<std::size_t>(n));
        for (double& x : v)
            x = scale * u(rng);
        return v;
    };
    Frame f;
    f.index = index;
    f.protocol = Protocol::Polydispersity;
    f.ensemble = Ensemble::FixedPressure;
    f.strainName = "eta";
    f.strain = 1e-3 * double(index) + 1e-9 * u(rng);
    f.targetPressure = 1e-3 * (1 + u(rng));
    f.precision = "double";
    f.Lx = 9 + u(rng);
    f.Ly = 8 + u(rng);
    f.gamma = 0.1 * u(rng);
    f.alpha = 2.5;
    f.eta = 0.2 + 0.01 * u(rng);
    f.x = values(9);
    f.y = values(8);
    f.diameter = values(0.1);
    f.delta = values(0.5);
    for (int i = 0; i < n; ++i) {
        f.diameter[i] += 1;
        f.rattler.push_back(static_cast<char>(rng() % 2));
        f.contactNumber.push_back(static_cast<int>(rng() % 7));
    }
    f.diskPressure = values(1e-3);
    f.motionX = values(3);
    f.motionY = values(3);
    for (int k = 0; k < 2 * n; ++k) {
        FrameContact c;
        c.i = k % n;
        c.j = (k * 7 + 1) % n;
        c.n1 = k % 3 - 1;
        c.n2 = (k / 3) % 3 - 1;
        c.x0 = 9 * u(rng);
        c.y0 = 8 * u(rng);
        c.dx = u(rng);
        c.dy = u(rng);
        c.force = 1e-3 * u(rng);
        c.overlap = 1e-2 * u(rng);
        c.backbone = k % 3 != 0;
        f.contacts.push_back(c);
    }
    f.energy = 1e-5 * u(rng);
    f.potentialEnergy = 1e-6 * u(rng);
    f.pressure = 1e-3 * u(rng);
    f.phi = 0.84 + 0.01 * u(rng);
    f.stress = 1e-4 * u(rng);
    f.modulus = 1e-2 * u(rng);
    f.modulusAffine = 2e-2 * u(rng);
    f.contactCount = 2 * n;
    f.contactsIso = 2 * n - 3;
    f.rattlers = 3;
    f.z = 4 + u(rng);
    f.zIso = 4 - 1.0 / n;
    f.jamming = Jamming::Hyperstatic;
    f.stable = false;
    f.gradient = 1e-15 * (2 + u(rng));
    f.status = MinimizationStatus::PrecisionFloor;
    ContactChange point;
    point.strain = f.strain - 5e-4;
    point.bracketLow = point.strain - 1e-8;
    point.bracketHigh = point.strain + 1e-8;
    point.type = ChangeType::Point;
    point.added = {{1, 2, 0, -1}};
    point.dEnergy = 1e-15 * u(rng);
    point.dModulus = 1e-3 * u(rng);
    point.displacementExcess = 1e-12;
    point.stepIndex = static_cast<int>(index) - 1;
    ContactChange jump = point;
    jump.type = ChangeType::Jump;
    jump.strain += 1e-4;
    jump.added = {{0, 3, 1, 0}, {2, 5, 0, 0}};
    jump.removed = {{1, 4, -1, 1}, {3, 6, 0, 1}, {0, 7, 0, 0}};
    jump.displacementExcess = 0.3;
    f.events = {point, jump};
    return f;
}

FramePtr shared(Frame f) {
    return std::make_shared<const Frame>(std::move(f));
}

bool sameBits(double a, double b) {
    std::uint64_t x = 0, y = 0;
    std::memcpy(&x, &a, sizeof a);
    std::memcpy(&y, &b, sizeof b);
    return x == y;
}

#define COMPARE_BITS(a, b) QVERIFY2(sameBits(a, b), #a)

void compareValues(const std::vector<double>& a, const std::vector<double>& b, const char* what) {
    QVERIFY2(a.size() == b.size(), what);
    for (std::size_t k = 0; k < a.size(); ++k)
        QVERIFY2(sameBits(a[k], b[k]), qPrintable(QString("%1[%2]").arg(what).arg(k)));
}

void compareEvents(const std::vector<ContactChange>& a, const std::vector<ContactChange>& b) {
    QCOMPARE(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
        COMPARE_BITS(a[k].strain, b[k].strain);
        COMPARE_BITS(a[k].bracketLow, b[k].bracketLow);
        COMPARE_BITS(a[k].bracketHigh, b[k].bracketHigh);
        QVERIFY(a[k].type == b[k].type);
        QVERIFY(a[k].added == b[k].added);
        QVERIFY(a[k].removed == b[k].removed);
        COMPARE_BITS(a[k].dEnergy, b[k].dEnergy);
        COMPARE_BITS(a[k].dModulus, b[k].dModulus);
        COMPARE_BITS(a[k].displacementExcess, b[k].displacementExcess);
        QCOMPARE(a[k].stepIndex, b[k].stepIndex);
    }
}

void compareContacts(const std::vector<FrameContact>& a, const std::vector<FrameContact>& b) {
    QCOMPARE(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
        QCOMPARE(a[k].i, b[k].i);
        QCOMPARE(a[k].j, b[k].j);
        QCOMPARE(a[k].n1, b[k].n1);
        QCOMPARE(a[k].n2, b[k].n2);
        COMPARE_BITS(a[k].x0, b[k].x0);
        COMPARE_BITS(a[k].y0, b[k].y0);
        COMPARE_BITS(a[k].dx, b[k].dx);
        COMPARE_BITS(a[k].dy, b[k].dy);
        COMPARE_BITS(a[k].force, b[k].force);
        COMPARE_BITS(a[k].overlap, b[k].overlap);
        QCOMPARE(a[k].backbone, b[k].backbone);
    }
}

/// Every field of Frame, doubles bit for bit.
void compareFrames(const Frame& a, const Frame& b) {
    QCOMPARE(a.index, b.index);
    QVERIFY(a.protocol == b.protocol);
    QVERIFY(a.ensemble == b.ensemble);
    QCOMPARE(a.strainName, b.strainName);
    COMPARE_BITS(a.strain, b.strain);
    COMPARE_BITS(a.targetPressure, b.targetPressure);
    QCOMPARE(a.precision, b.precision);
    COMPARE_BITS(a.Lx, b.Lx);
    COMPARE_BITS(a.Ly, b.Ly);
    COMPARE_BITS(a.gamma, b.gamma);
    COMPARE_BITS(a.alpha, b.alpha);
    COMPARE_BITS(a.eta, b.eta);
    compareValues(a.x, b.x, "x");
    compareValues(a.y, b.y, "y");
    compareValues(a.diameter, b.diameter, "diameter");
    compareValues(a.delta, b.delta, "delta");
    QVERIFY(a.rattler == b.rattler);
    QVERIFY(a.contactNumber == b.contactNumber);
    compareValues(a.diskPressure, b.diskPressure, "diskPressure");
    compareContacts(a.contacts, b.contacts);
    compareValues(a.motionX, b.motionX, "motionX");
    compareValues(a.motionY, b.motionY, "motionY");
    COMPARE_BITS(a.energy, b.energy);
    COMPARE_BITS(a.potentialEnergy, b.potentialEnergy);
    COMPARE_BITS(a.pressure, b.pressure);
    COMPARE_BITS(a.phi, b.phi);
    COMPARE_BITS(a.stress, b.stress);
    COMPARE_BITS(a.modulus, b.modulus);
    COMPARE_BITS(a.modulusAffine, b.modulusAffine);
    QCOMPARE(a.contactCount, b.contactCount);
    QCOMPARE(a.contactsIso, b.contactsIso);
    QCOMPARE(a.rattlers, b.rattlers);
    COMPARE_BITS(a.z, b.z);
    COMPARE_BITS(a.zIso, b.zIso);
    QVERIFY(a.jamming == b.jamming);
    QCOMPARE(a.stable, b.stable);
    COMPARE_BITS(a.gradient, b.gradient);
    QVERIFY(a.status == b.status);
    compareEvents(a.events, b.events);
}

#define COMPARE_FRAMES(a, b)                                                                       \
    do {                                                                                           \
        compareFrames(a, b);                                                                       \
        if (QTest::currentTestFailed())                                                            \
            QFAIL(qPrintable(QString("frame %1 differs").arg((a).index)));                         \
    } while (false)

} // namespace

class TestFrameHistory : public QObject {
    Q_OBJECT
private slots:
    // Budget 0: every frame but the last lives only in the spill file.
    void spilledFramesComeBackExactly() {
        QTemporaryDir dir;
        FrameHistory history(0, dir.path().toStdString());
        std::vector<FramePtr> appended;
        for (long k = 0; k < 4; ++k) {
            Frame f = sampleFrame(k, 16);
            if (k == 1) {
                // What a real session has too: no motion field, no events, no contacts; and
                // values that only a bitwise copy keeps.
                f.motionX.clear();
                f.motionY.clear();
                f.events.clear();
                f.contacts.clear();
                f.modulusAffine = std::numeric_limits<double>::quiet_NaN();
                f.gamma = -0.0;
                f.strainName = "gamma  ";
                f.precision = "long";
                f.protocol = Protocol::Compression;
                f.ensemble = Ensemble::FixedPhi;
                f.jamming = Jamming::Unjammed;
                f.status = MinimizationStatus::Unstable;
                f.stable = true;
            }
            appended.push_back(shared(f));
            history.append(appended.back());
        }
        QCOMPARE(history.size(), 4L);
        QCOMPARE(history.spilledCount(), 3L);
        QVERIFY(history.spillError().empty());
        QVERIFY(fs::exists(history.spillPath()));
        QCOMPARE(QString::fromStdString(history.spillPath().parent_path().string()), dir.path());
        for (long k = 0; k < 4; ++k) {
            const FramePtr back = history.at(k);
            QVERIFY(back);
            // Spilled frames are new objects read from the file; the last is the one appended.
            QCOMPARE(back == appended[k], k == 3);
            COMPARE_FRAMES(*back, *appended[k]);
        }
        QVERIFY(!history.at(-1));
        QVERIFY(!history.at(4));
    }

    void readFramesAreCached() {
        QTemporaryDir dir;
        const std::size_t frame = frameBytes(sampleFrame(0, 16));
        // The cache's eighth of the budget holds ten frames: its count limit of eight applies.
        FrameHistory history(80 * frame, dir.path().toStdString());
        for (long k = 0; k < 120; ++k)
            history.append(shared(sampleFrame(k, 16)));
        QCOMPARE(history.spilledCount(), 50L);
        const FramePtr first = history.at(0);
        for (long k = 1; k < 8; ++k)
            history.at(k);
        QCOMPARE(history.at(0), first); // from the cache, not read again
        for (long k = 8; k < 16; ++k)
            history.at(k);
        QVERIFY(history.at(0) != first); // pushed out by eight newer reads
        COMPARE_FRAMES(*history.at(0), *first);
        QVERIFY(history.memoryBytes() <= history.budget());
    }

    // A budget of eight frames of N = 64; 200 frames appended.
    void memoryStaysWithinTheBudget() {
        QTemporaryDir dir;
        const std::size_t frame = frameBytes(sampleFrame(0, 64));
        QVERIFY(frame > 64 * 7 * sizeof(double) + 128 * sizeof(FrameContact));
        const std::size_t budget = 8 * frame;
        FrameHistory history(budget, dir.path().toStdString());
        for (long k = 0; k < 200; ++k) {
            history.append(shared(sampleFrame(k, 64)));
            QVERIFY2(history.memoryBytes() <= budget,
                     qPrintable(QString("%1 bytes after frame %2, budget %3")
                                    .arg(history.memoryBytes())
                                    .arg(k)
                                    .arg(budget)));
        }
        QCOMPARE(history.size(), 200L);
        // The cache takes an eighth, which leaves room for seven frames in memory: the newest.
        QCOMPARE(history.spilledCount(), 193L);
        QCOMPARE(history.at(199)->index, 199L);
        for (long k = 0; k < 200; ++k) {
            const FramePtr f = history.at(k);
            QVERIFY(f);
            COMPARE_FRAMES(*f, sampleFrame(k, 64));
            QVERIFY(history.memoryBytes() <= budget);
        }
        // Lowering the budget spills at once, down to the last frame.
        history.setBudget(0);
        QCOMPARE(history.spilledCount(), 199L);
        QCOMPARE(history.memoryBytes(), frameBytes(*history.at(199)));
    }

    void truncateAcrossTheSpilledRegionThenGrow() {
        QTemporaryDir dir;
        const std::size_t frame = frameBytes(sampleFrame(0, 32));
        FrameHistory history(8 * frame, dir.path().toStdString());
        for (long k = 0; k < 20; ++k)
            history.append(shared(sampleFrame(k, 32)));
        QCOMPARE(history.spilledCount(), 13L);
        history.at(8); // in the cache, then cut
        const auto fileSize = fs::file_size(history.spillPath());

        history.truncate(7);
        QCOMPARE(history.size(), 7L);
        QCOMPARE(history.spilledCount(), 7L);
        QVERIFY(fs::file_size(history.spillPath()) < fileSize);
        QVERIFY(!history.at(7));
        // A different branch of the session from frame 7 on (seed 2).
        for (long k = 7; k < 30; ++k)
            history.append(shared(sampleFrame(k, 32, 2)));
        QCOMPARE(history.size(), 30L);
        for (long k = 0; k < 30; ++k)
            COMPARE_FRAMES(*history.at(k), sampleFrame(k, 32, k < 7 ? 1 : 2));

        // Within the frames in memory, and to nothing.
        history.truncate(29);
        QCOMPARE(history.size(), 29L);
        COMPARE_FRAMES(*history.at(28), sampleFrame(28, 32, 2));
        history.truncate(100); // longer than the history: nothing changes
        QCOMPARE(history.size(), 29L);
        history.truncate(0);
        QCOMPARE(history.size(), 0L);
        QCOMPARE(history.memoryBytes(), std::size_t(0));
        history.append(shared(sampleFrame(0, 32, 3)));
        history.append(shared(sampleFrame(1, 32, 3)));
        COMPARE_FRAMES(*history.at(0), sampleFrame(0, 32, 3));
    }

    // A reader never waits for a spill (issue 11, item 7). The spill hook stands for a disk that
    // does not answer: it holds the appending thread inside the spill of frame 0 until a reader
    // has asked for the size and for frame 0, which is still in memory while it is written. Were
    // the frames locked while spilling (as they were), the reader would wait for the writer,
    // which waits for the reader; the 60 s bounds end that deadlock and the test fails.
    void readersDoNotWaitForASpill() {
        QTemporaryDir dir;
        const std::size_t frame = frameBytes(sampleFrame(0, 16));
        // Room for three frames in memory (the cache takes an eighth): the fourth spills one.
        FrameHistory history(4 * frame, dir.path().toStdString());
        std::promise<void> spilling, answered;
        std::shared_future<void> released = answered.get_future().share();
        std::atomic<int> spills{0};
        history.setSpillHook([&](long) {
            if (spills++ == 0) {
                spilling.set_value();
                released.wait_for(std::chrono::seconds(60));
            }
        });
        std::thread writer([&] {
            for (long k = 0; k < 6; ++k)
                history.append(shared(sampleFrame(k, 16)));
        });
        const bool inSpill =
            spilling.get_future().wait_for(std::chrono::seconds(60)) == std::future_status::ready;
        auto reader = std::async(std::launch::async,
                                 [&] { return std::make_pair(history.size(), history.at(0)); });
        const bool read = reader.wait_for(std::chrono::seconds(60)) == std::future_status::ready;
        answered.set_value();
        writer.join();
        QVERIFY(inSpill);
        QVERIFY2(read, "the reader waited for the spill");
        const auto [size, first] = reader.get();
        QCOMPARE(size, 4L);
        QVERIFY(first);
        QCOMPARE(first->index, 0L);
        // The spill went on afterwards: frame 0 and the others come back from the file.
        QCOMPARE(history.size(), 6L);
        QCOMPARE(history.spilledCount(), 3L);
        QVERIFY(spills.load() >= 3);
        for (long k = 0; k < 6; ++k)
            COMPARE_FRAMES(*history.at(k), sampleFrame(k, 16));
    }

    // Readers on other threads while frames are appended, spilled, cut back and re-read: every
    // frame read is the one appended under its index (the records cut and rewritten under a
    // reader are read again, not reported as damaged).
    void concurrentReadersSeeConsistentFrames() {
        QTemporaryDir dir;
        const std::size_t frame = frameBytes(sampleFrame(0, 8));
        FrameHistory history(3 * frame, dir.path().toStdString());
        std::atomic<bool> done{false};
        std::atomic<long> checked{0}, wrong{0};
        auto read = [&] {
            do {
                const long n = history.size();
                for (long k = std::max(0L, n - 12); k < n; ++k) {
                    const FramePtr f = history.at(k);
                    if (!f)
                        continue; // cut meanwhile
                    wrong += f->index != k;
                    ++checked;
                }
            } while (!done.load());
        };
        std::thread a(read), b(read);
        for (long k = 0; k < 40; ++k) {
            history.append(shared(sampleFrame(k, 8)));
            if (k % 10 == 9) {
                history.truncate(k - 3);
                for (long j = k - 3; j <= k; ++j)
                    history.append(shared(sampleFrame(j, 8)));
            }
        }
        done.store(true);
        a.join();
        b.join();
        QCOMPARE(wrong.load(), 0L);
        QVERIFY(checked.load() > 0);
        for (long k = 0; k < 40; ++k)
            COMPARE_FRAMES(*history.at(k), sampleFrame(k, 8));
    }

    void appendRefusesAFrameOutOfOrder() {
        FrameHistory history;
        history.append(shared(sampleFrame(0, 4)));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, history.append(shared(sampleFrame(2, 4))));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, history.append(nullptr));
        QCOMPARE(history.size(), 1L);
    }

    void theSpillFileGoesWithTheHistory() {
        QTemporaryDir dir;
        fs::path path;
        {
            FrameHistory history(0, dir.path().toStdString());
            for (long k = 0; k < 3; ++k)
                history.append(shared(sampleFrame(k, 8)));
            path = history.spillPath();
            QVERIFY(fs::exists(path));
            history.clear();
            QVERIFY(!fs::exists(path));
            QCOMPARE(history.size(), 0L);
            for (long k = 0; k < 3; ++k)
                history.append(shared(sampleFrame(k, 8)));
            path = history.spillPath();
            QVERIFY(fs::exists(path));
        }
        QVERIFY(!fs::exists(path));
        QVERIFY(fs::is_empty(dir.path().toStdString()));
    }

    // The folder's parent is a regular file: no spill file can be created, even by root.
    void anUnwritableFolderKeepsTheFramesInMemory() {
        QTemporaryDir dir;
        const fs::path file = fs::path(dir.path().toStdString()) / "not-a-folder";
        std::ofstream(file) << "x";
        const fs::path folder = file / "spill";
        FrameHistory history(1, folder);
        std::vector<FramePtr> appended;
        for (long k = 0; k < 10; ++k) {
            appended.push_back(shared(sampleFrame(k, 8)));
            history.append(appended.back());
        }
        QCOMPARE(history.size(), 10L);
        QCOMPARE(history.spilledCount(), 0L);
        const QString why = QString::fromStdString(history.spillError());
        QVERIFY2(why.contains(QString::fromStdString(folder.string())) &&
                     why.contains("Not a directory"),
                 qPrintable(why));
        for (long k = 0; k < 10; ++k)
            QCOMPARE(history.at(k), appended[k]);
        // Over the budget, and honest about it.
        QVERIFY(history.memoryBytes() > history.budget());

        // A new session tries again, here in a folder that works.
        history.setSpillFolder(dir.path().toStdString());
        history.clear();
        QVERIFY(history.spillError().empty());
        for (long k = 0; k < 3; ++k)
            history.append(shared(sampleFrame(k, 8)));
        QCOMPARE(history.spilledCount(), 2L);
        COMPARE_FRAMES(*history.at(0), sampleFrame(0, 8));
    }

    void aDamagedRecordIsReported() {
        QTemporaryDir dir;
        FrameHistory history(0, dir.path().toStdString());
        for (long k = 0; k < 3; ++k)
            history.append(shared(sampleFrame(k, 8)));
        {
            std::fstream f(history.spillPath(), std::ios::in | std::ios::out | std::ios::binary);
            f.seekp(100);
            f.write("damage", 6);
        }
        try {
            history.at(0);
            QFAIL("no error");
        } catch (const IoError& e) {
            const QString why = e.what();
            QVERIFY2(why.contains("frame 0") && why.contains("checksum"), e.what());
        }
        COMPARE_FRAMES(*history.at(1), sampleFrame(1, 8)); // the other records are intact
        fs::resize_file(history.spillPath(), 10);
        QVERIFY_THROWS_EXCEPTION(IoError, history.at(1));
    }
};

QTEST_APPLESS_MAIN(TestFrameHistory)
#include "test_frame_history.moc"
