// The studio's document: every edit undoes and redoes to the identical document (the saved
// project's bytes), projects round-trip, bad projects are refused with the open work intact, and
// an autosave survives a killed studio and is offered back.
#include <autosave.h>
#include <commands/addsubstratecommand.h>
#include <commands/setdesigncommand.h>
#include <commands/setdevicecommand.h>
#include <commands/setlutsizecommand.h>
#include <commands/setmachineprofilecommand.h>
#include <commands/setplacementcommand.h>
#include <commands/setstrategycommand.h>
#include <commands/setsubstratecommand.h>
#include <designloader.h>
#include <documentmanager.h>
#include <mainwindow.h>
#include <preferences.h>
#include <studiodocument.h>
#include <studiopool.h>
#include <studiotranslations.h>

#include <skinscreen/fabrication/job.h>
#include <skinscreen/io/files.h>
#include <skinscreen/library/library.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QProgressDialog>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <QTranslator>
#include <QMessageBox>
#include <QTimer>
#include <QElapsedTimer>

#include <gtest/gtest.h>

#include <csignal>

using namespace skinscreen;
using namespace skinscreen::ui;

namespace {

std::string bytesOf(const StudioDocument& d) { return projectToJson(d.toProject()); }

QString fish() { return QStringLiteral(SKINSCREEN_SOURCE_DIR "/resources/samples/fish.svg"); }

// Every kind of edit, as the studio makes them.
std::vector<std::function<QUndoCommand*(StudioDocument*)>> everyEdit() {
    return {
        [](StudioDocument* d) {
            QFile f(fish());
            EXPECT_TRUE(f.open(QIODevice::ReadOnly));
            const QByteArray bytes = f.readAll();
            ProjectDesign src;
            src.storage = ProjectDesign::Storage::Embedded;
            src.fileName = "fish.svg";
            src.path = fish().toStdString();
            src.bytes = bytes.toStdString();
            src.sha1 = sha1Hex(src.bytes);
            return new SetDesignCommand(d, StudioDocument::tiledDesign(*loadDesignData(bytes, QStringLiteral("fish.svg"))), src);
        },
        [](StudioDocument* d) { return new SetSubstrateCommand(d, QStringLiteral("monk-08")); },
        [](StudioDocument* d) {
            Substrate s = *findSubstrate("monk-05");
            s.id = "client-forearm";
            s.name = "Client's forearm";
            s.material.K[3] *= 1.2;
            return new AddSubstrateCommand(d, s);
        },
        [](StudioDocument* d) { return new SetStrategyCommand(d, MappingStrategy::Hpminde, QStringLiteral("HPMINDE")); },
        [](StudioDocument* d) {
            Device dev = d->device();
            dev.name = "My calibrated CMYK";
            dev.inks[0].material.K[5] *= 1.1;
            return new SetDeviceCommand(d, dev);
        },
        [](StudioDocument* d) { return new SetLutSizeCommand(d, 65); },
        [](StudioDocument* d) { return new SetPlacementCommand(d, Placement{62.5, 20, 30}); },
        [](StudioDocument* d) {
            MachineProfile p = d->machineProfile();
            p.name = "Slow gantry";
            p.tattooFeedMmPerMin = 180;
            return new SetMachineProfileCommand(d, p);
        },
    };
}

} // namespace

TEST(StudioDocument, EveryEditUndoesAndRedoesToTheIdenticalDocument) {
    StudioDocument doc;
    std::vector<std::string> states{bytesOf(doc)};
    for (const auto& edit : everyEdit()) {
        doc.undoStack()->push(edit(&doc));
        states.push_back(bytesOf(doc));
        EXPECT_NE(states.back(), states[states.size() - 2]) << "an edit that changes nothing: " << doc.undoStack()->text(doc.undoStack()->index() - 1).toStdString();
        EXPECT_TRUE(doc.isModified());
    }
    for (std::size_t i = states.size() - 1; i > 0; --i) {
        doc.undoStack()->undo();
        EXPECT_EQ(bytesOf(doc), states[i - 1]) << "undo of edit " << i;
    }
    EXPECT_FALSE(doc.isModified());
    for (std::size_t i = 1; i < states.size(); ++i) {
        doc.undoStack()->redo();
        EXPECT_EQ(bytesOf(doc), states[i]) << "redo of edit " << i;
    }
}

