#include "mainwindow.h"

#include "calibrationwizard.h"
#include "fabricationdialog.h"
#include "machinepanel.h"

#include "designloader.h"
#include "gamutpanel.h"
#include "substratelistmodel.h"

#include <skinscreen/io/materialio.h>
#include <skinscreen/library/library.h>

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDateTime>
#include <QDockWidget>
#include <QStandardPaths>
#include <QKeyEvent>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QSettings>
#include <QSignalBlocker>
#include <QSplitter>
#include <QStatusBar>
#include <QToolBar>
#include <QToolButton>
#include <QUndoCommand>
#include <QUndoStack>

namespace skinscreen::ui {

QImage toQImage(const Image& image) {
    QImage out(image.width, image.height, QImage::Format_RGBA8888);
    for (int y = 0; y < image.height; ++y) {
        uchar* line = out.scanLine(y);
        const float* src = image.pixel(0, y);
        for (int x = 0; x < image.width * 4; ++x)
            line[x] = static_cast<uchar>(std::lround(std::clamp(src[x], 0.f, 1.f) * 255.f));
    }
    return out;
}

// Undoable: replace the design (open, drop, recent file).
class SetDesignCommand : public QUndoCommand {
public:
    SetDesignCommand(MainWindow* w, std::shared_ptr<const Image> design, QString path)
        : m_w(w), m_new(std::move(design)), m_newPath(std::move(path)), m_old(w->m_design),
          m_oldPath(w->m_designPath) {
        setText(QCoreApplication::translate("MainWindow", "Open %1").arg(QFileInfo(m_newPath).fileName()));
    }
    void redo() override { m_w->setDesign(m_new, m_newPath); }
    void undo() override { m_w->setDesign(m_old, m_oldPath); }

private:
    MainWindow* m_w;
    std::shared_ptr<const Image> m_new;
    QString m_newPath;
    std::shared_ptr<const Image> m_old;
    QString m_oldPath;
};

// Undoable: a change of a preview setting (skin, strategy), as two closures.
class SettingCommand : public QUndoCommand {
public:
    SettingCommand(const QString& text, std::function<void()> redo, std::function<void()> undo)
        : m_redo(std::move(redo)), m_undo(std::move(undo)) {
        setText(text);
    }
    void redo() override { m_redo(); }
    void undo() override { m_undo(); }

private:
    std::function<void()> m_redo, m_undo;
};

namespace {

QString strategyName(MappingStrategy s) {
    switch (s) {
    case MappingStrategy::Direct: return MainWindow::tr("Direct");
    case MappingStrategy::Adapted: return MainWindow::tr("White-point adapted");
    case MappingStrategy::Morph: return MainWindow::tr("Substrate morphing");
    case MappingStrategy::Sgck: return MainWindow::tr("SGCK (CIE 156)");
    case MappingStrategy::Hpminde: return MainWindow::tr("HPMINDE (CIE 156)");
    case MappingStrategy::None: return MainWindow::tr("No mapping (separation only)");
    }
    return {};
}

// A few hundred distinct colours of a design, for the gamut panel.
std::vector<Lab> designColours(const Image& img) {
    std::vector<Lab> out;
    std::vector<std::uint32_t> seen;
    const int step = std::max(1, int(std::sqrt(double(img.pixelCount()) / 4000.0)));
    for (int y = 0; y < img.height; y += step)
        for (int x = 0; x < img.width; x += step) {
            const float* p = img.pixel(x, y);
            if (p[3] < 0.5f)
                continue;
            const std::uint32_t key = (std::uint32_t(p[0] * 31) << 10) | (std::uint32_t(p[1] * 31) << 5) | std::uint32_t(p[2] * 31);
            if (std::find(seen.begin(), seen.end(), key) != seen.end())
                continue;
            seen.push_back(key);
            out.push_back(srgbToLab({p[0], p[1], p[2]}));
            if (out.size() >= 400)
                return out;
        }
    return out;
}

QImage overlayImage(const QImage& predicted, const PreviewImages& images) {
    QImage out = predicted.convertToFormat(QImage::Format_RGBA8888);
    for (int y = 0; y < out.height(); ++y) {
        uchar* line = out.scanLine(y);
        for (int x = 0; x < out.width(); ++x)
            if (images.outOfGamut[static_cast<std::size_t>(y) * out.width() + x] && ((x + y) / 4) % 2 == 0) {
                line[x * 4 + 0] = 255;
                line[x * 4 + 1] = 0;
                line[x * 4 + 2] = 255;
            }
    }
    return out;
}

} // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), m_device(referenceDevice()), m_substrates(new SubstrateListModel(this)),
      m_undo(new QUndoStack(this)) {
    setAcceptDrops(true);
    resize(1280, 760);

    m_view = new CompareView(this);
    setCentralWidget(m_view);

    m_gamutPanel = new GamutPanel(this);
    auto* dock = new QDockWidget(tr("Gamut"), this);
    dock->setObjectName(QStringLiteral("gamutDock"));
    dock->setWidget(m_gamutPanel);
    addDockWidget(Qt::RightDockWidgetArea, dock);

    m_machinePanel = new MachinePanel(this);
    m_machineDock = new QDockWidget(tr("Machine"), this);
    m_machineDock->setObjectName(QStringLiteral("machineDock"));
    m_machineDock->setWidget(m_machinePanel);
    addDockWidget(Qt::RightDockWidgetArea, m_machineDock);
    tabifyDockWidget(dock, m_machineDock);
    dock->raise();

    m_substrateBox = new QComboBox(this);
    m_substrateBox->setModel(m_substrates);
    m_substrateBox->setToolTip(tr("The client's skin (substrate)"));
    m_substrateBox->setMinimumContentsLength(20);

    m_strategyBox = new QComboBox(this);
    for (MappingStrategy st : allMappingStrategies())
        m_strategyBox->addItem(strategyName(st), static_cast<int>(st));
    m_strategyBox->setToolTip(tr("How colours the skin cannot show are brought into its gamut"));

    m_viewBox = new QComboBox(this);
    m_viewBox->addItem(tr("Side by side"), int(CompareView::Mode::SideBySide));
    m_viewBox->addItem(tr("Split"), int(CompareView::Mode::Split));
    m_viewBox->addItem(tr("Toggle"), int(CompareView::Mode::Toggle));
    m_viewBox->addItem(tr("Out of gamut"), int(CompareView::Mode::OutOfGamut));
    m_viewBox->addItem(tr("ΔE00 heat map"), int(CompareView::Mode::HeatMap));
    connect(m_viewBox, &QComboBox::currentIndexChanged, this, [this](int i) {
        m_view->setMode(static_cast<CompareView::Mode>(m_viewBox->itemData(i).toInt()));
    });

    m_statsLabel = new QLabel(this);
    m_deviceLabel = new QLabel(this);
    m_progress = new QProgressBar(this);
    m_progress->setMaximumWidth(200);
    m_progress->setVisible(false);
    m_cancelButton = new QToolButton(this);
    m_cancelButton->setText(tr("Cancel"));
    m_cancelButton->setToolTip(tr("Stop computing the preview"));
    m_cancelButton->setVisible(false);
    statusBar()->addWidget(m_statsLabel, 1);
    statusBar()->addPermanentWidget(m_deviceLabel);
    statusBar()->addPermanentWidget(m_progress);
    statusBar()->addPermanentWidget(m_cancelButton);
    connect(m_cancelButton, &QToolButton::clicked, this, &MainWindow::cancelPreview);

    buildActions();

    for (auto* w : {static_cast<QFutureWatcherBase*>(&m_bakeWatcher), static_cast<QFutureWatcherBase*>(&m_applyWatcher)}) {
        connect(w, &QFutureWatcherBase::progressRangeChanged, m_progress, &QProgressBar::setRange);
        connect(w, &QFutureWatcherBase::progressValueChanged, m_progress, &QProgressBar::setValue);
    }
    connect(&m_bakeWatcher, &QFutureWatcherBase::finished, this, &MainWindow::onBakeFinished);
    connect(&m_applyWatcher, &QFutureWatcherBase::finished, this, &MainWindow::onApplyFinished);

    m_substrateRow = std::max(0, m_substrates->rowOf(QString::fromLatin1(kDefaultSubstrateId)));
    m_substrateBox->setCurrentIndex(m_substrateRow);
    connect(m_substrateBox, &QComboBox::currentIndexChanged, this, [this](int row) {
        if (m_applyingUndo || row < 0 || row == m_substrateRow)
            return;
        const int from = m_substrateRow;
        m_undo->push(new SettingCommand(
            tr("Change skin to %1").arg(QString::fromStdString(m_substrates->substrate(row).name)),
            [this, row] { applySubstrateRow(row); }, [this, from] { applySubstrateRow(from); }));
    });
    connect(m_strategyBox, &QComboBox::currentIndexChanged, this, [this](int i) {
        const auto st = static_cast<MappingStrategy>(m_strategyBox->itemData(i).toInt());
        if (m_applyingUndo || st == m_strategy)
            return;
        const MappingStrategy from = m_strategy;
        m_undo->push(new SettingCommand(tr("Use %1 mapping").arg(strategyName(st)),
                                        [this, st] { applyStrategy(st); }, [this, from] { applyStrategy(from); }));
    });

    m_deviceLabel->setText(tr("Device: %1").arg(QString::fromStdString(m_device.name)));
    if (QSettings().value(QStringLiteral("highAccuracyPreview"), false).toBool()) {
        m_lutSize = 65;
        const QSignalBlocker block(m_highAccuracy);
        m_highAccuracy->setChecked(true);
    }
    m_view->setToolTip(tr("Sample design. Open your own with File ▸ Open or drop it here."));
    setDesign(std::make_shared<const Image>(sampleDesign()), QString());
}

MainWindow::~MainWindow() {
    m_bake.cancel();
    m_job.future.cancel();
    m_bake.waitForFinished();
    m_job.future.waitForFinished();
}

void MainWindow::buildActions() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* open = file->addAction(tr("&Open Design…"), this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open Design"), QString(), designFileFilter());
        if (!path.isEmpty())
            openDesign(path);
    });
    open->setShortcut(QKeySequence::Open);
    m_recentMenu = file->addMenu(tr("Open &Recent"));
    rebuildRecentMenu();
    QAction* exportAct = file->addAction(tr("&Export Preview…"), this, &MainWindow::exportPreview);
    exportAct->setShortcut(QKeySequence(tr("Ctrl+E")));
    file->addAction(tr("Export Soft-Proof &LUT (.cube)…"), this, &MainWindow::exportLut);
    file->addSeparator();
    file->addAction(tr("Load &Skin File…"), this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Load Skin (Substrate) File"), QString(),
                                                          tr("Substrates (*.json);;All files (*)"));
        if (path.isEmpty())
            return;
        auto s = loadSubstrateFile(path.toStdString());
        if (!s) {
            showError(tr("Cannot load skin"), QString::fromStdString(s.error().message));
            return;
        }
        const int row = m_substrates->addSubstrate(*s);
        m_substrateBox->setCurrentIndex(row);
    });
    file->addAction(tr("Load &Device File…"), this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Load Device File"), QString(),
                                                          tr("Devices (*.json);;All files (*)"));
        if (!path.isEmpty())
            openDevice(path);
    });
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = m_undo->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = m_undo->createRedoAction(this, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    edit->addAction(undo);
    edit->addAction(redo);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    m_highAccuracy = view->addAction(tr("&High-Accuracy Preview (65³ LUT)"));
    m_highAccuracy->setCheckable(true);
    m_highAccuracy->setToolTip(tr("Bake the preview on a 65³ grid: slower to prepare, closer to the exact prediction"));
    connect(m_highAccuracy, &QAction::toggled, this, [this](bool on) {
        QSettings().setValue(QStringLiteral("highAccuracyPreview"), on);
        setLutSize(on ? 65 : 33);
    });

    QMenu* tools = menuBar()->addMenu(tr("&Tools"));
    QAction* prepareTattoo = tools->addAction(tr("Prepare &Tattoo Job…"), this, &MainWindow::openFabricationDialog);
    prepareTattoo->setShortcut(QKeySequence(tr("Ctrl+Shift+T")));
    prepareTattoo->setToolTip(tr("Size and place the design on the bed, plan the toolpaths and see the time"));
    QAction* calibrate = tools->addAction(tr("&Calibrate…"), this, &MainWindow::openCalibrationWizard);
    calibrate->setShortcut(QKeySequence(tr("Ctrl+Shift+K")));
    calibrate->setToolTip(tr("Calibrate the machine and inks, or add a skin, from measured patches"));

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About Skin-Screen Studio"), this, [this] {
        QMessageBox::about(this, tr("About Skin-Screen Studio"),
                           tr("<b>Skin-Screen Studio %1</b><p>Predicts how a colour tattoo will look "
                              "on a given skin (Kubelka–Munk with the skin as one more ink) and "
                              "prepares it for a CNC tattoo machine.</p><p>The bundled device is a "
                              "virtual reference until you calibrate your own machine.</p>")
                               .arg(QApplication::applicationVersion()));
    });

    QToolBar* bar = addToolBar(tr("Main"));
    bar->setObjectName(QStringLiteral("mainToolBar"));
    bar->addAction(open);
    bar->addSeparator();
    bar->addWidget(new QLabel(tr("Skin: "), this));
    bar->addWidget(m_substrateBox);
    bar->addWidget(new QLabel(tr(" Mapping: "), this));
    bar->addWidget(m_strategyBox);
    bar->addWidget(new QLabel(tr(" View: "), this));
    bar->addWidget(m_viewBox);
    bar->addSeparator();
    bar->addAction(undo);
    bar->addAction(redo);
}

