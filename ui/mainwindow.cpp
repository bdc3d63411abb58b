#include "mainwindow.h"

#include "designloader.h"
#include "imageview.h"
#include "substratelistmodel.h"

#include <skinscreen/io/materialio.h>
#include <skinscreen/library/library.h>

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QSettings>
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

// Undoable: change the skin.
class SetSubstrateCommand : public QUndoCommand {
public:
    SetSubstrateCommand(MainWindow* w, int from, int to) : m_w(w), m_from(from), m_to(to) {
        setText(QCoreApplication::translate("MainWindow", "Change skin to %1")
                    .arg(QString::fromStdString(w->m_substrates->substrate(to).name)));
    }
    void redo() override { m_w->applySubstrateRow(m_to); }
    void undo() override { m_w->applySubstrateRow(m_from); }

private:
    MainWindow* m_w;
    int m_from, m_to;
};

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), m_device(referenceDevice()), m_substrates(new SubstrateListModel(this)),
      m_undo(new QUndoStack(this)) {
    setAcceptDrops(true);
    resize(1200, 720);

    m_original = new ImageView(tr("Design"), this);
    m_predicted = new ImageView(tr("Predicted on skin (healed)"), this);
    auto* split = new QSplitter(Qt::Horizontal, this);
    split->addWidget(m_original);
    split->addWidget(m_predicted);
    setCentralWidget(split);

    m_substrateBox = new QComboBox(this);
    m_substrateBox->setModel(m_substrates);
    m_substrateBox->setToolTip(tr("The client's skin (substrate)"));
    m_substrateBox->setMinimumContentsLength(24);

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

    connect(&m_watcher, &QFutureWatcher<PreviewStats>::progressRangeChanged, m_progress,
            &QProgressBar::setRange);
    connect(&m_watcher, &QFutureWatcher<PreviewStats>::progressValueChanged, m_progress,
            &QProgressBar::setValue);
    connect(&m_watcher, &QFutureWatcher<PreviewStats>::finished, this, &MainWindow::onPreviewFinished);

    m_substrateRow = std::max(0, m_substrates->rowOf(QString::fromLatin1(kDefaultSubstrateId)));
    m_substrateBox->setCurrentIndex(m_substrateRow);
    connect(m_substrateBox, &QComboBox::currentIndexChanged, this, [this](int row) {
        if (m_applyingUndo || row < 0 || row == m_substrateRow)
            return;
        m_undo->push(new SetSubstrateCommand(this, m_substrateRow, row));
    });

    m_deviceLabel->setText(tr("Device: %1").arg(QString::fromStdString(m_device.name)));
    setDesign(std::make_shared<const Image>(sampleDesign()), QString());
    m_original->setToolTip(tr("Sample design. Open your own with File ▸ Open or drop it here."));
}

MainWindow::~MainWindow() {
    m_job.future.cancel();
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
    m_device = *d;
    m_deviceLabel->setText(tr("Device: %1").arg(QString::fromStdString(m_device.name)));
    schedulePreview();
    return true;
}

QString MainWindow::currentSubstrateId() const {
    return QString::fromStdString(m_substrates->substrate(m_substrateRow).id);
}

bool MainWindow::isPreviewRunning() const { return m_shownGeneration != m_generation; }

const QImage& MainWindow::predictedImage() const { return m_predicted->image(); }

void MainWindow::setDesign(std::shared_ptr<const Image> design, const QString& path) {
    m_design = std::move(design);
    m_designPath = path;
    m_original->setImage(toQImage(*m_design));
    updateTitle();
    schedulePreview();
}

void MainWindow::applySubstrateRow(int row) {
    m_substrateRow = row;
    m_applyingUndo = true;
    m_substrateBox->setCurrentIndex(row);
    m_applyingUndo = false;
    const QColor skin = SubstrateListModel::swatch(m_substrates->substrate(row));
    m_original->setBackground(skin);
    updateTitle();
    schedulePreview();
}

void MainWindow::schedulePreview() {
    if (!m_design)
        return;
    ++m_generation;
    if (m_job.future.isRunning())
        m_job.future.cancel(); // it stops at its next block; finished() starts the new one
    else
        startPreviewJob();
}

void MainWindow::startPreviewJob() {
    m_jobGeneration = m_generation;
    auto ctx = PreviewContext::create(m_device, m_substrates->substrate(m_substrateRow));
    m_job = startPreview(ctx, m_design);
    m_watcher.setFuture(m_job.future);
    m_progress->setVisible(true);
    m_cancelButton->setVisible(true);
    m_statsLabel->setText(tr("Predicting on %1…").arg(QString::fromStdString(ctx->substrate.name)));
}

void MainWindow::onPreviewFinished() {
    m_progress->setVisible(false);
    m_cancelButton->setVisible(false);
    if (m_jobGeneration != m_generation) { // the design, skin or device changed meanwhile
        startPreviewJob();
        return;
    }
    if (m_job.future.isCanceled()) {
        m_shownGeneration = m_generation; // the user chose to stop; nothing more is coming
        m_statsLabel->setText(tr("Preview cancelled."));
        return;
    }
    m_shownGeneration = m_jobGeneration;
    m_lastStats = m_job.future.result();
    m_predicted->setImage(toQImage(*m_job.output));
    m_predicted->setBackground(SubstrateListModel::swatch(m_job.context->substrate));
    m_statsLabel->setText(tr("On %1: mean ΔE00 %2, std %3, max %4 (intended vs predicted, %5 colours "
                             "separated)")
                              .arg(QString::fromStdString(m_job.context->substrate.name))
                              .arg(m_lastStats.meanDeltaE00(), 0, 'f', 2)
                              .arg(m_lastStats.stdDeltaE00(), 0, 'f', 2)
                              .arg(m_lastStats.maxDeltaE00, 0, 'f', 2)
                              .arg(m_lastStats.solves));
    emit previewFinished();
}

void MainWindow::cancelPreview() {
    m_jobGeneration = m_generation; // a pending change is cancelled too
    m_job.future.cancel();
}

void MainWindow::exportPreview() {
    if (m_predicted->image().isNull() || !m_job.output) {
        showError(tr("Nothing to export"), tr("Wait until the preview has been computed."));
        return;
    }
    const QString path = QFileDialog::getSaveFileName(this, tr("Export Preview"), QStringLiteral("preview.png"),
                                                      tr("PNG (*.png);;TIFF (*.tif *.tiff)"));
    if (path.isEmpty())
        return;
    if (Status s = saveImage(path.toStdString(), *m_job.output, 8); !s)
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
    m_job.future.cancel();
    m_job.future.waitForFinished();
    event->accept();
}

} // namespace skinscreen::ui