TEST(StudioDocument, PlacementDragsMergeIntoOneUndoStep) {
    StudioDocument doc;
    const std::string before = bytesOf(doc);
    for (double w = 51; w <= 60; w += 1)
        doc.undoStack()->push(new SetPlacementCommand(&doc, Placement{w, 10, 10}));
    EXPECT_EQ(doc.undoStack()->count(), 1);
    EXPECT_DOUBLE_EQ(doc.placement().widthMm, 60);
    doc.undoStack()->undo();
    EXPECT_EQ(bytesOf(doc), before);
    // Dragged back to where it started: nothing to undo.
    doc.undoStack()->push(new SetPlacementCommand(&doc, Placement{70, 10, 10}));
    doc.undoStack()->push(new SetPlacementCommand(&doc, Placement{50, 10, 10}));
    EXPECT_EQ(doc.undoStack()->count(), 0);
}

TEST(StudioDocument, SaveOpenRoundTripAndTheTitleShowsTheUnsavedMark) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("fish.skinscreen"));
    std::string saved;
    {
        MainWindow w;
        ASSERT_TRUE(w.openDesign(fish()));
        ASSERT_TRUE(w.selectSubstrate(QStringLiteral("monk-06")));
        w.selectStrategy(MappingStrategy::Sgck);
        EXPECT_TRUE(w.isWindowModified());
        EXPECT_TRUE(w.windowTitle().startsWith(QStringLiteral("fish.svg[*]")));
        ASSERT_TRUE(w.saveProjectAs(path));
        EXPECT_FALSE(w.isWindowModified());
        EXPECT_TRUE(w.windowTitle().startsWith(QStringLiteral("fish.skinscreen[*]"))) << w.windowTitle().toStdString();
        EXPECT_TRUE(w.recentFiles().contains(QFileInfo(path).absoluteFilePath()));
        saved = bytesOf(*w.document());
        w.selectStrategy(MappingStrategy::Direct);
        EXPECT_TRUE(w.isWindowModified());
        w.undoStack()->undo(); // back at the saved state
        EXPECT_FALSE(w.isWindowModified());
    }
    auto text = readTextFile(path.toStdString());
    ASSERT_TRUE(text.ok());
    EXPECT_EQ(*text, saved);
    MainWindow w2;
    ASSERT_TRUE(w2.openFile(path));
    EXPECT_EQ(bytesOf(*w2.document()), saved);
    EXPECT_EQ(w2.currentSubstrateId(), QStringLiteral("monk-06"));
    EXPECT_EQ(w2.currentStrategy(), MappingStrategy::Sgck);
    EXPECT_EQ(w2.document()->design()->width(), loadDesign(fish())->width);
    EXPECT_FALSE(w2.document()->isModified());
    EXPECT_EQ(w2.undoStack()->count(), 0);
}

