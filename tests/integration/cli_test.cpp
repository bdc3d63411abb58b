// Runs the real `skinscreen` binary, as a user would.
#include <skinscreen/colorimetry/color.h>
#include <skinscreen/io/image.h>
#include <skinscreen/io/files.h>
#include <skinscreen/fabrication/job.h>
#include <skinscreen/colorimetry/cie.h>
#include <skinscreen/km/mixing.h>
#include <skinscreen/library/library.h>
#include <skinscreen/project/project.h>
#include <skinscreen/common/encoding.h>

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QPainter>
#include <QPainterPath>
#include <QJsonArray>
#include <QImageReader>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QThread>

#include <ptygrbl.h>

#include <algorithm>
#include <map>
#include <csignal>
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <fishdesign.h>

#include "localeguard.h"
#include <lcms2.h>
#include <OpenColorIO/OpenColorIO.h>
#include <OpenImageIO/imageio.h>

using namespace skinscreen;

namespace {

struct CliRun {
    int code = -1;
    QString out, err;
};

CliRun cli(const QStringList& args, const QString& lcAll = QString()) {
    QProcess p;
    if (!lcAll.isEmpty()) {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("LC_ALL"), lcAll);
        env.insert(QStringLiteral("LANG"), lcAll);
        p.setProcessEnvironment(env);
    }
    p.start(QStringLiteral(SKINSCREEN_CLI), args);
    p.waitForFinished(120000);
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
            QString::fromUtf8(p.readAllStandardOutput()), QString::fromUtf8(p.readAllStandardError())};
}

QString data(const char* name) { return QStringLiteral(SKINSCREEN_TEST_DATA "/") + QLatin1String(name); }

// The sample fish as a job `widthMm` wide in `dir` (skinscreen gcode): its path, "" if it failed.
QString fishJob(const QTemporaryDir& dir, const char* widthMm) {
    const QString job = dir.filePath(QStringLiteral("fish.job.json"));
    const CliRun g = cli({QStringLiteral("gcode"), QStringLiteral(SKINSCREEN_SOURCE_DIR "/resources/samples/fish.svg"),
                          QStringLiteral("--width-mm"), QString::fromLatin1(widthMm), QStringLiteral("-o"), job});
    EXPECT_EQ(g.code, 0) << g.err.toStdString();
    return g.code == 0 ? job : QString();
}

QByteArray fileBytes(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// The machine commands run against the polite emulator and one as strict as GRBL 1.1h.
class CliSend : public ::testing::TestWithParam<bool> {
protected:
    static skinscreen::testing::GrblEmulator::Options board(skinscreen::testing::GrblEmulator::Options base = {}) {
        if (!GetParam()) return base;
        auto o = skinscreen::testing::GrblEmulator::Options::firmwareLike();
        o.maxTravelMm = base.maxTravelMm;
        return o;
    }
};

} // namespace

INSTANTIATE_TEST_SUITE_P(Emulator, CliSend, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& i) { return i.param ? "FirmwareLike" : "Polite"; });

TEST(Cli, HelpListsEveryCommand) {
    const CliRun r = cli({QStringLiteral("--help")});
    EXPECT_EQ(r.code, 0);
    for (const char* c : {"preview", "gamut", "substrates", "colorimetry", "delta-e", "make-library", "target",
                          "virtual-lab", "calibrate", "fit-skin", "gcode", "probe-grid", "send", "project", "ink-lab", "icc", "ocio-config"})
        EXPECT_TRUE(r.out.contains(QLatin1String(c))) << c;
    EXPECT_EQ(cli({QStringLiteral("frobnicate")}).code, 2);
    EXPECT_EQ(cli({QStringLiteral("preview"), QStringLiteral("--help")}).code, 0);
}

TEST(Cli, DeltaEPrintsOneValuePerRow) {
    const CliRun r = cli({QStringLiteral("delta-e"), QStringLiteral("--csv"), data("ciede2000_sharma.csv")});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    const QStringList lines = r.out.trimmed().split(QLatin1Char('\n'));
    ASSERT_EQ(lines.size(), 34);
    EXPECT_NEAR(lines[0].toDouble(), 2.0425, 1e-4);
    EXPECT_NEAR(lines[33].toDouble(), 0.9082, 1e-4);
    const CliRun missing = cli({QStringLiteral("delta-e"), QStringLiteral("--csv"), data("nope.csv")});
    EXPECT_EQ(missing.code, 1);
    EXPECT_TRUE(missing.err.contains(QStringLiteral("nope.csv")));
}

TEST(Cli, ColorimetryReadsTi3AndI1ProfilerFiles) {
    for (const char* f : {"tcs_argyll.ti3", "tcs_i1profiler.txt"}) {
        const CliRun r = cli({QStringLiteral("colorimetry"), data(f)});
        ASSERT_EQ(r.code, 0) << f << r.err.toStdString();
        const QStringList lines = r.out.trimmed().split(QLatin1Char('\n'));
        ASSERT_EQ(lines.size(), 4) << f;
        EXPECT_EQ(lines[0], QStringLiteral("id,X,Y,Z,L,a,b"));
        const QStringList white = lines[1].split(QLatin1Char(','));
        EXPECT_EQ(white[0], QStringLiteral("white"));
        EXPECT_NEAR(white[2].toDouble(), 100.0, 1e-3);
        EXPECT_NEAR(white[4].toDouble(), 100.0, 1e-3);
        EXPECT_NEAR(white[1].toDouble(), 95.04, 0.01);
    }
    const CliRun d50 = cli({QStringLiteral("colorimetry"), data("tcs_argyll.ti3"), QStringLiteral("--illuminant"),
                         QStringLiteral("D50"), QStringLiteral("--observer"), QStringLiteral("10")});
    ASSERT_EQ(d50.code, 0);
    EXPECT_NEAR(d50.out.split(QLatin1Char('\n'))[1].split(QLatin1Char(','))[1].toDouble(), 96.72, 0.05);
    EXPECT_EQ(cli({QStringLiteral("colorimetry"), data("tcs_argyll.ti3"), QStringLiteral("--illuminant"), QStringLiteral("X")}).code, 1);
    const CliRun bad = cli({QStringLiteral("colorimetry"), data("ciede2000_sharma.csv")});
    EXPECT_EQ(bad.code, 1);
    EXPECT_FALSE(bad.err.isEmpty());
}

TEST(Cli, PreviewWritesTheImageAndJsonStatistics) {
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("fish-on-monk08.png"));
    const CliRun r = cli({QStringLiteral("preview"), QStringLiteral(SKINSCREEN_SOURCE_DIR "/resources/samples/fish.svg"),
                       QStringLiteral("-o"), out, QStringLiteral("--substrate"), QStringLiteral("monk-08"), QStringLiteral("--json")});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
    EXPECT_EQ(o.value(QStringLiteral("substrate")).toString(), QStringLiteral("monk-08"));
    EXPECT_GT(o.value(QStringLiteral("mean_delta_e00")).toDouble(), 1.0) << "a dark skin cannot show the yellow";
    EXPECT_GE(o.value(QStringLiteral("max_delta_e00")).toDouble(), o.value(QStringLiteral("mean_delta_e00")).toDouble());
    auto img = loadImage(out.toStdString());
    ASSERT_TRUE(img.ok());
    EXPECT_EQ(img->width, o.value(QStringLiteral("width")).toInt());

    const CliRun unknown = cli({QStringLiteral("preview"), QStringLiteral(SKINSCREEN_SOURCE_DIR "/resources/samples/fish.svg"),
                             QStringLiteral("-o"), out, QStringLiteral("--substrate"), QStringLiteral("martian")});
    EXPECT_EQ(unknown.code, 1);
    EXPECT_TRUE(unknown.err.contains(QStringLiteral("monk-01")));
    EXPECT_EQ(cli({QStringLiteral("preview"), data("nope.png"), QStringLiteral("-o"), out}).code, 1);
    EXPECT_EQ(cli({QStringLiteral("preview"), data("nope.png")}).code, 1);
}

TEST(Cli, SubstratesListsTheLibrary) {
    const CliRun r = cli({QStringLiteral("substrates"), QStringLiteral("--json")});
    ASSERT_EQ(r.code, 0);
    const QJsonDocument d = QJsonDocument::fromJson(r.out.toUtf8());
    ASSERT_TRUE(d.isArray());
    EXPECT_EQ(d.array().size(), 13);
    EXPECT_EQ(d.array()[0].toObject().value(QStringLiteral("id")).toString(), QStringLiteral("white-silicone"));
}

TEST(Cli, GamutPrintsFiguresAndPlots) {
    QTemporaryDir dir;
    const QString plot = dir.filePath(QStringLiteral("gamuts.png"));
    const CliRun r = cli({QStringLiteral("gamut"), QStringLiteral("--substrate"), QStringLiteral("white-silicone"),
                          QStringLiteral("--substrate"), QStringLiteral("monk-06"), QStringLiteral("--json"),
                          QStringLiteral("--plot"), plot});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    const QJsonArray a = QJsonDocument::fromJson(r.out.toUtf8()).array();
    ASSERT_EQ(a.size(), 2);
    const QJsonObject white = a[0].toObject(), skin = a[1].toObject();
    EXPECT_NEAR(white.value(QStringLiteral("L_min")).toDouble(), 30.0, 1.5);
    EXPECT_NEAR(white.value(QStringLiteral("L_max")).toDouble(), 97.0, 1.0);
    EXPECT_LT(skin.value(QStringLiteral("volume")).toDouble(), white.value(QStringLiteral("volume")).toDouble());
    EXPECT_GT(white.value(QStringLiteral("srgb_coverage")).toDouble(), 0.0);
    EXPECT_TRUE(QImage(plot).width() > 100);
    EXPECT_EQ(cli({QStringLiteral("gamut"), QStringLiteral("--substrate"), QStringLiteral("nope")}).code, 1);
}

TEST(Cli, PreviewStrategiesLutAndHeatMap) {
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("p.png")), heat = dir.filePath(QStringLiteral("h.png")),
                  cube = dir.filePath(QStringLiteral("skin.cube"));
    double lastMean = -1;
    for (const char* st : {"direct", "adapted", "morph", "sgck", "hpminde", "none"}) {
        const CliRun r = cli({QStringLiteral("preview"), QStringLiteral(SKINSCREEN_SOURCE_DIR "/resources/samples/fish.svg"),
                              QStringLiteral("-o"), out, QStringLiteral("--substrate"), QStringLiteral("monk-06"),
                              QStringLiteral("--strategy"), QLatin1String(st), QStringLiteral("--lut-size"), QStringLiteral("17"),
                              QStringLiteral("--heatmap"), heat, QStringLiteral("--lut"), cube, QStringLiteral("--json")});
        ASSERT_EQ(r.code, 0) << st << r.err.toStdString();
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        EXPECT_EQ(o.value(QStringLiteral("strategy")).toString(), QLatin1String(st));
        EXPECT_GT(o.value(QStringLiteral("out_of_gamut_pixels")).toDouble(), 0.0) << st;
        EXPECT_NE(o.value(QStringLiteral("mean_delta_e00")).toDouble(), lastMean) << st;
        lastMean = o.value(QStringLiteral("mean_delta_e00")).toDouble();
        EXPECT_TRUE(QImage(heat).width() > 0);
    }
    QFile f(cube);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(f.readAll());
    EXPECT_TRUE(text.contains(QStringLiteral("LUT_3D_SIZE 17")));
    EXPECT_EQ(text.count(QLatin1Char('\n')), 17 * 17 * 17 + 5);
    EXPECT_EQ(cli({QStringLiteral("preview"), QStringLiteral(SKINSCREEN_SOURCE_DIR "/resources/samples/fish.svg"),
                   QStringLiteral("-o"), out, QStringLiteral("--strategy"), QStringLiteral("clip")}).code, 1);
}

TEST(Cli, CalibratesFromTheShippedVirtualLabSet) {
    // The README's calibration walk-through, on the measurement set in resources/.
    const QString lab = QStringLiteral(SKINSCREEN_SOURCE_DIR "/resources/virtual-lab/");
    QTemporaryDir dir;
    const QString device = dir.filePath(QStringLiteral("device.json"));
    const CliRun r = cli({QStringLiteral("calibrate"), QStringLiteral("--primaries"), lab + QStringLiteral("primaries.txt"),
                          QStringLiteral("--ramps"), lab + QStringLiteral("ramps.txt"), QStringLiteral("-o"), device,
                          QStringLiteral("--json"), QStringLiteral("--report"), dir.filePath(QStringLiteral("review"))});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
    const QJsonObject cv = o.value(QStringLiteral("cross_validation")).toObject();
    EXPECT_EQ(cv.value(QStringLiteral("count")).toInt(), 65);
    EXPECT_GT(cv.value(QStringLiteral("mean")).toDouble(), 0.3); // noisy data: not a perfect fit
    EXPECT_LT(cv.value(QStringLiteral("mean")).toDouble(), 2.0); // …but near its 1.0 noise floor
    EXPECT_TRUE(QFile::exists(device));
    EXPECT_FALSE(QImage(dir.filePath(QStringLiteral("review-swatches.png"))).isNull());
    // The new device drives the rest of the studio: a skin fitted with it, and a gamut.
    const QString skin = dir.filePath(QStringLiteral("skin.json"));
    const CliRun s = cli({QStringLiteral("fit-skin"), QStringLiteral("--device"), device, QStringLiteral("--id"),
                          QStringLiteral("client-1"), QStringLiteral("--measurements"), lab + QStringLiteral("skin-monk-05.txt"),
                          QStringLiteral("-o"), skin, QStringLiteral("--json")});
    ASSERT_EQ(s.code, 0) << s.err.toStdString();
    EXPECT_LT(QJsonDocument::fromJson(s.out.toUtf8()).object().value(QStringLiteral("fit")).toObject().value(QStringLiteral("mean")).toDouble(), 1.0);
    const CliRun g = cli({QStringLiteral("gamut"), QStringLiteral("--device"), device, QStringLiteral("--substrate"), skin});
    ASSERT_EQ(g.code, 0) << g.err.toStdString();
    EXPECT_TRUE(g.out.contains(QStringLiteral("client-1")));
    // The wrong file for a target: an error naming it, and no device written.
    const QString bad = dir.filePath(QStringLiteral("bad.json"));
    const CliRun w = cli({QStringLiteral("calibrate"), QStringLiteral("--primaries"), lab + QStringLiteral("ramps.txt"),
                          QStringLiteral("-o"), bad});
    EXPECT_EQ(w.code, 1);
    EXPECT_TRUE(w.err.contains(QStringLiteral("ramps.txt"))) << w.err.toStdString();
    EXPECT_FALSE(QFile::exists(bad));
}

TEST(Cli, TargetAndVirtualLabWriteTheirFiles) {
    QTemporaryDir dir;
    const CliRun t = cli({QStringLiteral("target"), QStringLiteral("skin"), QStringLiteral("-o"), dir.path()});
    ASSERT_EQ(t.code, 0) << t.err.toStdString();
    EXPECT_FALSE(QImage(dir.filePath(QStringLiteral("skin-layout.png"))).isNull());
    QFile tpl(dir.filePath(QStringLiteral("skin-template.txt")));
    ASSERT_TRUE(tpl.open(QIODevice::ReadOnly));
    EXPECT_TRUE(tpl.readAll().contains("SAMPLE_ID"));
    EXPECT_EQ(cli({QStringLiteral("target"), QStringLiteral("sideways"), QStringLiteral("-o"), dir.path()}).code, 1);
    const CliRun v = cli({QStringLiteral("virtual-lab"), QStringLiteral("-o"), dir.filePath(QStringLiteral("lab")),
                          QStringLiteral("--noise"), QStringLiteral("none"), QStringLiteral("--json")});
    ASSERT_EQ(v.code, 0) << v.err.toStdString();
    const QJsonObject floors = QJsonDocument::fromJson(v.out.toUtf8()).object().value(QStringLiteral("noise_floor_dE00")).toObject();
    EXPECT_NEAR(floors.value(QStringLiteral("primaries.txt")).toDouble(), 0.0, 1e-3);
    EXPECT_TRUE(QFile::exists(dir.filePath(QStringLiteral("lab/skin-monk-05.txt"))));
}

