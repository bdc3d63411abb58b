#include "mainwindow.h"
#include "taskwatcher.h"
#include "designcolourbutton.h"
#include "displaycolour.h"
#include "displaycolour.h"
#include "errortext.h"

#include "recolourcontroller.h"
#include "recolourpanel.h"
#include "coverupcontroller.h"
#include "coveruppanel.h"

#include "calibrationwizard.h"
#include "designloader.h"
#include "documentmanager.h"
#include "fabricationdialog.h"
#include "gamutpanel.h"
#include "inklabdialog.h"
#include "tryonpanel.h"
#include "tryonview.h"
#include "ageingpanel.h"
#include "ageingview.h"

#include <QStackedWidget>
#include "machinepanel.h"
#include "preferences.h"
#include "replicatedialog.h"
#include "skinfromphotodialog.h"
#include "skinpanel.h"

#include <skinscreen/fabrication/job.h>
#include <skinscreen/fabrication/jobbuilder.h>
#include <skinscreen/io/materialio.h>
#include <skinscreen/library/library.h>

#include <QAction>
#include <QFile>
#include <QVBoxLayout>
#include <QTextBrowser>
#include <QDialog>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDateTime>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QKeyEvent>
#include <QLabel>
#include <QMenuBar>
#include <QMimeData>
#include <QProgressBar>
#include <QScrollArea>
#include <QSettings>
#include <QSignalBlocker>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>

#include <functional>