TEST(StudioDocument, CorruptTruncatedAndFutureProjectsAreRefusedAndTheOpenWorkStays) {
    QTemporaryDir dir;
    MainWindow w;
    ASSERT_TRUE(w.openDesign(fish()));
    ASSERT_TRUE(w.selectSubstrate(QStringLiteral("monk-07")));
    w.setPromptAnswer([](const QString&) { return QMessageBox::Discard; }); // would discard, if it got that far
    const std::string before = bytesOf(*w.document());
    const int undoCount = w.undoStack()->count();
    const std::string good = projectToJson(w.document()->toProject());
    std::string future = good;
    future.replace(future.rfind("\n \"version\": 1"), 14, "\n \"version\": 2");
    const std::vector<std::pair<const char*, std::string>> bad = {
        {"truncated.skinscreen", good.substr(0, good.size() * 2 / 3)},
        {"corrupt.skinscreen", "{\"format\": \"skinscreen.project\", \"version\": 1, \"design\": 12}"},
        {"future.skinscreen", future},
        {"empty.skinscreen", ""},
    };
    for (const auto& [name, text] : bad) {
        const QString path = dir.filePath(QLatin1String(name));
        ASSERT_TRUE(writeFileAtomically(path.toStdString(), text).ok());
        EXPECT_FALSE(w.openFile(path)) << name;
        EXPECT_EQ(bytesOf(*w.document()), before) << name;
        EXPECT_EQ(w.undoStack()->count(), undoCount) << name;
        EXPECT_TRUE(w.document()->isModified()) << name;
    }
    EXPECT_FALSE(w.openFile(dir.filePath(QStringLiteral("missing.skinscreen"))));
    EXPECT_EQ(bytesOf(*w.document()), before);
}

TEST(StudioDocument, OpeningAnotherProjectAsksBeforeDiscardingChanges) {
    QTemporaryDir dir;
    const QString other = dir.filePath(QStringLiteral("other.skinscreen"));
    {
        StudioDocument d;
        d.setSubstrateId(QStringLiteral("monk-09"));
        ASSERT_TRUE(d.saveAs(other).ok());
    }
    MainWindow w;
    ASSERT_TRUE(w.selectSubstrate(QStringLiteral("monk-02")));
    QStringList asked;
    w.setPromptAnswer([&](const QString& q) { asked << q; return QMessageBox::Cancel; });
    EXPECT_FALSE(w.openFile(other));
    EXPECT_EQ(asked.size(), 1);
    EXPECT_EQ(w.currentSubstrateId(), QStringLiteral("monk-02"));
    w.setPromptAnswer([&](const QString& q) { asked << q; return QMessageBox::Discard; });
    EXPECT_TRUE(w.openFile(other));
    EXPECT_EQ(asked.size(), 2);
    EXPECT_EQ(w.currentSubstrateId(), QStringLiteral("monk-09"));
    // Closing with changes asks too; Cancel keeps the window open.
    ASSERT_TRUE(w.selectSubstrate(QStringLiteral("monk-01")));
    w.setPromptAnswer([&](const QString& q) { asked << q; return QMessageBox::Cancel; });
    w.show();
    EXPECT_FALSE(w.close());
    EXPECT_EQ(asked.size(), 3);
    w.setPromptAnswer([&](const QString&) { return QMessageBox::Discard; });
    EXPECT_TRUE(w.close());
}

// The child half of the crash test: edits, autosaves, says so, and waits to be killed.
TEST(StudioDocumentCrashChild, EditsAutosavesAndWaits) {
    const QByteArray expectedPath = qgetenv("SKINSCREEN_CRASH_CHILD");
    if (expectedPath.isEmpty()) GTEST_SKIP() << "run by StudioDocument.AnAutosaveSurvivesAKilledStudio";
    MainWindow w;
    ASSERT_TRUE(w.openDesign(fish()));
    ASSERT_TRUE(w.selectSubstrate(QStringLiteral("monk-08")));
    w.selectStrategy(MappingStrategy::Hpminde);
    w.document()->undoStack()->push(new SetPlacementCommand(w.document(), Placement{44, 12, 14}));
    ASSERT_TRUE(w.autosave()->saveNow());
    ASSERT_TRUE(writeFileAtomically(expectedPath.toStdString(), bytesOf(*w.document())).ok());
    std::printf("AUTOSAVED\n");
    std::fflush(stdout);
    for (;;) QTest::qWait(1000); // killed here
}