TEST(Cli, GcodeWritesAJobPlainGcodeAndAPreview) {
    QTemporaryDir dir;
    const QString fish = QStringLiteral(SKINSCREEN_SOURCE_DIR "/resources/samples/fish.svg");
    const QString job = dir.filePath(QStringLiteral("fish.job.json"));
    const CliRun r = cli({QStringLiteral("gcode"), fish, QStringLiteral("--width-mm"), QStringLiteral("20"),
                          QStringLiteral("--substrate"), QStringLiteral("monk-05"), QStringLiteral("-o"), job,
                          QStringLiteral("--nc"), dir.filePath(QStringLiteral("fish.nc")), QStringLiteral("--preview"),
                          dir.filePath(QStringLiteral("path.png")), QStringLiteral("--json")});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
    EXPECT_EQ(o.value(QStringLiteral("columns")).toInt(), 96); // 20 mm / 0.209 mm
    EXPECT_EQ(o.value(QStringLiteral("surface")).toString(), QStringLiteral("flat"));
    EXPECT_GT(o.value(QStringLiteral("estimated_seconds")).toDouble(), 60);
    EXPECT_LT(o.value(QStringLiteral("bytes_per_inked_pixel")).toDouble(), 20); // an outline-heavy 20 mm design
    EXPECT_EQ(o.value(QStringLiteral("inks")).toArray().first().toObject().value(QStringLiteral("id")).toString(),
              QStringLiteral("Y")); // light to dark
    EXPECT_FALSE(QImage(dir.filePath(QStringLiteral("path.png"))).isNull());
    QFile nc(dir.filePath(QStringLiteral("fish.nc")));
    ASSERT_TRUE(nc.open(QIODevice::ReadOnly));
    const QByteArray g = nc.readAll();
    EXPECT_TRUE(g.contains("G21 G90"));
    EXPECT_TRUE(g.contains("M0 (MSG,"));
    // A height map and a probe program.
    const QString csv = dir.filePath(QStringLiteral("surface.csv"));
    {
        QFile f(csv);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write("x_mm,y_mm,z_mm\n0,0,0.1\n300,0,0.3\n0,180,0.2\n300,180,0.4\n");
    }
    const CliRun h = cli({QStringLiteral("gcode"), fish, QStringLiteral("--width-mm"), QStringLiteral("10"),
                          QStringLiteral("--height-map"), csv, QStringLiteral("-o"), dir.filePath(QStringLiteral("h.json"))});
    ASSERT_EQ(h.code, 0) << h.err.toStdString();
    EXPECT_TRUE(h.out.contains(QStringLiteral("surface.csv")));
    const CliRun probe = cli({QStringLiteral("probe-grid"), QStringLiteral("--width-mm"), QStringLiteral("40"),
                              QStringLiteral("--height-mm"), QStringLiteral("30"), QStringLiteral("--points"),
                              QStringLiteral("4x3"), QStringLiteral("-o"), dir.filePath(QStringLiteral("probe.nc"))});
    ASSERT_EQ(probe.code, 0) << probe.err.toStdString();
    // The LUT grid the liftoffs come from: a finer one changes the liftoffs; a silly one is refused.
    auto ncWith = [&](const QString& size) {
        const QString nc = dir.filePath(QStringLiteral("lut%1.nc").arg(size));
        const CliRun g = cli({QStringLiteral("gcode"), fish, QStringLiteral("--width-mm"), QStringLiteral("10"),
                              QStringLiteral("--substrate"), QStringLiteral("monk-06"), QStringLiteral("--lut-size"), size,
                              QStringLiteral("-o"), dir.filePath(QStringLiteral("lut%1.json").arg(size)),
                              QStringLiteral("--nc"), nc, QStringLiteral("--json")});
        EXPECT_EQ(g.code, 0) << g.err.toStdString();
        EXPECT_EQ(QJsonDocument::fromJson(g.out.toUtf8()).object().value(QStringLiteral("lut_size")).toInt(), size.toInt());
        QFile f(nc);
        return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    };
    const QByteArray coarse = ncWith(QStringLiteral("9")), fine = ncWith(QStringLiteral("33"));
    EXPECT_FALSE(coarse.isEmpty());
    EXPECT_NE(coarse, fine);
    const CliRun badSize = cli({QStringLiteral("gcode"), fish, QStringLiteral("--width-mm"), QStringLiteral("10"),
                                QStringLiteral("--lut-size"), QStringLiteral("1"), QStringLiteral("-o"),
                                dir.filePath(QStringLiteral("bad.json"))});
    EXPECT_NE(badSize.code, 0);
    EXPECT_TRUE(badSize.err.contains(QStringLiteral("--lut-size"))) << badSize.err.toStdString();
    EXPECT_FALSE(QFile::exists(dir.filePath(QStringLiteral("bad.json"))));
    // Too large for the bed: a clear error, no job.
    const QString big = dir.filePath(QStringLiteral("big.json"));
    const CliRun b = cli({QStringLiteral("gcode"), fish, QStringLiteral("--width-mm"), QStringLiteral("400"),
                          QStringLiteral("-o"), big});
    EXPECT_EQ(b.code, 1);
    EXPECT_TRUE(b.err.contains(QStringLiteral("bed"))) << b.err.toStdString();
    EXPECT_FALSE(QFile::exists(big));
}

TEST_P(CliSend, StreamsAJobStopsOnCtrlCAndResumes) {
    using skinscreen::testing::GrblEmulator;
    skinscreen::testing::PtyGrbl pty(100.0, board());
    ASSERT_TRUE(pty.ok());
    QTemporaryDir dir;
    const QString job = fishJob(dir, "12");
    ASSERT_FALSE(job.isEmpty());
    // Ctrl-C mid-job: a safe stop and a checkpoint, exit 1.
    QProcess p;
    p.start(QStringLiteral(SKINSCREEN_CLI), {QStringLiteral("send"), job, QStringLiteral("--port"),
                                             QString::fromStdString(pty.devicePath()), QStringLiteral("--yes")});
    ASSERT_TRUE(p.waitForStarted());
    for (int i = 0; i < 500 && pty.with([](GrblEmulator& e) { return e.linesProcessed(); }) < 400; ++i) QThread::msleep(20);
    ::kill(pid_t(p.processId()), SIGINT);
    ASSERT_TRUE(p.waitForFinished(60000));
    const QString err1 = QString::fromUtf8(p.readAllStandardError());
    EXPECT_EQ(p.exitCode(), 1) << err1.toStdString();
    EXPECT_TRUE(err1.contains(QStringLiteral("stopped"))) << err1.toStdString();
    EXPECT_FALSE(pty.with([](GrblEmulator& e) { return e.gunOn(); }));
    const QString cp = job + QStringLiteral(".checkpoint.json");
    ASSERT_TRUE(QFile::exists(cp));
    const QString copy = dir.filePath(QStringLiteral("elsewhere.checkpoint.json"));
    ASSERT_TRUE(QFile::copy(cp, copy));
    {
        // Started afresh instead of resumed: refused, naming both ways on.
        const long before = pty.with([](GrblEmulator& e) { return e.linesProcessed(); });
        const CliRun again = cli({QStringLiteral("send"), job, QStringLiteral("--port"), QString::fromStdString(pty.devicePath()),
                                  QStringLiteral("--yes")});
        EXPECT_EQ(again.code, 1) << again.err.toStdString();
        EXPECT_TRUE(again.err.contains(QStringLiteral("--resume ") + cp)) << again.err.toStdString();
        EXPECT_TRUE(again.err.contains(QStringLiteral("--restart"))) << again.err.toStdString();
        EXPECT_EQ(pty.with([](GrblEmulator& e) { return e.linesProcessed(); }), before);
    }
    // Resume: the rest of the job, exit 0, and the log next to the job.
    QProcess r;
    r.start(QStringLiteral(SKINSCREEN_CLI), {QStringLiteral("send"), job, QStringLiteral("--port"),
                                             QString::fromStdString(pty.devicePath()), QStringLiteral("--yes"),
                                             QStringLiteral("--resume"), cp});
    ASSERT_TRUE(r.waitForFinished(180000));
    const QString err2 = QString::fromUtf8(r.readAllStandardError());
    EXPECT_EQ(r.exitCode(), 0) << err2.toStdString();
    EXPECT_TRUE(err2.contains(QStringLiteral("job finished"))) << err2.toStdString();
    EXPECT_TRUE(err2.contains(QStringLiteral("100.0 %"))) << "progress reaches 100 % when the last line ran";
    EXPECT_TRUE(QFile::exists(job + QStringLiteral(".log")));
    EXPECT_FALSE(pty.with([](GrblEmulator& e) { return e.overflowed(); }));
    // Issue 31: the finished job's checkpoint is spent; resuming it again, or a copy of it made
    // before, exits 1 before the port opens, and the machine receives nothing.
    EXPECT_TRUE(fileBytes(cp).contains("\"status\": \"finished\"")) << fileBytes(cp).toStdString();
    const long linesBefore = pty.with([](GrblEmulator& e) { return e.linesProcessed(); });
    const auto piecesBefore = pty.with([](GrblEmulator& e) { return e.executed().size(); });
    for (const QString& from : {cp, copy}) {
        const CliRun again = cli({QStringLiteral("send"), job, QStringLiteral("--port"), QString::fromStdString(pty.devicePath()),
                                  QStringLiteral("--yes"), QStringLiteral("--resume"), from});
        EXPECT_EQ(again.code, 1) << again.err.toStdString();
        EXPECT_TRUE(again.err.contains(QStringLiteral("the job finished at"))) << again.err.toStdString();
        EXPECT_TRUE(again.err.contains(QStringLiteral("nothing was sent"))) << again.err.toStdString();
        EXPECT_FALSE(again.err.contains(QStringLiteral("connected"))) << "the port was opened";
    }
    // Sent again from the start, the finished job would be tattooed over itself: refused
    // unless --restart says so.
    const CliRun fresh = cli({QStringLiteral("send"), job, QStringLiteral("--port"), QString::fromStdString(pty.devicePath()),
                              QStringLiteral("--yes")});
    EXPECT_EQ(fresh.code, 1) << fresh.err.toStdString();
    EXPECT_TRUE(fresh.err.contains(QStringLiteral("--restart"))) << fresh.err.toStdString();
    EXPECT_TRUE(fresh.err.contains(QStringLiteral("nothing was sent"))) << fresh.err.toStdString();
    EXPECT_EQ(pty.with([](GrblEmulator& e) { return e.linesProcessed(); }), linesBefore);
    EXPECT_EQ(pty.with([](GrblEmulator& e) { return e.executed().size(); }), piecesBefore);
    // A port that is not there: a clear message and exit 1.
    // (--restart: the job has its finished checkpoint beside it.)
    const CliRun bad = cli({QStringLiteral("send"), job, QStringLiteral("--port"), QStringLiteral("/dev/nonexistent-tty"),
                            QStringLiteral("--restart")});
    EXPECT_EQ(bad.code, 1);
    EXPECT_TRUE(bad.err.contains(QStringLiteral("nonexistent"))) << bad.err.toStdString();
}

// The issue's defect: on a German desktop `gcode` stopped at "G4 P0,50" and `preview --lut` wrote
// "0,286592". Every file the CLI writes must be byte-identical under de_DE, fr_FR and C.
TEST(Cli, FilesAreTheSameOnGermanAndFrenchDesktops) {
    QTemporaryDir dir;
    const QString fish = QStringLiteral(SKINSCREEN_SOURCE_DIR "/resources/samples/fish.svg");
    const QString profile = dir.filePath(QStringLiteral("profile.json"));
    {
        const CliRun r = cli({QStringLiteral("machine-profile"), QStringLiteral("-o"), profile});
        ASSERT_EQ(r.code, 0) << r.err.toStdString();
        QByteArray text = fileBytes(profile);
        ASSERT_TRUE(text.contains("\"gun_spin_up_s\": 0.5")) << text.toStdString(); // the issue's "G4 P0,50"
    }
    auto outputs = [&](const QString& locale) {
        const QString sub = dir.filePath(locale.isEmpty() ? QStringLiteral("C") : locale);
        QDir().mkpath(sub);
        const QString job = sub + QStringLiteral("/fish.job.json"), nc = sub + QStringLiteral("/fish.nc");
        const QString cube = sub + QStringLiteral("/fish.cube"), probe = sub + QStringLiteral("/probe.nc");
        const CliRun g = cli({QStringLiteral("gcode"), fish, QStringLiteral("--width-mm"), QStringLiteral("12.5"),
                              QStringLiteral("--x-mm"), QStringLiteral("10.25"), QStringLiteral("--profile"), profile,
                              QStringLiteral("--substrate"), QStringLiteral("monk-05"), QStringLiteral("-o"), job,
                              QStringLiteral("--nc"), nc},
                             locale);
        EXPECT_EQ(g.code, 0) << locale.toStdString() << ": " << g.err.toStdString();
        const CliRun p = cli({QStringLiteral("preview"), fish, QStringLiteral("-o"), sub + QStringLiteral("/p.png"),
                              QStringLiteral("--substrate"), QStringLiteral("monk-08"), QStringLiteral("--lut"), cube},
                             locale);
        EXPECT_EQ(p.code, 0) << locale.toStdString() << ": " << p.err.toStdString();
        const CliRun pg = cli({QStringLiteral("probe-grid"), QStringLiteral("--width-mm"), QStringLiteral("10.5"),
                               QStringLiteral("--height-mm"), QStringLiteral("7.25"), QStringLiteral("-o"), probe},
                              locale);
        EXPECT_EQ(pg.code, 0) << locale.toStdString() << ": " << pg.err.toStdString();
        return std::vector<QByteArray>{fileBytes(job), fileBytes(nc), fileBytes(cube), fileBytes(probe)};
    };
    const auto reference = outputs(QString());
    for (const QByteArray& b : reference)
        ASSERT_FALSE(b.isEmpty());
    EXPECT_TRUE(reference[1].contains("G4 P0.50"));
    for (const char* loc : skinscreen::test::kCommaLocales) {
        const auto got = outputs(QString::fromLatin1(loc));
        for (std::size_t i = 0; i < reference.size(); ++i)
            EXPECT_TRUE(got[i] == reference[i]) << loc << ": output " << i << " differs";
    }
}

// skinscreen project new/show, and a project wherever a design goes: the same settings give
// exactly the same files as on the design.
TEST(Cli, ProjectsWorkWhereverADesignDoes) {
    QTemporaryDir dir;
    const QString fish = QStringLiteral(SKINSCREEN_SOURCE_DIR "/resources/samples/fish.svg");
    const QString project = dir.filePath(QStringLiteral("fish.skinscreen"));
    const CliRun made = cli({QStringLiteral("project"), QStringLiteral("new"), fish, QStringLiteral("--substrate"),
                             QStringLiteral("monk-08"), QStringLiteral("--strategy"), QStringLiteral("hpminde"),
                             QStringLiteral("--width-mm"), QStringLiteral("30"), QStringLiteral("-o"), project});
    ASSERT_EQ(made.code, 0) << made.err.toStdString();
    const CliRun shown = cli({QStringLiteral("project"), QStringLiteral("show"), project, QStringLiteral("--json")});
    ASSERT_EQ(shown.code, 0) << shown.err.toStdString();
    const QJsonObject o = QJsonDocument::fromJson(shown.out.toUtf8()).object();
    EXPECT_EQ(o.value(QStringLiteral("substrate")).toString(), QStringLiteral("monk-08"));
    EXPECT_EQ(o.value(QStringLiteral("strategy")).toString(), QStringLiteral("hpminde"));
    EXPECT_EQ(o.value(QStringLiteral("design")).toObject().value(QStringLiteral("storage")).toString(), QStringLiteral("embedded"));
    EXPECT_DOUBLE_EQ(o.value(QStringLiteral("placement")).toObject().value(QStringLiteral("width_mm")).toDouble(), 30.0);

    auto run = [&](QStringList args) {
        const CliRun r = cli(args);
        EXPECT_EQ(r.code, 0) << args.join(QLatin1Char(' ')).toStdString() << ": " << r.err.toStdString();
    };
    const QStringList same = {QStringLiteral("--substrate"), QStringLiteral("monk-08"), QStringLiteral("--strategy"), QStringLiteral("hpminde")};
    run({QStringLiteral("preview"), project, QStringLiteral("-o"), dir.filePath(QStringLiteral("p.png"))});
    run(QStringList{QStringLiteral("preview"), fish, QStringLiteral("-o"), dir.filePath(QStringLiteral("d.png"))} + same);
    EXPECT_EQ(fileBytes(dir.filePath(QStringLiteral("p.png"))), fileBytes(dir.filePath(QStringLiteral("d.png"))));
    run({QStringLiteral("gcode"), project, QStringLiteral("-o"), dir.filePath(QStringLiteral("p.job.json")), QStringLiteral("--nc"),
         dir.filePath(QStringLiteral("p.nc")), QStringLiteral("--maps"), dir.filePath(QStringLiteral("maps"))});
    run(QStringList{QStringLiteral("gcode"), fish, QStringLiteral("--width-mm"), QStringLiteral("30"), QStringLiteral("-o"),
                    dir.filePath(QStringLiteral("d.job.json")), QStringLiteral("--nc"), dir.filePath(QStringLiteral("d.nc"))} + same);
    EXPECT_FALSE(fileBytes(dir.filePath(QStringLiteral("p.nc"))).isEmpty());
    EXPECT_EQ(fileBytes(dir.filePath(QStringLiteral("p.nc"))), fileBytes(dir.filePath(QStringLiteral("d.nc"))));
    EXPECT_EQ(fileBytes(dir.filePath(QStringLiteral("p.job.json"))), fileBytes(dir.filePath(QStringLiteral("d.job.json"))));
    EXPECT_EQ(QDir(dir.filePath(QStringLiteral("maps"))).entryList(QDir::Files).size(), 9); // 4 inks × 2 + legend
    // An option overrides the project's setting.
    run({QStringLiteral("preview"), project, QStringLiteral("--substrate"), QStringLiteral("monk-02"), QStringLiteral("-o"),
         dir.filePath(QStringLiteral("o.png"))});
    EXPECT_NE(fileBytes(dir.filePath(QStringLiteral("o.png"))), fileBytes(dir.filePath(QStringLiteral("p.png"))));

    // Bad input: a clear message, exit 1, nothing written.
    QFile bad(dir.filePath(QStringLiteral("bad.skinscreen")));
    ASSERT_TRUE(bad.open(QIODevice::WriteOnly));
    bad.write(fileBytes(project).left(200));
    bad.close();
    const CliRun refused = cli({QStringLiteral("preview"), bad.fileName(), QStringLiteral("-o"), dir.filePath(QStringLiteral("x.png"))});
    EXPECT_EQ(refused.code, 1);
    EXPECT_TRUE(refused.err.contains(QStringLiteral("truncated"))) << refused.err.toStdString();
    EXPECT_FALSE(QFileInfo::exists(dir.filePath(QStringLiteral("x.png"))));
    const CliRun missing = cli({QStringLiteral("project"), QStringLiteral("new"), dir.filePath(QStringLiteral("none.png")),
                                QStringLiteral("-o"), dir.filePath(QStringLiteral("none.skinscreen"))});
    EXPECT_EQ(missing.code, 1);
    EXPECT_FALSE(QFileInfo::exists(dir.filePath(QStringLiteral("none.skinscreen"))));
    EXPECT_EQ(cli({QStringLiteral("project"), QStringLiteral("frob")}).code, 2);
}