namespace skinscreen::ui {

namespace {

// The view box's entry for the try-on: not a CompareView mode (the canvas shows the TryOnView).
constexpr int kTryOnViewMode = 1000;
// The same for the ageing view (an AgeingView).
constexpr int kAgeingViewMode = 1001;
// Designs larger than this are drawn from the preview's tiles of them (no whole display image).
constexpr std::size_t kTiledOriginalFrom = 1'500'000;

// A few hundred distinct colours of a design, for the gamut panel.
std::vector<Lab> designColours(const TiledImage& img) {
    std::vector<Lab> out;
    std::vector<std::uint32_t> seen;
    const int step = std::max(1, int(std::sqrt(double(img.pixelCount()) / 4000.0)));
    float p[4];
    for (int y = 0; y < img.height(); y += step)
        for (int x = 0; x < img.width(); x += step) {
            img.readPixel(0, x, y, p);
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

} // namespace

namespace {
// A panel wider or taller than its dock scrolls in it (as Krita's dockers do), so that the docks
// can start narrow and leave the width to the canvas.
QWidget* scrollable(QWidget* panel) {
    auto* area = new QScrollArea;
    area->setFrameShape(QFrame::NoFrame);
    area->setWidgetResizable(true);
    area->setWidget(panel);
    return area;
}
} // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent), m_doc(new StudioDocument(this)) {
    setAcceptDrops(true);
    resize(1280, 760);
    QString prefWarning;
    Preferences::load().applyTo(*m_doc, &prefWarning); // defaults of a new document, not edits
    m_preview = new PreviewController(m_doc, this);
    applyMonitorPreference(&prefWarning);
    // Everything on screen goes through the monitor transform: draw it all again when it changes.
    connect(DisplayColour::instance(), &DisplayColour::monitorChanged, this, [this] {
        onDesignChanged();
        m_preview->redraw();
        for (QWidget* w : findChildren<QWidget*>()) w->update();
    });
    m_files = new DocumentManager(m_doc, m_preview, this);
    m_autosave = new Autosave(m_doc, Autosave::defaultFolder(), this);
    connect(m_autosave, &Autosave::failed, this, [this](const QString& m) { showStatus(m, 8000); });

    // The canvas: the design and its prediction, or (the "Try on" view mode) the client's photo.
    m_centre = new QStackedWidget(this);
    m_view = new CompareView(m_centre);
    m_tryOnView = new TryOnView(m_centre);
    m_ageingView = new AgeingView(m_centre);
    m_centre->addWidget(m_view);
    m_centre->addWidget(m_tryOnView);
    m_centre->addWidget(m_ageingView);
    setCentralWidget(m_centre);

    m_gamutPanel = new GamutPanel(this);
    auto* dock = new QDockWidget(tr("Gamut"), this);
    dock->setObjectName(QStringLiteral("gamutDock"));
    dock->setWidget(m_gamutPanel);
    addDockWidget(Qt::RightDockWidgetArea, dock);

    m_skinPanel = new SkinPanel(m_doc, this);
    auto* skinDock = new QDockWidget(tr("Skin"), this);
    skinDock->setObjectName(QStringLiteral("skinDock"));
    skinDock->setWidget(m_skinPanel);
    addDockWidget(Qt::LeftDockWidgetArea, skinDock);
    connect(m_skinPanel, &SkinPanel::skinChosen, this, &MainWindow::selectSubstrate);
    connect(m_skinPanel, &SkinPanel::pickFromPhotoRequested, this, &MainWindow::openSkinFromPhoto);
    connect(m_skinPanel, &SkinPanel::importSpectrumRequested, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Import Measured Skin Spectrum"), QString(),
                                                          tr("Spectral measurements (*.txt *.cgats *.ti3 *.it8);;All files (*)"));
        if (!path.isEmpty()) importSkinSpectrum(path);
    });
    connect(m_skinPanel, &SkinPanel::loadSkinFileRequested, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Load Skin (Substrate) File"), QString(),
                                                          tr("Substrates (*.json);;All files (*)"));
        if (!path.isEmpty()) loadSkinFile(path);
    });

    m_recolour = new RecolourController(m_doc, m_preview, this);
    m_recolourPanel = new RecolourPanel(m_recolour, this);
    m_recolourDock = new QDockWidget(tr("Recolour"), this);
    m_recolourDock->setObjectName(QStringLiteral("recolourDock"));
    m_recolourDock->setWidget(scrollable(m_recolourPanel));
    addDockWidget(Qt::LeftDockWidgetArea, m_recolourDock);
    connect(m_view, &CompareView::pixelClicked, this, [this](const QPoint& px) {
        const int key = m_recolour->keyAt(px);
        if (key < 0) return; // bare skin
        m_recolour->pick(key);
        m_recolourDock->show();
        m_recolourDock->raise();
    });
    connect(m_recolour, &RecolourController::marksChanged, m_view, &CompareView::setMarks);
    connect(m_recolourPanel, &RecolourPanel::proposalHovered, this, [this](int i) {
        if (i < 0) endRecolourPreview();
        else m_recolour->requestProposalPreview(i); // on the pool: livePreviewReady shows it
    });
    connect(m_recolourPanel, &RecolourPanel::pickerColour, this, [this](const QColor& c) {
        const int key = m_recolour->picked();
        const auto near = c.isValid() && key >= 0 ? m_recolour->nearestInGamut({c.redF(), c.greenF(), c.blueF()}) : std::nullopt;
        if (!near) {
            endRecolourPreview();
            return;
        }
        std::vector<Rgb> colours = m_recolour->currentColours();
        colours[std::size_t(key)] = near->design;
        m_recolour->requestLivePreview(colours); // on the pool: livePreviewReady shows it
    });
    connect(m_recolour, &RecolourController::livePreviewReady, this,
            [this](const QImage& design, const QImage& predicted) { showRecolourPreview({design, predicted}); });

    m_coverup = new CoverupController(m_doc, this);
    m_coverupPanel = new CoverupPanel(m_coverup, m_doc, this);
    m_tryOnPanel = new TryOnPanel(m_doc, m_preview, m_tryOnView, this);
    connect(m_preview, &PreviewController::finished, m_tryOnPanel, &TryOnPanel::refreshLayer);
    connect(m_tryOnPanel, &TryOnPanel::pickSkinRequested, this, [this] {
        // Skin ▸ Pick from Photo on the try-on's photo, the skin under the design picked already.
        SkinFromPhotoDialog* d = openSkinFromPhoto();
        d->setPhoto(*m_tryOnPanel->photo());
        d->pickSkin(m_tryOnPanel->skinUnderDesign());
    });
    m_tryOnDock = new QDockWidget(tr("Try On"), this);
    m_tryOnDock->setObjectName(QStringLiteral("tryOnDock"));
    m_tryOnDock->setWidget(scrollable(m_tryOnPanel));
    addDockWidget(Qt::LeftDockWidgetArea, m_tryOnDock);
    m_ageingPanel = new AgeingPanel(m_doc, m_preview, m_ageingView, this);
    connect(m_preview, &PreviewController::finished, m_ageingPanel, &AgeingPanel::refresh);
    m_ageingDock = new QDockWidget(tr("Ageing"), this);
    m_ageingDock->setObjectName(QStringLiteral("ageingDock"));
    m_ageingDock->setWidget(scrollable(m_ageingPanel));
    addDockWidget(Qt::LeftDockWidgetArea, m_ageingDock);
    m_coverupDock = new QDockWidget(tr("Cover-up"), this);
    m_coverupDock->setObjectName(QStringLiteral("coverupDock"));
    m_coverupDock->setWidget(scrollable(m_coverupPanel));
    addDockWidget(Qt::LeftDockWidgetArea, m_coverupDock);
    tabifyDockWidget(m_recolourDock, m_coverupDock);
    tabifyDockWidget(m_coverupDock, m_tryOnDock);
    tabifyDockWidget(m_tryOnDock, m_ageingDock);
    m_recolourDock->raise();
    connect(m_doc, &StudioDocument::coverupChanged, this, [this] {
        if (m_doc->coverup()) {
            m_coverupDock->show();
            m_coverupDock->raise();
        }
    });
    // The cover-up on the main canvas (issue 31, item 10): its pictures in the cover-up view
    // modes, and a drag of the old tattoo there is an alignment edit (undoable, as the panel's).
    connect(m_coverup, &CoverupController::outcomeChanged, this, [this] {
        const auto o = m_coverup->outcome();
        if (!m_doc->coverup() || !o) {
            m_view->setCoverup({}, {}, {}, {}, 0);
            return;
        }
        if (!m_coverup->isCurrent()) return; // the last plan stays until the new one is ready
        m_view->setCoverup(ViewImage{o->oldOnSkin, {}, {}}, ViewImage{o->planned, {}, {}}, ViewImage{o->rule, {}, {}}, o->designImage,
                           m_doc->coverup()->opacity);
    });
    connect(m_view, &CompareView::oldTattooDragged, this, [this](const QPointF& d) {
        if (const auto& c = m_doc->coverup()) m_coverup->setAlignment(c->dx + d.x(), c->dy + d.y(), c->scale);
    });
    connect(m_coverupPanel, &CoverupPanel::showOnCanvasRequested, this, [this] { setViewMode(CompareView::Mode::CoverupAlign); });

    m_machinePanel = new MachinePanel(this);
    m_machineDock = new QDockWidget(tr("Machine"), this);
    m_machineDock->setObjectName(QStringLiteral("machineDock"));
    m_machineDock->setWidget(scrollable(m_machinePanel));
    addDockWidget(Qt::RightDockWidgetArea, m_machineDock);
    // At the machine the panel is what matters: once raised, its dock is at least as wide as the
    // panel's controls need (a fifth of the window cut off the jog pad and the job's buttons).
    connect(m_machineDock, &QDockWidget::visibilityChanged, this, [this](bool visible) {
        if (!visible || m_machineDock->isFloating()) return;
        const int need = m_machinePanel->minimumSizeHint().width() + 24;
        if (m_machineDock->width() < need) resizeDocks({m_machineDock}, {need}, Qt::Horizontal);
    });
    tabifyDockWidget(dock, m_machineDock);
    dock->raise();

    buildToolbarAndStatus();

    buildActions();
    connect(m_files, &DocumentManager::statusMessage, this, [this](const QString& text, int ms) { showStatus(text, ms); });
    connect(m_files, &DocumentManager::recentFilesChanged, this, &MainWindow::rebuildRecentMenu);
    // A large design shows as it decodes: its rows so far, and their look on the skin.
    connect(m_files, &DocumentManager::designDecoding, this, [this](std::shared_ptr<const Image> proxy, const QSize& size) {
        m_view->setDesignSize(size);
        m_shownOriginal = ViewImage{toDisplayImage(*proxy), {}, {}};
        m_view->setOriginal(m_shownOriginal, SubstrateListModel::swatch(m_doc->substrate()));
        m_preview->previewProxy(std::move(proxy));
    });

    wirePreview();
    wireDocument();

    m_deviceLabel->setText(tr("Device: %1").arg(QString::fromStdString(m_doc->device().name)));
    if (!prefWarning.isEmpty()) showStatus(prefWarning, 10000);
    {
        const QSignalBlocker block(m_highAccuracy);
        m_highAccuracy->setChecked(m_doc->lutSize() == 65);
    }
    syncSubstrateBox();
    syncStrategyBox();
    m_view->setToolTip(tr("Sample design. Open your own with File ▸ Open or drop it here."));
    onDesignChanged();
    restoreLayout();
}