TEST(StudioDocument, AnAutosaveSurvivesAKilledStudioAndIsOfferedBack) {
    QTemporaryDir data;
    const QString expected = data.filePath(QStringLiteral("expected.json"));
    QProcess child;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("XDG_DATA_HOME"), data.path());
    env.insert(QStringLiteral("SKINSCREEN_CRASH_CHILD"), expected);
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    child.setProcessEnvironment(env);
    child.start(QCoreApplication::applicationFilePath(), {QStringLiteral("--gtest_filter=StudioDocumentCrashChild.*")});
    ASSERT_TRUE(child.waitForStarted());
    QByteArray out;
    for (int i = 0; i < 600 && !out.contains("AUTOSAVED"); ++i) {
        child.waitForReadyRead(100);
        out += child.readAllStandardOutput();
    }
    ASSERT_TRUE(out.contains("AUTOSAVED")) << out.toStdString() << child.readAllStandardError().toStdString();
    ::kill(pid_t(child.processId()), SIGKILL); // a crash: no clean-up of any kind
    ASSERT_TRUE(child.waitForFinished(10000));
    EXPECT_EQ(child.exitStatus(), QProcess::CrashExit);

    const QString folder = data.filePath(QStringLiteral("Skin-Screen-Tests/ui_tests/autosave"));
    const auto pending = Autosave::pendingRecoveries(folder);
    ASSERT_EQ(pending.size(), 1) << folder.toStdString();
    EXPECT_EQ(pending.front().designName, QStringLiteral("fish.svg"));
    MainWindow w;
    QStringList asked;
    w.setPromptAnswer([&](const QString& q) { asked << q; return QMessageBox::Yes; });
    ASSERT_TRUE(w.offerRecovery(folder));
    EXPECT_EQ(asked.size(), 1);
    EXPECT_TRUE(asked.front().contains(QStringLiteral("fish.svg")));
    auto want = readTextFile(expected.toStdString());
    ASSERT_TRUE(want.ok());
    EXPECT_EQ(bytesOf(*w.document()), *want) << "the recovered document is the one that was autosaved";
    EXPECT_TRUE(w.document()->isModified()) << "recovered work is unsaved";
    EXPECT_EQ(w.currentSubstrateId(), QStringLiteral("monk-08"));
    EXPECT_TRUE(Autosave::pendingRecoveries(folder).isEmpty()) << "offered once, then it is this session's";
}

TEST(StudioDocument, ACleanExitLeavesNothingToRecover) {
    QTemporaryDir data;
    {
        StudioDocument doc;
        Autosave a(&doc, data.path());
        doc.undoStack()->push(new SetSubstrateCommand(&doc, QStringLiteral("monk-04")));
        ASSERT_TRUE(a.saveNow());
        EXPECT_TRUE(QFileInfo::exists(a.path()));
        EXPECT_TRUE(Autosave::pendingRecoveries(data.path()).isEmpty()) << "its studio still runs";
        ASSERT_TRUE(doc.saveAs(data.filePath(QStringLiteral("saved.skinscreen"))).ok());
        EXPECT_FALSE(QFileInfo::exists(a.path())) << "saved: the autosave is not needed";
        doc.undoStack()->push(new SetSubstrateCommand(&doc, QStringLiteral("monk-05")));
        ASSERT_TRUE(a.saveNow());
        a.discard(); // what a clean close does
    }
    EXPECT_TRUE(Autosave::pendingRecoveries(data.path()).isEmpty());
}

TEST(StudioDocument, ExportsInkMapsOfTheDocumentsPlacementThroughThePreviewTable) {
    QTemporaryDir dir;
    MainWindow w;
    EXPECT_TRUE(w.exportInkMaps(dir.path()).isEmpty()) << "nothing before the preview is baked";
    QSignalSpy spy(&w, &MainWindow::previewFinished);
    for (int i = 0; i < 600 && w.isPreviewRunning(); ++i) spy.wait(100);
    ASSERT_FALSE(w.isPreviewRunning());
    w.document()->undoStack()->push(new SetPlacementCommand(w.document(), Placement{20, 10, 10}));
    const QStringList files = w.exportInkMaps(dir.path());
    ASSERT_EQ(files.size(), 9) << "4 inks x (concentration, liftoff) + legend";
    for (const QString& f : files) EXPECT_GT(QFileInfo(f).size(), 0) << f.toStdString();
    EXPECT_TRUE(files.last().endsWith(QStringLiteral("-legend.txt")));
}

