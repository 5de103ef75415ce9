// jamscope-cli render and movie end to end (issue 9): pictures and movies read back by the tools
// that read them elsewhere (rsvg-convert for SVG, pdfinfo and pdftoppm for PDF, ffprobe for MP4
// and GIF, Qt for PNG), the sizes asked for, a reference picture, the event holds, a missing
// ffmpeg, and a read-only folder or a full disk leaving no file.
#include "../common/ImageDifference.hpp"
#include "CliFaults.hpp"
#include "ExitCodes.hpp"
#include "ProcessRun.hpp"
#include <QDir>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QXmlStreamReader>
#include <QtTest>

namespace {

using Run = ProcessRun;

Run cli(const QStringList& args, const std::function<void(QProcess&)>& setup = {}) {
    return runProgram(QStringLiteral(JAMSCOPE_CLI), args, setup);
}

/// Runs an outside tool (ffprobe, pdfinfo, rsvg-convert); a tool that is missing fails the test
/// through its exit code (-2 from QProcess), it is never skipped.
Run tool(const QString& program, const QStringList& args) {
    QProcess p;
    p.start(program, args);
    if (!p.waitForStarted(30000))
        return {-2, {}, program + " cannot start: " + p.errorString()};
    if (!p.waitForFinished(300000))
        qFatal("%s did not finish", qPrintable(program));
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
            QString::fromUtf8(p.readAllStandardOutput()),
            QString::fromUtf8(p.readAllStandardError())};
}

QString preset(const QString& name) {
    return QStringLiteral(JAMSCOPE_RESOURCE_DIR "/presets/%1.xyz").arg(name);
}

QJsonObject measured(const QString& file) {
    return QJsonDocument::fromJson(cli({"measure", file, "--json"}).out.toUtf8()).object();
}

struct SvgCounts {
    int circles = 0, lines = 0, paths = 0;
    QString error;
};

/// The drawing elements of an SVG, read as XML: circles, straight segments (Qt writes a line as a
/// two-point polyline) and paths.
SvgCounts svgCounts(const QString& file) {
    QFile f(file);
    SvgCounts c;
    if (!f.open(QIODevice::ReadOnly)) {
        c.error = "cannot open " + file;
        return c;
    }
    QXmlStreamReader xml(&f);
    while (!xml.atEnd()) {
        if (xml.readNext() != QXmlStreamReader::StartElement)
            continue;
        if (xml.name() == QLatin1String("circle"))
            ++c.circles;
        else if (xml.name() == QLatin1String("path"))
            ++c.paths;
        else if (xml.name() == QLatin1String("polyline") && xml.attributes()
                                                                    .value("points")
                                                                    .toString()
                                                                    .split(' ', Qt::SkipEmptyParts)
                                                                    .size() == 2)
            ++c.lines;
    }
    if (xml.hasError())
        c.error = xml.errorString();
    return c;
}

struct VideoInfo {
    int width = 0, height = 0, frames = 0;
    QString codec, error;
};

/// What ffprobe finds in a movie, counting its frames by decoding them.
VideoInfo probe(const QString& file) {
    const Run r =
        tool("ffprobe", {"-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                         "stream=codec_name,width,height,nb_read_frames", "-of", "json", file});
    VideoInfo v;
    if (r.code != 0) {
        v.error = r.err;
        return v;
    }
    const QJsonObject s = QJsonDocument::fromJson(r.out.toUtf8())
                              .object()
                              .value("streams")
                              .toArray()
                              .at(0)
                              .toObject();
    v.codec = s.value("codec_name").toString();
    v.width = s.value("width").toInt();
    v.height = s.value("height").toInt();
    v.frames = s.value("nb_read_frames").toString().toInt();
    return v;
}

QStringList entries(const QString& folder) {
    return QDir(folder).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot);
}

/// The environment without ffmpeg on PATH (only a folder with nothing in it).
std::function<void(QProcess&)> withoutFfmpeg(const QString& emptyFolder) {
    return [emptyFolder](QProcess& p) {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("PATH", emptyFolder);
        p.setProcessEnvironment(env);
    };
}

} // namespace

class TestRenderCli : public QObject {
    Q_OBJECT
    QTemporaryDir dir;
    QString path(const QString& name) const { return dir.filePath(name); }
    QString jump; ///< the trajectory of the jump preset: 21 frames, one contact change

private slots:
    void initTestCase() {
        QVERIFY(dir.isValid());
        jump = path("jump.h5");
        const Run r = cli({"strain", "--preset", "jump", "-o", jump});
        QVERIFY2(r.code == 0, qPrintable(r.err));
    }

