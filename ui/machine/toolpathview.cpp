#include "toolpathview.h"

#include "backgroundtask.h"
#include "fabricationtask.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QPainterPath>
#include <QSlider>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace skinscreen::ui {

class ToolpathCanvas : public QWidget {
public:
    explicit ToolpathCanvas(ToolpathView* view) : QWidget(view), m_view(view) {
        setMinimumSize(160, 120);
        setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    }
    QSize sizeHint() const override { return {300, 220}; }

protected:
    void paintEvent(QPaintEvent*) override {
        QPainter p(this);
        m_view->paintCanvas(p, rect());
    }

private:
    ToolpathView* m_view;
};

namespace {

// An ink's colour on the bed view: by its usual name, else one of a few distinct colours.
QColor inkColour(const JobInk& ink, int index) {
    const QString id = QString::fromStdString(ink.id).toUpper();
    if (id == QLatin1String("C")) return QColor(0, 170, 230);
    if (id == QLatin1String("M")) return QColor(230, 0, 140);
    if (id == QLatin1String("Y")) return QColor(240, 200, 0);
    if (id == QLatin1String("K")) return QColor(20, 20, 20);
    static const QColor others[] = {QColor(40, 160, 80), QColor(230, 110, 20), QColor(110, 60, 200), QColor(150, 90, 40)};
    return others[index % 4];
}

constexpr int kMargin = 10;

} // namespace

static QRectF boundsOf(const std::vector<TimedInkPath>& paths, const TattooJob* job);

namespace {

} // namespace

ToolpathView::ToolpathView(QWidget* parent) : QWidget(parent) {
    auto* v = new QVBoxLayout(this);
    v->setContentsMargins(0, 0, 0, 0);
    m_canvas = new ToolpathCanvas(this);
    m_canvas->setToolTip(tr("The job on the bed: tattooing in the ink's colour, hovering dashed, travel grey; the red cross is the "
                            "machine now, the ring where the needle will be at the scrubbed time"));
    v->addWidget(m_canvas, 1);
    auto* row = new QHBoxLayout;
    m_slider = new QSlider(Qt::Horizontal, this);
    m_slider->setRange(0, 1000);
    m_slider->setToolTip(tr("Scrub through the shown ink's run"));
    m_scrubLabel = new QLabel(this);
    row->addWidget(m_slider, 1);
    row->addWidget(m_scrubLabel);
    v->addLayout(row);
    connect(&m_watcher, &QFutureWatcherBase::finished, this, &ToolpathView::onPathsComputed);
    connect(m_slider, &QSlider::valueChanged, this, [this](int v) {
        m_scrub = v / 1000.0;
        refreshScrub();
    });
    refreshScrub();
}

void ToolpathView::setJob(std::shared_ptr<const TattooJob> job) {
    // A job of a hundred thousand lines is replanned in tens of milliseconds: on the pool, so
    // that handing a job to the panel never stalls the window.
    m_pending = std::move(job);
    m_tool.reset();
    if (!m_pending) {
        m_job.reset();
        m_paths.clear();
        m_bounds = boundsOf(m_paths, nullptr);
        m_slider->setValue(0);
        refreshScrub();
        emit pathsReady();
        return;
    }
    m_watcher.setFuture(BackgroundTask<std::vector<TimedInkPath>>::start(
        [job = m_pending](const RunControl&) { return timedPathOf(*job); }).future());
}

void ToolpathView::onPathsComputed() {
    if (!m_pending) return;
    m_job = m_pending;
    m_paths = m_watcher.result();
    m_bounds = boundsOf(m_paths, m_job.get()); // once, not for every point painted
    m_ink = std::clamp(m_ink, -1, int(m_paths.size()) - 1); // the ink asked for, kept while computing
    m_slider->setValue(0);
    refreshScrub();
    emit pathsReady();
}

void ToolpathView::setInk(int ink) {
    // Kept even while the paths are computed (the caller's choice holds once they are ready).
    if (ink == m_ink || ink < -1 || (!m_paths.empty() && ink >= int(m_paths.size()))) return;
    m_ink = ink;
    refreshScrub();
}

void ToolpathView::setToolPosition(std::optional<QPointF> workXY) {
    m_tool = workXY;
    m_canvas->update();
}

void ToolpathView::setScrub(double fraction) { m_slider->setValue(int(std::lround(std::clamp(fraction, 0.0, 1.0) * 1000))); }

QPointF ToolpathView::scrubPosition() const {
    if (m_ink < 0 || m_ink >= int(m_paths.size())) return {};
    const TimedInkPath& p = m_paths[std::size_t(m_ink)];
    const auto xy = p.positionAt(m_scrub * p.seconds);
    return {xy[0], xy[1]};
}

QString ToolpathView::scrubText() const { return m_scrubLabel->text(); }

