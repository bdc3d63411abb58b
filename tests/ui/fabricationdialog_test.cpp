#include <fabricationdialog.h>
#include <machinepanel.h>
#include <mainwindow.h>

#include <skinscreen/io/files.h>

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
    // The prepared job is handed to the machine panel for Tattoo.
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