// The CLI needs no display, and the commands that draw nothing need no Qt platform plugin at all:
// with a platform that does not exist any QGuiApplication would abort, a QCoreApplication does
// not care. Commands that draw text (SVG designs, plots) pick the offscreen platform themselves.
TEST(Cli, RunsWithNoDisplayAndNoPlatformPlugin) {
    QTemporaryDir dir;
    const Image design = [] {
        Image img = Image::filled(60, 40, 0.0f, 0.66f, 0.88f, 1.0f);
        for (int x = 0; x < 60; ++x) img.pixel(x, 0)[3] = 0;
        return img;
    }();
    const QString png = dir.filePath(QStringLiteral("d.png"));
    ASSERT_TRUE(saveImage(png.toStdString(), design, 8).ok());
    auto headless = [](const QStringList& args, const char* platform) {
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        for (const char* v : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"}) env.remove(QLatin1String(v));
        if (platform) env.insert(QStringLiteral("QT_QPA_PLATFORM"), QLatin1String(platform));
        p.setProcessEnvironment(env);
        p.start(QStringLiteral(SKINSCREEN_CLI), args);
        p.waitForFinished(120000);
        return CliRun{p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, QString::fromUtf8(p.readAllStandardOutput()),
                      QString::fromUtf8(p.readAllStandardError())};
    };
    const QString project = dir.filePath(QStringLiteral("d.skinscreen"));
    const std::vector<QStringList> plain = {
        {QStringLiteral("substrates")},
        {QStringLiteral("preview"), png, QStringLiteral("-o"), dir.filePath(QStringLiteral("p.png")), QStringLiteral("--substrate"), QStringLiteral("monk-08")},
        {QStringLiteral("gcode"), png, QStringLiteral("--width-mm"), QStringLiteral("12"), QStringLiteral("-o"), dir.filePath(QStringLiteral("j.json"))},
        {QStringLiteral("project"), QStringLiteral("new"), png, QStringLiteral("-o"), project},
        {QStringLiteral("project"), QStringLiteral("show"), project},
        {QStringLiteral("preview"), project, QStringLiteral("-o"), dir.filePath(QStringLiteral("q.png"))},
        {QStringLiteral("delta-e"), QStringLiteral("--csv"), data("ciede2000_sharma.csv")},
    };
    for (const QStringList& args : plain) {
        const CliRun r = headless(args, "no-such-platform");
        EXPECT_EQ(r.code, 0) << args.join(QLatin1Char(' ')).toStdString() << ": " << r.err.toStdString();
    }
    const CliRun svg = headless({QStringLiteral("preview"), QStringLiteral(SKINSCREEN_SOURCE_DIR "/resources/samples/fish.svg"),
                                 QStringLiteral("-o"), dir.filePath(QStringLiteral("s.png"))},
                                nullptr);
    EXPECT_EQ(svg.code, 0) << svg.err.toStdString();
    EXPECT_TRUE(QFileInfo::exists(dir.filePath(QStringLiteral("s.png"))));
}

TEST(Cli, CalibrateRefusesARampsFileOfAnotherTarget) {
    QTemporaryDir dir;
    const QString lab = QStringLiteral(SKINSCREEN_SOURCE_DIR "/resources/virtual-lab/");
    const QString out = dir.filePath(QStringLiteral("dev.json"));
    const CliRun r = cli({QStringLiteral("calibrate"), QStringLiteral("--primaries"), lab + QStringLiteral("primaries.txt"),
                          QStringLiteral("--ramps"), lab + QStringLiteral("skin-monk-05.txt"), QStringLiteral("-o"), out});
    EXPECT_EQ(r.code, 1);
    EXPECT_TRUE(r.err.contains(QStringLiteral("skin-monk-05.txt"))) << r.err.toStdString();
    EXPECT_FALSE(QFileInfo::exists(out));
}

TEST_P(CliSend, AtEachInkItWaitsForEnterWhileTheControllerIsStillPolled) {
    // The ink prompt blocks nothing: the session goes on polling the controller while the
    // operator takes longer than the reply timeout (3 s) to press Enter, and the job then
    // finishes instead of faulting on a "silent" controller.
    using skinscreen::testing::GrblEmulator;
    skinscreen::testing::PtyGrbl pty(200.0, board());
    ASSERT_TRUE(pty.ok());
    QTemporaryDir dir;
    const QString job = fishJob(dir, "8");
    ASSERT_FALSE(job.isEmpty());
    QProcess p;
    p.start(QStringLiteral(SKINSCREEN_CLI), {QStringLiteral("send"), job, QStringLiteral("--port"), QString::fromStdString(pty.devicePath())});
    ASSERT_TRUE(p.waitForStarted());
    QString err;
    int answered = 0;
    for (int i = 0; i < 3000 && p.state() != QProcess::NotRunning; ++i) {
        p.waitForReadyRead(50);
        err += QString::fromUtf8(p.readAllStandardError());
        if (err.count(QStringLiteral("Press Enter")) > answered) {
            const long polls = pty.with([](GrblEmulator& e) { return long(std::count(e.received().begin(), e.received().end(), '?')); });
            QThread::msleep(3600);
            // Polled all along at about 5 Hz while it waited.
            EXPECT_GE(pty.with([](GrblEmulator& e) { return long(std::count(e.received().begin(), e.received().end(), '?')); }) - polls, 10);
            p.write("\n");
            ++answered;
        }
    }
    if (p.state() != QProcess::NotRunning) ASSERT_TRUE(p.waitForFinished(60000));
    err += QString::fromUtf8(p.readAllStandardError());
    EXPECT_EQ(p.exitCode(), 0) << err.toStdString();
    EXPECT_GE(answered, 2);
    EXPECT_TRUE(err.contains(QStringLiteral("job finished"))) << err.toStdString();
    EXPECT_FALSE(err.contains(QStringLiteral("sent nothing"))) << err.toStdString();
}

// An edited job whose bed is wider than the machine profile's, or whose moves exceed the
// controller's $130, is refused before anything is sent.
TEST_P(CliSend, RefusesEditedJobsBeforeAnythingIsSent) {
    using skinscreen::testing::GrblEmulator;
    QTemporaryDir dir;
    const QString job = fishJob(dir, "12");
    ASSERT_FALSE(job.isEmpty());
    auto loaded = loadJobFile(job.toStdString());
    ASSERT_TRUE(loaded.ok());
    // 1. The job file's own profile widened to a 500 mm bed with a move to X400.
    TattooJob wide = *loaded;
    wide.profile.bedWidthMm = 500;
    wide.inks[0].gcode.insert(wide.inks[0].gcode.begin() + 4, "G0 X400");
    const QString widePath = dir.filePath(QStringLiteral("wide.job.json"));
    ASSERT_TRUE(saveJobFile(widePath.toStdString(), wide).ok());
    {
        skinscreen::testing::PtyGrbl pty(100.0, board());
        ASSERT_TRUE(pty.ok());
        const CliRun r = cli({QStringLiteral("send"), widePath, QStringLiteral("--port"), QString::fromStdString(pty.devicePath()),
                              QStringLiteral("--yes")});
        EXPECT_EQ(r.code, 1);
        EXPECT_TRUE(r.err.contains(QStringLiteral("larger bed"))) << r.err.toStdString();
        EXPECT_EQ(pty.with([](GrblEmulator& e) { return e.linesProcessed(); }), 0) << "the port was never opened";
    }
    // 2. A controller whose X travel ($130) is shorter than the job's extent, the machine
    // profile allowing it: refused after $$, before the first line of the job.
    MachineProfile big;
    big.bedWidthMm = 500;
    const QString bigProfile = dir.filePath(QStringLiteral("big.json"));
    ASSERT_TRUE(writeFileAtomically(bigProfile.toStdString(), machineProfileToJson(big)).ok());
    GrblEmulator::Options o;
    o.maxTravelMm = {300, 180, 30};
    skinscreen::testing::PtyGrbl pty(100.0, board(o));
    ASSERT_TRUE(pty.ok());
    const CliRun r = cli({QStringLiteral("send"), widePath, QStringLiteral("--port"), QString::fromStdString(pty.devicePath()),
                          QStringLiteral("--yes"), QStringLiteral("--profile"), bigProfile});
    EXPECT_EQ(r.code, 1);
    EXPECT_TRUE(r.err.contains(QStringLiteral("$130"))) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("nothing was sent"))) << r.err.toStdString();
    EXPECT_TRUE(pty.with([](GrblEmulator& e) { return e.executed().empty(); })) << "no motion at all";
}

// Issue 32: `send --estimate --json` connects, reads $$ and the position, and moves nothing: the
// bytes it wrote are the handshake (a soft reset, $$, $I) and status requests alone. On a board
// at GRBL's stock Z ($112=600, $122=50) it says the job takes longer than the profile says, by
// the same planner the studio uses, from where the board stands.
TEST_P(CliSend, TheEstimateOnTheControllerReadsItsSettingsAndMovesNothing) {
    using skinscreen::testing::GrblEmulator;
    GrblEmulator::Options o = board();
    o.settings = {{112, 600}, {122, 50}};
    skinscreen::testing::PtyGrbl pty(20.0, o);
    ASSERT_TRUE(pty.ok());
    QTemporaryDir dir;
    const QString jobPath = dir.filePath(QStringLiteral("fish.job.json"));
    const CliRun g = cli({QStringLiteral("gcode"), QStringLiteral(SKINSCREEN_SOURCE_DIR "/resources/samples/fish.svg"),
                          QStringLiteral("--width-mm"), QStringLiteral("8"), QStringLiteral("-o"), jobPath});
    ASSERT_EQ(g.code, 0) << g.err.toStdString();
    const CliRun r = cli({QStringLiteral("send"), jobPath, QStringLiteral("--port"), QString::fromStdString(pty.devicePath()),
                          QStringLiteral("--estimate"), QStringLiteral("--json")});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    const QJsonObject j = QJsonDocument::fromJson(r.out.toUtf8()).object();
    ASSERT_TRUE(j.contains(QStringLiteral("estimated_seconds"))) << r.out.toStdString();
    const double here = j.value(QStringLiteral("estimated_seconds")).toDouble(), profile = j.value(QStringLiteral("profile_estimated_seconds")).toDouble();
    EXPECT_EQ(j.value(QStringLiteral("settings")).toObject().value(QStringLiteral("$112")).toDouble(), 600);
    EXPECT_EQ(j.value(QStringLiteral("settings")).toObject().value(QStringLiteral("$122")).toDouble(), 50);
    EXPECT_EQ(j.value(QStringLiteral("rates_used")).toObject().value(QStringLiteral("z_mm_per_min")).toDouble(), 600);
    EXPECT_TRUE(j.value(QStringLiteral("differs")).toBool());
    EXPECT_GT(here, 1.2 * profile) << "the slow Z costs time at every run's ends";
    EXPECT_GT(j.value(QStringLiteral("travel_to_start_seconds")).toDouble(), 0.3);
    // The same figure as the core's, from the position it reported.
    auto job = loadJobFile(jobPath.toStdString());
    ASSERT_TRUE(job.ok());
    const QJsonArray at = j.value(QStringLiteral("position_mm")).toArray();
    ASSERT_EQ(at.size(), 3);
    const grbl::Settings stock = {{110, 3000}, {111, 3000}, {112, 600}, {120, 200}, {121, 200}, {122, 50}, {11, 0.01}};
    const grbl::ControllerEstimate e = grbl::estimateOnController(*job, stock, std::array<double, 3>{at[0].toDouble(), at[1].toDouble(), at[2].toDouble()});
    EXPECT_NEAR(here, e.controllerSeconds, 0.01);
    EXPECT_NEAR(profile, e.profileSeconds, 0.01);
    // Nothing but the handshake and status requests went to the board; nothing moved.
    std::string received = pty.with([](GrblEmulator& e) { return e.received(); });
    for (const std::string& allowed : {std::string("$$\n"), std::string("$I\n"), std::string("?"), std::string(1, '\x18')})
        for (std::size_t at2; (at2 = received.find(allowed)) != std::string::npos;) received.erase(at2, allowed.size());
    EXPECT_TRUE(received.empty()) << "unexpected bytes: " << received;
    EXPECT_TRUE(pty.with([](GrblEmulator& e) { return e.executed().empty(); }));
    // Text for people without --json; --json alone is refused.
    const CliRun text = cli({QStringLiteral("send"), jobPath, QStringLiteral("--port"), QString::fromStdString(pty.devicePath()),
                             QStringLiteral("--estimate")});
    EXPECT_EQ(text.code, 0) << text.err.toStdString();
    EXPECT_TRUE(text.out.contains(QStringLiteral("on this controller"))) << text.out.toStdString();
    EXPECT_TRUE(text.out.contains(QStringLiteral("by the machine profile"))) << text.out.toStdString();
    EXPECT_EQ(cli({QStringLiteral("send"), jobPath, QStringLiteral("--port"), QStringLiteral("/dev/null"), QStringLiteral("--json")}).code, 1);
    EXPECT_EQ(cli({QStringLiteral("send"), jobPath, QStringLiteral("--port"), QStringLiteral("/dev/null"), QStringLiteral("--estimate"),
                   QStringLiteral("--air")}).code, 1);
}

// The job log is written through line by line: a studio killed mid-job leaves a log holding every
// line it sent.
TEST_P(CliSend, TheJobLogOfAKilledSendHoldsEveryLineSent) {
    using skinscreen::testing::GrblEmulator;
    skinscreen::testing::PtyGrbl pty(50.0, board());
    ASSERT_TRUE(pty.ok());
    QTemporaryDir dir;
    const QString job = fishJob(dir, "12");
    ASSERT_FALSE(job.isEmpty());
    auto loaded = loadJobFile(job.toStdString());
    ASSERT_TRUE(loaded.ok());
    QProcess p;
    p.start(QStringLiteral(SKINSCREEN_CLI), {QStringLiteral("send"), job, QStringLiteral("--port"),
                                             QString::fromStdString(pty.devicePath()), QStringLiteral("--yes")});
    ASSERT_TRUE(p.waitForStarted());
    for (int i = 0; i < 1000 && pty.with([](GrblEmulator& e) { return e.linesProcessed(); }) < 300; ++i) QThread::msleep(10);
    ::kill(pid_t(p.processId()), SIGKILL); // no clean-up of any kind
    ASSERT_TRUE(p.waitForFinished(10000));
    const long received = pty.with([](GrblEmulator& e) { return e.linesProcessed(); });
    ASSERT_GE(received, 300);
    QFile log(job + QStringLiteral(".log"));
    ASSERT_TRUE(log.open(QIODevice::ReadOnly));
    QStringList sent;
    for (const QByteArray& l : log.readAll().split('\n')) {
        const int at = l.indexOf(" > ");
        if (at >= 0) sent << QString::fromUtf8(l.mid(at + 3));
    }
    // Every G-code line the controller received was logged before the kill.
    EXPECT_GE(sent.size(), received) << received << " lines received";
    // And they are the job's lines, in its order.
    const auto& gcode = loaded->inks.front().gcode;
    ASSERT_FALSE(sent.isEmpty());
    EXPECT_TRUE(std::find(gcode.begin(), gcode.end(), sent.last().toStdString()) != gcode.end() ||
                loaded->inks.size() > 1) << sent.last().toStdString();
}

namespace {

// A fish painted with Qt's anti-aliasing: black outline, cyan body, yellow belly, transparent.
QString paintFish(const QString& path) {
    QImage img(320, 200, QImage::Format_ARGB32);
    img.fill(Qt::transparent);
    QPainter g(&img);
    g.setRenderHint(QPainter::Antialiasing);
    QPainterPath body;
    body.addEllipse(QRectF(30, 30, 240, 140));
    g.setPen(Qt::NoPen);
    g.setBrush(QColor(0x00, 0xa8, 0xe0));
    g.drawPath(body);
    QPainterPath belly;
    belly.moveTo(60, 120);
    belly.quadTo(150, 190, 250, 120);
    belly.quadTo(150, 140, 60, 120);
    g.setBrush(QColor(0xff, 0xd5, 0x00));
    g.drawPath(belly);
    g.setPen(QPen(QColor(0x11, 0x11, 0x11), 8));
    g.setBrush(Qt::NoBrush);
    g.drawPath(body);
    g.end();
    img.save(path);
    return path;
}

} // namespace