// The skin, strategy and view choosers, and the status bar (statistics, device, progress, Cancel).
void MainWindow::buildToolbarAndStatus() {
    m_substrateBox = new QComboBox(this);
    m_substrateBox->setModel(m_doc->substrateModel());
    m_substrateBox->setToolTip(tr("The client's skin (substrate)"));
    m_substrateBox->setMinimumContentsLength(20);

    m_strategyBox = new QComboBox(this);
    for (MappingStrategy st : allMappingStrategies())
        m_strategyBox->addItem(strategyDisplayName(st), static_cast<int>(st));
    m_strategyBox->setToolTip(tr("How colours the skin cannot show are brought into its gamut"));

    m_viewBox = new QComboBox(this);
    m_viewBox->addItem(tr("Side by side"), int(CompareView::Mode::SideBySide));
    m_viewBox->addItem(tr("Split"), int(CompareView::Mode::Split));
    m_viewBox->addItem(tr("Toggle"), int(CompareView::Mode::Toggle));
    m_viewBox->addItem(tr("Out of gamut"), int(CompareView::Mode::OutOfGamut));
    m_viewBox->addItem(tr("ΔE00 heat map"), int(CompareView::Mode::HeatMap));
    m_viewBox->addItem(tr("Cover-up: align"), int(CompareView::Mode::CoverupAlign));
    m_viewBox->addItem(tr("Cover-up: plan"), int(CompareView::Mode::CoverupPlan));
    m_viewBox->addItem(tr("Cover-up: plan vs rule of thumb"), int(CompareView::Mode::CoverupRule));
    m_viewBox->addItem(tr("Try on: the client's photo"), kTryOnViewMode);
    m_viewBox->addItem(tr("Ageing: in years"), kAgeingViewMode);
    connect(m_viewBox, &QComboBox::currentIndexChanged, this, [this](int i) {
        const int mode = m_viewBox->itemData(i).toInt();
        m_ageingPanel->setActive(mode == kAgeingViewMode);
        if (mode == kAgeingViewMode) {
            m_centre->setCurrentWidget(m_ageingView);
            m_ageingDock->show();
            m_ageingDock->raise();
            return;
        }
        if (mode == kTryOnViewMode) {
            m_centre->setCurrentWidget(m_tryOnView);
            m_tryOnDock->show();
            m_tryOnDock->raise();
            return;
        }
        m_centre->setCurrentWidget(m_view);
        m_view->setMode(static_cast<CompareView::Mode>(mode));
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
    m_designColour = new DesignColourButton(m_doc, this);
    statusBar()->addPermanentWidget(m_designColour);
    statusBar()->addPermanentWidget(m_deviceLabel);
    statusBar()->addPermanentWidget(m_progress);
    statusBar()->addPermanentWidget(m_cancelButton);
    connect(m_cancelButton, &QToolButton::clicked, m_preview, &PreviewController::cancel);
}

// The preview's work, shown.
void MainWindow::wirePreview() {
    connect(m_preview, &PreviewController::progressRange, m_progress, &QProgressBar::setRange);
    connect(m_preview, &PreviewController::progressValue, m_progress, &QProgressBar::setValue);
    connect(m_preview, &PreviewController::busyChanged, this, [this](bool busy) {
        m_progress->setVisible(busy);
        m_cancelButton->setVisible(busy);
    });
    connect(m_preview, &PreviewController::statusText, m_statsLabel, &QLabel::setText);
    connect(m_preview, &PreviewController::imagesReady, this,
            [this](const ViewImage& predicted, const ViewImage& overlay, const ViewImage& heat, bool) {
                m_shownPredicted = predicted, m_shownOverlay = overlay, m_shownHeat = heat;
                m_view->setPrediction(predicted, overlay, heat);
            });
    connect(m_preview, &PreviewController::designPictureReady, this, [this](const ViewImage& design) {
        const auto shown = m_doc->effectiveDesign();
        if (!shown || shown->pixelCount() <= kTiledOriginalFrom || design.size() != QSize(shown->width(), shown->height())) return;
        m_shownOriginal = design;
        m_view->setOriginal(m_shownOriginal, SubstrateListModel::swatch(m_doc->substrate()));
    });
    connect(m_preview, &PreviewController::gamutsReady, m_gamutPanel, &GamutPanel::setGamuts);
    connect(m_preview, &PreviewController::finished, this, &MainWindow::previewFinished);
}

// The document, shown; user edits become commands.
void MainWindow::wireDocument() {
    connect(m_substrateBox, &QComboBox::activated, this, [this](int row) { // the user chose (not a model reset)
        if (row < 0) return;
        const QString id = QString::fromStdString(m_doc->substrateModel()->substrate(row).id);
        m_doc->chooseSkin(id);
    });
    connect(m_strategyBox, &QComboBox::activated, this, [this](int i) {
        const auto st = static_cast<MappingStrategy>(m_strategyBox->itemData(i).toInt());
        m_doc->chooseStrategy(st, strategyDisplayName(st));
    });
    connect(m_doc, &StudioDocument::effectiveDesignChanged, this, &MainWindow::onDesignChanged);
    connect(m_doc, &StudioDocument::substrateChanged, this, [this] {
        syncSubstrateBox();
        m_view->setSkin(SubstrateListModel::swatch(m_doc->substrate()));
        updateTitle();
    });
    connect(m_doc, &StudioDocument::userSubstratesChanged, this, &MainWindow::syncSubstrateBox);
    connect(m_doc, &StudioDocument::strategyChanged, this, &MainWindow::syncStrategyBox);
    connect(m_doc, &StudioDocument::deviceChanged, this, [this] {
        m_deviceLabel->setText(tr("Device: %1").arg(QString::fromStdString(m_doc->device().name)));
    });
    connect(m_doc, &StudioDocument::lutSizeChanged, this, [this] {
        const QSignalBlocker block(m_highAccuracy);
        m_highAccuracy->setChecked(m_doc->lutSize() == 65);
    });
    connect(m_doc, &StudioDocument::modifiedChanged, this, &MainWindow::updateTitle);
    // The machine checks every job against the document's machine profile.
    connect(m_doc, &StudioDocument::machineProfileChanged, this, [this] { m_machinePanel->setMachineProfile(m_doc->machineProfile()); });
    m_machinePanel->setMachineProfile(m_doc->machineProfile());
    connect(m_doc, &StudioDocument::filePathChanged, this, &MainWindow::updateTitle);
}

MainWindow::~MainWindow() {
    m_preview->shutdown();
    m_originalTask.waitForFinished();
}

namespace {
// The window's layout in the settings: its geometry and where its docks and toolbar are. Bumped
// when the docks change, so that an old layout is not forced on new panels.
constexpr int kLayoutVersion = 2; // 2: the narrower default panels (issue 31, item 5)
} // namespace

void MainWindow::restoreLayout() {
    const QSettings settings;
    if (const QByteArray g = settings.value(QStringLiteral("window/geometry")).toByteArray(); !g.isEmpty()) restoreGeometry(g);
    if (const QByteArray s = settings.value(QStringLiteral("window/state")).toByteArray(); !s.isEmpty() && restoreState(s, kLayoutVersion))
        return;
    // The canvas first (issue 31, item 5: at 1600 px the gamut plot took 570 px and the canvas
    // 400): the panels on either side start at a fifth of the window each, the plot keeps its
    // own aspect within its dock, and the artist widens what they need (remembered).
    const int side = std::max(260, width() / 5), leftSide = std::max(320, side); // the Recolour panel's swatches fit
    QList<QDockWidget*> left, right;
    for (QDockWidget* d : findChildren<QDockWidget*>(QString(), Qt::FindDirectChildrenOnly))
        (dockWidgetArea(d) == Qt::LeftDockWidgetArea ? left : right) << d;
    QList<QDockWidget*> docks;
    QList<int> widths;
    for (QDockWidget* d : left) docks << d, widths << leftSide;
    for (QDockWidget* d : right) docks << d, widths << side;
    resizeDocks(docks, widths, Qt::Horizontal);
}

void MainWindow::saveLayout() const {
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/state"), saveState(kLayoutVersion));
}

void MainWindow::addPanelsAndModes(QMenu* view) {
    // Every panel can come back from here (a closed dock was reachable only from a dock's
    // context menu), and the view modes have menu items and shortcuts beside the toolbar's box.
    QMenu* panels = view->addMenu(tr("&Panels"));
    for (QDockWidget* d : findChildren<QDockWidget*>(QString(), Qt::FindDirectChildrenOnly)) panels->addAction(d->toggleViewAction());
    for (QToolBar* t : findChildren<QToolBar*>(QString(), Qt::FindDirectChildrenOnly)) panels->addAction(t->toggleViewAction());
    QMenu* modes = view->addMenu(tr("View &Mode"));
    auto* group = new QActionGroup(this);
    for (int i = 0; i < m_viewBox->count(); ++i) {
        QAction* a = modes->addAction(m_viewBox->itemText(i));
        a->setCheckable(true);
        a->setChecked(i == m_viewBox->currentIndex());
        a->setShortcut(QKeySequence(tr("Alt+%1").arg(i + 1)));
        a->setData(m_viewBox->itemData(i));
        group->addAction(a);
        connect(a, &QAction::triggered, this, [this, i] { m_viewBox->setCurrentIndex(i); });
    }
    connect(m_viewBox, &QComboBox::currentIndexChanged, group, [group](int i) {
        if (i >= 0 && i < group->actions().size()) group->actions()[i]->setChecked(true);
    });
}

void MainWindow::addHelpItems(QMenu* help) {
    QAction* guide = help->addAction(tr("&User Guide"), this, &MainWindow::showUserGuide);
    guide->setShortcut(QKeySequence::HelpContents);
    help->addAction(tr("&Keyboard Shortcuts"), this, &MainWindow::showShortcuts)->setShortcut(QKeySequence(tr("Ctrl+/")));
    help->addSeparator();
}

QString MainWindow::shortcutsText() const {
    // Read from the menus themselves, so that the list is never out of date.
    QString html = QStringLiteral("<table>");
    std::function<void(const QMenu*, const QString&)> walk = [&](const QMenu* menu, const QString& path) {
        for (const QAction* a : menu->actions()) {
            const QString name = a->text().remove(QLatin1Char('&'));
            if (a->menu()) {
                walk(a->menu(), path + name + QStringLiteral(" ▸ "));
                continue;
            }
            for (const QKeySequence& k : a->shortcuts())
                html += QStringLiteral("<tr><td>%1</td><td>&nbsp;&nbsp;<b>%2</b></td></tr>")
                            .arg((path + name).toHtmlEscaped(), k.toString(QKeySequence::NativeText).toHtmlEscaped());
        }
    };
    for (const QAction* top : menuBar()->actions())
        if (top->menu()) walk(top->menu(), top->text().remove(QLatin1Char('&')) + QStringLiteral(" ▸ "));
    html += QStringLiteral("<tr><td>%1</td><td>&nbsp;&nbsp;<b>%2</b></td></tr>").arg(tr("Canvas: pan"), tr("Arrow keys, Space+drag"));
    html += QStringLiteral("<tr><td>%1</td><td>&nbsp;&nbsp;<b>%2</b></td></tr>").arg(tr("Toggle view: original / prediction"), QStringLiteral("T"));
    html += QStringLiteral("<tr><td>%1</td><td>&nbsp;&nbsp;<b>%2</b></td></tr>").arg(tr("Machine: jog X/Y, Z"), tr("Arrow keys, Page Up/Down (held)"));
    html += QStringLiteral("<tr><td>%1</td><td>&nbsp;&nbsp;<b>%2</b></td></tr>").arg(tr("Machine: emergency stop"), QStringLiteral("Esc"));
    return html + QStringLiteral("</table>");
}

void MainWindow::showShortcuts() {
    auto* box = new QMessageBox(QMessageBox::NoIcon, tr("Keyboard Shortcuts"), shortcutsText(), QMessageBox::Close, this);
    box->setTextFormat(Qt::RichText);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
}

void MainWindow::showUserGuide() {
    // The guide is compiled in (ui/CMakeLists.txt): the studio needs no documentation folder.
    QFile f(QStringLiteral(":/docs/user-guide.md"));
    if (!f.open(QIODevice::ReadOnly)) {
        showError(tr("User Guide"), tr("The user guide is missing from this build."));
        return;
    }
    auto* dialog = new QDialog(this);
    dialog->setWindowTitle(tr("Skin-Screen Studio User Guide"));
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setObjectName(QStringLiteral("userGuide"));
    auto* layout = new QVBoxLayout(dialog);
    auto* text = new QTextBrowser(dialog);
    text->setObjectName(QStringLiteral("userGuideText"));
    text->setOpenExternalLinks(true);
    text->setMarkdown(QString::fromUtf8(f.readAll()));
    layout->addWidget(text);
    dialog->resize(820, 720);
    dialog->show();
}

QUndoStack* MainWindow::undoStack() const { return m_doc->undoStack(); }

void MainWindow::buildActions() {
    const auto [open, save] = buildFileMenu();
    const auto [undo, redo] = buildEditMenu();
    QMenu* view = buildViewMenu();
    buildSkinToolsHelpMenus();
    QToolBar* bar = addToolBar(tr("Main"));
    bar->setObjectName(QStringLiteral("mainToolBar"));
    bar->addAction(open);
    bar->addAction(save);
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
    view->addSeparator();
    addPanelsAndModes(view); // once the docks and the toolbar exist
}

// File: projects and designs, recent files, exports, quit. Returns Open and Save (the toolbar's).
std::pair<QAction*, QAction*> MainWindow::buildFileMenu() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* newProject = file->addAction(tr("&New Project"), this, [this] { m_files->newProject(); });
    newProject->setShortcut(QKeySequence::New);
    newProject->setToolTip(tr("Start again on the sample design with the preferences' settings (asks to save changes)"));
    QAction* open = file->addAction(tr("&Open…"), this, [this] {
        const QString path = QFileDialog::getOpenFileName(
            this, tr("Open Design or Project"), QString(),
            tr("Designs and projects (*.skinscreen *.png *.jpg *.jpeg *.tif *.tiff *.psd *.exr *.svg *.svgz *.bmp "
               "*.tga *.webp);;") +
                DocumentManager::projectFilter() + QStringLiteral(";;") + designFileFilter());
        if (!path.isEmpty())
            openFile(path);
    });
    open->setShortcut(QKeySequence::Open);
    open->setToolTip(tr("Open a design to start a new project, or a saved project"));
    m_recentMenu = file->addMenu(tr("Open &Recent"));
    rebuildRecentMenu();
    QAction* save = file->addAction(tr("&Save Project"), this, &MainWindow::saveProject);
    save->setShortcut(QKeySequence::Save);
    QAction* saveAs = file->addAction(tr("Save Project &As…"), this, [this] {
        const QString suggested = m_doc->filePath().isEmpty()
                                      ? QFileInfo(m_doc->designName()).completeBaseName() + QLatin1String(kProjectSuffix)
                                      : m_doc->filePath();
        QString path = QFileDialog::getSaveFileName(this, tr("Save Project"), suggested, DocumentManager::projectFilter());
        if (path.isEmpty()) return;
        if (!path.endsWith(QLatin1String(kProjectSuffix))) path += QLatin1String(kProjectSuffix);
        saveProjectAs(path);
    });
    saveAs->setShortcut(QKeySequence::SaveAs);
    file->addSeparator();
    QMenu* exportMenu = file->addMenu(tr("&Export"));
    QAction* exportAct = exportMenu->addAction(tr("&Prediction (16-bit PNG/TIFF)…"), m_files, &DocumentManager::exportPreview);
    exportAct->setShortcut(QKeySequence(tr("Ctrl+E")));
    exportMenu->addAction(tr("&Ink Maps (concentration and liftoff, 16-bit TIFF)…"), this, [this] {
        const QString dir = QFileDialog::getExistingDirectory(this, tr("Export Ink Maps into"));
        if (!dir.isEmpty()) exportInkMaps(dir);
    });
    exportMenu->addAction(tr("Soft-Proof &LUT (.cube)…"), m_files, &DocumentManager::exportLut);
    exportMenu->addAction(tr("&OCIO Config (Krita, Blender)…"), this, [this] { m_files->exportOcioConfig(); });
    exportMenu->addAction(tr("I&CC Profile for Soft-Proofing…"), this, [this] { m_files->exportIccProfile(); })
        ->setToolTip(tr("The tattoo on this skin as an ICC output profile: Krita, Photoshop, GIMP and Affinity "
                        "soft-proof with it in their Proof Setup"));
    QAction* recoloured = exportMenu->addAction(tr("&Recoloured Design (PNG/TIFF)…"), this, [this] { m_files->exportRecolouredDesign(); });
    recoloured->setObjectName(QStringLiteral("exportRecolouredAction"));
    recoloured->setToolTip(tr("The design with the colours changed in the Recolour panel, at its size, with its transparency"));
    // Offered once there is something to export: a colour changed and the design rendered with it.
    auto offerRecoloured = [this, recoloured] { recoloured->setEnabled(!m_doc->colourEdits().empty() && m_doc->hasRecolouredDesign()); };
    connect(m_doc, &StudioDocument::colourEditsChanged, recoloured, offerRecoloured);
    connect(m_doc, &StudioDocument::effectiveDesignChanged, recoloured, offerRecoloured);
    offerRecoloured();
    exportMenu->addAction(tr("Clie&nt Proof (PDF)…"), this, [this] { m_tryOnPanel->exportProof(); })
        ->setToolTip(tr("A PDF for the client: the try-on, the design, its predicted colours, the size and the machine time"));
    exportMenu->addAction(tr("Tattoo &Job…"), this, &MainWindow::openFabricationDialog)
        ->setToolTip(tr("Prepare the job, then save it or export plain G-code from the dialog"));
    file->addSeparator();
    file->addAction(tr("Load &Skin File…"), m_skinPanel, &SkinPanel::loadSkinFileRequested);
    file->addAction(tr("Load &Device File…"), this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Load Device File"), QString(),
                                                          tr("Devices (*.json);;All files (*)"));
        if (!path.isEmpty())
            openDevice(path);
    });
    file->addAction(tr("Load &Machine Profile…"), this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Load Machine Profile"), QString(),
                                                          tr("Machine profiles (*.json);;All files (*)"));
        if (path.isEmpty()) return;
        auto profile = loadMachineProfileFile(path.toStdString());
        if (!profile) {
            showError(tr("Cannot load the machine profile"), errorText(profile.error()));
            return;
        }
        m_doc->useMachineProfile(*profile);
    });
    file->addSeparator();
    file->addAction(tr("&Close Window"), this, &QWidget::close)->setShortcut(QKeySequence::Close);
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);
    return {open, save};
}