void ToolpathView::refreshScrub() {
    if (m_ink < 0 || m_ink >= int(m_paths.size())) {
        m_scrubLabel->setText(m_job ? QString() : tr("No job"));
    } else {
        const TimedInkPath& p = m_paths[std::size_t(m_ink)];
        m_scrubLabel->setText(tr("%1 at %2 of %3").arg(QString::fromStdString(m_job->inks[std::size_t(m_ink)].name),
                                                        formatDuration(m_scrub * p.seconds), formatDuration(p.seconds)));
    }
    m_canvas->update();
}

QRectF ToolpathView::workBounds() const { return m_bounds; }

static QRectF boundsOf(const std::vector<TimedInkPath>& paths, const TattooJob* job) {
    QRectF r;
    bool any = false;
    for (const TimedInkPath& p : paths)
        for (const TimedMove& m : p.moves)
            for (const auto& pt : {m.from, m.to}) {
                const QRectF dot(pt[0], pt[1], 0, 0);
                r = any ? r.united(dot) : dot;
                any = true;
            }
    if (job) { // the design's own rectangle too: a sparse ink does not shrink the view
        const Placement& pl = job->placement;
        const QRectF design(pl.xMm, pl.yMm, pl.widthMm, job->heightMm);
        r = any ? r.united(design) : design;
    }
    if (r.width() < 1) r.adjust(-0.5, 0, 0.5, 0);
    if (r.height() < 1) r.adjust(0, -0.5, 0, 0.5);
    return r;
}

QPointF ToolpathView::toCanvas(const QPointF& w) const {
    const QRectF b = workBounds();
    const QRectF area = QRectF(m_canvas->rect()).adjusted(kMargin, kMargin, -kMargin, -kMargin);
    const double s = std::min(area.width() / b.width(), area.height() / b.height());
    const QPointF origin(area.center().x() - s * b.width() / 2, area.center().y() - s * b.height() / 2);
    return {origin.x() + s * (w.x() - b.left()), origin.y() + s * (w.y() - b.top())}; // Y down, as on the bed
}

QWidget* ToolpathView::canvas() const { return m_canvas; }

void ToolpathView::paintCanvas(QPainter& p, const QRect& area) const {
    p.fillRect(area, QColor(235, 232, 226));
    if (m_paths.empty()) {
        p.setPen(QColor(90, 90, 90));
        p.drawText(area, Qt::AlignCenter, tr("No job"));
        return;
    }
    p.setRenderHint(QPainter::Antialiasing);
    // The design's rectangle on the bed.
    const Placement& pl = m_job->placement;
    p.setPen(QPen(QColor(160, 160, 160), 1, Qt::DotLine));
    p.setBrush(Qt::NoBrush);
    p.drawRect(QRectF(toCanvas({pl.xMm, pl.yMm}), toCanvas({pl.xMm + pl.widthMm, pl.yMm + m_job->heightMm})));
    auto drawInk = [&](int k, bool front) {
        const QColor ink = inkColour(m_job->inks[std::size_t(k)], k);
        QPainterPath tattoo, hover, travel;
        for (const TimedMove& m : m_paths[std::size_t(k)].moves) {
            QPainterPath& into = m.what == LineTime::What::Tattooing ? tattoo : m.what == LineTime::What::Hovering ? hover : travel;
            into.moveTo(toCanvas({m.from[0], m.from[1]}));
            into.lineTo(toCanvas({m.to[0], m.to[1]}));
        }
        const int alpha = front ? 255 : 60;
        p.setPen(QPen(QColor(120, 120, 120, front ? 160 : 40), 0.8));
        p.drawPath(travel);
        QColor h = ink;
        h.setAlpha(front ? 180 : 40);
        p.setPen(QPen(h, 1.0, Qt::DashLine));
        p.drawPath(hover);
        QColor t = ink;
        t.setAlpha(alpha);
        p.setPen(QPen(t, front ? 1.6 : 1.0));
        p.drawPath(tattoo);
    };
    const bool one = m_ink >= 0 && m_ink < int(m_paths.size());
    for (int k = 0; k < int(m_paths.size()); ++k)
        if (k != m_ink) drawInk(k, !one);
    if (one) drawInk(m_ink, true);
    // Where the needle will be at the scrubbed time: a ring.
    if (one) {
        p.setPen(QPen(QColor(30, 30, 30), 1.5));
        p.setBrush(Qt::NoBrush);
        p.drawEllipse(toCanvas(scrubPosition()), 5, 5);
    }
    // The machine now: a red cross.
    if (m_tool) {
        const QPointF c = toCanvas(*m_tool);
        p.setRenderHint(QPainter::Antialiasing, false);
        p.setPen(QPen(QColor(220, 30, 30), 2));
        p.drawLine(c - QPointF(7, 0), c + QPointF(7, 0));
        p.drawLine(c - QPointF(0, 7), c + QPointF(0, 7));
    }
}

} // namespace skinscreen::ui