// The artist's loop on the command line: the fish on Monk 08, its yellow flagged, replacements
// that show, one applied; bad input refused with a message and nothing written.
TEST(Cli, RecolourFlagsTheYellowOnMonk08AndAppliesAProposal) {
    QTemporaryDir dir;
    const QString fish = paintFish(dir.filePath(QStringLiteral("fish.png")));
    const QStringList base = {QStringLiteral("recolour"), fish, QStringLiteral("--substrate"), QStringLiteral("monk-08"),
                              QStringLiteral("--strategy"), QStringLiteral("adapted")};
    const CliRun r = cli(base + QStringList{QStringLiteral("--json")});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
    EXPECT_EQ(o.value(QStringLiteral("substrate")).toString(), QStringLiteral("monk-08"));
    EXPECT_EQ(o.value(QStringLiteral("skin_lab")).toArray().size(), 3);
    const QJsonArray keys = o.value(QStringLiteral("keys")).toArray();
    ASSERT_GE(keys.size(), 3);
    int yellow = -1;
    for (const QJsonValue& k : keys)
        if (k.toObject().value(QStringLiteral("design_srgb")).toString() == QStringLiteral("#ffd500")) yellow = k.toObject().value(QStringLiteral("index")).toInt();
    ASSERT_GE(yellow, 0) << r.out.toStdString();
    const QJsonObject yk = keys.at(yellow).toObject();
    EXPECT_TRUE(yk.value(QStringLiteral("problem")).toBool());
    EXPECT_TRUE(yk.value(QStringLiteral("reasons")).toArray().contains(QStringLiteral("invisible")));
    EXPECT_EQ(o.value(QStringLiteral("picked")).toInt(-1), yellow) << "the invisible key is the one to fix first";
    const QJsonArray props = o.value(QStringLiteral("proposals")).toArray();
    ASSERT_GE(props.size(), 1);
    for (const QJsonValue& v : props) {
        const QJsonObject pr = v.toObject();
        EXPECT_TRUE(pr.value(QStringLiteral("design_srgb")).toString().startsWith(QLatin1Char('#')));
        EXPECT_GE(pr.value(QStringLiteral("delta_e_skin")).toDouble(), 20.0);
        EXPECT_GE(pr.value(QStringLiteral("delta_e_old")).toDouble(), 15.0);
        const QJsonObject h = pr.value(QStringLiteral("harmony")).toObject();
        EXPECT_TRUE(h.contains(QStringLiteral("skin")));
        EXPECT_FALSE(h.contains(QString::number(yellow))) << "no harmony with itself";
        EXPECT_EQ(h.size(), keys.size()) << "the skin and every other key";
        EXPECT_GT(pr.value(QStringLiteral("score")).toDouble(), 0.0);
    }
    EXPECT_EQ(o.value(QStringLiteral("triad_fit")).toObject().value(QStringLiteral("triads")).toInt(), (keys.size() + 2) / 3);
    // --pick on the belly picks the yellow; apply proposal 0.
    const QString outPath = dir.filePath(QStringLiteral("recoloured.png"));
    const CliRun a = cli(base + QStringList{QStringLiteral("--pick"), QStringLiteral("150,140"), QStringLiteral("--apply"), QStringLiteral("0"),
                                            QStringLiteral("-o"), outPath, QStringLiteral("--json")});
    ASSERT_EQ(a.code, 0) << a.err.toStdString();
    const QJsonObject ao = QJsonDocument::fromJson(a.out.toUtf8()).object();
    EXPECT_EQ(ao.value(QStringLiteral("picked")).toInt(-1), yellow);
    const QString paint = ao.value(QStringLiteral("proposals")).toArray().at(0).toObject().value(QStringLiteral("design_srgb")).toString();
    const QImage before(fish), after(outPath);
    ASSERT_EQ(after.size(), before.size());
    int same = 0, repainted = 0;
    for (int y = 0; y < before.height(); ++y)
        for (int x = 0; x < before.width(); ++x) {
            const QRgb b = before.pixel(x, y), c = after.pixel(x, y);
            EXPECT_EQ(qAlpha(b), qAlpha(c));
            if (b == qRgba(0xff, 0xd5, 0x00, 255)) repainted += QColor(c).name() == paint;
            else if (qRed(b) < 0x30 || (qRed(b) == 0 && qGreen(b) == 0xa8)) same += b == c; // black outline, cyan body
        }
    EXPECT_GT(repainted, 1000) << "the flat yellow is painted with the proposal";
    EXPECT_GT(same, 10000);
    // Bad input: a transparent pick, a key out of range, thresholds nothing meets, a blank design.
    const CliRun t = cli(base + QStringList{QStringLiteral("--pick"), QStringLiteral("2,2")});
    EXPECT_EQ(t.code, 1);
    EXPECT_TRUE(t.err.contains(QStringLiteral("transparent"))) << t.err.toStdString();
    const CliRun k = cli(base + QStringList{QStringLiteral("--key"), QStringLiteral("99")});
    EXPECT_EQ(k.code, 1);
    EXPECT_TRUE(k.err.contains(QStringLiteral("does not exist"))) << k.err.toStdString();
    const QString never = dir.filePath(QStringLiteral("never.png"));
    const CliRun f = cli(base + QStringList{QStringLiteral("--t-skin"), QStringLiteral("90"), QStringLiteral("--apply"), QStringLiteral("0"),
                                            QStringLiteral("-o"), never});
    EXPECT_EQ(f.code, 1);
    EXPECT_TRUE(f.err.contains(QStringLiteral("--t-skin"))) << f.err.toStdString();
    EXPECT_FALSE(QFile::exists(never));
    QImage blank(16, 16, QImage::Format_ARGB32);
    blank.fill(Qt::transparent);
    blank.save(dir.filePath(QStringLiteral("blank.png")));
    const CliRun bl = cli({QStringLiteral("recolour"), dir.filePath(QStringLiteral("blank.png"))});
    EXPECT_EQ(bl.code, 1);
    EXPECT_TRUE(bl.err.contains(QStringLiteral("transparent"))) << bl.err.toStdString();
    // On the white sheet: no problem key, nothing picked.
    const CliRun w = cli({QStringLiteral("recolour"), fish, QStringLiteral("--substrate"), QStringLiteral("white-silicone"), QStringLiteral("--json")});
    ASSERT_EQ(w.code, 0) << w.err.toStdString();
    const QJsonObject wo = QJsonDocument::fromJson(w.out.toUtf8()).object();
    for (const QJsonValue& kk : wo.value(QStringLiteral("keys")).toArray())
        EXPECT_FALSE(kk.toObject().value(QStringLiteral("problem")).toBool()) << kk.toObject().value(QStringLiteral("explanation")).toString().toStdString();
    EXPECT_TRUE(wo.value(QStringLiteral("picked")).isNull());
}

// A cover-up on the command line: red over a green square, the plan against the rule of thumb,
// the JSON the issue asks for, and sizes that do not match refused.
TEST(Cli, CoverupPlansRedOverGreenAgainstTheRuleOfThumb) {
    QTemporaryDir dir;
    QImage old(60, 40, QImage::Format_ARGB32), fresh(60, 40, QImage::Format_ARGB32);
    old.fill(Qt::transparent);
    fresh.fill(QColor(0xa0, 0x4a, 0x40));
    for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 40; ++x) old.setPixelColor(x, y, QColor(0x2e, 0x8b, 0x3e));
    const QString oldPath = dir.filePath(QStringLiteral("old.png")), newPath = dir.filePath(QStringLiteral("new.png"));
    ASSERT_TRUE(old.save(oldPath));
    ASSERT_TRUE(fresh.save(newPath));
    const QString outPath = dir.filePath(QStringLiteral("result.png"));
    const CliRun r = cli({QStringLiteral("coverup"), oldPath, newPath, QStringLiteral("--substrate"), QStringLiteral("monk-02"),
                          QStringLiteral("-o"), outPath, QStringLiteral("--json")});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
    EXPECT_EQ(o.value(QStringLiteral("substrate")).toString(), QStringLiteral("monk-02"));
    EXPECT_LE(o.value(QStringLiteral("mean_delta_e")).toDouble(), o.value(QStringLiteral("naive_mean_delta_e")).toDouble());
    const QJsonArray pairs = o.value(QStringLiteral("pairs")).toArray();
    ASSERT_EQ(pairs.size(), 2) << "red over green, red over bare skin";
    int bare = 0;
    for (const QJsonValue& v : pairs) {
        const QJsonObject pr = v.toObject();
        bare += pr.value(QStringLiteral("old_srgb")).isNull();
        EXPECT_EQ(pr.value(QStringLiteral("new_srgb")).toString(), QStringLiteral("#a04a40"));
        const QJsonArray oldC = pr.value(QStringLiteral("old_concentrations")).toArray(), c = pr.value(QStringLiteral("concentrations")).toArray();
        ASSERT_EQ(c.size(), 4);
        double sum = 0;
        for (int i = 0; i < 4; ++i) {
            EXPECT_GE(c[i].toDouble(), oldC[i].toDouble() - 1e-4);
            sum += c[i].toDouble();
        }
        EXPECT_LE(sum, 1.0 + 1e-3);
        EXPECT_EQ(pr.value(QStringLiteral("predicted_lab")).toArray().size(), 3);
        EXPECT_EQ(pr.value(QStringLiteral("target_lab")).toArray().size(), 3);
        EXPECT_LE(pr.value(QStringLiteral("delta_e")).toDouble(), pr.value(QStringLiteral("naive_delta_e")).toDouble() + 0.05);
        // The same red on bare skin, beside it: over bare skin the two are one.
        ASSERT_TRUE(pr.value(QStringLiteral("bare_skin_delta_e")).isDouble());
        if (pr.value(QStringLiteral("old_srgb")).isNull())
            EXPECT_DOUBLE_EQ(pr.value(QStringLiteral("bare_skin_delta_e")).toDouble(), pr.value(QStringLiteral("delta_e")).toDouble());
        EXPECT_EQ(pr.value(QStringLiteral("worse_than_bare_skin")).toBool(),
                  pr.value(QStringLiteral("delta_e")).toDouble() - pr.value(QStringLiteral("bare_skin_delta_e")).toDouble() > 5.0);
    }
    EXPECT_EQ(bare, 1);
    EXPECT_TRUE(o.value(QStringLiteral("worse_than_bare_skin_pixels")).isDouble());
    EXPECT_TRUE(o.value(QStringLiteral("unreachable_on_bare_skin_pixels")).isDouble());
    EXPECT_EQ(QImage(outPath).size(), QSize(60, 40));
    // Sizes that do not match, without an offset.
    QImage small(30, 20, QImage::Format_ARGB32);
    small.fill(QColor(0x2e, 0x8b, 0x3e));
    ASSERT_TRUE(small.save(dir.filePath(QStringLiteral("small.png"))));
    const QString never = dir.filePath(QStringLiteral("never.png"));
    const CliRun bad = cli({QStringLiteral("coverup"), dir.filePath(QStringLiteral("small.png")), newPath, QStringLiteral("-o"), never});
    EXPECT_EQ(bad.code, 1);
    EXPECT_TRUE(bad.err.contains(QStringLiteral("offset and scale"))) << bad.err.toStdString();
    EXPECT_FALSE(QFile::exists(never));
    const CliRun placed = cli({QStringLiteral("coverup"), dir.filePath(QStringLiteral("small.png")), newPath, QStringLiteral("--offset"),
                               QStringLiteral("10,10"), QStringLiteral("--json")});
    EXPECT_EQ(placed.code, 0) << placed.err.toStdString();
}

// A cover-up of a previous job (its G-code gives the old ink), with the added-ink job and the
// heat map written; the recolour and cover-up writers give the same bytes (files and JSON) on
// German and French desktops; an old job for another device is refused and nothing is written.
TEST(Cli, CoverupOfAnOldJobWritesTheAddedInkJobTheSameOnEveryDesktop) {
    QTemporaryDir dir;
    QImage old(60, 40, QImage::Format_ARGB32), fresh(60, 40, QImage::Format_ARGB32);
    old.fill(Qt::transparent);
    fresh.fill(QColor(0xa0, 0x4a, 0x40));
    for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 30; ++x) {
            old.setPixelColor(x, y, QColor(0x2e, 0x8b, 0x3e));
            fresh.setPixelColor(x, y, QColor(0x2e, 0x8b, 0x3e)); // the green kept on the left
        }
    const QString oldPath = dir.filePath(QStringLiteral("old.png")), newPath = dir.filePath(QStringLiteral("new.png"));
    ASSERT_TRUE(old.save(oldPath));
    ASSERT_TRUE(fresh.save(newPath));
    const QString oldJob = dir.filePath(QStringLiteral("old.json"));
    const CliRun g = cli({QStringLiteral("gcode"), oldPath, QStringLiteral("--width-mm"), QStringLiteral("15"), QStringLiteral("--substrate"),
                          QStringLiteral("monk-02"), QStringLiteral("-o"), oldJob});
    ASSERT_EQ(g.code, 0) << g.err.toStdString();
    const QString fish = QStringLiteral(SKINSCREEN_SOURCE_DIR "/resources/samples/fish.svg");
    auto outputs = [&](const QString& locale) {
        const QString sub = dir.filePath(locale.isEmpty() ? QStringLiteral("C") : locale);
        QDir().mkpath(sub);
        const CliRun c = cli({QStringLiteral("coverup"), oldJob, newPath, QStringLiteral("--substrate"), QStringLiteral("monk-02"),
                              QStringLiteral("--job"), sub + QStringLiteral("/add.json"), QStringLiteral("--heatmap"),
                              sub + QStringLiteral("/heat.png"), QStringLiteral("-o"), sub + QStringLiteral("/result.png"), QStringLiteral("--json")},
                             locale);
        EXPECT_EQ(c.code, 0) << locale.toStdString() << ": " << c.err.toStdString();
        const CliRun r = cli({QStringLiteral("recolour"), fish, QStringLiteral("--substrate"), QStringLiteral("monk-08"), QStringLiteral("--apply"),
                              QStringLiteral("0"), QStringLiteral("-o"), sub + QStringLiteral("/recoloured.png"), QStringLiteral("--json")},
                             locale);
        EXPECT_EQ(r.code, 0) << locale.toStdString() << ": " << r.err.toStdString();
        QString coverJson = c.out;
        coverJson.replace(sub, QStringLiteral("DIR")); // the job's path is in the JSON
        QString recolourJson = r.out;
        recolourJson.replace(sub, QStringLiteral("DIR"));
        return std::vector<QByteArray>{fileBytes(sub + QStringLiteral("/add.json")), fileBytes(sub + QStringLiteral("/heat.png")),
                                       fileBytes(sub + QStringLiteral("/result.png")), coverJson.toUtf8(),
                                       fileBytes(sub + QStringLiteral("/recoloured.png")), recolourJson.toUtf8()};
    };
    const auto reference = outputs(QString());
    for (const QByteArray& b : reference) ASSERT_FALSE(b.isEmpty());
    const QJsonObject o = QJsonDocument::fromJson(reference[3]).object();
    EXPECT_EQ(o.value(QStringLiteral("old_kind")).toString(), QStringLiteral("job"));
    const QJsonObject job = o.value(QStringLiteral("job")).toObject();
    EXPECT_GT(job.value(QStringLiteral("inked_pixels")).toDouble(), 0);
    // The old job's green kept where the new design keeps it: no ink is added there. The pair
    // over the old green whose new colour is green again plans (almost) nothing.
    bool greenAgain = false;
    for (const QJsonValue& v : o.value(QStringLiteral("pairs")).toArray()) {
        const QJsonObject pr = v.toObject();
        if (pr.value(QStringLiteral("new_srgb")).toString() != QLatin1String("#2e8b3e") || pr.value(QStringLiteral("old_srgb")).isNull()) continue;
        greenAgain = true;
        const QJsonArray oldC = pr.value(QStringLiteral("old_concentrations")).toArray(), c = pr.value(QStringLiteral("concentrations")).toArray();
        for (int i = 0; i < 4; ++i) EXPECT_GE(c[i].toDouble(), oldC[i].toDouble() - 1e-4);
    }
    EXPECT_TRUE(greenAgain);
    const QJsonObject added = QJsonDocument::fromJson(reference[0]).object();
    EXPECT_EQ(added.value(QStringLiteral("format")).toString(), QStringLiteral("skinscreen.job"));
    EXPECT_EQ(added.value(QStringLiteral("strategy")).toString(), QStringLiteral("coverup"));
    // Built by the one function Prepare Tattoo uses (issue 30, item 3): the device named, the
    // skin, light to dark by default; --ink-order as in the studio.
    EXPECT_EQ(added.value(QStringLiteral("device")).toString().toStdString(), referenceDevice().name);
    EXPECT_EQ(added.value(QStringLiteral("substrate")).toString(), QStringLiteral("monk-02"));
    {
        const QString ordered = dir.filePath(QStringLiteral("ordered.json"));
        const CliRun o2 = cli({QStringLiteral("coverup"), oldJob, newPath, QStringLiteral("--substrate"), QStringLiteral("monk-02"),
                               QStringLiteral("--job"), ordered, QStringLiteral("--ink-order"), QStringLiteral("K,C,M,Y")});
        ASSERT_EQ(o2.code, 0) << o2.err.toStdString();
        auto ids = [](const QByteArray& job) {
            QString out;
            for (const QJsonValue& v : QJsonDocument::fromJson(job).object().value(QStringLiteral("inks")).toArray())
                out += v.toObject().value(QStringLiteral("id")).toString();
            return out;
        };
        const QString asked = ids(fileBytes(ordered)), byDefault = ids(reference[0]);
        std::printf("cover-up inks: %s by default, %s asked K,C,M,Y\n", qPrintable(byDefault), qPrintable(asked));
        ASSERT_GE(asked.size(), 2);
        QString wanted;
        for (QChar c : QStringLiteral("KCMY"))
            if (byDefault.contains(c)) wanted += c;
        EXPECT_EQ(asked, wanted) << "the inks the plan adds, in the order asked for";
        EXPECT_NE(asked, byDefault);
        const CliRun badOrder = cli({QStringLiteral("coverup"), oldJob, newPath, QStringLiteral("--job"), dir.filePath(QStringLiteral("no.json")),
                                     QStringLiteral("--ink-order"), QStringLiteral("K,Q")});
        EXPECT_EQ(badOrder.code, 1);
        EXPECT_TRUE(badOrder.err.contains(QStringLiteral("'Q'"))) << badOrder.err.toStdString();
    }
    EXPECT_DOUBLE_EQ(added.value(QStringLiteral("design")).toObject().value(QStringLiteral("width_mm")).toDouble(),
                     QJsonDocument::fromJson(fileBytes(oldJob)).object().value(QStringLiteral("design")).toObject().value(QStringLiteral("width_mm")).toDouble())
        << "an old job's size and place by default";
    EXPECT_EQ(QImage(dir.filePath(QStringLiteral("C/heat.png"))).size(), QSize(60, 40));
    for (const char* loc : skinscreen::test::kCommaLocales) {
        const auto got = outputs(QString::fromLatin1(loc));
        for (std::size_t i = 0; i < reference.size(); ++i) EXPECT_TRUE(got[i] == reference[i]) << loc << ": output " << i << " differs";
    }
    // An old job for another device: refused, nothing written.
    QJsonObject other = QJsonDocument::fromJson(fileBytes(oldJob)).object();
    other[QStringLiteral("device")] = QStringLiteral("Another ink set");
    const QString otherJob = dir.filePath(QStringLiteral("other.json"));
    {
        QFile f(otherJob);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(QJsonDocument(other).toJson());
    }
    const QString never = dir.filePath(QStringLiteral("never.json")), neverPng = dir.filePath(QStringLiteral("never.png"));
    const CliRun bad = cli({QStringLiteral("coverup"), otherJob, newPath, QStringLiteral("--job"), never, QStringLiteral("-o"), neverPng});
    EXPECT_EQ(bad.code, 1);
    EXPECT_TRUE(bad.err.contains(QStringLiteral("device"))) << bad.err.toStdString();
    EXPECT_FALSE(QFile::exists(never));
    EXPECT_FALSE(QFile::exists(neverPng));
    // An image as the old tattoo with --job needs the new design's width.
    const CliRun noWidth = cli({QStringLiteral("coverup"), oldPath, newPath, QStringLiteral("--job"), never});
    EXPECT_EQ(noWidth.code, 1);
    EXPECT_TRUE(noWidth.err.contains(QStringLiteral("--width-mm"))) << noWidth.err.toStdString();
    EXPECT_FALSE(QFile::exists(never));
}