TEST(StudioDocument, ExportsAnIccProfileOfThePreviewAndACancelWritesNothing) {
    QTemporaryDir dir;
    MainWindow w;
    QSignalSpy spy(&w, &MainWindow::previewFinished);
    for (int i = 0; i < 600 && w.isPreviewRunning(); ++i) spy.wait(100);
    ASSERT_FALSE(w.isPreviewRunning());
    QSignalSpy exported(w.files(), &DocumentManager::iccProfileExported);
    const QString path = dir.filePath(QStringLiteral("skin.icc"));
    w.files()->exportIccProfile(path);
    ASSERT_TRUE(exported.count() > 0 || exported.wait(60000));
    EXPECT_TRUE(exported.at(0).at(1).toBool());
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QByteArray bytes = f.readAll();
    ASSERT_GT(bytes.size(), 128);
    // ICC header: its size, the output class, CMYK for the reference device, the Lab PCS, 'acsp'.
    const auto be32 = [&](int at) {
        return quint32(quint8(bytes[at])) << 24 | quint32(quint8(bytes[at + 1])) << 16 | quint32(quint8(bytes[at + 2])) << 8 |
               quint32(quint8(bytes[at + 3]));
    };
    EXPECT_EQ(be32(0), quint32(bytes.size()));
    EXPECT_EQ(bytes.mid(12, 4), QByteArray("prtr"));
    EXPECT_EQ(bytes.mid(16, 4), QByteArray("CMYK"));
    EXPECT_EQ(bytes.mid(20, 4), QByteArray("Lab "));
    EXPECT_EQ(bytes.mid(36, 4), QByteArray("acsp"));
    EXPECT_EQ(quint8(bytes[8]), 0x04) << "version 4.3 by default";

    // Version 2.4 on request (the save dialog's second file type): the header says so.
    const QString v2 = dir.filePath(QStringLiteral("skin-v2.icc"));
    w.files()->exportIccProfile(v2, 2);
    ASSERT_TRUE(exported.count() > 1 || exported.wait(60000));
    EXPECT_TRUE(exported.at(1).at(1).toBool());
    QFile f2(v2);
    ASSERT_TRUE(f2.open(QIODevice::ReadOnly));
    const QByteArray v2bytes = f2.readAll();
    ASSERT_GT(v2bytes.size(), 128);
    EXPECT_EQ(quint8(v2bytes[8]), 0x02);
    EXPECT_EQ(quint8(v2bytes[9]), 0x40);
    exported.clear();

    // Cancelled from its progress dialog: nothing written.
    const QString cancelled = dir.filePath(QStringLiteral("cancelled.icc"));
    w.files()->exportIccProfile(cancelled);
    const auto dialogs = w.findChildren<QProgressDialog*>(); // the first one may await its deletion
    ASSERT_FALSE(dialogs.isEmpty());
    QProgressDialog* dialog = dialogs.last();
    auto* cancelButton = dialog->findChild<QPushButton*>();
    ASSERT_NE(cancelButton, nullptr);
    cancelButton->click(); // as the artist does
    ASSERT_TRUE(exported.count() > 0 || exported.wait(60000));
    EXPECT_FALSE(exported.at(0).at(1).toBool());
    EXPECT_FALSE(QFile::exists(cancelled));
}

