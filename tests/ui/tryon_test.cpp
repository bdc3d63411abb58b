// Tools ▸ Try On…: a photo opened into the document (one undo step), the predicted fish on it,
// a corner dragged (undoable, merged while it moves), a ruler's size, the project keeps it, and
// the client proof written on the pool as a PDF that names the skin and the size.
#include <mainwindow.h>
#include <previewcontroller.h>
#include <skinfromphotodialog.h>
#include <studiodocument.h>
#include <tryonpanel.h>
#include <tryonview.h>

#include <skinscreen/colorimetry/cie.h>
#include <skinscreen/io/image.h>
#include <skinscreen/km/mixing.h>
#include <skinscreen/library/library.h>
#include <skinscreen/project/project.h>

#include <QFile>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <gtest/gtest.h>

using namespace skinscreen;
using namespace skinscreen::ui;

TEST(TryOn, TheStudioPutsThePredictedFishOnAPhotoUndoablyAndWritesTheClientProof) {
    QSettings().clear();
    MainWindow w;
    w.resize(1280, 800);
    w.show();
    ASSERT_TRUE(w.selectSubstrate(QStringLiteral("monk-08")));
    QSignalSpy done(&w, &MainWindow::previewFinished);
    for (int i = 0; i < 600 && (w.isPreviewRunning() || !w.preview()->isBaked()); ++i) done.wait(100);
    ASSERT_TRUE(w.preview()->isBaked());
    QTemporaryDir dir;
    const QString photoPath = dir.filePath(QStringLiteral("forearm.png"));
    ASSERT_TRUE(saveImage(photoPath.toStdString(), Image::filled(900, 600, 0.45f, 0.30f, 0.22f, 1.f), 8));
    TryOnPanel* d = w.openTryOn();
    ASSERT_EQ(w.openTryOn(), d) << "one panel";
    EXPECT_TRUE(w.isShowingTryOn()) << "the canvas shows the try-on";
    QUndoStack* undo = w.document()->undoStack();
    const int before = undo->count();
    ASSERT_TRUE(d->openPhoto(photoPath));
    EXPECT_EQ(undo->count(), before + 1);
    ASSERT_TRUE(w.document()->tryOn().has_value());
    EXPECT_EQ(w.document()->tryOn()->fileName, "forearm.png");
    TryOnView* view = d->view();
    for (int i = 0; i < 600 && (d->isWorking() || view->tattooedPixels() == 0); ++i) QTest::qWait(50);
    EXPECT_GT(view->tattooedPixels(), 1000u) << "the predicted design is on the photo";
    // Drag the top-left corner 40 photo pixels right and 30 down: many moves, one undo step.
    const TryOnPlacement placed = w.document()->tryOn()->placement;
    const QPoint from = view->toWidget(placed.corners[0]).toPoint();
    const QPoint to = view->toWidget({placed.corners[0].x + 40, placed.corners[0].y + 30}).toPoint();
    QTest::mousePress(view, Qt::LeftButton, {}, from);
    for (int k = 1; k <= 5; ++k) QTest::mouseMove(view, from + (to - from) * k / 5);
    QTest::mouseRelease(view, Qt::LeftButton, {}, to);
    const TryOnPlacement dragged = w.document()->tryOn()->placement;
    EXPECT_NEAR(dragged.corners[0].x, placed.corners[0].x + 40, 3.0);
    EXPECT_NEAR(dragged.corners[0].y, placed.corners[0].y + 30, 3.0);
    EXPECT_EQ(dragged.corners[2], placed.corners[2]);
    EXPECT_EQ(undo->count(), before + 2) << "the drag's moves merge into one step";
    undo->undo();
    EXPECT_EQ(w.document()->tryOn()->placement, placed);
    undo->redo();
    EXPECT_EQ(w.document()->tryOn()->placement, dragged);
    // The project keeps the photo and where the design lies on it.
    const Project p = w.document()->project();
    auto back = parseProjectJson(projectToJson(p), "t");
    ASSERT_TRUE(back);
    ASSERT_TRUE(back->tryOn.has_value());
    EXPECT_EQ(back->tryOn->placement, dragged);
    EXPECT_EQ(back->tryOn->bytes.size(), std::size_t(QFile(photoPath).size()));
    // The client proof, on the pool.
    const QString pdf = dir.filePath(QStringLiteral("proof.pdf"));
    QSignalSpy written(d, &TryOnPanel::proofWritten);
    d->exportProof(pdf);
    ASSERT_TRUE(written.wait(120000));
    EXPECT_TRUE(written.front().at(1).toString().isEmpty()) << written.front().at(1).toString().toStdString();
    QFile f(pdf);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    EXPECT_TRUE(f.read(5) == "%PDF-");
    QProcess text;
    text.start(QStringLiteral("pdftotext"), {pdf, QStringLiteral("-")});
    ASSERT_TRUE(text.waitForFinished(60000));
    const QString words = QString::fromUtf8(text.readAllStandardOutput());
    EXPECT_TRUE(words.contains(QString::fromStdString(findSubstrate("monk-08")->name))) << words.toStdString();
    EXPECT_TRUE(words.contains(QStringLiteral(" mm"))) << words.toStdString();
    // The client's skin picked from the photo, under the design: Skin ▸ Pick from Photo opens on
    // it with the skin already picked, and accepting it makes it the project's skin.
    QPushButton* pick = nullptr;
    for (QPushButton* b : d->findChildren<QPushButton*>())
        if (b->text().contains(QStringLiteral("Skin from This Photo"))) pick = b;
    ASSERT_NE(pick, nullptr);
    pick->click();
    SkinFromPhotoDialog* skinDialog = w.findChild<SkinFromPhotoDialog*>();
    ASSERT_NE(skinDialog, nullptr);
    auto picked = skinDialog->result();
    ASSERT_TRUE(picked) << picked.error().message;
    EXPECT_LT(deltaE2000(picked->pickedLab, srgbToLab(Rgb{0.45, 0.30, 0.22})), 0.5) << "the photo's skin, unbalanced";
    skinDialog->accept();
    EXPECT_LT(deltaE2000(Mixer(w.document()->device(), w.document()->substrate(), Colorimeter()).substrateLab(), picked->pickedLab), 1.0);
    // Undoing the photo takes the try-on away.
    while (undo->count() > before && undo->canUndo() && w.document()->tryOn()) undo->undo();
    EXPECT_FALSE(w.document()->tryOn().has_value());
}
