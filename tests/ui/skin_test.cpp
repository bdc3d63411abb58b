// The Skin panel: the swatch picker with search, pick from photo (with and without a white
// reference) and a measured spectrum, each becoming an undoable skin of the document.
#include <mainwindow.h>
#include <skinfromphotodialog.h>
#include <skinpanel.h>

#include <skinscreen/colorimetry/cie.h>
#include <skinscreen/io/cgats.h>
#include <skinscreen/km/mixing.h>

#include <QIcon>
#include <QLineEdit>
#include <QListView>
#include <QTest>
#include <QUndoStack>
#include <substratelistmodel.h>

#include <gtest/gtest.h>

using namespace skinscreen;
using namespace skinscreen::ui;

namespace {

Lab bareLab(const MainWindow& w) { return Mixer(w.device(), w.document()->substrate(), Colorimeter()).substrateLab(); }

// Skin on the left, a grey card on the right, both under a warm cast (Bradford D65 → ~4000 K).
Image castPhoto(const Rgb& skin) {
    const Xyz warm{101.0, 100.0, 64.4};
    Image img = Image::filled(60, 30, 0, 0, 0, 1);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const Rgb c = x < 40 ? skin : srgbEncode(Rgb{0.3, 0.3, 0.3});
            const Rgb out = clampUnit(srgbEncode(xyzToLinearSrgb(bradfordAdapt(linearSrgbToXyz(srgbDecode(c)), kD65WhiteSrgb, warm))));
            float* p = img.pixel(x, y);
            p[0] = float(out.r);
            p[1] = float(out.g);
            p[2] = float(out.b);
        }
    return img;
}

} // namespace

TEST(SkinPanel, SearchesTheSwatchesAndChoosesASkin) {
    MainWindow w;
    SkinPanel* panel = w.skinPanel();
    ASSERT_NE(panel, nullptr);
    const int all = panel->visibleCount();
    EXPECT_GE(all, 13);
    panel->setFilter(QStringLiteral("monk"));
    EXPECT_EQ(panel->visibleCount(), 10);
    panel->setFilter(QStringLiteral("TCS"));
    EXPECT_EQ(panel->visibleCount(), 2);
    panel->setFilter(QString());
    EXPECT_EQ(panel->visibleCount(), all);
    emit panel->skinChosen(QStringLiteral("monk-09"));
    EXPECT_EQ(w.currentSubstrateId(), QStringLiteral("monk-09"));
    EXPECT_TRUE(panel->currentName().startsWith(QStringLiteral("Monk 9")));
    w.undoStack()->undo();
    EXPECT_EQ(w.currentSubstrateId(), QStringLiteral("monk-03"));
}

TEST(SkinPanel, PickFromPhotoReproducesTheClickedColourWithAndWithoutAReference) {
    const Rgb skin{0xa0 / 255.0, 0x7e / 255.0, 0x56 / 255.0}; // Monk 6
    for (bool withReference : {false, true}) {
        MainWindow w;
        SkinFromPhotoDialog* d = w.openSkinFromPhoto();
        const Image photo = withReference ? castPhoto(skin) : Image::filled(40, 30, float(skin.r), float(skin.g), float(skin.b));
        d->setPhoto(photo);
        EXPECT_FALSE(d->result().ok()) << "nothing picked yet";
        d->pickSkin({5, 5, 10, 10});
        if (withReference) d->pickReference(PixelBox{45, 5, 10, 10});
        d->setSkinName(QStringLiteral("Ana's forearm"));
        ASSERT_TRUE(d->result().ok()) << d->result().error().message;
        d->accept();
        EXPECT_EQ(w.document()->substrate().name, "Ana's forearm");
        EXPECT_LT(deltaE2000(bareLab(w), srgbToLab(skin)), 1.0) << (withReference ? "balanced" : "plain");
        // Saved with the project, and undoable.
        const Project p = w.document()->toProject();
        ASSERT_EQ(p.userSubstrates.size(), 1u);
        EXPECT_EQ(p.substrateId, p.userSubstrates.front().id);
        w.undoStack()->undo();
        EXPECT_EQ(w.currentSubstrateId(), QStringLiteral("monk-03"));
        EXPECT_TRUE(w.document()->userSubstrates().empty());
    }
}

