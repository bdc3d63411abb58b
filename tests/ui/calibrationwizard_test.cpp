#include <calibrationwizard.h>
#include <mainwindow.h>

#include <skinscreen/calibration/virtuallab.h>
#include <skinscreen/io/files.h>
#include <skinscreen/library/library.h>

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QLabel>
#include <QSignalSpy>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace skinscreen;
using namespace skinscreen::ui;

namespace {

bool waitForFit(CalibrationWizard& w) {
    QSignalSpy spy(&w, &CalibrationWizard::fitFinished);
    return spy.wait(120000) && spy.takeFirst().at(0).toBool();
}

} // namespace

TEST(CalibrationWizard, CalibratesTheMachineFromVirtualLabMeasurementsOffTheGuiThread) {
    MainWindow main;
    CalibrationWizard* w = main.openCalibrationWizard();
    ASSERT_NE(w, nullptr);
    EXPECT_EQ(w->mode(), CalibrationWizard::Mode::Device);
    // Target files.
    QTemporaryDir dir;
    ASSERT_TRUE(w->saveTargetFiles(dir.path()));
    EXPECT_TRUE(QFile::exists(dir.filePath(QStringLiteral("primaries-template.txt"))));
    EXPECT_TRUE(QFile::exists(dir.filePath(QStringLiteral("ramps-layout.png"))));
    // A file of the wrong target is refused with a message; the input stays empty.
    const CalibrationTarget skin = *skinTarget(referenceDevice());
    const QString wrong = dir.filePath(QStringLiteral("skin.txt"));
    ASSERT_TRUE(writeFileAtomically(wrong.toStdString(),
                                    measurementsToCgats(skin, simulateMeasurements(skin, virtualLabDevice(), *findSubstrate("monk-05"), {}), "x")));
    QString error;
    EXPECT_FALSE(w->loadMeasurements(CalibrationWizard::Input::Primaries, wrong, &error));
    EXPECT_TRUE(error.contains(QStringLiteral("skin.txt"))) << error.toStdString();
    EXPECT_FALSE(w->hasInput(CalibrationWizard::Input::Primaries));
    // Virtual-lab measurements, fitted in the background while the GUI thread keeps running.
    w->useVirtualLab();
    ASSERT_TRUE(w->hasInput(CalibrationWizard::Input::Primaries));
    w->setCurrentId(CalibrationWizard::ImportPageId);
    w->next(); // the fit page starts the fit
    EXPECT_TRUE(w->isFitting());
    ASSERT_TRUE(waitForFit(*w)) << w->lastError().toStdString();
    const auto dev = w->calibratedDevice();
    ASSERT_TRUE(dev);
    EXPECT_EQ(dev->inkCount(), 4);
    EXPECT_LT(w->reviewStats().mean, 2.5);
    EXPECT_GT(w->reviewStats().count, 60u);
    w->next();
    w->next(); // save page
    EXPECT_EQ(w->currentId(), CalibrationWizard::SavePageId);
    w->accept();
    QApplication::processEvents();
    EXPECT_EQ(main.device().name, "My machine");
}

TEST(CalibrationWizard, AddsASkinAndCancelsCleanly) {
    MainWindow main;
    CalibrationWizard* w = main.openCalibrationWizard();
    w->setMode(CalibrationWizard::Mode::Skin);
    w->useVirtualLab();
    w->startFit();
    ASSERT_TRUE(waitForFit(*w)) << w->lastError().toStdString();
    ASSERT_TRUE(w->calibratedSkin());
    EXPECT_LE(w->reviewStats().mean, 1.0);
    w->setCurrentId(CalibrationWizard::ReviewPageId);
    w->next();
    w->accept();
    QApplication::processEvents();
    EXPECT_TRUE(main.currentSubstrateId().startsWith(QStringLiteral("skin-")));
    // A cancelled fit reports so and yields nothing.
    CalibrationWizard* v = main.openCalibrationWizard();
    v->useVirtualLab();
    QSignalSpy spy(v, &CalibrationWizard::fitFinished);
    v->startFit();
    v->cancelFit();
    ASSERT_TRUE(spy.wait(60000));
    EXPECT_FALSE(spy.takeFirst().at(0).toBool());
    EXPECT_FALSE(v->calibratedDevice());
    EXPECT_TRUE(v->lastError().contains(QStringLiteral("cancel")));
    v->reject();
}
