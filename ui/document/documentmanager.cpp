#include "documentmanager.h"
#include "errortext.h"

#include "taskwatcher.h"
#include "designloader.h"
#include "preferences.h"
#include "previewcontroller.h"
#include "studiodocument.h"

#include <skinscreen/lut/ocioexport.h>
#include <skinscreen/fabrication/jobbuilder.h>
#include <skinscreen/io/cgats.h>
#include <skinscreen/io/files.h>
#include <skinscreen/io/materialio.h>
#include <skinscreen/preview/rowproxy.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QPointer>
#include <QEventLoop>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QCryptographicHash>
#include <QFutureWatcher>
#include <QProgressDialog>
#include <QLocale>
#include <QSettings>
#include <QTimer>
#include <QUndoStack>

namespace skinscreen::ui {

namespace {

// Designs from this size are shown while they decode (designDecoding).
constexpr std::size_t kDecodingProxyFrom = 4'000'000;

// Designs up to this size are embedded in the project; larger files are linked (path and hash).
constexpr qint64 kEmbedLimitBytes = qint64(32) << 20;

} // namespace

QString DocumentManager::projectFilter() { return tr("Skin-Screen projects (*.skinscreen)"); }

DocumentManager::DocumentManager(StudioDocument* document, PreviewController* preview, QWidget* dialogParent)
    : QObject(dialogParent), m_doc(document), m_preview(preview), m_parent(dialogParent) {}

bool DocumentManager::openFile(const QString& path) { return isProjectFile(path) ? openProject(path) : openDesign(path); }

template <typename T, typename Work> std::optional<T> DocumentManager::runWhileLive(const QString& label, Work work) {
    if (m_opening) {
        emit statusMessage(tr("Still reading or writing another file; try again when it is done."), 4000);
        return std::nullopt;
    }
    m_opening = true;
    auto task = BackgroundTask<T>::start(std::move(work));
    QProgressDialog dialog(label, tr("Cancel"), 0, 1000, m_parent);
    dialog.setWindowModality(Qt::WindowModal);
    dialog.setMinimumDuration(400); // a small file opens before it would show
    dialog.setAutoClose(false);
    dialog.setAutoReset(false);
    QFutureWatcher<T> watcher;
    QEventLoop loop;
    bool cancelled = false;
    m_cancelOpening = [&] {
        cancelled = true;
        task.cancel();
        loop.quit();
    };
    connect(&dialog, &QProgressDialog::canceled, &loop, [this] { cancelOpening(); });
    connect(&watcher, &QFutureWatcherBase::progressValueChanged, &dialog, &QProgressDialog::setValue);
    connect(&watcher, &QFutureWatcherBase::finished, &loop, &QEventLoop::quit);
    watcher.setFuture(task.future());
    if (!task.future().isFinished()) loop.exec();
    m_cancelOpening = nullptr;
    m_opening = false;
    if (cancelled) return std::nullopt; // the decode still running finishes on the pool, unread
    return task.result();
}

void DocumentManager::cancelOpening() {
    if (m_cancelOpening) m_cancelOpening();
}

namespace {
// What the pool reads of a design file: its pixels and its bytes with their hash.
struct OpenedDesign {
    std::optional<Result<Image>> image; // decoded, then dropped once tiled
    std::shared_ptr<const TiledImage> tiles;
    ImageInfo info;
    QByteArray bytes; // when small enough to embed
    qint64 size = 0;
    QString readError;
    std::string sha1;
};
} // namespace

bool DocumentManager::openDesign(const QString& path) {
    // A large design is shown as it decodes: a view-sized proxy of the rows so far, every
    // quarter of a second (RowProxy on the loading thread, a few ms a band).
    const quint64 serial = ++m_openSerial;
    ImageLoadOptions options;
    options.rowsDecoded = [self = QPointer<DocumentManager>(this), serial, proxy = std::shared_ptr<RowProxy>(),
                           since = QElapsedTimer()](const Image& image, int rowsDone) mutable {
        if (image.pixelCount() < kDecodingProxyFrom) return;
        const bool first = !proxy;
        if (first) proxy = std::make_shared<RowProxy>(image.width, image.height, 1024);
        proxy->addRows(image, proxy->rowsDone(), rowsDone);
        if (!first && since.elapsed() < 250 && rowsDone < image.height) return; // the first band at once
        since.start();
        auto shown = std::make_shared<const Image>(proxy->snapshot());
        const QSize size(image.width, image.height);
        // `self` is only read on the GUI thread, where the manager lives.
        QMetaObject::invokeMethod(qApp, [self, serial, shown, size] {
            if (self && self->m_opening && self->m_openSerial == serial) emit self->designDecoding(shown, size);
        }, Qt::QueuedConnection);
    };
    const auto opened = runWhileLive<std::shared_ptr<OpenedDesign>>(
        tr("Opening %1…").arg(QFileInfo(path).fileName()), [path, options](const RunControl& run) {
            auto d = std::make_shared<OpenedDesign>();
            d->image = loadDesign(path, &d->info, options);
            if (!*d->image || run.cancelled()) return d;
            run.report(0.7);
            // The document keeps it in tiles at its own depth: its floats go once tiled.
            d->tiles = StudioDocument::tiledDesign(**d->image, d->info);
            releaseImage(**d->image);
            if (run.cancelled()) return d;
            run.report(0.8);
            QFile f(path);
            if (!f.open(QIODevice::ReadOnly)) {
                d->readError = f.errorString();
                return d;
            }
            // Hashed as it is read; the bytes are kept only when they will be embedded (a 48 MP
            // PNG's 84 MB were held beside its pixels for nothing).
            QCryptographicHash hash(QCryptographicHash::Sha1);
            const bool embed = f.size() <= kEmbedLimitBytes;
            while (!f.atEnd()) {
                const QByteArray chunk = f.read(qint64(4) << 20);
                if (chunk.isEmpty() && f.error() != QFileDevice::NoError) {
                    d->readError = f.errorString();
                    return d;
                }
                hash.addData(chunk);
                if (embed) d->bytes += chunk;
            }
            d->size = f.size();
            d->sha1 = hash.result().toHex().toStdString();
            run.report(1.0);
            return d;
        });
    if (!opened) {
        emit statusMessage(tr("Opening %1 was cancelled; the open design stays.").arg(QFileInfo(path).fileName()), 6000);
        return false;
    }
    OpenedDesign& d = **opened;
    if (!*d.image) {
        showError(tr("Cannot open design"), errorText(d.image->error()));
        return false;
    }
    if (!d.readError.isEmpty()) {
        showError(tr("Cannot open design"), tr("Cannot read '%1': %2").arg(path, d.readError));
        return false;
    }
    const ImageInfo& info = d.info;
    ProjectDesign source;
    source.fileName = QFileInfo(path).fileName().toStdString();
    source.path = QFileInfo(path).absoluteFilePath().toStdString();
    source.sha1 = d.sha1;
    if (d.size <= kEmbedLimitBytes) {
        source.storage = ProjectDesign::Storage::Embedded;
        source.bytes = d.bytes.toStdString();
    } else {
        source.storage = ProjectDesign::Storage::Linked; // too large to embed: path and hash
    }
    m_doc->replaceDesign(d.tiles, source, info);
    // After this event: QSettings' write and fsync are a stall of their own, not part of the open's.
    QTimer::singleShot(0, this, [this, path] { addRecentFile(path); });
    emit statusMessage(tr("Opened %1 (%2).").arg(QFileInfo(path).fileName(), QString::fromStdString(info.colourNote)), 6000);
    return true;
}

namespace {
// What the pool reads of a project file: the project and its design.
struct OpenedProject {
    std::optional<Result<Project>> project;
    std::optional<Result<Image>> design; // decoded, then dropped once tiled
    std::shared_ptr<const TiledImage> tiles;
    ImageInfo info;
    QString warning;
};
} // namespace

bool DocumentManager::openProject(const QString& path) {
    if (!maybeSave()) return false;
    const auto opened = runWhileLive<std::shared_ptr<OpenedProject>>(
        tr("Opening %1…").arg(QFileInfo(path).fileName()), [path](const RunControl& run) {
            auto o = std::make_shared<OpenedProject>();
            o->project = loadProjectFile(path.toStdString());
            if (!*o->project || run.cancelled()) return o;
            run.report(0.3);
            o->design = loadProjectDesign(**o->project, path, &o->info, &o->warning);
            if (*o->design) {
                o->tiles = StudioDocument::tiledDesign(**o->design, o->info);
                releaseImage(**o->design);
            }
            run.report(1.0);
            return o;
        });
    if (!opened) {
        emit statusMessage(tr("Opening %1 was cancelled; the open project stays.").arg(QFileInfo(path).fileName()), 6000);
        return false;
    }
    OpenedProject& o = **opened;
    if (!*o.project) {
        showError(tr("Cannot open project"), errorText(o.project->error()));
        return false;
    }
    if (!o.design || !*o.design) {
        showError(tr("Cannot open project"), o.design ? errorText(o.design->error()) : tr("The design could not be read."));
        return false;
    }
    const QString warning = o.warning;
    const ImageInfo& info = o.info;
    m_doc->loadProject(**o.project, o.tiles, path, info);
    addRecentFile(path);
    emit statusMessage(warning.isEmpty() ? tr("Opened project %1.").arg(QFileInfo(path).fileName()) : warning, 8000);
    if (!warning.isEmpty()) showError(tr("Opened with a warning"), warning);
    return true;
}

bool DocumentManager::newProject() {
    if (!maybeSave()) return false;
    StudioDocument fresh;
    Preferences::load().applyTo(fresh);
    m_doc->loadProject(fresh.toProject(), fresh.design(), QString(), fresh.designInfo());
    emit statusMessage(tr("New project on the sample design."), 4000);
    return true;
}

bool DocumentManager::saveProject() {
    if (m_doc->filePath().isEmpty()) {
        const QString suggested = QFileInfo(m_doc->designName()).completeBaseName() + QLatin1String(kProjectSuffix);
        QString path = QFileDialog::getSaveFileName(m_parent, tr("Save Project"), suggested, projectFilter());
        if (path.isEmpty()) return false;
        if (!path.endsWith(QLatin1String(kProjectSuffix))) path += QLatin1String(kProjectSuffix);
        return saveProjectAs(path);
    }
    return saveProjectAs(m_doc->filePath());
}

bool DocumentManager::saveProjectAs(const QString& path) {
    if (Status s = m_doc->saveAs(path); !s) {
        showError(tr("Cannot save the project"), errorText(s.error()));
        return false;
    }
    addRecentFile(path);
    emit statusMessage(tr("Saved %1.").arg(QFileInfo(path).fileName()), 4000);
    return true;
}

QMessageBox::StandardButton DocumentManager::ask(const QString& title, const QString& question, QMessageBox::StandardButtons buttons,
                                            QMessageBox::StandardButton fallback) {
    if (m_promptAnswer) return m_promptAnswer(question);
    if (QApplication::platformName() == QLatin1String("offscreen")) return fallback; // nobody to answer
    return QMessageBox::question(m_parent, title, question, buttons, fallback);
}

bool DocumentManager::maybeSave() {
    if (!m_doc->isModified()) return true;
    const auto answer = ask(tr("Unsaved changes"),
                            tr("The project '%1' has unsaved changes. Save them first?").arg(m_doc->displayName()),
                            QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Cancel);
    if (answer == QMessageBox::Save) return saveProject();
    return answer == QMessageBox::Discard;
}

bool DocumentManager::offerRecovery(const QString& folder) {
    bool recovered = false;
    for (const Autosave::Recovery& r : Autosave::pendingRecoveries(folder)) {
        const QString when = QLocale().toString(r.savedAt.toLocalTime(), QLocale::ShortFormat);
        const auto answer = ask(tr("Recover unsaved work"),
                                tr("Skin-Screen Studio did not close properly. Recover the unsaved work on '%1' "
                                   "(autosaved %2)?").arg(r.designName, when),
                                QMessageBox::Yes | QMessageBox::No | QMessageBox::Ignore, QMessageBox::Ignore);
        if (answer == QMessageBox::Yes && !recovered) {
            recovered = recover(r);
        } else if (answer == QMessageBox::No) {
            Autosave::removeRecovery(r); // declined: forget it
        } // Ignore: ask again next time
    }
    return recovered;
}

bool DocumentManager::recover(const Autosave::Recovery& r) {
    auto project = loadProjectFile(r.autosavePath.toStdString());
    if (!project) {
        showError(tr("Cannot recover"), errorText(project.error()));
        return false;
    }
    ImageInfo info;
    auto design = loadProjectDesign(*project, r.originalPath.isEmpty() ? r.autosavePath : r.originalPath, &info);
    if (!design) {
        showError(tr("Cannot recover"), errorText(design.error()));
        return false;
    }
    m_doc->loadProject(*project, StudioDocument::tiledDesign(*design, info), r.originalPath, info);
    m_doc->undoStack()->resetClean(); // recovered work is unsaved until the artist saves it
    Autosave::removeRecovery(r);      // this session's autosave protects it from here on
    emit statusMessage(tr("Recovered the unsaved work on %1.").arg(r.designName), 8000);
    return true;
}

bool DocumentManager::loadSkinFile(const QString& path) {
    auto s = loadSubstrateFile(path.toStdString());
    if (!s) {
        showError(tr("Cannot load skin"), errorText(s.error()));
        return false;
    }
    m_doc->addSkin(*s);
    return true;
}

bool DocumentManager::importSkinSpectrum(const QString& path, int sample) {
    auto m = loadSpectralMeasurements(path.toStdString());
    if (!m) {
        showError(tr("Cannot import the spectrum"), errorText(m.error()));
        return false;
    }
    if (sample < 0 || sample >= int(m->samples.size())) {
        showError(tr("Cannot import the spectrum"), tr("'%1' has %2 samples; there is no sample %3.")
                                                        .arg(path).arg(m->samples.size()).arg(sample + 1));
        return false;
    }
    const SpectralSample& s = m->samples[std::size_t(sample)];
    for (int b = 0; b < Spectrum::kBands; ++b)
        if (!(s.reflectance[b] > 0 && s.reflectance[b] <= 1.5)) {
            showError(tr("Cannot import the spectrum"), tr("Sample '%1' of '%2' is not a skin reflectance (a value at %3 nm is %4).")
                                                            .arg(QString::fromStdString(s.id), path)
                                                            .arg(SpectralGrid::wavelengthNm(b))
                                                            .arg(s.reflectance[b]));
            return false;
        }
    const QString base = QFileInfo(path).completeBaseName();
    const std::string id = ("measured-" + base + "-" + QString::fromStdString(s.id)).toLower().toStdString();
    m_doc->addSkin(Substrate::fromReflectance(
        id, (base + QStringLiteral(" ") + QString::fromStdString(s.id)).toStdString(),
        "Measured bare-skin reflectance, sample " + s.id + " of " + QFileInfo(path).fileName().toStdString() +
            "; S of the device's white base, K = S(1-R)^2/(2R) (method section 6).",
        s.reflectance, m_doc->device().base.material.S));
    return true;
}

bool DocumentManager::previewComputed(bool computed) {
    if (!computed) showError(tr("Nothing to export"), tr("Wait until the preview has been computed."));
    return computed;
}

void DocumentManager::exportLut() {
    if (!previewComputed(m_preview->isBaked())) {
        return;
    }
    const auto ctx = m_preview->context();
    const QString name = QStringLiteral("%1-%2.cube").arg(QString::fromStdString(ctx->substrate.id),
                                                          QString::fromStdString(toString(ctx->strategy)));
    const QString path = QFileDialog::getSaveFileName(m_parent, tr("Export Soft-Proof LUT"), name, tr("3D LUT (*.cube)"));
    if (path.isEmpty())
        return;
    const std::string title = "Skin-Screen: " + ctx->substrate.name + ", " + toString(ctx->strategy);
    if (Status s = writeCubeFile(path.toStdString(), ctx->lut, title); !s)
        showError(tr("Cannot export"), errorText(s.error()));
    else
        emit statusMessage(tr("Exported %1").arg(path), 4000);
}

QString DocumentManager::exportOcioConfig(const QString& given) {
    if (!previewComputed(m_preview->isBaked())) {
        return {};
    }
    const auto ctx = m_preview->context();
    QString dir = given;
    if (dir.isEmpty()) {
        dir = QFileDialog::getExistingDirectory(m_parent, tr("Export OCIO Config (choose or make a folder)"));
        if (dir.isEmpty())
            return {};
    }
    // The .cube of a 33³ or 65³ table and a short config: milliseconds, no background task needed.
    const std::string description = "Skin-Screen Studio: " + m_doc->device().name + " on " + ctx->substrate.name + ", " +
                                    toString(ctx->strategy) + " mapping";
    auto written = writeOcioConfig(dir.toStdString(), ctx->lut, ctx->substrate.id, description);
    if (!written) {
        showError(tr("Cannot export"), errorText(written.error()));
        return {};
    }
    emit statusMessage(tr("Exported the OCIO config %1 (view '%2')").arg(QString::fromStdString(written->configPath),
                                                                        QString::fromStdString(written->viewName)), 6000);
    return QString::fromStdString(written->configPath);
}

void DocumentManager::exportIccProfile(const QString& given, int version) {
    const auto ctx = m_preview->context();
    if (!previewComputed(m_preview->isBaked() && ctx && ctx->pipeline)) {
        return;
    }
    if (m_exportingIcc) {
        emit statusMessage(tr("An ICC profile is being built already."), 4000);
        return;
    }
    QString path = given;
    if (path.isEmpty()) {
        const QString name = QStringLiteral("skinscreen-%1-%2.icc").arg(QString::fromStdString(ctx->substrate.id),
                                                                        QString::fromStdString(toString(ctx->strategy)));
        const QString v4 = tr("ICC profiles, version 4.3 (*.icc *.icm)");
        const QString v2 = tr("ICC profiles, version 2.4, for ArgyllCMS and older tools (*.icc *.icm)");
        QString chosen = v4;
        path = QFileDialog::getSaveFileName(m_parent, tr("Export ICC Profile"), name, v4 + QStringLiteral(";;") + v2, &chosen);
        if (path.isEmpty())
            return;
        version = chosen == v2 ? 2 : 4;
    }
    m_exportingIcc = true;
    // The pipeline is shared: a new preview setting builds a new one, this one lives until done.
    const std::shared_ptr<const PreviewPipeline> pipeline = ctx->pipeline;
    auto task = BackgroundTask<Result<IccBake>>::start(
        [pipeline, version](const RunControl& run) {
            IccProfileOptions options;
            options.version = version;
            return bakeIccProfile(*pipeline, options, studioExecutor(), run);
        });
    auto* dialog = new QProgressDialog(tr("Building the ICC profile for %1…").arg(QString::fromStdString(ctx->substrate.name)),
                                       tr("Cancel"), 0, 1000, m_parent);
    dialog->setWindowTitle(tr("Export ICC Profile"));
    dialog->setWindowModality(Qt::WindowModal);
    dialog->setMinimumDuration(300);
    connect(dialog, &QProgressDialog::canceled, this, [task] { task.cancel(); });
    auto* watcher = whenFinished(this, task, [this, dialog, path](const Result<IccBake>& baked) {
        dialog->reset();
        dialog->deleteLater();
        m_exportingIcc = false;
        if (!baked) {
            if (baked.error().code == ErrorCode::Cancelled)
                emit statusMessage(tr("ICC profile cancelled; nothing was written."), 4000);
            else
                showError(tr("Cannot export"), errorText(baked.error()));
            emit iccProfileExported(path, false);
            return;
        }
        if (Status s = writeFileAtomically(path.toStdString(), baked->bytes); !s) {
            showError(tr("Cannot export"), errorText(s.error()));
            emit iccProfileExported(path, false);
            return;
        }
        emit statusMessage(baked->whiteIsBareSkin
                               ? tr("Exported %1: open it in your editor's Proof Setup (absolute colorimetric shows the skin).").arg(path)
                               : tr("Exported %1. The inks reach colours lighter than this skin, so its media white is the skin "
                                    "made as light as the lightest of them.").arg(path),
                           8000);
        emit iccProfileExported(path, true);
    });
    connect(watcher, &QFutureWatcherBase::progressValueChanged, dialog, &QProgressDialog::setValue);
}

bool DocumentManager::exportRecolouredDesign(const QString& given) {
    if (m_doc->colourEdits().empty() || !m_doc->hasRecolouredDesign()) {
        showError(tr("Nothing to export"), m_doc->colourEdits().empty() ? tr("No colour of the design has been changed (Recolour panel).")
                                                                        : tr("Wait until the recoloured design has been rendered."));
        return false;
    }
    const QString path = !given.isEmpty() ? given : QFileDialog::getSaveFileName(
        m_parent, tr("Export Recoloured Design"), QFileInfo(m_doc->designName()).completeBaseName() + tr("-recoloured.png"),
        tr("PNG (*.png);;TIFF (*.tif *.tiff)"));
    if (path.isEmpty()) return false;
    // Encoded on the pool, a band at a time (a 48 MP PNG takes seconds): the window stays live.
    const auto written = runWhileLive<Status>(tr("Exporting %1…").arg(QFileInfo(path).fileName()),
                                              [design = m_doc->effectiveDesign(), file = path.toStdString()](const RunControl& run) {
                                                  return saveTiledImage(file, *design, 8, run);
                                              });
    if (!written) {
        emit statusMessage(tr("Exporting %1 was cancelled.").arg(QFileInfo(path).fileName()), 6000);
        return false;
    }
    if (!*written) {
        showError(tr("Cannot export"), errorText(written->error()));
        return false;
    }
    emit statusMessage(tr("Exported %1").arg(path), 4000);
    return true;
}

void DocumentManager::exportPreview() {
    const auto pictures = m_preview->finalPictures();
    if (!previewComputed(pictures != nullptr)) {
        return;
    }
    const QString path = QFileDialog::getSaveFileName(m_parent, tr("Export Preview"), QStringLiteral("preview.png"),
                                                      tr("PNG (*.png);;TIFF (*.tif *.tiff)"));
    if (path.isEmpty())
        return;
    // The whole prediction is assembled from its tiles (what is missing computed) on the pool.
    const auto task = BackgroundTask<Status>::start([pictures, file = path.toStdString()](const RunControl&) {
        return saveImage(file, pictures->output().predicted, 16);
    });
    whenFinished(this, task, [this, path](const Status& s) {
        if (!s)
            showError(tr("Cannot export"), errorText(s.error()));
        else
            emit statusMessage(tr("Exported %1").arg(path), 4000);
    });
}

QStringList DocumentManager::exportInkMaps(const QString& dir) {
    if (!previewComputed(m_preview->isBaked())) {
        return {};
    }
    const auto ctx = m_preview->context();
    const std::string base = QFileInfo(m_doc->designName()).completeBaseName().toStdString();
    const std::string title = m_doc->designName().toStdString() + " on " + ctx->substrate.id + ", " + toString(ctx->strategy);
    // On the pool (the design read whole, as the job reads it, then put on the machine grid and
    // separated): the window stays live. A cancel before the maps are written writes none.
    const auto files = runWhileLive<Result<std::vector<std::string>>>(
        tr("Exporting the ink maps…"),
        [ctx, design = m_doc->effectiveDesign(), placement = m_doc->placement(), profile = m_doc->machineProfile(), dir = dir.toStdString(),
         base, title](const RunControl& run) -> Result<std::vector<std::string>> {
            const Image whole = design->toImage();
            auto grid = machineGrid(whole.width, whole.height, placement, profile);
            if (!grid) return grid.error();
            run.report(0.4);
            const DesignSeparation s = separateDesign(resampleArea(whole, grid->columns, grid->rows), ctx->lut, ctx->device);
            if (run.cancelled()) return makeError(ErrorCode::Cancelled, SKS_MSG_IN("skinscreen", "the ink maps were not written: cancelled"));
            run.report(0.8);
            return writeInkMaps(s, dir, base, title);
        });
    if (!files) {
        emit statusMessage(tr("Exporting the ink maps was cancelled."), 6000);
        return {};
    }
    if (!*files) {
        showError(tr("Cannot export"), errorText(files->error()));
        return {};
    }
    QStringList out;
    for (const std::string& f : **files) out << QString::fromStdString(f);
    emit statusMessage(tr("Exported %1 ink maps and their legend to %2").arg(out.size() - 1).arg(dir), 6000);
    return out;
}

QStringList DocumentManager::recentFiles() const {
    return QSettings().value(QStringLiteral("recentFiles")).toStringList();
}

void DocumentManager::addRecentFile(const QString& path) {
    QStringList list = recentFiles();
    const QString abs = QFileInfo(path).absoluteFilePath();
    list.removeAll(abs);
    list.prepend(abs);
    while (list.size() > 10)
        list.removeLast();
    QSettings().setValue(QStringLiteral("recentFiles"), list);
    emit recentFilesChanged();
}

void DocumentManager::showError(const QString& title, const QString& message) {
    if (QApplication::platformName() == QLatin1String("offscreen")) {
        // Tests and headless runs: no modal dialog that nobody can close.
        emit statusMessage(title + QStringLiteral(": ") + message, 0);
        qWarning("%s: %s", qPrintable(title), qPrintable(message));
        return;
    }
    QMessageBox::warning(m_parent, title, message);
}

} // namespace skinscreen::ui