TEST(SkinPanel, AMeasuredSpectrumBecomesASkinShowingItsColour) {
    MainWindow w;
    const QString file = QStringLiteral(SKINSCREEN_TEST_DATA "/tcs_i1profiler.txt");
    auto m = loadSpectralMeasurements(file.toStdString());
    ASSERT_TRUE(m.ok());
    const int last = int(m->samples.size()) - 1;
    ASSERT_TRUE(w.importSkinSpectrum(file, last));
    const Lab measured = Colorimeter().lab(m->samples.back().reflectance);
    EXPECT_LT(deltaE2000(bareLab(w), measured), 0.1) << "the bare substrate reflects the measured spectrum";
    EXPECT_EQ(w.document()->userSubstrates().size(), 1u);
    EXPECT_FALSE(w.importSkinSpectrum(file, last + 1));
    EXPECT_FALSE(w.importSkinSpectrum(QStringLiteral("/nonexistent.txt")));
    EXPECT_EQ(w.document()->userSubstrates().size(), 1u);
}

// Issue 31, item 7: the arrow keys moved the highlight but not the skin; "monk 08" found
// nothing; the selection tinted the swatch.
TEST(SkinPanel, ArrowKeysChooseAsTheyMoveTheSearchReadsNamesAsWrittenAndTheSwatchKeepsItsColour) {
    MainWindow w;
    SkinPanel* panel = w.skinPanel();
    for (const char* written : {"monk 08", "Monk-8", "MONK_08", "monk-08", " monk  8 "}) {
        panel->setFilter(QString::fromLatin1(written));
        EXPECT_EQ(panel->visibleCount(), 1) << written;
    }
    panel->setFilter(QStringLiteral("monk 1"));
    EXPECT_EQ(panel->visibleCount(), 2) << "Monk 1 and Monk 10";
    EXPECT_EQ(searchKey(QStringLiteral("Monk 08 (#604134)")), QStringLiteral("monk 8 (#604134)"));
    EXPECT_EQ(searchKey(QStringLiteral("cie-tcs13")), QStringLiteral("cie tcs13"));
    EXPECT_EQ(searchKey(QStringLiteral("0.05 mm, 10")), QStringLiteral("0.05 mm, 10"));
    EXPECT_EQ(w.currentSubstrateId(), QStringLiteral("monk-03")) << "searching chose nothing";
    panel->setFilter(QStringLiteral("monk"));
    const QString before = w.currentSubstrateId();
    QListView* list = panel->list();
    for (int r = 0; r < list->model()->rowCount(); ++r)
        if (list->model()->index(r, 0).data(SubstrateListModel::IdRole).toString() == before) list->setCurrentIndex(list->model()->index(r, 0));
    ASSERT_EQ(list->currentIndex().data(SubstrateListModel::IdRole).toString(), before);
    EXPECT_EQ(w.currentSubstrateId(), before) << "showing the current skin chooses nothing";
    list->setFocus();
    QTest::keyClick(list, Qt::Key_Down);
    EXPECT_EQ(w.currentSubstrateId(), QStringLiteral("monk-04")) << "the arrow key chose the next skin";
    QTest::keyClick(list, Qt::Key_Down);
    EXPECT_EQ(w.currentSubstrateId(), QStringLiteral("monk-05"));
    w.undoStack()->undo();
    EXPECT_EQ(w.currentSubstrateId(), QStringLiteral("monk-04"));
    w.undoStack()->undo();
    EXPECT_EQ(w.currentSubstrateId(), before);
    // The swatch of the selected row is the skin's colour, not a highlight-tinted one.
    const QModelIndex current = list->currentIndex();
    const QIcon icon = current.data(Qt::DecorationRole).value<QIcon>();
    ASSERT_FALSE(icon.isNull());
    EXPECT_EQ(icon.pixmap(32, 32, QIcon::Selected).toImage().pixel(16, 16), icon.pixmap(32, 32, QIcon::Normal).toImage().pixel(16, 16));
}

// Issue 31, item 9: Ctrl+Z in the skin search undid the typing, not the last edit.
TEST(SkinPanel, UndoInTheSearchFieldUndoesTheLastEdit) {
    MainWindow w;
    w.show();
    w.activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(&w));
    ASSERT_TRUE(w.selectSubstrate(QStringLiteral("monk-07")));
    auto* search = w.skinPanel()->findChild<QLineEdit*>();
    ASSERT_NE(search, nullptr);
    search->setFocus();
    QTest::keyClicks(search, QStringLiteral("monk"));
    QTest::keyClick(search, Qt::Key_Z, Qt::ControlModifier);
    EXPECT_EQ(w.currentSubstrateId(), QStringLiteral("monk-03")) << "the skin change was undone";
    EXPECT_EQ(search->text(), QStringLiteral("monk")) << "the typing stays";
}