TEST(StudioDocument, PreferencesAreWhatANewProjectStartsWith) {
    QTemporaryDir dir;
    const Preferences saved = Preferences::load();
    MachineProfile slow;
    slow.name = "Slow gantry";
    slow.tattooFeedMmPerMin = 150;
    const QString profilePath = dir.filePath(QStringLiteral("slow.json"));
    ASSERT_TRUE(writeFileAtomically(profilePath.toStdString(), machineProfileToJson(slow)).ok());
    Preferences p;
    p.profilePath = profilePath;
    p.strategy = MappingStrategy::Morph;
    p.lutSize = 65;
    p.inches = true;
    p.language = QStringLiteral("de");
    p.save();
    const Preferences back = Preferences::load();
    EXPECT_EQ(back.profilePath, profilePath);
    EXPECT_EQ(back.strategy, MappingStrategy::Morph);
    EXPECT_EQ(back.lutSize, 65);
    EXPECT_TRUE(back.inches);
    EXPECT_EQ(back.language, QStringLiteral("de"));
    {
        MainWindow w;
        EXPECT_EQ(w.currentStrategy(), MappingStrategy::Morph);
        EXPECT_EQ(w.lutSize(), 65);
        EXPECT_EQ(w.document()->machineProfile().name, "Slow gantry");
        EXPECT_TRUE(w.compareView()->rulerInches());
        EXPECT_FALSE(w.document()->isModified()) << "defaults are not edits";
        EXPECT_EQ(w.undoStack()->count(), 0);
    }
    // A default file that went missing is skipped with a warning, not an error.
    p.devicePath = dir.filePath(QStringLiteral("gone.json"));
    StudioDocument d;
    QString warning;
    p.applyTo(d, &warning);
    EXPECT_TRUE(warning.contains(QStringLiteral("gone.json"))) << warning.toStdString();
    EXPECT_EQ(d.device().name, referenceDevice().name);
    saved.save();
}

TEST(StudioDocument, NoBadFileOfTheCorpusReplacesTheOpenWork) {
    // tests/data/bad/: every design, project and job there is refused by the studio too, and the
    // design that was open stays, undo history and all.
    MainWindow w;
    const std::string before = bytesOf(*w.document());
    const int undoBefore = w.document()->undoStack()->count();
    int tried = 0;
    for (const QFileInfo& f : QDir(QStringLiteral(SKINSCREEN_TEST_DATA "/bad")).entryInfoList(QDir::Files)) {
        const QString name = f.fileName();
        if (!(name.endsWith(QLatin1String(".png")) || name.endsWith(QLatin1String(".tif")) || name.endsWith(QLatin1String(".psd")) ||
              name.endsWith(QLatin1String(".skinscreen")) || name.endsWith(QLatin1String(".job.json"))))
            continue;
        ++tried;
        EXPECT_FALSE(w.openFile(f.filePath())) << name.toStdString();
        EXPECT_EQ(bytesOf(*w.document()), before) << name.toStdString();
        EXPECT_EQ(w.document()->undoStack()->count(), undoBefore) << name.toStdString();
    }
    EXPECT_GE(tried, 13);
}