// Before the needle, from the command line: `send --check` streams the job in GRBL's check mode
// (nothing moves), `--frame hull` traces the outline and `--air` the route, both gun off at the
// safe height; none writes a checkpoint.
TEST_P(CliSend, ChecksFramesAndAirRunsAJobWithoutTheNeedle) {
    using skinscreen::testing::GrblEmulator;
    skinscreen::testing::PtyGrbl pty(400.0, board());
    ASSERT_TRUE(pty.ok());
    QTemporaryDir dir;
    const QString job = fishJob(dir, "10");
    ASSERT_FALSE(job.isEmpty());
    const QString dev = QString::fromStdString(pty.devicePath());
    const CliRun check = cli({QStringLiteral("send"), job, QStringLiteral("--port"), dev, QStringLiteral("--check")});
    EXPECT_EQ(check.code, 0) << check.err.toStdString();
    EXPECT_TRUE(check.err.contains(QStringLiteral("0 refused"))) << check.err.toStdString();
    EXPECT_TRUE(pty.with([](GrblEmulator& e) { return e.executed().empty(); })) << "check mode moved the machine";
    EXPECT_GT(pty.with([](GrblEmulator& e) { return e.linesProcessed(); }), 100);
    for (const char* kind : {"frame", "air"}) {
        const std::size_t from = pty.with([](GrblEmulator& e) { return e.executed().size(); });
        const QStringList args = kind == std::string("frame") ? QStringList{QStringLiteral("--frame"), QStringLiteral("hull")}
                                                              : QStringList{QStringLiteral("--air")};
        const CliRun r = cli(QStringList{QStringLiteral("send"), job, QStringLiteral("--port"), dev} + args);
        EXPECT_EQ(r.code, 0) << r.err.toStdString();
        EXPECT_TRUE(r.err.contains(kind == std::string("frame") ? QStringLiteral("frame traced") : QStringLiteral("air run finished")))
            << r.err.toStdString();
        const auto pieces = pty.with([](GrblEmulator& e) { return e.executed(); });
        EXPECT_GT(pieces.size(), from + 3) << kind;
        for (std::size_t i = from; i < pieces.size(); ++i) {
            EXPECT_FALSE(pieces[i].gun) << kind;
            if (std::hypot(pieces[i].b[0] - pieces[i].a[0], pieces[i].b[1] - pieces[i].a[1]) > 1e-9)
                EXPECT_GE(std::min(pieces[i].a[2], pieces[i].b[2]), 5.0 - 1e-6) << kind;
        }
    }
    EXPECT_FALSE(QFile::exists(job + QStringLiteral(".checkpoint.json")));
    const CliRun bad = cli({QStringLiteral("send"), job, QStringLiteral("--port"), dev, QStringLiteral("--frame"), QStringLiteral("circle")});
    EXPECT_EQ(bad.code, 1);
    EXPECT_TRUE(bad.err.contains(QStringLiteral("box"))) << bad.err.toStdString();
}

// The ink lab on the command line: a fifth ink for a dark skin, its device, and that device through
// gcode and send unchanged (five passes, five ink pauses).
TEST(Cli, InkLabDesignsAFifthInkThatGoesThroughGcodeAndSend) {
    using skinscreen::testing::GrblEmulator;
    QTemporaryDir dir;
    const QString dev = dir.filePath(QStringLiteral("dev5.json")), cg = dir.filePath(QStringLiteral("ks.txt"));
    const CliRun r = cli({QStringLiteral("ink-lab"), QStringLiteral("--substrate"), QStringLiteral("monk-08"), QStringLiteral("-o"), dev,
                          QStringLiteral("--cgats"), cg, QStringLiteral("--json")});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    const QJsonObject j = QJsonDocument::fromJson(r.out.toUtf8()).object();
    for (const char* k : {"volume_before", "volume_after", "srgb_share_before", "srgb_share_after", "targets_mean_delta_e_before",
                          "targets_mean_delta_e_after", "K", "S"})
        EXPECT_TRUE(j.contains(QLatin1String(k))) << k;
    EXPECT_GT(j[QStringLiteral("volume_after")].toDouble(), j[QStringLiteral("volume_before")].toDouble());
    EXPECT_LT(j[QStringLiteral("targets_mean_delta_e_after")].toDouble(), j[QStringLiteral("targets_mean_delta_e_before")].toDouble());
    EXPECT_EQ(j[QStringLiteral("K")].toArray().size(), 36);
    for (const QJsonValue& s : j[QStringLiteral("S")].toArray()) EXPECT_LE(s.toDouble(), 0.1 + 1e-9);
    ASSERT_TRUE(QFile::exists(dev));
    ASSERT_TRUE(QFile::exists(cg));
    // The five-ink device: gcode writes five passes, send pauses five times.
    const QString job = dir.filePath(QStringLiteral("five.job.json"));
    const CliRun g = cli({QStringLiteral("gcode"), QStringLiteral(SKINSCREEN_SOURCE_DIR "/resources/samples/fish.svg"), QStringLiteral("--device"), dev,
                          QStringLiteral("--substrate"), QStringLiteral("monk-08"), QStringLiteral("--width-mm"), QStringLiteral("8"),
                          QStringLiteral("-o"), job, QStringLiteral("--json")});
    ASSERT_EQ(g.code, 0) << g.err.toStdString();
    auto loaded = loadJobFile(job.toStdString());
    ASSERT_TRUE(loaded.ok());
    ASSERT_EQ(loaded->inks.size(), 5u);
    EXPECT_TRUE(std::any_of(loaded->inks.begin(), loaded->inks.end(), [](const JobInk& i) { return i.id == "N"; }));
    skinscreen::testing::PtyGrbl pty(1000.0);
    ASSERT_TRUE(pty.ok());
    const CliRun s = cli({QStringLiteral("send"), job, QStringLiteral("--port"), QString::fromStdString(pty.devicePath()), QStringLiteral("--yes")});
    EXPECT_EQ(s.code, 0) << s.err.toStdString();
    EXPECT_EQ(s.err.count(QStringLiteral(" of 5 (")), 5) << s.err.toStdString();
    // Bad targets: a clear error naming the file and line.
    const QString bad = dir.filePath(QStringLiteral("bad.txt"));
    {
        QFile f(bad);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write("50, 10, -20\n50, ten, 0\n");
    }
    const CliRun b = cli({QStringLiteral("ink-lab"), QStringLiteral("--targets"), bad});
    EXPECT_EQ(b.code, 1);
    EXPECT_TRUE(b.err.contains(QStringLiteral("line 2"))) << b.err.toStdString();
}

// `replicate`: a skin photo made from the model (a mottled birthmark on Monk 03 with a dark crease
// along one edge, under a warm light with a white card in it) replicates, white-balanced on the
// card, within 1 dE00 outside the crease; the crease is unreachable and counted apart; the job,
// prediction and heat map are written.
TEST(Cli, ReplicateReproducesAModelSkinPhotoAndCountsTheShadowsApart) {
    QTemporaryDir dir;
    const QString photo = dir.filePath(QStringLiteral("birthmark.png"));
    {
        const Substrate& skin = *findSubstrate("monk-03");
        const Mixer mixer(referenceDevice(), skin, Colorimeter());
        const Rgb card{0.93, 0.86, 0.72};
        const Xyz cx = linearSrgbToXyz(srgbDecode(card));
        const Xyz warm{cx.X / cx.Y * 100, 100, cx.Z / cx.Y * 100};
        const int w = 120, h = 90;
        Image img = Image::filled(w, h, 0, 0, 0, 1);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const double r = std::hypot(x - 60.0, (y - 45.0) * 1.2) / 30.0, m = std::max(0.0, 1 - r * r);
                Concentrations c(4);
                c << 0.004 + 0.01 * m, 0.01 + 0.03 * m * (0.6 + 0.4 * std::sin(x * 0.4)), 0.02 + 0.05 * m, 0.005 + 0.02 * m * m;
                Lab lab = mixer.lab(c);
                if (x > w - 12) lab.L *= 0.15 + 0.03 * (w - x); // a crease in shadow
                Rgb e = srgbEncode(xyzToLinearSrgb(bradfordAdapt(labToXyz(lab, kD65WhiteSrgb), kD65WhiteSrgb, warm)));
                if (x < 8 && y < 8) e = srgbEncode(xyzToLinearSrgb(bradfordAdapt(labToXyz({92, 0, 0}, kD65WhiteSrgb), kD65WhiteSrgb, warm)));
                float* p = img.pixel(x, y);
                p[0] = float(std::clamp(e.r, 0.0, 1.0)), p[1] = float(std::clamp(e.g, 0.0, 1.0)), p[2] = float(std::clamp(e.b, 0.0, 1.0));
            }
        ASSERT_TRUE(saveImage(photo.toStdString(), img, 16).ok());
    }
    const QString out = dir.filePath(QStringLiteral("pred.png")), map = dir.filePath(QStringLiteral("map.png")), job = dir.filePath(QStringLiteral("j.json"));
    const CliRun r = cli({QStringLiteral("replicate"), photo, QStringLiteral("--substrate"), QStringLiteral("monk-03"), QStringLiteral("--white"),
                          QStringLiteral("3,3"), QStringLiteral("-o"), out, QStringLiteral("--heatmap"), map, QStringLiteral("--job"), job,
                          QStringLiteral("--width-mm"), QStringLiteral("20"), QStringLiteral("--json")});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    const QJsonObject j = QJsonDocument::fromJson(r.out.toUtf8()).object();
    std::printf("%s\n", r.out.toStdString().c_str());
    for (const char* k : {"mean_delta_e", "std_delta_e", "max_delta_e", "mean_delta_e_reachable", "unreachable_share"})
        EXPECT_TRUE(j.contains(QLatin1String(k))) << k;
    EXPECT_LT(j[QStringLiteral("mean_delta_e_reachable")].toDouble(), 1.0);
    EXPECT_GT(j[QStringLiteral("unreachable_share")].toDouble(), 0.03);
    EXPECT_LT(j[QStringLiteral("unreachable_share")].toDouble(), 0.1);
    EXPECT_GT(j[QStringLiteral("mean_delta_e")].toDouble(), j[QStringLiteral("mean_delta_e_reachable")].toDouble());
    for (const QString& f : {out, map, job}) EXPECT_TRUE(QFile::exists(f)) << f.toStdString();
    EXPECT_EQ(QImage(map).size(), QSize(120, 90));
    auto loaded = loadJobFile(job.toStdString());
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    EXPECT_EQ(loaded->substrateId, "monk-03");
    // A --job without --width-mm writes nothing.
    const CliRun bad = cli({QStringLiteral("replicate"), photo, QStringLiteral("--job"), dir.filePath(QStringLiteral("x.json"))});
    EXPECT_EQ(bad.code, 1);
    EXPECT_FALSE(QFile::exists(dir.filePath(QStringLiteral("x.json"))));
}

// `gcode --trace`: an SVG path on the fish's canvas becomes a conductive trace in its own pass,
// with its length and resistance said before anything is tattooed.
TEST(Cli, GcodeWithATraceWritesItsOwnPassAndItsResistance) {
    QTemporaryDir dir;
    const QString svg = dir.filePath(QStringLiteral("button.svg"));
    {
        QFile f(svg);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write("<svg xmlns='http://www.w3.org/2000/svg' width='640' height='400' viewBox='0 0 640 400'>"
                "<path d='M 40 360 L 600 360 L 600 60' fill='none' stroke='black' stroke-width='8'/></svg>");
    }
    const QString job = dir.filePath(QStringLiteral("t.job.json"));
    const CliRun r = cli({QStringLiteral("gcode"), QStringLiteral(SKINSCREEN_SOURCE_DIR "/resources/samples/fish.svg"), QStringLiteral("--width-mm"),
                          QStringLiteral("40"), QStringLiteral("--trace"), svg, QStringLiteral("--trace-width-mm"), QStringLiteral("0.5"),
                          QStringLiteral("--sheet-resistance"), QStringLiteral("20"), QStringLiteral("--trace-clearance-mm"), QStringLiteral("0.4"),
                          QStringLiteral("-o"), job, QStringLiteral("--json")});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    const QJsonObject t = QJsonDocument::fromJson(r.out.toUtf8()).object()[QStringLiteral("trace")].toObject();
    ASSERT_FALSE(t.isEmpty()) << r.out.toStdString();
    // The path is (560 + 300) / 640 of the 40 mm width long: 53.75 mm; the mask's own width
    // (8 / 640 × 40 = 0.5 mm) matches --trace-width-mm, so the estimate is near it.
    EXPECT_NEAR(t[QStringLiteral("length_mm")].toDouble(), 53.75, 5.0);
    EXPECT_NEAR(t[QStringLiteral("resistance_ohm")].toDouble(), 20 * t[QStringLiteral("length_mm")].toDouble() / 0.5, 1.0);
    auto loaded = loadJobFile(job.toStdString());
    ASSERT_TRUE(loaded.ok());
    EXPECT_EQ(loaded->inks.back().id, "E");
    // The wrong shape of canvas: refused, nothing written.
    const QString tall = dir.filePath(QStringLiteral("tall.svg"));
    {
        QFile f(tall);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write("<svg xmlns='http://www.w3.org/2000/svg' width='100' height='400'><path d='M 10 10 L 10 390' stroke='black' stroke-width='8'/></svg>");
    }
    const QString job2 = dir.filePath(QStringLiteral("t2.job.json"));
    const CliRun bad = cli({QStringLiteral("gcode"), QStringLiteral(SKINSCREEN_SOURCE_DIR "/resources/samples/fish.svg"), QStringLiteral("--width-mm"),
                            QStringLiteral("40"), QStringLiteral("--trace"), tall, QStringLiteral("-o"), job2});
    EXPECT_EQ(bad.code, 1);
    EXPECT_TRUE(bad.err.contains(QStringLiteral("canvas"))) << bad.err.toStdString();
    EXPECT_FALSE(QFile::exists(job2));
}

// skinscreen(1) is written from the commands' own --help at build time: every command has its
// section and every option its --help lists is in the page; groff reads it without a warning.
TEST(Cli, TheManualPageHoldsEveryCommandAndOption) {
    QFile f(QStringLiteral(SKINSCREEN_MANPAGE));
    ASSERT_TRUE(f.open(QIODevice::ReadOnly)) << SKINSCREEN_MANPAGE;
    QString page = QString::fromUtf8(f.readAll());
    EXPECT_TRUE(page.startsWith(QStringLiteral(".\\\" -*- coding: utf-8 -*-\n.TH SKINSCREEN 1")));
    page.replace(QStringLiteral("\\-"), QStringLiteral("-")).replace(QStringLiteral("\\e"), QStringLiteral("\\"));
    const CliRun usage = cli({QStringLiteral("--help")});
    const QRegularExpression cmdLine(QStringLiteral("^  ([a-z-]+) "), QRegularExpression::MultilineOption);
    int commands = 0;
    for (auto it = cmdLine.globalMatch(usage.out); it.hasNext();) {
        const QString c = it.next().captured(1);
        ++commands;
        EXPECT_TRUE(page.contains(QStringLiteral(".SS skinscreen ") + c + QLatin1Char('\n'))) << c.toStdString();
        const CliRun help = cli({c, QStringLiteral("--help")});
        const QRegularExpression opt(QStringLiteral("(--[a-z][a-z0-9-]*)"));
        for (auto o = opt.globalMatch(help.out); o.hasNext();) {
            const QString name = o.next().captured(1);
            EXPECT_TRUE(page.contains(name)) << c.toStdString() << " " << name.toStdString();
        }
    }
    EXPECT_GE(commands, 19);
    if (QFile::exists(QStringLiteral("/usr/bin/groff"))) {
        QProcess g;
        g.start(QStringLiteral("/usr/bin/groff"), {QStringLiteral("-k"), QStringLiteral("-man"), QStringLiteral("-Tutf8"), QStringLiteral("-ww"),
                                                   QStringLiteral("-z"), QStringLiteral(SKINSCREEN_MANPAGE)});
        ASSERT_TRUE(g.waitForFinished(30000));
        EXPECT_EQ(g.exitCode(), 0);
        EXPECT_TRUE(g.readAllStandardError().isEmpty()) << "groff warns about the page";
    }
}