    // One circle per disk, one line per contact and one path per arrow (plus the cell), as the
    // measured packing has them; rsvg-convert reads the file and draws it at its size.
    void svgHasOneCirclePerDiskAndOneLinePerContact() {
        const QString in = preset("gamma-pressure"), svg = path("g.svg");
        const QJsonObject m = measured(in);
        QCOMPARE(m.value("rattlers").toInt(), 0); // every contact is drawn as a backbone one
        const int disks = m.value("N").toInt(), contacts = m.value("contacts").toInt();
        QVERIFY(disks > 10 && contacts > disks);
        Run r = cli({"render", in, "-o", svg, "--contacts", "--arrows", "--size", "800x600"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const SvgCounts c = svgCounts(svg);
        QVERIFY2(c.error.isEmpty(), qPrintable(c.error));
        QCOMPARE(c.circles, disks);
        QCOMPARE(c.lines, contacts);
        QCOMPARE(c.paths, disks + 1); // every disk moves under shear; the cell is a path too
        r = cli({"render", in, "-o", path("bare.svg")});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const SvgCounts bare = svgCounts(path("bare.svg"));
        QCOMPARE(bare.circles, disks);
        QCOMPARE(bare.lines, 0);
        QCOMPARE(bare.paths, 1);
        r = tool("rsvg-convert", {"-o", path("g-rsvg.png"), svg});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        // The size is written in mm, rounded: rsvg-convert may round a pixel up.
        const QSize drawn = QImage(path("g-rsvg.png")).size();
        QVERIFY2(std::abs(drawn.width() - 800) <= 1 && std::abs(drawn.height() - 600) <= 1,
                 qPrintable(QString("%1x%2").arg(drawn.width()).arg(drawn.height())));
    }

    // A PDF of a trajectory frame: one page of the size asked for (points), which poppler reads
    // and rasterizes with the disks on it.
    void pdfReadByPoppler() {
        const QString pdf = path("j.pdf");
        const Run r = cli({"render", jump, "--frame", "12", "-o", pdf, "--contacts", "--size",
                           "600x400", "--color", "pressure"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const Run info = tool("pdfinfo", {pdf});
        QVERIFY2(info.code == 0, qPrintable(info.err));
        QVERIFY2(info.out.contains(QRegularExpression("Pages:\\s+1\\n")), qPrintable(info.out));
        QVERIFY2(info.out.contains(QRegularExpression("Page size:\\s+600 x 400 pts")),
                 qPrintable(info.out));
        const Run raster = tool("pdftoppm", {"-png", "-r", "72", "-singlefile", pdf, path("jp")});
        QVERIFY2(raster.code == 0, qPrintable(raster.err));
        const QImage page(path("jp.png"));
        QCOMPARE(page.size(), QSize(600, 400));
        int coloured = 0; // the disks: pixels neither white nor grey
        for (int y = 0; y < page.height(); ++y)
            for (int x = 0; x < page.width(); ++x) {
                const QColor c = page.pixelColor(x, y);
                coloured += std::max({c.red(), c.green(), c.blue()}) -
                                std::min({c.red(), c.green(), c.blue()}) >
                            40;
            }
        QVERIFY2(coloured > 0.1 * 600 * 400, qPrintable(QString::number(coloured)));
    }

    // A 4K PNG has the size asked for and matches the stored reference. Metrics as in the packing
    // view's reference test (tests/common/ImageDifference.hpp). Measured against this reference
    // (mean / bad pixels): the same render 0 / 0; without the contacts 10.7 % / 16 %; with the
    // periodic images 12.6 % / 27 %; coloured by size 21 % / 40 %. Thresholds: mean < 0.5 %, bad
    // pixels < 1 % (a missing or changed layer fails; another font's hinting of the text moves a
    // few pixels only). The reference was made by this test with JAMSCOPE_UPDATE_BASELINES=1.
    void png4kMatchesReference() {
        const QString png = path("c4k.png");
        const Run r =
            cli({"render", preset("crystal"), "-o", png, "--size", "3840x2160", "--contacts"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QImage img = QImage(png).convertToFormat(QImage::Format_RGB32);
        QCOMPARE(img.size(), QSize(3840, 2160));
        const QString ref = QStringLiteral(JAMSCOPE_BASELINES "/render_crystal_4k.png");
        if (qEnvironmentVariableIntValue("JAMSCOPE_UPDATE_BASELINES") == 1) {
            QFile::remove(ref);
            QVERIFY(QFile::copy(png, ref));
        }
        QVERIFY2(QFile::exists(ref), qPrintable("missing reference image " + ref));
        const QImage expected = QImage(ref).convertToFormat(QImage::Format_RGB32);
        QCOMPARE(expected.size(), img.size());
        const ImageDifference d = compareImages(img, expected);
        qInfo("mean abs difference %.4f, bad pixels %.4f", d.meanAbs, d.badPixels);
        QVERIFY2(d.meanAbs < 0.005 && d.badPixels < 0.01,
                 qPrintable(QString("mean %1, bad %2").arg(d.meanAbs).arg(d.badPixels)));
    }

    // --scale multiplies the pixels and records the DPI (96 x scale); the drawing is the same
    // picture, so the scale-2 image matches the one drawn at twice the size.
    void scaleGivesHighDpi() {
        Run r = cli({"render", preset("crystal"), "-o", path("s2.png"), "--size", "400x300",
                     "--scale", "2", "--contacts"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QImage img(path("s2.png"));
        QCOMPARE(img.size(), QSize(800, 600));
        QCOMPARE(qRound(img.dotsPerMeterX() * 0.0254), 192);
        r = cli({"render", preset("crystal"), "-o", path("s2.png"), "--size", "400x300", "--scale",
                 "0.05"});
        QCOMPARE(r.code, int(jamscope::BadUsage));
        QVERIFY2(r.err.contains("--scale"), qPrintable(r.err));
    }

    // The app's saved display choices do not change a render: the same bytes with a settings
    // file that colours by pressure and shows the images.
    void independentOfSavedSettings() {
        const QString config = path("config");
        QDir().mkpath(config + "/Jamscope");
        QFile conf(config + "/Jamscope/Jamscope.conf");
        QVERIFY(conf.open(QIODevice::WriteOnly));
        conf.write("[display]\ncoloring=2\ncontacts=false\nmotion=true\nimages=true\n");
        conf.close();
        const QString plain = path("plain.png"), set = path("set.png");
        Run r = cli({"render", jump, "-o", plain});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        r = cli({"render", jump, "-o", set}, [config](QProcess& p) {
            QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
            env.insert("XDG_CONFIG_HOME", config);
            p.setProcessEnvironment(env);
        });
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QCOMPARE(faults::contents(set), faults::contents(plain));
    }

    // An MP4 of the 21-frame trajectory has 21 frames, plus 1 s at 10 fps held on its one
    // contact change, at the size asked for; so has the GIF.
    void movieFramesWithEventHolds_data() {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QString>("codec");
        QTest::newRow("mp4") << "j.mp4"
                             << "h264";
        QTest::newRow("gif") << "j.gif"
                             << "gif";
    }
    void movieFramesWithEventHolds() {
        QFETCH(QString, name);
        QFETCH(QString, codec);
        const QString movie = path(name);
        Run r = cli({"movie", jump, "-o", movie, "--fps", "10", "--size", "640x360",
                     "--hold-events", "1", "--plots"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains("31 frames, 21 states, 1 contact changes held 10 frames each"),
                 qPrintable(r.out));
        VideoInfo v = probe(movie);
        QVERIFY2(v.error.isEmpty(), qPrintable(v.error));
        QCOMPARE(v.codec, codec);
        QCOMPARE(v.width, 640);
        QCOMPARE(v.height, 360);
        QCOMPARE(v.frames, 31);
        QFile::remove(movie);
        r = cli({"movie", jump, "-o", movie, "--size", "320x240"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        v = probe(movie);
        QCOMPARE(v.frames, 21);
        QCOMPARE(v.width, 320);
    }

    // Without ffmpeg on PATH: a clear message, exit 1 and no file; the PNG sequence still works.
    void withoutFfmpegPngSequenceStillWorks() {
        const QString empty = path("empty-path");
        QDir().mkpath(empty);
        const QString mp4 = path("none.mp4"), seq = path("seq");
        Run r = cli({"movie", jump, "-o", mp4}, withoutFfmpeg(empty));
        QCOMPARE(r.code, int(jamscope::Failure));
        QVERIFY2(r.err.contains("ffmpeg was not found on PATH") &&
                     r.err.contains("A PNG sequence (a folder) needs no ffmpeg"),
                 qPrintable(r.err));
        QVERIFY(!QFile::exists(mp4));
        QVERIFY(faults::temporaries(dir.path()).isEmpty());
        r = cli(
            {"movie", jump, "-o", seq, "--size", "320x200", "--hold-events", "0.5", "--fps", "4"},
            withoutFfmpeg(empty));
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QStringList frames = QDir(seq).entryList({"frame-*.png"}, QDir::Files, QDir::Name);
        QCOMPARE(frames.size(), 23); // 21 states and 2 frames held on the change
        QCOMPARE(frames.first(), QStringLiteral("frame-00000.png"));
        QCOMPARE(frames.last(), QStringLiteral("frame-00022.png"));
        QCOMPARE(QImage(seq + "/" + frames.last()).size(), QSize(320, 200));
        // An existing folder is not written into.
        r = cli({"movie", jump, "-o", seq}, withoutFfmpeg(empty));
        QCOMPARE(r.code, int(jamscope::BadUsage));
        QCOMPARE(QDir(seq).entryList(QDir::Files).size(), 23);
    }

    // A read-only folder: a clear message, and nothing is left in it.
    void readOnlyFolderLeavesNoFile() {
        QFile::setPermissions(dir.path(), QFile::permissions(dir.path()) | QFile::ReadOther |
                                              QFile::ExeOther | QFile::ReadGroup | QFile::ExeGroup);
        QFile::setPermissions(jump, QFile::permissions(jump) | QFile::ReadOther);
        QDir(dir.path()).mkpath("ro");
        const QString ro = path("ro");
        QVERIFY(QFile::setPermissions(ro, QFile::ReadOwner | QFile::ExeOwner | QFile::ReadOther |
                                              QFile::ExeOther));
        for (const QStringList& args : {QStringList{"render", jump, "-o", ro + "/x.png"},
                                        QStringList{"render", jump, "-o", ro + "/x.svg"},
                                        QStringList{"render", jump, "-o", ro + "/x.pdf"},
                                        QStringList{"movie", jump, "-o", ro + "/x.mp4"},
                                        QStringList{"movie", jump, "-o", ro + "/x.gif"},
                                        QStringList{"movie", jump, "-o", ro + "/frames"}}) {
            const Run r = cli(args, faults::unprivileged());
            QCOMPARE(r.code, int(jamscope::Failure));
            QVERIFY2(r.err.contains("the folder '" + ro + "' is not writable (Permission denied)"),
                     qPrintable(args.join(' ') + ": " + r.err));
            QVERIFY(entries(ro).isEmpty());
        }
    }

    // A full disk (the files may not pass 1 KB): a clear message and no file, also when ffmpeg
    // is the one that cannot write.
    void fullDiskLeavesNoFile() {
        QDir(dir.path()).mkpath("full");
        const QString full = path("full");
        for (const QStringList& args : {QStringList{"render", jump, "-o", full + "/x.png"},
                                        QStringList{"render", jump, "-o", full + "/x.svg"},
                                        QStringList{"render", jump, "-o", full + "/x.pdf"},
                                        QStringList{"movie", jump, "-o", full + "/x.mp4"},
                                        QStringList{"movie", jump, "-o", full + "/x.gif"},
                                        QStringList{"movie", jump, "-o", full + "/frames"}}) {
            const Run r = cli(args, faults::fileSizeLimit(1024));
            QCOMPARE(r.code, int(jamscope::Failure));
            QVERIFY2(r.err.contains("File too large") && r.err.contains("nothing written"),
                     qPrintable(args.join(' ') + ": " + r.err));
            QVERIFY2(entries(full).isEmpty(), qPrintable(entries(full).join(' ')));
        }
    }

    void badUsage() {
        for (const QStringList& args :
             {QStringList{"render", jump, "-o", path("x.jpg")},
              QStringList{"render", jump, "-o", path("x.png"), "--size", "0x100"},
              QStringList{"render", jump, "-o", path("x.png"), "--frame", "21"},
              QStringList{"movie", jump, "-o", path("x.avi")},
              QStringList{"movie", jump, "-o", path("x.mp4"), "--size", "641x360"},
              QStringList{"movie", jump, "-o", path("x.mp4"), "--fps", "0"},
              QStringList{"movie", jump, "-o", jump + ".mp4", "--hold-events", "61"}}) {
            const Run r = cli(args);
            QVERIFY2(r.code == int(jamscope::BadUsage), qPrintable(args.join(' ') + ": " + r.err));
            QVERIFY(!r.err.isEmpty());
        }
        QVERIFY(!QFile::exists(path("x.png")) && !QFile::exists(path("x.mp4")));
    }
};

QTEST_GUILESS_MAIN(TestRenderCli)
#include "test_render_cli.moc"