// Edit: undo, redo and the document's edits. Returns Undo and Redo (the toolbar's).
std::pair<QAction*, QAction*> MainWindow::buildEditMenu() {
    QUndoStack* stack = m_doc->undoStack();
    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = stack->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = stack->createRedoAction(this, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    QAction* prefs = edit->addAction(tr("&Preferences…"), this, [this] {
        auto* d = new PreferencesDialog(Preferences::load(), this);
        d->setAttribute(Qt::WA_DeleteOnClose);
        connect(d, &QDialog::accepted, this, [this, d] {
            d->preferences().save();
            m_view->setRulerInches(d->preferences().inches);
            QString warning;
            applyMonitorPreference(&warning);
            if (!warning.isEmpty()) QMessageBox::warning(this, tr("Monitor profile"), warning);
            showStatus(tr("Preferences saved; they apply to new projects (the language after a restart)."), 6000);
        });
        d->open();
    });
    prefs->setShortcut(QKeySequence::Preferences);
    return {undo, redo};
}

// View: zoom, modes, marks, the preview's accuracy.
QMenu* MainWindow::buildViewMenu() {
    QMenu* view = menuBar()->addMenu(tr("&View"));
    QAction* zoomIn = view->addAction(tr("Zoom &In"), m_view, &CompareView::zoomIn);
    zoomIn->setShortcuts({QKeySequence::ZoomIn, QKeySequence(tr("Ctrl+="))});
    view->addAction(tr("Zoom &Out"), m_view, &CompareView::zoomOut)->setShortcut(QKeySequence::ZoomOut);
    view->addAction(tr("&Fit in Window"), m_view, &CompareView::fitToWindow)->setShortcut(QKeySequence(tr("Ctrl+0")));
    view->addAction(tr("&Actual Pixels (1:1)"), m_view, &CompareView::actualSize)->setShortcut(QKeySequence(tr("Ctrl+1")));
    QAction* ruler = view->addAction(tr("Show &Ruler (mm)"));
    ruler->setCheckable(true);
    ruler->setChecked(QSettings().value(QStringLiteral("showRuler"), true).toBool());
    ruler->setToolTip(tr("A ruler in mm at the tattoo's size on the bed (Prepare Tattoo Job sets the size)"));
    connect(ruler, &QAction::toggled, this, [this](bool on) {
        QSettings().setValue(QStringLiteral("showRuler"), on);
        m_view->setPhysicalWidthMm(on ? m_doc->placement().widthMm : 0.0);
    });
    connect(m_doc, &StudioDocument::placementChanged, this, [this, ruler] {
        m_view->setPhysicalWidthMm(ruler->isChecked() ? m_doc->placement().widthMm : 0.0);
    });
    m_view->setPhysicalWidthMm(ruler->isChecked() ? m_doc->placement().widthMm : 0.0);
    m_view->setRulerInches(Preferences::load().inches);
    // The Recolour panel's hatching over the keys that will not show: hidden to judge the design.
    QAction* marks = view->addAction(tr("Show &Problem Marks"));
    marks->setObjectName(QStringLiteral("problemMarksAction"));
    marks->setCheckable(true);
    marks->setShortcut(QKeySequence(tr("Ctrl+Shift+H")));
    marks->setToolTip(tr("Hatch the key colours that will not look right on this skin (Recolour panel)"));
    marks->setChecked(QSettings().value(QStringLiteral("showProblemMarks"), true).toBool());
    m_view->setMarksVisible(marks->isChecked());
    connect(marks, &QAction::toggled, this, [this](bool on) {
        QSettings().setValue(QStringLiteral("showProblemMarks"), on);
        m_view->setMarksVisible(on);
    });
    view->addSeparator();
    m_highAccuracy = view->addAction(tr("&High-Accuracy Preview (65³ LUT)"));
    m_highAccuracy->setCheckable(true);
    m_highAccuracy->setToolTip(tr("Bake the preview on a 65³ grid: slower to prepare, closer to the exact prediction"));
    connect(m_highAccuracy, &QAction::toggled, this, [this](bool on) {
        QSettings().setValue(QStringLiteral("highAccuracyPreview"), on);
        setLutSize(on ? 65 : 33);
    });
    return view;
}

// Skin, Tools and Help.
void MainWindow::buildSkinToolsHelpMenus() {
    QMenu* skin = menuBar()->addMenu(tr("&Skin"));
    skin->addAction(tr("Pick from &Photo…"), this, &MainWindow::openSkinFromPhoto)->setShortcut(QKeySequence(tr("Ctrl+Shift+P")));
    skin->addAction(tr("Import Measured &Spectrum…"), m_skinPanel, &SkinPanel::importSpectrumRequested);
    skin->addAction(tr("Load Skin &File…"), m_skinPanel, &SkinPanel::loadSkinFileRequested);

    QMenu* tools = menuBar()->addMenu(tr("&Tools"));
    QAction* prepareTattoo = tools->addAction(tr("Prepare &Tattoo Job…"), this, &MainWindow::openFabricationDialog);
    prepareTattoo->setShortcut(QKeySequence(tr("Ctrl+Shift+T")));
    prepareTattoo->setToolTip(tr("Size and place the design on the bed, plan the toolpaths and see the time"));
    QAction* coverupAct = tools->addAction(tr("Plan a C&over-up…"), this, [this] {
        m_coverupDock->show();
        m_coverupDock->raise();
        m_coverupPanel->chooseOldTattoo();
    });
    coverupAct->setToolTip(tr("Load the old tattoo this design goes over (its design, a job file or a photo) and plan the new ink over the old"));
    QAction* tryOn = tools->addAction(tr("Tr&y On…"), this, [this] {
        if (!openTryOn()->hasPhoto()) m_tryOnPanel->openPhoto();
    });
    tryOn->setShortcut(QKeySequence(tr("Ctrl+Shift+O")));
    tryOn->setToolTip(tr("See the predicted tattoo on a photo of the client's own skin, and send them a proof"));
    QAction* ageing = tools->addAction(tr("&Ageing…"), this, [this] { showAgeing(); });
    ageing->setShortcut(QKeySequence(tr("Ctrl+Shift+Y")));
    ageing->setToolTip(tr("See how the tattoo will look in 5, 10 or 20 years, and which details will not last"));
    QAction* replicate = tools->addAction(tr("&Replicate Skin…"), this, &MainWindow::openReplicateSkin);
    replicate->setToolTip(tr("Reproduce a photographed skin region (birthmark, scar, areola, vitiligo) on this skin"));
    QAction* inkLab = tools->addAction(tr("&Ink Lab…"), this, &MainWindow::openInkLab);
    inkLab->setToolTip(tr("Design a new ink that helps most on this skin (Eq. 11) and see how far the gamut grows"));
    QAction* calibrate = tools->addAction(tr("&Calibrate…"), this, &MainWindow::openCalibrationWizard);
    calibrate->setShortcut(QKeySequence(tr("Ctrl+Shift+K")));
    calibrate->setToolTip(tr("Calibrate the machine and inks, or add a skin, from measured patches"));

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    addHelpItems(help);
    help->addAction(tr("&About Skin-Screen Studio"), this, [this] {
        QMessageBox::about(this, tr("About Skin-Screen Studio"),
                           tr("<b>Skin-Screen Studio %1</b><p>Predicts how a colour tattoo will look "
                              "on a given skin (Kubelka–Munk with the skin as one more ink) and "
                              "prepares it for a CNC tattoo machine.</p><p>The bundled device is a "
                              "virtual reference until you calibrate your own machine.</p>")
                               .arg(QApplication::applicationVersion()));
    });
}

void MainWindow::syncSubstrateBox() {
    const QSignalBlocker block(m_substrateBox);
    m_substrateBox->setCurrentIndex(m_doc->substrateModel()->rowOf(m_doc->substrateId()));
}

void MainWindow::applyMonitorPreference(QString* warning) {
    const QString choice = Preferences::load().monitorProfile;
    auto t = DisplayColour::forChoice(choice, windowHandle());
    if (!t) {
        if (warning) *warning = tr("The monitor profile cannot be used: %1").arg(errorText(t.error()));
        DisplayColour::setMonitor(nullptr);
        return;
    }
    if ((*t)->profile() != DisplayColour::monitor()->profile()) // the same monitor: nothing to redraw
        DisplayColour::setMonitor(*t);
}

void MainWindow::syncStrategyBox() {
    const QSignalBlocker block(m_strategyBox);
    m_strategyBox->setCurrentIndex(m_strategyBox->findData(static_cast<int>(m_doc->strategy())));
}

void MainWindow::onDesignChanged() {
    const auto design = m_doc->effectiveDesign(); // as recoloured
    m_view->setDesignSize(QSize(design->width(), design->height())); // a recolour keeps the view
    // Small designs are converted here; a mid-sized one through a monitor transform (LittleCMS
    // adds about 13 ns a pixel) on the pool; a large one is drawn from the preview's tiles of it
    // (designPictureReady), never as a whole image.
    if (design->pixelCount() <= (DisplayColour::monitor()->isIdentity() ? 1'500'000u : 400'000u)) {
        m_shownOriginal = ViewImage{toDisplayImage(design->toImage()), {}, {}};
        m_view->setOriginal(m_shownOriginal, SubstrateListModel::swatch(m_doc->substrate()));
    } else if (design->pixelCount() <= kTiledOriginalFrom) {
        m_originalTask = BackgroundTask<ViewImage>::start([design](const RunControl&) { return ViewImage::of(toDisplayImage(design->toImage())); });
        whenFinished(this, m_originalTask, [this, design](ViewImage shown) {
            if (m_doc->effectiveDesign() != design) return; // another design came meanwhile
            m_shownOriginal = std::move(shown);
            m_view->setOriginal(m_shownOriginal, SubstrateListModel::swatch(m_doc->substrate()));
        });
    }
    m_gamutPanel->setDesignColours(designColours(*design));
    updateTitle();
}










void MainWindow::showRecolourPreview(const std::pair<QImage, QImage>& images) {
    if (images.first.isNull()) return;
    m_view->setOriginal(ViewImage{images.first, {}, {}}, SubstrateListModel::swatch(m_doc->substrate()));
    m_view->setPrediction(ViewImage{images.second, {}, {}}, ViewImage{images.second, {}, {}}, ViewImage{images.second, {}, {}});
}

void MainWindow::endRecolourPreview() {
    m_recolour->endLivePreview();
    m_view->setOriginal(m_shownOriginal, SubstrateListModel::swatch(m_doc->substrate()));
    m_view->setPrediction(m_shownPredicted, m_shownOverlay, m_shownHeat);
}

bool MainWindow::selectSubstrate(const QString& id) {
    if (m_doc->substrateModel()->rowOf(id) < 0)
        return false;
    m_doc->chooseSkin(id);
    return true;
}

void MainWindow::selectStrategy(MappingStrategy strategy) {
    m_doc->chooseStrategy(strategy, strategyDisplayName(strategy));
}

void MainWindow::setLutSize(int size) {
    m_doc->chooseLutSize(size);
}

bool MainWindow::openDevice(const QString& path) {
    auto d = loadDeviceFile(path.toStdString());
    if (!d) {
        showError(tr("Cannot load device"), errorText(d.error()));
        return false;
    }
    useDevice(*d);
    return true;
}

void MainWindow::useDevice(const Device& device) { m_doc->useDevice(device); }

void MainWindow::useSubstrate(const Substrate& substrate) {
    m_doc->addSkin(substrate);
}

QString jobBaseName(const QString& designOrProject, const QString& skinId) {
    // "fish.svg" or "Forearm koi.skinscreen" on Monk 08: "fish-monk-08", "Forearm-koi-monk-08";
    // every run of characters other than letters, digits, '_' and '.' becomes one '-', so the
    // name is a file name on every desktop.
    const QString base = QFileInfo(designOrProject).completeBaseName();
    QString name;
    for (const QChar c : base + QLatin1Char('-') + skinId) {
        if (c.isLetterOrNumber() || c == QLatin1Char('_') || c == QLatin1Char('.')) name += c;
        else if (!name.isEmpty() && !name.endsWith(QLatin1Char('-'))) name += QLatin1Char('-');
    }
    while (name.endsWith(QLatin1Char('-'))) name.chop(1);
    return name.isEmpty() ? QStringLiteral("tattoo") : name;
}

FabricationDialog* MainWindow::openFabricationDialog() {
    JobRequest r;
    r.device = m_doc->device();
    r.substrate = m_doc->substrate();
    r.strategy = m_doc->strategy();
    r.designSource = designPath().toStdString();
    r.lutSize = m_doc->lutSize(); // View ▸ High-Accuracy Preview plans the job from the same 65³ table
    r.profile = m_doc->machineProfile();
    r.placement = m_doc->placement();
    std::shared_ptr<const CoverupPlan> coverupPlan;
    if (m_doc->coverup()) {
        // A cover-up tattoos the plan's added ink: it must be planned for the design as it is.
        if (!m_coverup->isCurrent()) {
            if (m_coverup->isPlanning())
                showStatus(tr("The cover-up is still being planned; prepare the job when the Cover-up panel shows its figures."), 8000);
            else
                showError(tr("Cannot prepare the cover-up job"),
                          m_coverup->lastError().isEmpty() ? tr("The cover-up has not been planned.") : m_coverup->lastError());
            m_coverupDock->show();
            m_coverupDock->raise();
            return nullptr;
        }
        coverupPlan = m_coverup->outcome()->plan;
    }
    auto* d = new FabricationDialog(m_doc->effectiveDesign(), r, this); // as recoloured
    d->setControllerSettings(m_machinePanel->controllerSettings()); // the job's time on the machine connected now
    d->setSuggestedName(jobBaseName(m_doc->displayName(), m_doc->substrateId()));
    if (coverupPlan) d->setCoverupPlan(coverupPlan);
    d->setAttribute(Qt::WA_DeleteOnClose);
    // A prepared job goes to the machine panel, saved where its log and checkpoint can live; the
    // placement it was prepared at becomes the document's.
    connect(d, &FabricationDialog::prepared, this, [this, d](bool ok) {
        if (!ok || !d->job()) return;
        m_doc->placeTattoo(d->job()->placement);
        const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/jobs");
        QDir().mkpath(dir);
        // Named for what it tattoos (the Machine panel lists it by this name), the time after.
        const QString path = dir + QStringLiteral("/%1-%2.job.json").arg(d->suggestedName(),
                                                                      QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss")));
        QString error;
        if (!d->saveJob(path, &error)) {
            showStatus(tr("The job could not be saved for the machine: %1").arg(error), 8000);
            return;
        }
        m_machinePanel->setJob(std::make_shared<const TattooJob>(*d->job()), path);
        showStatus(tr("Job ready in the Machine panel (%1).").arg(QFileInfo(path).fileName()), 8000);
    });
    d->open();
    return d;
}



SkinFromPhotoDialog* MainWindow::openSkinFromPhoto() {
    auto* d = new SkinFromPhotoDialog(m_doc->device(), this);
    d->setAttribute(Qt::WA_DeleteOnClose);
    connect(d, &QDialog::accepted, this, [this, d] {
        if (auto r = d->result()) useSubstrate(r->substrate);
    });
    d->open();
    return d;
}

CalibrationWizard* MainWindow::openCalibrationWizard() {
    auto* w = new CalibrationWizard(m_doc->device(), this);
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

InkLabDialog* MainWindow::openInkLab() {
    auto* d = new InkLabDialog(m_doc->device(), m_doc->substrate(), m_doc->effectiveDesign(), this);
    d->setAttribute(Qt::WA_DeleteOnClose);
    connect(d, &InkLabDialog::useDevice, this, &MainWindow::useDevice);
    d->show();
    return d;
}

TryOnPanel* MainWindow::openTryOn() {
    m_viewBox->setCurrentIndex(m_viewBox->findData(kTryOnViewMode));
    m_tryOnDock->show();
    m_tryOnDock->raise();
    return m_tryOnPanel;
}

bool MainWindow::isShowingTryOn() const { return m_centre->currentWidget() == m_tryOnView; }

AgeingPanel* MainWindow::showAgeing() {
    m_viewBox->setCurrentIndex(m_viewBox->findData(kAgeingViewMode));
    return m_ageingPanel;
}

bool MainWindow::isShowingAgeing() const { return m_centre->currentWidget() == m_ageingView; }

ReplicateDialog* MainWindow::openReplicateSkin() {
    auto* d = new ReplicateDialog(m_doc->device(), m_doc->substrate(), this);
    d->setAttribute(Qt::WA_DeleteOnClose);
    connect(d, &ReplicateDialog::useDesign, this,
            [this](const QByteArray& png, const QString& name) { useDesignImage(png, name, MappingStrategy::Hpminde); });
    d->show();
    return d;
}

void MainWindow::useDesignImage(const QByteArray& png, const QString& fileName, std::optional<MappingStrategy> strategy) {
    ImageInfo info;
    auto img = loadDesignData(png, fileName, &info);
    if (!img) {
        QMessageBox::warning(this, tr("Cannot use the image"), errorText(img.error()));
        return;
    }
    ProjectDesign source;
    source.storage = ProjectDesign::Storage::Embedded;
    source.fileName = fileName.toStdString();
    source.bytes = png.toStdString();
    source.sha1 = sha1Hex(source.bytes);
    m_doc->replaceDesign(StudioDocument::tiledDesign(*img, info), source, info, strategy,
                         strategy ? strategyDisplayName(*strategy) : QString(), tr("Use %1 as the design").arg(fileName));
}

void MainWindow::showStatus(const QString& text, int ms) {
    // A message shown before the window is (a job or design opened from the command line) does
    // not hide the status bar's own text (QStatusBar hides only visible widgets): it would be
    // drawn over it. Shown once the window is up instead.
    if (isVisible()) statusBar()->showMessage(text, ms);
    else QTimer::singleShot(0, this, [this, text, ms] { statusBar()->showMessage(text, ms); });
}

void MainWindow::setViewMode(CompareView::Mode mode) {
    m_viewBox->setCurrentIndex(m_viewBox->findData(static_cast<int>(mode)));
}






void MainWindow::rebuildRecentMenu() {
    m_recentMenu->clear();
    const QStringList list = recentFiles();
    for (const QString& f : list)
        m_recentMenu->addAction(QFileInfo(f).fileName(), this, [this, f] { openFile(f); })->setToolTip(f);
    m_recentMenu->setEnabled(!list.isEmpty());
}

void MainWindow::updateTitle() {
    // "[*]" is where Qt puts the unsaved mark while the window is modified.
    setWindowTitle(tr("%1[*] on %2 — Skin-Screen Studio").arg(m_doc->displayName(), QString::fromStdString(m_doc->substrate().name)));
    setWindowModified(m_doc->isModified());
}


bool MainWindow::canAcceptUrls(const QList<QUrl>& urls) {
    for (const QUrl& url : urls)
        if (url.isLocalFile() && (isSupportedDesignFile(url.toLocalFile()) || isProjectFile(url.toLocalFile()) ||
                                  isJobFile(url.toLocalFile())))
            return true;
    return false;
}

bool MainWindow::openFile(const QString& path) {
    if (!isJobFile(path))
        return m_files->openFile(path);
    QString error;
    if (!m_machinePanel->loadJob(path, &error)) {
        m_files->showError(tr("Cannot load the job"), error);
        return false;
    }
    m_machineDock->show();
    m_machineDock->raise();
    showStatus(tr("Loaded the job %1 into the Machine panel").arg(QFileInfo(path).fileName()), 6000);
    return true;
}

bool MainWindow::openDroppedUrls(const QList<QUrl>& urls) {
    for (const QUrl& url : urls)
        if (url.isLocalFile() && (isSupportedDesignFile(url.toLocalFile()) || isProjectFile(url.toLocalFile()) ||
                                  isJobFile(url.toLocalFile())))
            return openFile(url.toLocalFile());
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
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    saveLayout();
    m_preview->shutdown();
    m_autosave->discard(); // a clean exit: nothing to recover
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