bool MainWindow::openDesign(const QString& path) {
    ImageInfo info;
    auto img = loadDesign(path, &info);
    if (!img) {
        showError(tr("Cannot open design"), QString::fromStdString(img.error().message));
        return false;
    }
    m_undo->push(new SetDesignCommand(this, std::make_shared<const Image>(std::move(img).value()), path));
    addRecentFile(path);
    statusBar()->showMessage(tr("Opened %1 (%2).").arg(QFileInfo(path).fileName(),
                                                      QString::fromStdString(info.colourNote)), 6000);
    return true;
}

bool MainWindow::selectSubstrate(const QString& id) {
    const int row = m_substrates->rowOf(id);
    if (row < 0)
        return false;
    m_substrateBox->setCurrentIndex(row);
    return true;
}

bool MainWindow::openDevice(const QString& path) {
    auto d = loadDeviceFile(path.toStdString());
    if (!d) {
        showError(tr("Cannot load device"), QString::fromStdString(d.error().message));
        return false;
    }
    useDevice(*d);
    return true;
}

FabricationDialog* MainWindow::openFabricationDialog() {
    if (!m_design) {
        showError(tr("Nothing to tattoo"), tr("Open a design first."));
        return nullptr;
    }
    JobRequest r;
    r.device = m_device;
    r.substrate = m_substrates->substrate(m_substrateRow);
    r.strategy = m_strategy;
    r.designSource = m_designPath;
    r.lutSize = m_lutSize; // View ▸ High-Accuracy Preview plans the job from the same 65³ table
    auto* d = new FabricationDialog(m_design, r, this);
    d->setAttribute(Qt::WA_DeleteOnClose);
    // A prepared job goes to the machine panel, saved where its log and checkpoint can live.
    connect(d, &FabricationDialog::prepared, this, [this, d](bool ok) {
        if (!ok || !d->job()) return;
        const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/jobs");
        QDir().mkpath(dir);
        const QString path = dir + QStringLiteral("/%1.job.json").arg(QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss")));
        QString error;
        if (!d->saveJob(path, &error)) {
            statusBar()->showMessage(tr("The job could not be saved for the machine: %1").arg(error), 8000);
            return;
        }
        m_machinePanel->setJob(std::make_shared<const TattooJob>(*d->job()), path);
        statusBar()->showMessage(tr("Job ready in the Machine panel (%1).").arg(QFileInfo(path).fileName()), 8000);
    });
    d->open();
    return d;
}

CalibrationWizard* MainWindow::openCalibrationWizard() {
    auto* w = new CalibrationWizard(m_device, this);
    w->setAttribute(Qt::WA_DeleteOnClose);
    connect(w, &QDialog::accepted, this, [this, w] {
        if (!w->useInStudio())
            return;
        if (auto d = w->calibratedDevice())
            useDevice(*d);
        else if (auto s = w->calibratedSkin())
            useSubstrate(*s);
    });
    w->open();
    return w;
}

void MainWindow::useSubstrate(const Substrate& substrate) {
    const int row = m_substrates->addSubstrate(substrate);
    m_gamutCache.clear();
    m_substrateBox->setCurrentIndex(row);
}

void MainWindow::useDevice(const Device& device) {
    m_device = device;
    ++m_deviceVersion;
    m_whiteGamut.reset();
    m_gamutCache.clear();
    m_deviceLabel->setText(tr("Device: %1").arg(QString::fromStdString(m_device.name)));
    schedulePreview();
}

QString MainWindow::currentSubstrateId() const {
    return QString::fromStdString(m_substrates->substrate(m_substrateRow).id);
}

bool MainWindow::isPreviewRunning() const { return m_shownGeneration != m_generation; }

void MainWindow::setDesign(std::shared_ptr<const Image> design, const QString& path) {
    m_design = std::move(design);
    m_designPath = path;
    // Large designs get a view-sized proxy shown first, then the full resolution.
    m_proxy = m_design->pixelCount() > 1'500'000
                  ? std::make_shared<const Image>(proxyOf(*m_design, 1024))
                  : nullptr;
    m_view->setOriginal(toQImage(*m_design), SubstrateListModel::swatch(m_substrates->substrate(m_substrateRow)));
    m_gamutPanel->setDesignColours(designColours(*m_design));
    updateTitle();
    schedulePreview();
}

void MainWindow::applySubstrateRow(int row) {
    m_substrateRow = row;
    m_applyingUndo = true;
    m_substrateBox->setCurrentIndex(row);
    m_applyingUndo = false;
    m_view->setOriginal(toQImage(*m_design), SubstrateListModel::swatch(m_substrates->substrate(row)));
    updateTitle();
    schedulePreview();
}

void MainWindow::selectStrategy(MappingStrategy strategy) {
    m_strategyBox->setCurrentIndex(m_strategyBox->findData(static_cast<int>(strategy)));
}

void MainWindow::applyStrategy(MappingStrategy strategy) {
    m_strategy = strategy;
    m_applyingUndo = true;
    m_strategyBox->setCurrentIndex(m_strategyBox->findData(static_cast<int>(strategy)));
    m_applyingUndo = false;
    schedulePreview();
}

void MainWindow::setLutSize(int size) {
    if (size == m_lutSize)
        return;
    m_lutSize = size;
    if (m_highAccuracy && m_highAccuracy->isChecked() != (size == 65)) {
        const QSignalBlocker block(m_highAccuracy);
        m_highAccuracy->setChecked(size == 65);
    }
    schedulePreview();
}

void MainWindow::setViewMode(CompareView::Mode mode) {
    m_viewBox->setCurrentIndex(m_viewBox->findData(static_cast<int>(mode)));
}

bool MainWindow::busy() const { return m_bake.isRunning() || m_job.future.isRunning(); }

void MainWindow::schedulePreview() {
    if (!m_design)
        return;
    ++m_generation;
    if (busy()) { // the running work stops at its next slice; finished() starts the new one
        m_bake.cancel();
        m_job.future.cancel();
    } else {
        startPreviewJob();
    }
}

void MainWindow::startPreviewJob() {
    m_jobGeneration = m_generation;
    const Key key{m_substrateRow, m_strategy, m_deviceVersion, m_lutSize};
    m_progress->setVisible(true);
    m_cancelButton->setVisible(true);
    if (m_ctx && key == m_ctxKey && m_ctxBaked) { // only the design changed
        if (m_proxy) // a first look through the table as it is, refined for the last design
            startApply(m_ctx, true, Stage::ProxyApply);
        else if (m_ctx->focus != m_design)
            startRefocus();
        else
            startApply(m_ctx, false, Stage::FullApply);
        return;
    }
    const Substrate& substrate = m_substrates->substrate(m_substrateRow);
    m_ctx = PreviewContext::create(m_device, substrate, m_strategy, m_lutSize);
    m_quickCtx = PreviewContext::create(m_device, substrate, m_strategy, 17);
    m_ctx->focus = m_design; // refined where the design's colours are
    m_quickCtx->focus = m_proxy ? m_proxy : m_design; // what the first look is applied to
    if (auto it = m_gamutCache.find({m_deviceVersion, m_substrateRow}); it != m_gamutCache.end())
        m_quickCtx->skinGamut = it->second;
    if (m_whiteGamut)
        m_quickCtx->whiteGamut = m_whiteGamut;
    m_ctxKey = key;
    m_ctxBaked = false;
    m_statsLabel->setText(tr("Preparing %1 on %2…").arg(strategyName(m_strategy), QString::fromStdString(substrate.name)));
    m_stage = Stage::QuickBake;
    m_bake = startLutBake(m_quickCtx);
    m_bakeWatcher.setFuture(m_bake);
}

void MainWindow::startRefocus() {
    m_ctx = refocusedContext(*m_ctx, m_design);
    m_stage = Stage::FullBake;
    m_bake = startLutBake(m_ctx);
    m_bakeWatcher.setFuture(m_bake);
}

void MainWindow::startApply(std::shared_ptr<PreviewContext> ctx, bool onProxy, Stage stage) {
    m_stage = stage;
    m_job = startLutApply(std::move(ctx), onProxy ? m_proxy : m_design);
    m_applyWatcher.setFuture(m_job.future);
}

void MainWindow::onBakeFinished() {
    if (m_jobGeneration != m_generation) {
        startPreviewJob();
        return;
    }
    if (m_bake.isCanceled()) {
        m_progress->setVisible(false);
        m_cancelButton->setVisible(false);
        m_stage = Stage::Idle;
        m_shownGeneration = m_generation; // the user chose to stop; nothing more is coming
        m_statsLabel->setText(tr("Preview cancelled."));
        return;
    }
    if (m_stage == Stage::QuickBake) {
        // Share what the quick bake built with the full one and with later settings.
        m_ctx->pipeline = m_quickCtx->pipeline;
        m_ctx->skinGamut = m_quickCtx->skinGamut;
        m_ctx->whiteGamut = m_quickCtx->whiteGamut;
        m_whiteGamut = m_quickCtx->whiteGamut;
        m_gamutCache[{m_deviceVersion, m_substrateRow}] = m_quickCtx->pipeline->sharedGamut();
        updateGamutPanel();
        startApply(m_quickCtx, m_proxy != nullptr, Stage::QuickApply);
        return;
    }
    m_ctxBaked = true;
    startApply(m_ctx, false, Stage::FullApply);
}

void MainWindow::onApplyFinished() {
    if (m_jobGeneration != m_generation) {
        startPreviewJob();
        return;
    }
    if (m_job.future.isCanceled()) {
        m_progress->setVisible(false);
        m_cancelButton->setVisible(false);
        m_stage = Stage::Idle;
        m_shownGeneration = m_generation;
        m_statsLabel->setText(tr("Preview cancelled."));
        return;
    }
    const PreviewImages& out = *m_job.output;
    const QImage predicted = toQImage(out.predicted);
    const QImage heat = toQImage(skinscreen::heatMapImage(out, *m_job.design));
    const QImage overlay = overlayImage(predicted, out);
    m_view->setPrediction(predicted, overlay, heat);
    if (m_stage == Stage::QuickApply || m_stage == Stage::ProxyApply) {
        ++m_proxyShown; // a first look: 17³ LUT and/or view-sized proxy
        if (m_stage == Stage::QuickApply) {
            m_stage = Stage::FullBake;
            m_bake = startLutBake(m_ctx);
            m_bakeWatcher.setFuture(m_bake);
        } else if (m_ctxBaked && m_ctx->focus != m_design) {
            startRefocus();
        } else {
            startApply(m_ctx, false, Stage::FullApply);
        }
        return;
    }
    m_stage = Stage::Idle;
    m_progress->setVisible(false);
    m_cancelButton->setVisible(false);
    m_shownGeneration = m_jobGeneration;
    m_predictedImage = predicted;
    m_heatImage = heat;
    m_overlayImage = overlay;
    m_lastStats = m_job.future.result();
    std::size_t oog = 0;
    for (std::uint8_t v : out.outOfGamut)
        oog += v;
    m_statsLabel->setText(tr("%1 on %2: ΔE00 mean %3, std %4, max %5; %6 % of the inked area cannot show")
                              .arg(strategyName(m_ctx->strategy), QString::fromStdString(m_ctx->substrate.name))
                              .arg(m_lastStats.meanDeltaE00(), 0, 'f', 2)
                              .arg(m_lastStats.stdDeltaE00(), 0, 'f', 2)
                              .arg(m_lastStats.maxDeltaE00, 0, 'f', 2)
                              .arg(m_lastStats.pixels ? 100.0 * double(oog) / double(m_lastStats.pixels) : 0.0, 0, 'f', 1));
    emit previewFinished();
}

void MainWindow::updateGamutPanel() {
    if (!m_ctx || !m_ctx->pipeline)
        return;
    std::shared_ptr<const GamutDescriptor> skin(m_ctx, &m_ctx->pipeline->gamut());
    m_gamutPanel->setGamuts(skin, QString::fromStdString(m_ctx->substrate.name), m_ctx->whiteGamut);
}

void MainWindow::cancelPreview() {
    m_jobGeneration = m_generation; // a pending change is cancelled too
    m_bake.cancel();
    m_job.future.cancel();
}

void MainWindow::exportLut() {
    if (!m_ctx || !m_ctxBaked) {
        showError(tr("Nothing to export"), tr("Wait until the preview has been computed."));
        return;
    }
    const QString name = QStringLiteral("%1-%2.cube").arg(QString::fromStdString(m_ctx->substrate.id),
                                                          QString::fromStdString(toString(m_ctx->strategy)));
    const QString path = QFileDialog::getSaveFileName(this, tr("Export Soft-Proof LUT"), name, tr("3D LUT (*.cube)"));
    if (path.isEmpty())
        return;
    const std::string title = "Skin-Screen: " + m_ctx->substrate.name + ", " + toString(m_ctx->strategy);
    if (Status s = writeCubeFile(path.toStdString(), m_ctx->lut, title); !s)
        showError(tr("Cannot export"), QString::fromStdString(s.error().message));
    else
        statusBar()->showMessage(tr("Exported %1").arg(path), 4000);
}

void MainWindow::exportPreview() {
    if (m_predictedImage.isNull() || !m_job.output) {
        showError(tr("Nothing to export"), tr("Wait until the preview has been computed."));
        return;
    }
    const QString path = QFileDialog::getSaveFileName(this, tr("Export Preview"), QStringLiteral("preview.png"),
                                                      tr("PNG (*.png);;TIFF (*.tif *.tiff)"));
    if (path.isEmpty())
        return;
    if (Status s = saveImage(path.toStdString(), m_job.output->predicted, 8); !s)
        showError(tr("Cannot export"), QString::fromStdString(s.error().message));
    else
        statusBar()->showMessage(tr("Exported %1").arg(path), 4000);
}

QStringList MainWindow::recentFiles() const {
    return QSettings().value(QStringLiteral("recentFiles")).toStringList();
}

void MainWindow::addRecentFile(const QString& path) {
    QStringList list = recentFiles();
    const QString abs = QFileInfo(path).absoluteFilePath();
    list.removeAll(abs);
    list.prepend(abs);
    while (list.size() > 8)
        list.removeLast();
    QSettings().setValue(QStringLiteral("recentFiles"), list);
    rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
    m_recentMenu->clear();
    const QStringList list = recentFiles();
    for (const QString& f : list)
        m_recentMenu->addAction(QFileInfo(f).fileName(), this, [this, f] { openDesign(f); })->setToolTip(f);
    m_recentMenu->setEnabled(!list.isEmpty());
}

void MainWindow::updateTitle() {
    const QString name = m_designPath.isEmpty() ? tr("Sample: fish") : QFileInfo(m_designPath).fileName();
    setWindowTitle(tr("%1 on %2 — Skin-Screen Studio")
                       .arg(name, QString::fromStdString(m_substrates->substrate(m_substrateRow).name)));
}

void MainWindow::showError(const QString& title, const QString& message) {
    if (QApplication::platformName() == QLatin1String("offscreen")) {
        // Tests and headless runs: no modal dialog that nobody can close.
        statusBar()->showMessage(title + QStringLiteral(": ") + message);
        qWarning("%s: %s", qPrintable(title), qPrintable(message));
        return;
    }
    QMessageBox::warning(this, title, message);
}

bool MainWindow::canAcceptUrls(const QList<QUrl>& urls) {
    for (const QUrl& url : urls)
        if (url.isLocalFile() && isSupportedDesignFile(url.toLocalFile()))
            return true;
    return false;
}

bool MainWindow::openDroppedUrls(const QList<QUrl>& urls) {
    for (const QUrl& url : urls)
        if (url.isLocalFile() && isSupportedDesignFile(url.toLocalFile()))
            return openDesign(url.toLocalFile());
    return false;
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
    if (event->mimeData()->hasUrls() && canAcceptUrls(event->mimeData()->urls()))
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
    if (openDroppedUrls(event->mimeData()->urls()))
        event->acceptProposedAction();
}

void MainWindow::closeEvent(QCloseEvent* event) {
    m_jobGeneration = m_generation;
    m_bake.cancel();
    m_job.future.cancel();
    m_bake.waitForFinished();
    m_job.future.waitForFinished();
    event->accept();
}

void MainWindow::keyPressEvent(QKeyEvent* event) {
    if (event->key() == Qt::Key_T && m_view->mode() == CompareView::Mode::Toggle) {
        m_view->setShowingOriginal(!m_view->showingOriginal());
        return;
    }
    QMainWindow::keyPressEvent(event);
}

} // namespace skinscreen::ui