// The lab's writers under German and French desktops: the ink lab's device and CGATS, its JSON,
// replicate's JSON and a job with a trace are byte-identical to the C locale's.
TEST(Cli, TheLabsFilesAreTheSameOnGermanAndFrenchDesktops) {
    QTemporaryDir dir;
    const QString svg = dir.filePath(QStringLiteral("trace.svg"));
    {
        QFile f(svg);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write("<svg xmlns='http://www.w3.org/2000/svg' width='640' height='400' viewBox='0 0 640 400'>"
                "<path d='M 40 370 L 600 370' fill='none' stroke='black' stroke-width='10'/></svg>");
    }
    auto outputs = [&](const QString& locale) {
        const QString tag = locale.isEmpty() ? QStringLiteral("C") : locale.left(2);
        const QString dev = dir.filePath(tag + QStringLiteral("-dev.json")), cg = dir.filePath(tag + QStringLiteral("-ks.txt")),
                      job = dir.filePath(tag + QStringLiteral("-job.json"));
        const CliRun lab = cli({QStringLiteral("ink-lab"), QStringLiteral("--substrate"), QStringLiteral("monk-08"), QStringLiteral("-o"), dev,
                                QStringLiteral("--cgats"), cg, QStringLiteral("--json")}, locale);
        EXPECT_EQ(lab.code, 0) << lab.err.toStdString();
        const CliRun rep = cli({QStringLiteral("replicate"), QStringLiteral(SKINSCREEN_SOURCE_DIR "/resources/samples/fish.svg"),
                                QStringLiteral("--json")}, locale);
        EXPECT_EQ(rep.code, 0) << rep.err.toStdString();
        const CliRun g = cli({QStringLiteral("gcode"), QStringLiteral(SKINSCREEN_SOURCE_DIR "/resources/samples/fish.svg"), QStringLiteral("--width-mm"),
                              QStringLiteral("12"), QStringLiteral("--trace"), svg, QStringLiteral("--sheet-resistance"), QStringLiteral("12.5"),
                              QStringLiteral("-o"), job}, locale);
        EXPECT_EQ(g.code, 0) << g.err.toStdString();
        return std::vector<QByteArray>{fileBytes(dev), fileBytes(cg), lab.out.toUtf8(), rep.out.toUtf8(), fileBytes(job)};
    };
    const auto reference = outputs(QString());
    for (const QByteArray& b : reference) ASSERT_FALSE(b.isEmpty());
    EXPECT_TRUE(reference[1].contains(".")) << "CGATS numbers with a decimal point";
    for (const char* loc : skinscreen::test::kCommaLocales) {
        const auto got = outputs(QString::fromLatin1(loc));
        for (std::size_t i = 0; i < reference.size(); ++i) EXPECT_TRUE(got[i] == reference[i]) << loc << ": output " << i << " differs";
    }
}

TEST(Cli, IccWritesAProfileThatLittleCmsOpensTheSameOnEveryDesktop) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("monk08.icc"));
    const CliRun r = cli({QStringLiteral("icc"), QStringLiteral("--substrate"), QStringLiteral("monk-08"),
                          QStringLiteral("--strategy"), QStringLiteral("sgck"), QStringLiteral("-o"), path,
                          QStringLiteral("--json")});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
    EXPECT_EQ(o.value(QStringLiteral("inks")).toInt(), 4);
    EXPECT_FALSE(o.value(QStringLiteral("media_white_is_bare_skin")).toBool()) << "yellow is lighter than Monk 8";
    const QByteArray bytes = fileBytes(path);
    EXPECT_EQ(o.value(QStringLiteral("bytes")).toDouble(), double(bytes.size()));
    cmsHPROFILE h = cmsOpenProfileFromMem(bytes.constData(), cmsUInt32Number(bytes.size()));
    ASSERT_NE(h, nullptr);
    EXPECT_EQ(cmsGetColorSpace(h), cmsSigCmykData);
    EXPECT_EQ(cmsGetDeviceClass(h), cmsSigOutputClass);
    char desc[256] = {};
    cmsGetProfileInfoASCII(h, cmsInfoDescription, "en", "US", desc, sizeof desc);
    EXPECT_NE(std::string(desc).find("Monk 8"), std::string::npos) << desc;
    EXPECT_NE(std::string(desc).find("sgck"), std::string::npos) << desc;
    cmsCloseProfile(h);

    // Byte-identical under German and French desktops but for the creation date (header bytes
    // 24-35) and the profile ID, the MD5 that covers the date (84-99).
    auto masked = [](QByteArray b) {
        if (b.size() > 100) {
            b.replace(24, 12, QByteArray(12, '\0'));
            b.replace(84, 16, QByteArray(16, '\0'));
        }
        return b;
    };
    for (const char* loc : skinscreen::test::kCommaLocales) {
        const QString other = dir.filePath(QStringLiteral("%1.icc").arg(QLatin1String(loc)));
        ASSERT_EQ(cli({QStringLiteral("icc"), QStringLiteral("--substrate"), QStringLiteral("monk-08"), QStringLiteral("--strategy"),
                       QStringLiteral("sgck"), QStringLiteral("-o"), other}, QLatin1String(loc)).code, 0);
        EXPECT_TRUE(masked(fileBytes(other)) == masked(bytes)) << loc;
    }

    // Bad options: a clear message, exit code 1, nothing written.
    const QString bad = dir.filePath(QStringLiteral("bad.icc"));
    for (const QStringList& args : {QStringList{QStringLiteral("--grid"), QStringLiteral("5")},
                                    QStringList{QStringLiteral("--strategy"), QStringLiteral("vivid")},
                                    QStringList{QStringLiteral("--substrate"), QStringLiteral("nobody")},
                                    QStringList{QStringLiteral("--icc-version"), QStringLiteral("3")}}) {
        const CliRun b = cli(QStringList{QStringLiteral("icc"), QStringLiteral("-o"), bad} + args);
        EXPECT_EQ(b.code, 1) << args.join(QLatin1Char(' ')).toStdString();
        EXPECT_TRUE(b.err.startsWith(QStringLiteral("skinscreen: "))) << b.err.toStdString();
        EXPECT_FALSE(QFile::exists(bad));
    }
    EXPECT_EQ(cli({QStringLiteral("icc")}).code, 1) << "-o is required";

    // Version 2.4 for ArgyllCMS (issue 31, item 14): its header says so, its tables are lut16.
    const QString v2 = dir.filePath(QStringLiteral("monk08-v2.icc"));
    const CliRun r2 = cli({QStringLiteral("icc"), QStringLiteral("--substrate"), QStringLiteral("monk-08"), QStringLiteral("--strategy"),
                           QStringLiteral("sgck"), QStringLiteral("--icc-version"), QStringLiteral("2"), QStringLiteral("-o"), v2,
                           QStringLiteral("--json")});
    ASSERT_EQ(r2.code, 0) << r2.err.toStdString();
    EXPECT_EQ(QJsonDocument::fromJson(r2.out.toUtf8()).object().value(QStringLiteral("icc_version")).toString(), QStringLiteral("2.4"));
    EXPECT_EQ(o.value(QStringLiteral("icc_version")).toString(), QStringLiteral("4.3"));
    const QByteArray v2bytes = fileBytes(v2);
    ASSERT_GT(v2bytes.size(), 132);
    EXPECT_EQ(quint8(v2bytes[8]), 0x02);
    EXPECT_EQ(quint8(v2bytes[9]), 0x40);
    EXPECT_EQ(quint8(bytes[8]), 0x04);
    cmsHPROFILE h2 = cmsOpenProfileFromMem(v2bytes.constData(), cmsUInt32Number(v2bytes.size()));
    ASSERT_NE(h2, nullptr);
    char raw[4] = {};
    EXPECT_EQ(cmsReadRawTag(h2, cmsSigAToB0Tag, raw, 4), 4u);
    EXPECT_EQ(std::string(raw, 4), "mft2");
    cmsCloseProfile(h2);
    // The version 2 writer is locale-proof too: the same bytes on German and French desktops
    // but for the creation date.
    for (const char* loc : skinscreen::test::kCommaLocales) {
        const QString other = dir.filePath(QStringLiteral("%1-v2.icc").arg(QLatin1String(loc)));
        ASSERT_EQ(cli({QStringLiteral("icc"), QStringLiteral("--substrate"), QStringLiteral("monk-08"), QStringLiteral("--strategy"),
                       QStringLiteral("sgck"), QStringLiteral("--icc-version"), QStringLiteral("2"), QStringLiteral("-o"), other},
                      QLatin1String(loc)).code, 0);
        EXPECT_TRUE(masked(fileBytes(other)) == masked(v2bytes)) << loc;
    }
}

namespace {

// Runs the CLI with fork/exec and wait4, so that the child's peak memory (ru_maxrss) is known.
struct MeasuredRun {
    int code = -1;
    std::string out;
    long maxRssKb = 0;
};
MeasuredRun runMeasured(const std::vector<std::string>& args, const std::string& outputFile) {
    MeasuredRun r;
    const pid_t pid = fork();
    if (pid == 0) {
        const int fd = ::open(outputFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        dup2(fd, 1);
        dup2(fd, 2);
        std::vector<char*> argv;
        std::string exe = SKINSCREEN_CLI;
        argv.push_back(exe.data());
        for (const std::string& a : args)
            argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        execv(exe.c_str(), argv.data());
        _exit(127);
    }
    int status = 0;
    struct rusage usage {};
    wait4(pid, &status, 0, &usage);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.maxRssKb = usage.ru_maxrss;
    r.out = fileBytes(QString::fromStdString(outputFile)).toStdString();
    return r;
}

} // namespace

// Issue 29: `skinscreen preview` of a 48 MP design (8000 × 6000) within 1.2 GB resident: the
// design is decoded a band at a time and the prediction written a band at a time (it was 1.88 GB:
// the file's channels, the design and the whole prediction with its planes at once). The time
// against oiiotool is BM_CliPreview48MPAgainstOiiotool's.
TEST(Cli, APreviewOfA48MegapixelDesignStaysWithinItsMemoryBound) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "AddressSanitizer's shadow memory is not the program's";
#endif
    QTemporaryDir dir;
    const std::string in = dir.filePath(QStringLiteral("fish-48mp.png")).toStdString();
    {
        const auto fish = skinscreen::testing::fishDesign(8000, 6000, 1);
        ASSERT_TRUE(saveImage(in, *fish, 8).ok());
    }
    const QString out = dir.filePath(QStringLiteral("preview.png"));
    const MeasuredRun r = runMeasured({"preview", in, "--substrate", "monk-05", "-o", out.toStdString(), "--json"},
                                      dir.filePath(QStringLiteral("log.txt")).toStdString());
    ASSERT_EQ(r.code, 0) << r.out;
    std::printf("skinscreen preview of 48 MP: %ld MB resident at most\n", r.maxRssKb / 1024);
    EXPECT_LT(r.maxRssKb, 1200L * 1024) << r.maxRssKb / 1024 << " MB";
    EXPECT_EQ(QImageReader(out).size(), QSize(8000, 6000));
    const QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(r.out.substr(r.out.find('{')))).object();
    EXPECT_EQ(o.value(QStringLiteral("width")).toInt(), 8000);
    EXPECT_GT(o.value(QStringLiteral("ink_pixels")).toDouble(), 1e7);
}

// The peak memory any bad file may take: 400 MB (a 3 GB claim must never be believed). Under
// AddressSanitizer the same run starts at ~500 MB (shadow memory, the 256 MB quarantine), so the
// asan preset allows 1 GB: it still catches a claim believed.
#if defined(__SANITIZE_ADDRESS__)
constexpr long kBadFileMemoryBoundKb = 1024 * 1024;
#else
constexpr long kBadFileMemoryBoundKb = 400 * 1024;
#endif

TEST(Cli, EveryBadFileIsRefusedWithItsNameAndNothingIsWritten) {
    // tests/data/bad/: truncated, wrong grids, NaN, huge claimed sizes, decompression bombs, wrong
    // encodings, a job edited out of the bed (bad-files.txt says which command reads each).
    const QString dir = data("bad");
    QFile table(dir + QStringLiteral("/bad-files.txt"));
    ASSERT_TRUE(table.open(QIODevice::ReadOnly));
    QTemporaryDir scratch;
    const std::string fish = SKINSCREEN_SOURCE_DIR "/resources/samples/fish.svg";
    int bad = 0, converted = 0;
    long worstKb = 0;
    for (const QString& line : QString::fromUtf8(table.readAll()).split(QLatin1Char('\n'))) {
        if (line.isEmpty() || line.startsWith(QLatin1Char('#')))
            continue;
        QStringList cols = line.split(QLatin1Char('\t'));
        ASSERT_EQ(cols.size(), 3) << line.toStdString();
        const bool ok = cols[0].startsWith(QStringLiteral("ok "));
        const QString name = ok ? cols[0].mid(3) : cols[0];
        const std::string in = (dir + QLatin1Char('/') + name).toStdString();
        ASSERT_TRUE(QFile::exists(QString::fromStdString(in))) << in;
        // Each case writes into a folder of its own, which must stay empty when it fails.
        const QString outDir = scratch.filePath(QStringLiteral("case%1").arg(bad + converted));
        ASSERT_TRUE(QDir().mkpath(outDir));
        const std::string out = (outDir + QStringLiteral("/result.png")).toStdString();
        std::vector<std::string> args;
        for (const QString& a : cols[1].split(QLatin1Char(' '), Qt::SkipEmptyParts)) {
            std::string s = a.toStdString();
            if (s == "{in}") s = in;
            else if (s == "{out}") s = out;
            else if (s == "{fish}") s = fish;
            args.push_back(s);
        }
        const MeasuredRun r = runMeasured(args, scratch.filePath(QStringLiteral("log%1.txt").arg(bad + converted)).toStdString());
        const std::string expected = cols[2].toStdString();
        EXPECT_LT(r.maxRssKb, kBadFileMemoryBoundKb) << name.toStdString() << ": " << r.maxRssKb / 1024 << " MB";
        worstKb = std::max(worstKb, r.maxRssKb);
        if (ok) {
            ++converted;
            EXPECT_EQ(r.code, 0) << name.toStdString() << ": " << r.out;
            EXPECT_NE(r.out.find(expected), std::string::npos) << name.toStdString() << ": " << r.out;
            continue;
        }
        ++bad;
        EXPECT_EQ(r.code, 1) << name.toStdString() << ": " << r.out;
        EXPECT_NE(r.out.find("skinscreen: "), std::string::npos) << name.toStdString() << ": " << r.out;
        EXPECT_NE(r.out.find(name.toStdString()), std::string::npos) << "the message names the file: " << r.out;
        EXPECT_NE(r.out.find(expected), std::string::npos) << name.toStdString() << " should say '" << expected << "': " << r.out;
        EXPECT_TRUE(QDir(outDir).isEmpty()) << name.toStdString() << " left a file behind";
    }
    EXPECT_GE(bad, 20);
    EXPECT_GE(converted, 3);
    std::printf("%d bad files refused, %d converted; the most memory any took: %ld MB\n", bad, converted, worstKb / 1024);
}

namespace {

/// The sample design as a PNG (QSvgRenderer at the studio's 1280 px, straight alpha), so that the
/// OCIO processor and `skinscreen preview` see the same pixels.
QString samplePng(const QTemporaryDir& dir) {
    QSvgRenderer svg(QStringLiteral(SKINSCREEN_SOURCE_DIR "/resources/samples/fish.svg"));
    QSizeF size = svg.defaultSize();
    const double scale = 1280.0 / std::max(size.width(), size.height());
    QImage img(QSize(qRound(size.width() * scale), qRound(size.height() * scale)), QImage::Format_RGBA8888);
    img.fill(Qt::transparent);
    {
        QPainter p(&img);
        p.setRenderHint(QPainter::Antialiasing);
        svg.render(&p);
    }
    const QString path = dir.filePath(QStringLiteral("fish.png"));
    img.save(path);
    return path;
}

} // namespace

TEST(Cli, OcioConfigCarriesTheStudiosPreviewToOtherTools) {
    // Issue 20: the config validates, and its 'Tattoo on monk-05' view applied with OpenColorIO
    // to the sample design agrees with `skinscreen preview` of it within 0.5 ΔE00 on average.
    QTemporaryDir dir;
    const QString cfgDir = dir.filePath(QStringLiteral("ocio"));
    const CliRun r = cli({QStringLiteral("ocio-config"), QStringLiteral("--substrate"), QStringLiteral("monk-05"),
                          QStringLiteral("-o"), cfgDir, QStringLiteral("--json")});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
    EXPECT_EQ(o.value(QStringLiteral("look")).toString(), QStringLiteral("monk-05"));
    EXPECT_EQ(o.value(QStringLiteral("views")).toArray().at(1).toString(), QStringLiteral("Tattoo on monk-05"));
    const std::string configPath = o.value(QStringLiteral("config")).toString().toStdString();
    namespace OCIO = OCIO_NAMESPACE;
    auto config = OCIO::Config::CreateFromFile(configPath.c_str());
    ASSERT_NO_THROW(config->validate());
    auto t = OCIO::DisplayViewTransform::Create();
    t->setSrc("sRGB");
    t->setDisplay("sRGB");
    t->setView("Tattoo on monk-05");
    auto cpu = config->getProcessor(t)->getDefaultCPUProcessor();

    const QString design = samplePng(dir);
    const QString predicted = dir.filePath(QStringLiteral("pred.png"));
    const CliRun pr = cli({QStringLiteral("preview"), design, QStringLiteral("--substrate"), QStringLiteral("monk-05"),
                           QStringLiteral("--bits"), QStringLiteral("16"), QStringLiteral("-o"), predicted});
    ASSERT_EQ(pr.code, 0) << pr.err.toStdString();
    auto in = loadImage(design.toStdString());
    auto want = loadImage(predicted.toStdString());
    ASSERT_TRUE(in.ok() && want.ok());
    ASSERT_EQ(in->pixelCount(), want->pixelCount());
    double sum = 0, worst = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < in->pixelCount(); ++i) {
        const float* d = in->rgba.data() + i * 4;
        if (d[3] < 1.f) continue; // the inked, opaque pixels
        float rgb[3] = {d[0], d[1], d[2]};
        cpu->applyRGB(rgb);
        const float* p = want->rgba.data() + i * 4;
        const double e = deltaE2000(srgbToLab({rgb[0], rgb[1], rgb[2]}), srgbToLab({p[0], p[1], p[2]}));
        sum += e;
        worst = std::max(worst, e);
        ++n;
    }
    ASSERT_GT(n, 10000u);
    std::printf("OCIO 'Tattoo on monk-05' vs skinscreen preview on the sample design: mean %.3f, max %.3f ΔE00 over %zu pixels\n",
                sum / n, worst, n);
    EXPECT_LT(sum / n, 0.5);

    EXPECT_EQ(cli({QStringLiteral("ocio-config"), QStringLiteral("--substrate"), QStringLiteral("no-such-skin"), QStringLiteral("-o"), cfgDir}).code, 1);
    EXPECT_EQ(cli({QStringLiteral("ocio-config")}).code, 1) << "-o DIR is needed";
}