// Issue 29, opening off the GUI thread: a large design is read and decoded on the studio's pool
// while the event loop goes on (a probe timer keeps firing), and Cancel keeps the open design.
TEST(StudioDocument, ALargeDesignOpensWhileTheWindowStaysLiveAndCancelKeepsTheOpenOne) {
    QTemporaryDir dir;
    const QString big = dir.filePath(QStringLiteral("big.tif"));
    {
        // 2400 × 1600 16-bit RGBA with noise (no codec shortcut): a file that takes a while to decode.
        Image img = Image::filled(2400, 1600, 0.2f, 0.5f, 0.7f, 1.f);
        std::uint32_t state = 7;
        for (float& v : img.rgba) {
            state = state * 1664525u + 1013904223u;
            v = float(state >> 8) / float(1u << 24);
        }
        ASSERT_TRUE(saveImage(big.toStdString(), img, 16).ok());
    }
    MainWindow w;
    const std::string before = projectToJson(w.document()->toProject());
    // Cancelled at once: the sample stays, nothing is pushed, the status line says so.
    QSignalSpy status(w.files(), &DocumentManager::statusMessage);
    QTimer::singleShot(0, w.files(), [&] { w.files()->cancelOpening(); });
    EXPECT_FALSE(w.files()->openDesign(big));
    EXPECT_FALSE(w.files()->isOpening());
    EXPECT_EQ(projectToJson(w.document()->toProject()), before);
    ASSERT_GE(status.count(), 1);
    EXPECT_TRUE(status.last().at(0).toString().contains(QStringLiteral("cancelled"))) << status.last().at(0).toString().toStdString();
    // Opened: the event loop ran all along (a 10 ms timer fired while it decoded).
    int ticks = 0;
    QTimer probe;
    probe.setInterval(10);
    QObject::connect(&probe, &QTimer::timeout, [&] { ++ticks; });
    probe.start();
    QElapsedTimer clock;
    clock.start();
    ASSERT_TRUE(w.files()->openDesign(big));
    const qint64 ms = clock.elapsed();
    probe.stop();
    EXPECT_EQ(w.document()->design()->width(), 2400);
    // Kept in tiles at the file's own 16 bits (8 bytes a pixel, not a float image's 16), the
    // tiles the preview reads.
    EXPECT_EQ(w.document()->design()->depth(), SampleDepth::UInt16);
    EXPECT_LT(w.document()->design()->bytes(), std::size_t(2400) * 1600 * 8 * 4 / 3 + 1) << "level 0 and its pyramid";
    EXPECT_GE(ticks, int(ms / 10 / 3)) << "the GUI thread was blocked while the design opened (" << ms << " ms, " << ticks << " ticks)";
    EXPECT_GT(ms, 50) << "too quick to tell";
    std::printf("opened a 3.8 MP 16-bit TIFF in %lld ms; the probe fired %d times\n", static_cast<long long>(ms), ticks);
    // The cancelled decode went on unread on the pool: let it end before the file goes.
    studioPool()->waitForDone();
}

// Issue 31, item 8: the quit prompt named the design ('fish.svg') while the title showed the
// project; both now say the project's file name once it has one.
TEST(StudioDocument, TheQuitPromptNamesTheProjectTheTitleShows) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("anna-forearm.skinscreen"));
    MainWindow w;
    ASSERT_TRUE(w.files()->saveProjectAs(path));
    ASSERT_TRUE(w.selectSubstrate(QStringLiteral("monk-07")));
    EXPECT_TRUE(w.windowTitle().contains(QStringLiteral("anna-forearm.skinscreen"))) << w.windowTitle().toStdString();
    QStringList asked;
    w.setPromptAnswer([&](const QString& q) { asked << q; return QMessageBox::Discard; });
    w.show();
    EXPECT_TRUE(w.close());
    ASSERT_EQ(asked.size(), 1);
    EXPECT_TRUE(asked.front().contains(QStringLiteral("'anna-forearm.skinscreen'"))) << asked.front().toStdString();
    EXPECT_FALSE(asked.front().contains(w.document()->designName())) << asked.front().toStdString();
}

// Issue 31, item 8: in German the Save/Discard/Cancel buttons stayed English (Qt's own strings
// were not installed); they come with the studio's language now.
TEST(StudioLanguage, QtsOwnButtonsFollowTheStudiosLanguage) {
    const QList<QTranslator*> installed = installStudioTranslations(*QCoreApplication::instance(), QLocale(QLocale::German, QLocale::Germany));
    ASSERT_FALSE(installed.isEmpty()) << "Qt's German strings (qt6-translations-l10n, packaging/install-deps.sh)";
    {
        QMessageBox box;
        box.setStandardButtons(QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
        auto text = [&](QMessageBox::StandardButton b) { return box.button(b)->text().remove(QLatin1Char('&')); };
        EXPECT_EQ(text(QMessageBox::Save), QStringLiteral("Speichern"));
        EXPECT_EQ(text(QMessageBox::Cancel), QStringLiteral("Abbrechen"));
        EXPECT_NE(text(QMessageBox::Discard), QStringLiteral("Discard"));
    }
    for (QTranslator* t : installed) {
        QCoreApplication::removeTranslator(t);
        delete t;
    }
    QMessageBox english;
    english.setStandardButtons(QMessageBox::Save);
    EXPECT_EQ(english.button(QMessageBox::Save)->text().remove(QLatin1Char('&')), QStringLiteral("Save"));
}
