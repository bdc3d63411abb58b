#include <fabricationdialog.h>
#include <machinepanel.h>
#include <toolpathview.h>
#include <mainwindow.h>

#include <skinscreen/io/files.h>

#include <QFile>
#include <QLocale>
#include <QSignalSpy>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <algorithm>

using namespace skinscreen;
using namespace skinscreen::ui;

TEST(FabricationDialog, PlansTheJobOffTheGuiThreadAndShowsTheTime) {
    MainWindow main; // opens the sample design
    // The job comes from the preview's LUT grid: View ▸ High-Accuracy Preview reaches it.
    main.setLutSize(65);
    FabricationDialog* fine = main.openFabricationDialog();
    ASSERT_NE(fine, nullptr);
    EXPECT_EQ(fine->lutSize(), 65);
    fine->close();
    main.setLutSize(33);
    FabricationDialog* d = main.openFabricationDialog();
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(d->lutSize(), 33);
    d->setWidthMm(30);
    {
        const auto design = main.document()->effectiveDesign();
        const double high = 30.0 * design->height() / design->width();
        EXPECT_TRUE(d->heightText().contains(QLocale().toString(high, 'f', 1))) << "the height beside the width: " << d->heightText().toStdString();
    }
    d->setInkOrder(QStringLiteral("Y,M,C,K"));
    QSignalSpy spy(d, &FabricationDialog::prepared);
    d->prepare();
    EXPECT_TRUE(d->isPreparing());
    ASSERT_TRUE(spy.wait(120000));
    ASSERT_TRUE(spy.takeFirst().at(0).toBool()) << d->lastError().toStdString();
    ASSERT_NE(d->job(), nullptr);
    EXPECT_EQ(d->job()->inks.front().id, "Y");
    EXPECT_NEAR(d->job()->placement.widthMm, 30, 0.21);
    EXPECT_TRUE(d->summaryText().contains(QStringLiteral("Estimated time")));
    EXPECT_TRUE(d->summaryText().contains(QStringLiteral("flat surface")));
    // The prepared job is handed to the machine panel for Tattoo, named for what it tattoos
    // (issue 31, item 11: it was listed by a time stamp, and the save dialog suggested nothing).
    const QString name = jobBaseName(main.document()->displayName(), main.document()->substrateId());
    EXPECT_TRUE(name.contains(QStringLiteral("fish"))) << name.toStdString();
    EXPECT_TRUE(name.endsWith(main.document()->substrateId())) << name.toStdString();
    EXPECT_EQ(d->suggestedName(), name);
    EXPECT_TRUE(main.machinePanel()->jobText().contains(name)) << main.machinePanel()->jobText().toStdString();
    EXPECT_EQ(jobBaseName(QStringLiteral("Forearm: koi?.skinscreen"), QStringLiteral("monk-08")), QStringLiteral("Forearm-koi-monk-08"));
    EXPECT_EQ(jobBaseName(QStringLiteral("fish.svg"), QStringLiteral("monk-08")), QStringLiteral("fish-monk-08"));
    EXPECT_TRUE(main.machinePanel()->preflightText().contains(QStringLiteral("Ink order: Yellow")));
    EXPECT_TRUE(main.machinePanel()->preflightText().contains(QStringLiteral("hovering"))) << "the machine time split by what it does";
    EXPECT_TRUE(d->summaryText().contains(QStringLiteral("the needle's own time"))) << d->summaryText().toStdString();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("fish.job.json"));
    ASSERT_TRUE(d->saveJob(path));
    auto back = loadJobFile(path.toStdString());
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(back->inks.size(), d->job()->inks.size());
    // A change of settings drops the prepared job; an unknown ink is refused with a message.
    d->setInkOrder(QStringLiteral("Y,Q"));
    EXPECT_EQ(d->job(), nullptr);
    d->prepare();
    ASSERT_TRUE(spy.wait(120000));
    EXPECT_FALSE(spy.takeFirst().at(0).toBool());
    EXPECT_TRUE(d->lastError().contains(QStringLiteral("'Q'")));
    // A bad height map is refused and the flat assumption stays.
    const QString bad = dir.filePath(QStringLiteral("bad.csv"));
    ASSERT_TRUE(writeFileAtomically(bad.toStdString(), "x_mm,y_mm,z_mm\n0,0,0\n1,0,0\n"));
    QString error;
    EXPECT_FALSE(d->loadHeightMap(bad, &error));
    EXPECT_TRUE(error.contains(QStringLiteral("bad.csv")));
    // Functional-ink mode with a cartridge offset: one ink, commanded higher by the offset.
    d->setFunctionalInk(true, QStringLiteral("K"), 1.5);
    d->setCartridgeOffsets(QStringLiteral("K=0.1"));
    d->prepare();
    ASSERT_TRUE(spy.wait(120000));
    ASSERT_TRUE(spy.takeFirst().at(0).toBool()) << d->lastError().toStdString();
    ASSERT_EQ(d->job()->inks.size(), 1u);
    EXPECT_EQ(d->job()->inks[0].id, "K");
    const auto& g = d->job()->inks[0].gcode;
    // Onto the skin within the first step at 1.5 + 0.1 mm, never at the uncorrected 1.5.
    EXPECT_TRUE(std::any_of(g.begin(), g.end(), [](const std::string& l) { return l.find(" Z1.6 F1800") != std::string::npos; }));
    EXPECT_TRUE(std::none_of(g.begin(), g.end(), [](const std::string& l) { return l.find("Z1.5") != std::string::npos; }));
    d->setCartridgeOffsets(QStringLiteral("K=oops"));
    d->prepare();
    ASSERT_TRUE(spy.wait(120000));
    EXPECT_FALSE(spy.takeFirst().at(0).toBool());
    EXPECT_TRUE(d->lastError().contains(QStringLiteral("cartridge"))) << d->lastError().toStdString();
    d->setFunctionalInk(false);
    d->setCartridgeOffsets(QString());
    // Cancelling stops the preparation.
    d->setInkOrder(QString());
    d->prepare();
    d->cancel();
    ASSERT_TRUE(spy.wait(120000));
    EXPECT_FALSE(spy.takeFirst().at(0).toBool());
    d->reject();
}

