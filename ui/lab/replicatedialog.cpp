#include "replicatedialog.h"
#include "displaycolour.h"
#include "errortext.h"

#include "designloader.h"
#include "previewcontroller.h"

#include <skinscreen/lut/separationlut.h>
#include <skinscreen/skin/photoskin.h>

#include <QLocale>
#include <QBuffer>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QMouseEvent>
#include <QPainter>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

namespace skinscreen::ui {

namespace {
constexpr int kPane = 300; // each pane's side in pixels
QPixmap paneOf(const QImage& img) { return displayPixmap(img.scaled(kPane, kPane, Qt::KeepAspectRatio, Qt::SmoothTransformation)); }
} // namespace

ReplicateDialog::ReplicateDialog(const Device& device, const Substrate& skin, QWidget* parent)
    : QDialog(parent), m_device(device), m_skin(skin) {
    setObjectName(QStringLiteral("replicateDialog"));
    setWindowTitle(tr("Replicate Skin on %1").arg(QString::fromStdString(skin.name.empty() ? skin.id : skin.name)));
    auto* v = new QVBoxLayout(this);
    m_hint = new QLabel(tr("Load a photo of the skin region to reproduce. Click a white or grey card in it to white-balance "
                           "the photo (optional)."),
                        this);
    m_hint->setWordWrap(true);
    v->addWidget(m_hint);
    auto* grid = new QGridLayout;
    const QStringList titles = {tr("Photo (white-balanced)"), tr("Predicted on the skin"), tr("ΔE00 (blue 0, green 2, yellow 5, red ≥ 10)")};
    QLabel** panes[] = {&m_photoView, &m_predicted, &m_heat};
    for (int i = 0; i < 3; ++i) {
        grid->addWidget(new QLabel(titles[i], this), 0, i);
        *panes[i] = new QLabel(this);
        (*panes[i])->setFixedSize(kPane, kPane);
        (*panes[i])->setAlignment(Qt::AlignCenter);
        (*panes[i])->setStyleSheet(QStringLiteral("background: #202020;"));
        grid->addWidget(*panes[i], 1, i);
    }
    m_photoView->installEventFilter(this);
    m_photoView->setCursor(Qt::CrossCursor);
    v->addLayout(grid);
    m_stats = new QLabel(this);
    m_stats->setWordWrap(true);
    m_stats->setTextInteractionFlags(Qt::TextSelectableByMouse);
    v->addWidget(m_stats);
    auto* load = new QPushButton(tr("Load Photo…"), this);
    m_run = new QPushButton(tr("Replicate"), this);
    m_run->setEnabled(false);
    m_progress = new ProgressRow(this);
    m_progress->row()->insertWidget(0, load);
    m_progress->row()->insertWidget(1, m_run);
    m_task.attach(m_progress);
    v->addWidget(m_progress);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    m_use = buttons->addButton(tr("Use as Design"), QDialogButtonBox::AcceptRole);
    m_use->setToolTip(tr("Make the white-balanced photo the design; Prepare Tattoo then writes the job that tattoos it"));
    m_use->setEnabled(false);
    v->addWidget(buttons);
    connect(load, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Photo of the Skin"), QString(), designFileFilter());
        QString e;
        if (!path.isEmpty() && !loadPhoto(path, &e)) QMessageBox::warning(this, tr("Cannot open the photo"), e);
    });
    connect(m_run, &QPushButton::clicked, this, &ReplicateDialog::run);
    connect(m_use, &QPushButton::clicked, this, [this] {
        useResult();
        accept();
    });
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
}

ReplicateDialog::~ReplicateDialog() {
    m_task.cancelAndWait();
}

bool ReplicateDialog::loadPhoto(const QString& path, QString* error) {
    auto img = loadDesign(path);
    if (!img) {
        if (error) *error = errorText(img.error());
        return false; // the photo shown before stays
    }
    setPhoto(*img, QFileInfo(path).fileName());
    return true;
}

void ReplicateDialog::setPhoto(const Image& photo, const QString& name) {
    m_photo = photo;
    m_name = name;
    m_white.reset();
    m_result.reset();
    m_use->setEnabled(false);
    m_run->setEnabled(!photo.empty());
    m_stats->clear();
    showImages();
}

bool ReplicateDialog::setWhiteReference(const QPoint& px) {
    if (px.x() < 0 || px.y() < 0 || px.x() >= m_photo.width || px.y() >= m_photo.height) return false;
    m_white = px;
    m_hint->setText(tr("White reference at %1, %2. Click elsewhere to move it.").arg(px.x()).arg(px.y()));
    showImages();
    return true;
}