TEST(Cli, PreviewReadsADesignThroughAnOcioInputSpace) {
    QTemporaryDir dir;
    const QString exr = dir.filePath(QStringLiteral("cg.exr"));
    {
        auto outImg = OIIO::ImageOutput::create(exr.toStdString());
        ASSERT_TRUE(outImg);
        OIIO::ImageSpec spec(32, 16, 3, OIIO::TypeDesc::HALF);
        std::vector<float> px(32 * 16 * 3);
        for (std::size_t i = 0; i < px.size(); i += 3) { px[i] = 0.4f; px[i + 1] = 0.1f; px[i + 2] = 0.05f; }
        ASSERT_TRUE(outImg->open(exr.toStdString(), spec));
        ASSERT_TRUE(outImg->write_image(OIIO::TypeDesc::FLOAT, px.data()));
        outImg->close();
    }
    const QString out = dir.filePath(QStringLiteral("p.png"));
    auto run = [&](QStringList extra) {
        QStringList args{QStringLiteral("preview"), exr, QStringLiteral("-o"), out, QStringLiteral("--json")};
        return cli(args + extra);
    };
    const CliRun automatic = run({});
    ASSERT_EQ(automatic.code, 0) << automatic.err.toStdString();
    EXPECT_EQ(QJsonDocument::fromJson(automatic.out.toUtf8()).object().value(QStringLiteral("colour_space")).toString(),
              QStringLiteral("Linear Rec.709"));
    const CliRun cg = run({QStringLiteral("--input-space"), QStringLiteral("ACEScg")});
    ASSERT_EQ(cg.code, 0) << cg.err.toStdString();
    EXPECT_EQ(QJsonDocument::fromJson(cg.out.toUtf8()).object().value(QStringLiteral("colour_space")).toString(), QStringLiteral("ACEScg"));
    const CliRun unknown = run({QStringLiteral("--input-space"), QStringLiteral("Rec.2020")});
    EXPECT_EQ(unknown.code, 1);
    EXPECT_TRUE(unknown.err.contains(QStringLiteral("ACEScg"))) << "lists the spaces there are: " << unknown.err.toStdString();
    EXPECT_EQ(run({QStringLiteral("--ocio-config"), dir.filePath(QStringLiteral("none.ocio")), QStringLiteral("--input-space"), QStringLiteral("ACEScg")}).code, 1);
    EXPECT_EQ(run({QStringLiteral("--ocio-config"), dir.filePath(QStringLiteral("none.ocio"))}).code, 1) << "a config needs a space";
    // A user config by file gives the same as the built-in one for the same space.
    const QString cfgDir = dir.filePath(QStringLiteral("cfg"));
    ASSERT_EQ(cli({QStringLiteral("ocio-config"), QStringLiteral("-o"), cfgDir, QStringLiteral("--lut-size"), QStringLiteral("9")}).code, 0);
    const CliRun viaFile = run({QStringLiteral("--ocio-config"), cfgDir + QStringLiteral("/config.ocio"), QStringLiteral("--input-space"), QStringLiteral("Linear Rec.709")});
    ASSERT_EQ(viaFile.code, 0) << viaFile.err.toStdString();
    EXPECT_NEAR(QJsonDocument::fromJson(viaFile.out.toUtf8()).object().value(QStringLiteral("mean_delta_e00")).toDouble(),
                QJsonDocument::fromJson(automatic.out.toUtf8()).object().value(QStringLiteral("mean_delta_e00")).toDouble(), 0.05);
}

TEST(Cli, TheOcioConfigIsTheSameOnGermanAndFrenchDesktops) {
    QTemporaryDir dir;
    auto write = [&](const QString& locale) {
        const QString out = dir.filePath(QStringLiteral("ocio-") + (locale.isEmpty() ? QStringLiteral("C") : locale));
        const CliRun r = cli({QStringLiteral("ocio-config"), QStringLiteral("--lut-size"), QStringLiteral("9"), QStringLiteral("-o"), out}, locale);
        EXPECT_EQ(r.code, 0) << locale.toStdString() << ": " << r.err.toStdString();
        return std::make_pair(fileBytes(out + QStringLiteral("/config.ocio")), fileBytes(out + QStringLiteral("/tattoo-on-monk-03.cube")));
    };
    const auto c = write(QStringLiteral("C"));
    ASSERT_FALSE(c.first.isEmpty());
    ASSERT_FALSE(c.second.isEmpty());
    for (const char* locale : skinscreen::test::kCommaLocales) {
        const auto l = write(QLatin1String(locale));
        EXPECT_EQ(l.first, c.first) << locale;
        EXPECT_EQ(l.second, c.second) << locale;
    }
}