// A functional trace in Prepare Tattoo: shown over the design before the job, its own pass last,
// its length and resistance in the summary and the Machine panel's pre-flight.
TEST(FabricationDialog, ATraceIsShownOverTheDesignAndItsResistanceBeforeTattooing) {
    MainWindow main;
    FabricationDialog* d = main.openFabricationDialog();
    ASSERT_NE(d, nullptr);
    QTemporaryDir dir;
    const QString svg = dir.filePath(QStringLiteral("sensor.svg"));
    {
        QFile f(svg);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write("<svg xmlns='http://www.w3.org/2000/svg' width='640' height='400' viewBox='0 0 640 400'>"
                "<path d='M 40 370 L 600 370' fill='none' stroke='black' stroke-width='10'/></svg>");
    }
    QString e;
    ASSERT_TRUE(d->loadTrace(svg, &e)) << e.toStdString();
    EXPECT_TRUE(d->hasTrace());
    const QImage overlay = d->traceOverlay();
    EXPECT_EQ(overlay.pixelColor(overlay.width() / 2, overlay.height() * 370 / 400), QColor(214, 120, 40)) << "the trace is drawn over the design";
    d->setWidthMm(32);
    d->setTraceParameters(0.5, 15, 0.3, 1.2);
    QSignalSpy spy(d, &FabricationDialog::prepared);
    d->prepare();
    ASSERT_TRUE(spy.wait(120000));
    ASSERT_TRUE(spy.takeFirst().at(0).toBool()) << d->lastError().toStdString();
    ASSERT_NE(d->job(), nullptr);
    EXPECT_EQ(d->job()->inks.back().id, "E");
    ASSERT_TRUE(d->job()->trace.has_value());
    // 560 of 640 canvas units at 32 mm: 28 mm long, 0.5 mm wide: 56 squares, 840 ohm at 15 ohm/sq.
    EXPECT_NEAR(d->job()->trace->lengthMm, 28.0, 3.0);
    EXPECT_NEAR(d->job()->trace->resistanceOhm, 15 * d->job()->trace->lengthMm / 0.5, 1e-6);
    EXPECT_TRUE(d->summaryText().contains(QStringLiteral("Trace"))) << d->summaryText().toStdString();
    EXPECT_TRUE(d->summaryText().contains(QStringLiteral("Ω"))) << d->summaryText().toStdString();
    EXPECT_TRUE(main.machinePanel()->preflightText().contains(QStringLiteral("Trace: ink E"))) << main.machinePanel()->preflightText().toStdString();
    // A canvas of another shape is refused and the trace kept.
    const QString tall = dir.filePath(QStringLiteral("tall.svg"));
    {
        QFile f(tall);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write("<svg xmlns='http://www.w3.org/2000/svg' width='100' height='400'/>");
    }
    EXPECT_FALSE(d->loadTrace(tall, &e));
    EXPECT_TRUE(e.contains(QStringLiteral("canvas"))) << e.toStdString();
    EXPECT_TRUE(d->hasTrace());
    d->close();
}