void ReplicateDialog::clearWhiteReference() {
    m_white.reset();
    showImages();
}

bool ReplicateDialog::eventFilter(QObject* watched, QEvent* event) {
    if (watched == m_photoView && event->type() == QEvent::MouseButtonPress && !m_photo.empty()) {
        const QPoint at = static_cast<QMouseEvent*>(event)->position().toPoint();
        const double s = std::min(double(kPane) / m_photo.width, double(kPane) / m_photo.height);
        const QPoint origin((kPane - int(m_photo.width * s)) / 2, (kPane - int(m_photo.height * s)) / 2);
        setWhiteReference(QPoint(int((at.x() - origin.x()) / s), int((at.y() - origin.y()) / s)));
        return true;
    }
    return QDialog::eventFilter(watched, event);
}

void ReplicateDialog::showImages() {
    const Image& shown = m_result ? m_result->target : m_photo;
    if (shown.empty()) return;
    QImage photo = toQImage(shown);
    if (m_white) {
        QPainter p(&photo);
        p.setPen(QPen(Qt::red, std::max(1, photo.width() / 150)));
        p.drawEllipse(*m_white, std::max(3, photo.width() / 60), std::max(3, photo.width() / 60));
    }
    m_photoView->setPixmap(paneOf(photo));
    if (m_result) {
        m_predicted->setPixmap(paneOf(toQImage(m_result->predicted)));
        QImage heat(m_result->predicted.width, m_result->predicted.height, QImage::Format_RGB32);
        for (int y = 0; y < heat.height(); ++y)
            for (int x = 0; x < heat.width(); ++x) {
                const Rgb c = heatColour(m_result->deltaE00[std::size_t(y) * heat.width() + x]);
                heat.setPixelColor(x, y, QColor::fromRgbF(float(c.r), float(c.g), float(c.b)));
            }
        m_heat->setPixmap(paneOf(heat));
    } else {
        m_predicted->clear();
        m_heat->clear();
    }
}

void ReplicateDialog::run() {
    if (m_running || m_photo.empty()) return;
    ReplicationOptions o;
    if (m_white) {
        auto c = meanColour(m_photo, PixelBox{std::max(0, m_white->x() - 2), std::max(0, m_white->y() - 2), 5, 5});
        if (!c) {
            m_stats->setText(errorText(c.error()));
            return;
        }
        o.whiteReference = *c;
    }
    m_running = true;
    m_run->setEnabled(false);
    m_use->setEnabled(false);
    m_stats->setText(tr("Replicating…"));
    m_task.start(
        [photo = m_photo, device = m_device, skin = m_skin, o](const RunControl& run) mutable {
            o.run = run;
            return replicateSkin(photo, device, skin, o);
        });
}

void ReplicateDialog::cancel() {
    if (m_running) m_task.cancel();
}

void ReplicateDialog::onFinished() {
    m_running = false;
    m_run->setEnabled(!m_photo.empty());
    const Result<Replication> r = m_task.result();
    if (!r) {
        m_stats->setText(r.error().code == ErrorCode::Cancelled ? tr("Cancelled.") : errorText(r.error()));
        emit runFinished();
        return;
    }
    m_result = *r;
    const ReplicationStats& s = m_result->stats;
    m_stats->setText(tr("<b>ΔE00 of the prediction against the photo</b>: mean %1, std %2, max %3 over %4 pixels.<br>"
                        "Outside the shadows below the gamut's L* %5 (%6 % of the pixels, which no ink reaches): "
                        "mean %7, std %8, max %9.")
                         .arg(QLocale().toString(s.mean, 'f', 2)).arg(QLocale().toString(s.std, 'f', 2)).arg(QLocale().toString(s.max, 'f', 2)).arg(s.pixels)
                         .arg(QLocale().toString(s.lightnessMin, 'f', 1)).arg(QLocale().toString(100 * s.unreachableShare, 'f', 1))
                         .arg(QLocale().toString(s.meanReachable, 'f', 2)).arg(QLocale().toString(s.stdReachable, 'f', 2)).arg(QLocale().toString(s.maxReachable, 'f', 2)));
    m_use->setEnabled(true);
    showImages();
    emit runFinished();
}

QString ReplicateDialog::statsText() const { return m_stats->text(); }

void ReplicateDialog::useResult() {
    if (!m_result) return;
    QByteArray png;
    QBuffer buf(&png);
    buf.open(QIODevice::WriteOnly);
    toQImage(m_result->target).save(&buf, "PNG");
    emit useDesign(png, QStringLiteral("replicated-%1.png").arg(QFileInfo(m_name).completeBaseName()));
}

} // namespace skinscreen::ui