// Issue 31, item 9: `skinscreen-studio --help` aborted without a display (QApplication needs
// one); --help and --version print and exit with none, in the desktop's language.
TEST(Studio, HelpAndVersionNeedNoDisplay) {
    for (const QString& lang : {QStringLiteral("C"), QStringLiteral("de_DE.UTF-8")}) {
        for (const QString& flag : {QStringLiteral("--help"), QStringLiteral("--version")}) {
            QProcess p;
            QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
            for (const char* v : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"}) env.remove(QString::fromLatin1(v));
            env.insert(QStringLiteral("LC_ALL"), lang);
            env.insert(QStringLiteral("LANG"), lang);
            // A settings file of its own: no stored language overrides LANG.
            QTemporaryDir home;
            env.insert(QStringLiteral("XDG_CONFIG_HOME"), home.path());
            p.setProcessEnvironment(env);
            p.start(QStringLiteral(SKINSCREEN_STUDIO), {flag});
            ASSERT_TRUE(p.waitForFinished(30000));
            const QString out = QString::fromUtf8(p.readAllStandardOutput()), err = QString::fromUtf8(p.readAllStandardError());
            EXPECT_EQ(p.exitStatus(), QProcess::NormalExit) << err.toStdString();
            EXPECT_EQ(p.exitCode(), 0) << err.toStdString();
            if (flag == QLatin1String("--help")) {
                EXPECT_TRUE(out.contains(QStringLiteral("--screenshot"))) << out.toStdString() << err.toStdString();
                EXPECT_TRUE(out.contains(QStringLiteral("--view-mode"))) << out.toStdString();
                EXPECT_TRUE(out.contains(QStringLiteral("skinscreen --help"))) << out.toStdString();
                if (lang.startsWith(QLatin1String("de")))
                    EXPECT_TRUE(out.contains(QStringLiteral("Optionen"))) << "Qt's own words in German: " << out.toStdString();
            } else {
                EXPECT_TRUE(out.contains(QStringLiteral("Skin-Screen Studio"))) << out.toStdString();
            }
        }
    }
}

// skinscreen tryon: the fish on a photo of Monk 08's skin under a lighting gradient, the photo
// untouched away from it, the skin from the option or picked from the photo, the same files on a
// German desktop, the client proof a PDF whose text names the skin and the size and whose pages
// hold the images; bad input refused with nothing written.
TEST(Cli, TryOnPutsThePredictionOnThePhotoAndWritesTheClientProof) {
    QTemporaryDir dir;
    const QString fish = paintFish(dir.filePath(QStringLiteral("fish.png")));
    const Substrate* monk08 = findSubstrate("monk-08");
    ASSERT_NE(monk08, nullptr);
    const Lab skin = Mixer(referenceDevice(), *monk08, Colorimeter()).substrateLab();
    const Rgb lin = srgbDecode(clampUnit(labToSrgb(skin)));
    Image photo = Image::filled(400, 300, 0, 0, 0, 1);
    for (int y = 0; y < photo.height; ++y)
        for (int x = 0; x < photo.width; ++x) {
            const double g = 0.7 + 0.5 * x / 400.0;
            float* p = photo.pixel(x, y);
            for (int c = 0; c < 3; ++c) p[c] = float(std::round(srgbEncode(std::min(1.0, (&lin.r)[c] * g)) * 255) / 255);
        }
    const QString photoPath = dir.filePath(QStringLiteral("arm.png"));
    ASSERT_TRUE(saveImage(photoPath.toStdString(), photo, 8));
    const QString corners = QStringLiteral("120.5,60,330,80,320,230,110,210");
    auto run = [&](const QString& sub, QStringList extra, const QString& locale = QString()) {
        QDir().mkpath(dir.filePath(sub));
        QStringList args{QStringLiteral("tryon"), fish, QStringLiteral("--photo"), photoPath, QStringLiteral("--corners"), corners,
                         QStringLiteral("-o"), dir.filePath(sub + QStringLiteral("/out.png")), QStringLiteral("--json")};
        return cli(args + extra, locale);
    };
    const CliRun r = run(QStringLiteral("c"), {QStringLiteral("--substrate"), QStringLiteral("monk-08"), QStringLiteral("--width-mm"),
                                               QStringLiteral("60"), QStringLiteral("--proof"), dir.filePath(QStringLiteral("c/proof.pdf")),
                                               QStringLiteral("--client"), QStringLiteral("Ana Lima")});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    const QJsonObject j = QJsonDocument::fromJson(r.out.toUtf8()).object();
    EXPECT_EQ(j.value(QStringLiteral("substrate")).toString(), QStringLiteral("monk-08"));
    const QJsonArray lab = j.value(QStringLiteral("skin_lab")).toArray();
    ASSERT_EQ(lab.size(), 3);
    EXPECT_LT(deltaE2000(Lab{lab[0].toDouble(), lab[1].toDouble(), lab[2].toDouble()}, skin), 0.05);
    const double tattooed = j.value(QStringLiteral("tattooed_pixels")).toDouble();
    EXPECT_GT(tattooed, 11000); // the fish's body is about 0.45 of a ~205 × 160 px quad
    EXPECT_LT(tattooed, 210.0 * 170.0);
    EXPECT_DOUBLE_EQ(j.value(QStringLiteral("placement")).toObject().value(QStringLiteral("corners")).toArray()[0].toArray()[0].toDouble(), 120.5);
    EXPECT_DOUBLE_EQ(j.value(QStringLiteral("placement")).toObject().value(QStringLiteral("width_mm")).toDouble(), 60);
    // Away from the design the photo's bytes; under it, darker than the skin (the fish's inks).
    auto out = loadImage(dir.filePath(QStringLiteral("c/out.png")).toStdString());
    ASSERT_TRUE(out);
    for (int y = 0; y < 300; y += 7)
        for (int x = 0; x < 400; x += 7) {
            if (x >= 108 && x <= 332 && y >= 58 && y <= 232) continue;
            for (int c = 0; c < 3; ++c)
                ASSERT_EQ(std::lround(out->pixel(x, y)[c] * 255), std::lround(photo.pixel(x, y)[c] * 255)) << x << "," << y;
        }
    const float* body = out->pixel(220, 140);
    EXPECT_LT(body[0], photo.pixel(220, 140)[0] - 0.05f);
    // The proof: a PDF whose text names the skin, the size and the client, and whose pages hold
    // the try-on, the design and the prediction.
    const QString pdf = dir.filePath(QStringLiteral("c/proof.pdf"));
    EXPECT_TRUE(fileBytes(pdf).startsWith("%PDF-"));
    QProcess text;
    text.start(QStringLiteral("pdftotext"), {QStringLiteral("-layout"), pdf, QStringLiteral("-")});
    ASSERT_TRUE(text.waitForFinished(60000)) << "pdftotext (poppler-utils) must be installed";
    const QString words = QString::fromUtf8(text.readAllStandardOutput());
    EXPECT_TRUE(words.contains(QString::fromStdString(monk08->name))) << words.toStdString();
    EXPECT_TRUE(words.contains(QStringLiteral("60 × 38 mm"))) << words.toStdString(); // 320 × 200 px at 60 mm
    EXPECT_TRUE(words.contains(QStringLiteral("Ana Lima")));
    EXPECT_TRUE(words.contains(QStringLiteral("Estimated machine time")));
    EXPECT_TRUE(words.contains(QStringLiteral("yellow"))) << "the key colours named";
    QProcess images;
    images.start(QStringLiteral("pdfimages"), {QStringLiteral("-list"), pdf});
    ASSERT_TRUE(images.waitForFinished(60000));
    const QStringList rows = QString::fromUtf8(images.readAllStandardOutput()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    int pictures = 0;
    for (const QString& row : rows.mid(2)) pictures += row.simplified().section(QLatin1Char(' '), 2, 2) == QLatin1String("image");
    EXPECT_GE(pictures, 3) << rows.join(QLatin1Char('\n')).toStdString();
    // The same files on a German desktop.
    const CliRun de = run(QStringLiteral("de"), {QStringLiteral("--substrate"), QStringLiteral("monk-08")}, QStringLiteral("de_DE.UTF-8"));
    ASSERT_EQ(de.code, 0) << de.err.toStdString();
    EXPECT_EQ(fileBytes(dir.filePath(QStringLiteral("de/out.png"))), fileBytes(dir.filePath(QStringLiteral("c/out.png"))));
    // The skin picked from the photo at a lit spot: the skin there, balanced as it is.
    const CliRun picked = run(QStringLiteral("pick"), {QStringLiteral("--skin-at"), QStringLiteral("380,20")});
    ASSERT_EQ(picked.code, 0) << picked.err.toStdString();
    const QJsonObject pj = QJsonDocument::fromJson(picked.out.toUtf8()).object();
    EXPECT_EQ(pj.value(QStringLiteral("skin_source")).toString(), QStringLiteral("photo"));
    const QJsonArray pl = pj.value(QStringLiteral("skin_lab")).toArray();
    const float* spot = photo.pixel(380, 20);
    EXPECT_LT(deltaE2000(Lab{pl[0].toDouble(), pl[1].toDouble(), pl[2].toDouble()}, srgbToLab(Rgb{spot[0], spot[1], spot[2]})), 1.5);
    // A project's try-on: its photo and placement, no --photo or --corners needed; the same
    // pixels as the options gave.
    {
        Project proj = newProject("fish.png", fish.toStdString(), fileBytes(fish).toStdString());
        proj.substrateId = "monk-08";
        ProjectTryOn t;
        t.fileName = "arm.png";
        t.bytes = fileBytes(photoPath).toStdString();
        t.sha1 = sha1Hex(t.bytes);
        t.placement.corners = {{{120.5, 60}, {330, 80}, {320, 230}, {110, 210}}};
        proj.tryOn = t;
        const QString projPath = dir.filePath(QStringLiteral("client.skinscreen"));
        ASSERT_TRUE(saveProjectFile(projPath.toStdString(), proj));
        const QString fromProject = dir.filePath(QStringLiteral("c/from-project.png"));
        const CliRun pr = cli({QStringLiteral("tryon"), projPath, QStringLiteral("-o"), fromProject, QStringLiteral("--json")});
        ASSERT_EQ(pr.code, 0) << pr.err.toStdString();
        EXPECT_EQ(QJsonDocument::fromJson(pr.out.toUtf8()).object().value(QStringLiteral("photo")).toString(), QStringLiteral("arm.png"));
        EXPECT_EQ(fileBytes(fromProject), fileBytes(dir.filePath(QStringLiteral("c/out.png"))));
    }
    // Bad input: a message, exit 1, nothing written.
    const QString none = dir.filePath(QStringLiteral("bad/out.png"));
    QDir().mkpath(dir.filePath(QStringLiteral("bad")));
    const CliRun crossed = cli({QStringLiteral("tryon"), fish, QStringLiteral("--photo"), photoPath, QStringLiteral("--corners"),
                                QStringLiteral("120,60,320,230,330,80,110,210"), QStringLiteral("-o"), none});
    EXPECT_EQ(crossed.code, 1);
    EXPECT_TRUE(crossed.err.contains(QStringLiteral("do not make a quad"))) << crossed.err.toStdString();
    const CliRun badPhoto = cli({QStringLiteral("tryon"), fish, QStringLiteral("--photo"), data("bad/truncated.png"), QStringLiteral("--corners"),
                                 corners, QStringLiteral("-o"), none});
    EXPECT_EQ(badPhoto.code, 1);
    const CliRun both = cli({QStringLiteral("tryon"), fish, QStringLiteral("--photo"), photoPath, QStringLiteral("--corners"), corners,
                             QStringLiteral("--substrate"), QStringLiteral("monk-02"), QStringLiteral("--skin-at"), QStringLiteral("1,1"),
                             QStringLiteral("-o"), none});
    EXPECT_EQ(both.code, 1);
    const CliRun noSize = cli({QStringLiteral("tryon"), fish, QStringLiteral("--photo"), photoPath, QStringLiteral("--corners"), corners,
                               QStringLiteral("--proof"), dir.filePath(QStringLiteral("bad/p.pdf")), QStringLiteral("-o"), none});
    EXPECT_EQ(noSize.code, 1);
    EXPECT_TRUE(noSize.err.contains(QStringLiteral("--width-mm"))) << noSize.err.toStdString();
    EXPECT_TRUE(QDir(dir.filePath(QStringLiteral("bad"))).entryList(QDir::Files | QDir::Hidden).isEmpty());
}

// skinscreen age: the fish after ten years on Monk 05 (the JSON the issue asks for, the inks
// fading, the outline's thin details at risk), the same files on a German desktop, and bad
// input refused with nothing written.
TEST(Cli, AgeWritesTheAgedTattooAndListsTheDetailsAtRisk) {
    QTemporaryDir dir;
    const QString fish = paintFish(dir.filePath(QStringLiteral("fish.png")));
    auto run = [&](const QString& out, QStringList extra, const QString& locale = QString()) {
        return cli(QStringList{QStringLiteral("age"), fish, QStringLiteral("--substrate"), QStringLiteral("monk-05"), QStringLiteral("--width-mm"),
                               QStringLiteral("40"), QStringLiteral("-o"), out, QStringLiteral("--json")} + extra, locale);
    };
    const QString out = dir.filePath(QStringLiteral("aged.png"));
    const CliRun r = run(out, {QStringLiteral("--years"), QStringLiteral("10"), QStringLiteral("--heatmap"), dir.filePath(QStringLiteral("heat.png"))});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    const QJsonObject j = QJsonDocument::fromJson(r.out.toUtf8()).object();
    EXPECT_EQ(j.value(QStringLiteral("years")).toDouble(), 10);
    EXPECT_NEAR(j.value(QStringLiteral("spread_sigma_mm")).toDouble(), 0.4, 1e-9);
    const QJsonArray inks = j.value(QStringLiteral("inks")).toArray();
    ASSERT_EQ(inks.size(), 4);
    for (const QJsonValue& v : inks) {
        const QJsonObject ink = v.toObject();
        if (ink.value(QStringLiteral("total_before")).toDouble() > 1)
            EXPECT_LT(ink.value(QStringLiteral("total_after")).toDouble(), ink.value(QStringLiteral("total_before")).toDouble())
                << ink.value(QStringLiteral("id")).toString().toStdString();
    }
    EXPECT_GT(j.value(QStringLiteral("mean_delta_e_vs_fresh")).toDouble(), 1.0);
    const QJsonArray risks = j.value(QStringLiteral("details_at_risk")).toArray();
    EXPECT_EQ(risks.size(), j.value(QStringLiteral("details_at_risk_count")).toInt());
    for (const QJsonValue& v : risks) {
        const QJsonObject d = v.toObject();
        EXPECT_TRUE(d.value(QStringLiteral("kind")) == QStringLiteral("line") || d.value(QStringLiteral("kind")) == QStringLiteral("gap"));
        EXPECT_EQ(d.value(QStringLiteral("box")).toArray().size(), 4);
        EXPECT_GT(d.value(QStringLiteral("width_mm")).toDouble(), 0.0);
        EXPECT_LT(d.value(QStringLiteral("width_mm")).toDouble(), 2.0) << "thin details, not the body";
    }
    auto img = loadImage(out.toStdString());
    ASSERT_TRUE(img);
    EXPECT_EQ(img->width, 320);
    EXPECT_TRUE(QFileInfo::exists(dir.filePath(QStringLiteral("heat.png"))));
    // Without fading the totals are kept; without spreading nothing is at risk.
    const CliRun kept = run(dir.filePath(QStringLiteral("kept.png")), {QStringLiteral("--years"), QStringLiteral("10"), QStringLiteral("--no-fade")});
    ASSERT_EQ(kept.code, 0) << kept.err.toStdString();
    for (const QJsonValue& v : QJsonDocument::fromJson(kept.out.toUtf8()).object().value(QStringLiteral("inks")).toArray()) {
        const double before = v.toObject().value(QStringLiteral("total_before")).toDouble();
        if (before > 1) EXPECT_NEAR(v.toObject().value(QStringLiteral("total_after")).toDouble() / before, 1.0, 0.01);
    }
    const CliRun still = run(dir.filePath(QStringLiteral("still.png")), {QStringLiteral("--years"), QStringLiteral("10"), QStringLiteral("--no-spread")});
    ASSERT_EQ(still.code, 0);
    EXPECT_EQ(QJsonDocument::fromJson(still.out.toUtf8()).object().value(QStringLiteral("details_at_risk_count")).toInt(), 0);
    // A German desktop: the same image and the same JSON.
    const QString de = dir.filePath(QStringLiteral("aged-de.png"));
    const CliRun g = run(de, {QStringLiteral("--years"), QStringLiteral("10"), QStringLiteral("--sigma10-mm"), QStringLiteral("0.4")}, QStringLiteral("de_DE.UTF-8"));
    ASSERT_EQ(g.code, 0) << g.err.toStdString();
    EXPECT_EQ(fileBytes(de), fileBytes(out));
    QJsonObject gj = QJsonDocument::fromJson(g.out.toUtf8()).object();
    gj.insert(QStringLiteral("output"), out);
    EXPECT_EQ(gj, j);
    // A skin that changes by then: named in the JSON.
    const CliRun tan = run(dir.filePath(QStringLiteral("tan.png")), {QStringLiteral("--years"), QStringLiteral("10"), QStringLiteral("--aged-substrate"), QStringLiteral("monk-07")});
    ASSERT_EQ(tan.code, 0) << tan.err.toStdString();
    EXPECT_EQ(QJsonDocument::fromJson(tan.out.toUtf8()).object().value(QStringLiteral("aged_substrate")).toString(), QStringLiteral("monk-07"));
    EXPECT_NE(fileBytes(dir.filePath(QStringLiteral("tan.png"))), fileBytes(out));
    // Fitted to a "photo" of the same tattoo healed 12 years with twice the fading and σ₁₀ 0.6.
    const QString old12 = dir.filePath(QStringLiteral("old12.png"));
    ASSERT_EQ(run(old12, {QStringLiteral("--years"), QStringLiteral("12"), QStringLiteral("--sigma10-mm"), QStringLiteral("0.6"),
                          QStringLiteral("--fade-scale"), QStringLiteral("2")}).code, 0);
    const CliRun fit = run(dir.filePath(QStringLiteral("fitted.png")), {QStringLiteral("--years"), QStringLiteral("20"), QStringLiteral("--fit-photo"), old12,
                                                                       QStringLiteral("--fit-years"), QStringLiteral("12")});
    ASSERT_EQ(fit.code, 0) << fit.err.toStdString();
    const QJsonObject fj = QJsonDocument::fromJson(fit.out.toUtf8()).object().value(QStringLiteral("fit")).toObject();
    EXPECT_NEAR(fj.value(QStringLiteral("sigma10_mm")).toDouble(), 0.6, 0.08) << fit.out.toStdString();
    EXPECT_NEAR(fj.value(QStringLiteral("fade_scale")).toDouble(), 2.0, 0.4);
    EXPECT_LT(fj.value(QStringLiteral("mean_delta_e")).toDouble(), fj.value(QStringLiteral("mean_delta_e_with_defaults")).toDouble());
    // Bad input: a message, exit 1, nothing written.
    const QString none = dir.filePath(QStringLiteral("none.png"));
    for (const QStringList& bad : {QStringList{QStringLiteral("--years"), QStringLiteral("-3")}, QStringList{QStringLiteral("--years"), QStringLiteral("abc")},
                                   QStringList{QStringLiteral("--years"), QStringLiteral("5"), QStringLiteral("--sun"), QStringLiteral("noon")},
                                   QStringList{QStringLiteral("--years"), QStringLiteral("5"), QStringLiteral("--half-life"), QStringLiteral("Z=3")},
                                   QStringList{QStringLiteral("--years"), QStringLiteral("5"), QStringLiteral("--sigma10-mm"), QStringLiteral("nan")},
                                   QStringList{QStringLiteral("--years"), QStringLiteral("5"), QStringLiteral("--fit-photo"), old12}}) {
        const CliRun b = run(none, bad);
        EXPECT_EQ(b.code, 1) << bad.join(QLatin1Char(' ')).toStdString();
        EXPECT_FALSE(b.err.isEmpty());
    }
    EXPECT_FALSE(QFileInfo::exists(none));
}

// Issue 29: moving the preview engine into core (tiles, the executor, RunControl, the band-wise
// CLI) changed none of the CLI's outputs. The digests below are of the files and JSON that main
// f18f31e (the issue's base, before the move) wrote for these very inputs; the CLI of today must
// write the same bytes: the predictions and heat maps of 8- and 16-bit designs with alpha and of an
// SVG, the soft-proof .cube and the 65³ table's, the statistics, the ICC profile (but for its
// creation date and the profile ID made from it), the OpenColorIO config and its table, the
// gamut figures and a replicated photo. A change to the model that is meant to change them updates
// the digests in the same commit, saying why: SKINSCREEN_GOLDEN_CLI=/path/to/skinscreen runs this
// test against another build (its digests are printed on a mismatch).
TEST(Cli, ThePreviewEnginesOutputsAreTheBytesTheyWereBeforeItMovedIntoCore) {
    QTemporaryDir dir;
    const QString d8 = dir.filePath(QStringLiteral("d8.png")), d16 = dir.filePath(QStringLiteral("d16.png")),
                  photo = dir.filePath(QStringLiteral("photo.png"));
    ASSERT_TRUE(saveImage(d8.toStdString(), skinscreen::testing::fishOnSteps(320, 200, 255.f, 5), 8).ok());
    ASSERT_TRUE(saveImage(d16.toStdString(), skinscreen::testing::fishOnSteps(320, 200, 65535.f, 6), 16).ok());
    {
        Image p = Image::filled(160, 120, 0, 0, 0, 1); // a skin photo's soft light, on 8-bit steps
        for (int y = 0; y < p.height; ++y)
            for (int x = 0; x < p.width; ++x) {
                float* px = p.pixel(x, y);
                px[0] = std::round(255.f * (0.80f - 0.10f * y / p.height + 0.04f * x / p.width)) / 255.f;
                px[1] = std::round(255.f * (0.58f - 0.08f * y / p.height)) / 255.f;
                px[2] = std::round(255.f * (0.46f - 0.06f * y / p.height + 0.02f * x / p.width)) / 255.f;
            }
        ASSERT_TRUE(saveImage(photo.toStdString(), p, 8).ok());
    }
    const QString cliPath = !qEnvironmentVariableIsEmpty("SKINSCREEN_GOLDEN_CLI") ? qEnvironmentVariable("SKINSCREEN_GOLDEN_CLI")
                                                                               : QStringLiteral(SKINSCREEN_CLI);
    auto run = [&](const QStringList& args) {
        QProcess p;
        p.start(cliPath, args);
        p.waitForFinished(120000);
        EXPECT_EQ(p.exitStatus(), QProcess::NormalExit);
        EXPECT_EQ(p.exitCode(), 0) << args.join(QLatin1Char(' ')).toStdString() << ": " << p.readAllStandardError().toStdString();
        return p.readAllStandardOutput();
    };
    auto f = [&](const char* name) { return dir.filePath(QLatin1String(name)); };
    // What each output is, and its bytes.
    std::vector<std::pair<std::string, QByteArray>> outputs;
    auto keep = [&](const char* name, QByteArray bytes) { // where a JSON gives a path: the temporary folder as DIR, the checkout as SRC
        bytes.replace(dir.path().toUtf8(), "DIR");
        outputs.emplace_back(name, std::move(bytes.replace(SKINSCREEN_SOURCE_DIR, "SRC")));
    };
    const QString sub = QStringLiteral("--substrate");
    keep("preview 8-bit: JSON", run({"preview", d8, sub, "monk-05", "-o", f("p8.png"), "--heatmap", f("h8.png"), "--lut", f("p8.cube"), "--json"}));
    keep("preview 8-bit: prediction", fileBytes(f("p8.png")));
    keep("preview 8-bit: heat map", fileBytes(f("h8.png")));
    keep("preview 8-bit: .cube", fileBytes(f("p8.cube")));
    keep("preview 16-bit sgck: JSON", run({"preview", d16, sub, "monk-08", "--strategy", "sgck", "--bits", "16", "-o", f("p16.png"), "--heatmap", f("h16.png"), "--json"}));
    keep("preview 16-bit sgck: prediction", fileBytes(f("p16.png")));
    keep("preview 16-bit sgck: heat map", fileBytes(f("h16.png")));
    keep("preview SVG adapted knee: JSON",
         run({"preview", QStringLiteral(SKINSCREEN_SOURCE_DIR "/resources/samples/fish.svg"), sub, "monk-03", "--strategy", "adapted", "--knee", "-o", f("psvg.png"), "--json"}));
    keep("preview SVG adapted knee: prediction", fileBytes(f("psvg.png")));
    keep("preview 65³: JSON", run({"preview", d8, sub, "cie-tcs13", "--lut-size", "65", "-o", f("p65.png"), "--lut", f("p65.cube"), "--json"}));
    keep("preview 65³: prediction", fileBytes(f("p65.png")));
    keep("preview 65³: .cube", fileBytes(f("p65.cube")));
    run({"icc", sub, "monk-06", "-o", f("a.icc")});
    QByteArray icc = fileBytes(f("a.icc"));
    ASSERT_GT(icc.size(), 100);
    icc.replace(24, 12, QByteArray(12, '\0')); // the creation date
    icc.replace(84, 16, QByteArray(16, '\0')); // the profile ID (an MD5 over the header with the date)
    keep("icc: profile", icc);
    run({"ocio-config", sub, "monk-05", "-o", f("ocio")});
    keep("ocio-config: config.ocio", fileBytes(f("ocio/config.ocio")));
    keep("ocio-config: table", fileBytes(f("ocio/tattoo-on-monk-05.cube")));
    keep("gamut: JSON", run({"gamut", "--json"}));
    keep("replicate: JSON", run({"replicate", photo, sub, "monk-05", "-o", f("rep.png"), "--heatmap", f("reph.png"), "--json"}));
    keep("replicate: prediction", fileBytes(f("rep.png")));
    keep("replicate: heat map", fileBytes(f("reph.png")));

    // SHA-256 of each, as main f18f31e wrote them.
    const std::map<std::string, std::string> before = {
        {"preview 8-bit: JSON", "e9bb2de84ab1ff8ea7d524790ca470ffdbb3b28e3065c3281463508fafc386cc"},
        {"preview 8-bit: prediction", "57bbec94630d9dfa4b80d307ed884d309a9a595a788b3f1af37bd84c4c2afbe0"},
        {"preview 8-bit: heat map", "1aee522458f9425758e97945133872077f1e0736867ab869fc8694d1f11cc342"},
        {"preview 8-bit: .cube", "b4c7419a36a3908a10d2f983ce9f9ca2321fc49802f9427474a5b1cb735fd855"},
        {"preview 16-bit sgck: JSON", "c54e7cc7f54de99befeda62a746e488e7188bc57a87fa2f881efa92735eeb7aa"},
        {"preview 16-bit sgck: prediction", "ace4a71710889c6110365cd66484e6b0d4b6db7591fc5b6dee612d1524e11c9c"},
        {"preview 16-bit sgck: heat map", "26db7eeb931bd76399bb2033b237469fa1de35571a9d0a9cff1d648da669f861"},
        {"preview SVG adapted knee: JSON", "d6088a74fcd3ecc2198a5a0b9faed72be6ec9fbbb97bc6916432200e2d68c69c"},
        {"preview SVG adapted knee: prediction", "91b127655d31be0358458079e9ef7b8562f292a9eb84984770db48dcd8209b1f"},
        {"preview 65³: JSON", "c0e6f094237b448e1f8c191ccbc5f6f9613a378bd756e9ea7ace63e2c95c8915"},
        {"preview 65³: prediction", "908c17810cc9ab42b0d31f49e463098b331cc6e417b49afb8db4263d59a382a5"},
        {"preview 65³: .cube", "3c99b64e4fbe7c4a506047c6a0b6471f06926de8712d4dc263d1955818955936"},
        {"icc: profile", "8143d0e2788013fd0d2a21b9ae42f8a1ed3fcdeae26313e1b7f6aac5d82de1b4"},
        {"ocio-config: config.ocio", "5da854b96adb264cf401e3222ecba33740d0acd832986b3a06400a169cbc777f"},
        {"ocio-config: table", "b31012d900f7b42dc15ed202dd93b44a0357b231f1cd3d51248cf73cccbe9e89"},
        {"gamut: JSON", "0ed9f7be1fc9fec495215725c839d135ffbc1436ea735a6ff33a8a84858f323f"},
        {"replicate: JSON", "ec0bc2a5273522e7aca3545c691f2b78e6bb45a6bea199a8d934fd503f4889e9"},
        {"replicate: prediction", "7ac430106632b5c2f03840156d16cf723e113adfd9dff1f86373ca4ab6be16cb"},
        {"replicate: heat map", "69237e1af04dbe006ce96997dbace541891e3914df2311337cc256fa2620358e"}
    };
    std::string table;
    for (const auto& [name, bytes] : outputs) {
        const std::string digest = QCryptographicHash::hash(bytes, QCryptographicHash::Sha256).toHex().toStdString();
        table += "        {\"" + name + "\", \"" + digest + "\"},\n";
        EXPECT_FALSE(bytes.isEmpty()) << name;
        const auto it = before.find(name);
        EXPECT_TRUE(it != before.end() && it->second == digest) << name << ": its bytes are not what they were";
    }
    if (::testing::Test::HasFailure()) std::printf("The digests of this build:\n%s", table.c_str());
}