// Issue 31, item 11: Prepare Tattoo shows the job as the machine runs it (the toolpath view, one
// path per ink, a scrubber) and the liftoff maps fitted to their pane, the whole path in view (the
// one-ink map was drawn at 700 × 520 in a smaller pane and cut off the fish's tail).
TEST(FabricationDialog, TheJobIsShownAsItsToolpathAndWholeInItsPane) {
    MainWindow main;
    FabricationDialog* d = main.openFabricationDialog();
    ASSERT_NE(d, nullptr);
    d->show();
    d->setWidthMm(16);
    QSignalSpy spy(d, &FabricationDialog::prepared);
    QSignalSpy paths(d->toolpathView(), &ToolpathView::pathsReady);
    d->prepare();
    ASSERT_TRUE(spy.wait(120000));
    ASSERT_TRUE(spy.takeFirst().at(0).toBool()) << d->lastError().toStdString();
    ASSERT_TRUE(paths.count() > 0 || paths.wait(60000));
    const TattooJob& job = *d->job();
    ASSERT_EQ(d->toolpathView()->paths().size(), job.inks.size());
    for (int ink = -1; ink < int(job.inks.size()); ++ink) {
        d->setPreviewInk(ink);
        EXPECT_EQ(d->toolpathView()->ink(), ink);
        QCoreApplication::processEvents();
        const QImage img = d->liftoffMapsImage();
        const QSize pane = d->mapsSize();
        ASSERT_FALSE(img.isNull());
        EXPECT_LE(img.width(), pane.width()) << "ink " << ink << ": no horizontal scrolling";
        EXPECT_LE(img.height(), pane.height()) << "ink " << ink << ": no vertical scrolling";
        // Every stroke lies inside the picture with its margin, and the path fills it (not a
        // thumbnail): the painted extent spans most of the limiting side.
        const QRgb bg = QColor(250, 250, 248).rgb();
        int x0 = img.width(), x1 = -1, y0 = img.height(), y1 = -1;
        for (int y = 22; y < img.height(); ++y)
            for (int x = 0; x < img.width(); ++x)
                if (img.pixel(x, y) != bg) x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
        ASSERT_GE(x1, 0);
        if (ink >= 0) {
            EXPECT_GT(x0, 2) << "ink " << ink;
            EXPECT_LT(x1, img.width() - 3) << "ink " << ink << ": the tail is in view";
            EXPECT_LT(y1, img.height() - 3) << "ink " << ink;
            EXPECT_GT(std::max(double(x1 - x0) / img.width(), double(y1 - y0) / (img.height() - 24)), 0.8) << "ink " << ink;
        }
    }
    d->setPreviewInk(0);
    QCoreApplication::processEvents();
    if (const QByteArray keep = qgetenv("SKINSCREEN_KEEP_SHOT"); !keep.isEmpty()) d->grab().save(QString::fromLocal8Bit(keep));
    // A change of settings clears what no longer is the job.
    d->setWidthMm(18);
    EXPECT_TRUE(d->toolpathView()->paths().empty());
    d->close();
}

// Issue 32: with a controller connected, Prepare Tattoo also gives the job's time on its rates and
// accelerations (GRBL's stock Z here: far slower than the profile's), computed with the job on the
// pool; without one, the profile's figure alone.
TEST(FabricationDialog, TheJobsTimeOnTheConnectedControllerStandsBesideTheProfiles) {
    MainWindow main;
    FabricationDialog* d = main.openFabricationDialog();
    ASSERT_NE(d, nullptr);
    d->setWidthMm(12);
    const grbl::Settings stock = {{110, 3000}, {111, 3000}, {112, 120}, {120, 200}, {121, 200}, {122, 50}, {11, 0.01}};
    d->setControllerSettings(stock);
    QSignalSpy spy(d, &FabricationDialog::prepared);
    d->prepare();
    ASSERT_TRUE(spy.wait(120000));
    ASSERT_TRUE(spy.takeFirst().at(0).toBool()) << d->lastError().toStdString();
    const grbl::ControllerEstimate e = grbl::estimateOnController(*d->job(), stock);
    EXPECT_GT(e.controllerSeconds, 1.5 * e.profileSeconds);
    const QString s = d->summaryText();
    EXPECT_TRUE(s.contains(QStringLiteral("on the connected controller"))) << s.toStdString();
    EXPECT_TRUE(s.contains(formatDuration(e.controllerSeconds))) << s.toStdString();
    d->setControllerSettings({});
    d->prepare();
    ASSERT_TRUE(spy.wait(120000));
    EXPECT_FALSE(d->summaryText().contains(QStringLiteral("on the connected controller")));
    d->close();
}
