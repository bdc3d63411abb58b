#pragma once
// The job on the bed (issue 31, items 11-12): the path of each ink as the machine runs it,
// tattooing drawn in the ink's colour, hovering dashed, travel thin and grey, the other inks
// faint; the live tool position during a run (a red cross, from the status reports); and a time
// scrubber that shows where the needle will be at a time of the ink's run (the planner's clock).
// Y runs down the view, as it runs down the design's rows on the bed.

#include <skinscreen/fabrication/timedpath.h>

#include <QFutureWatcher>
#include <QPointF>
#include <QWidget>

#include <memory>
#include <optional>

class QSlider;
class QLabel;

namespace skinscreen::ui {

class ToolpathCanvas;

class ToolpathView : public QWidget {
    Q_OBJECT
public:
    explicit ToolpathView(QWidget* parent = nullptr);

    /// Computes the paths (the planner's clock per ink) on the pool, then shows them
    /// (pathsReady). Null clears the view.
    void setJob(std::shared_ptr<const TattooJob> job);
    /// Until the paths of the job last set are shown (not the task's own state: a task done on the
    /// pool whose result is still queued is computing too; the test saw it finish before it asked).
    bool isComputing() const { return m_pending && m_pending != m_job; }
    /// The ink drawn in front (the others faint); −1 shows every ink alike.
    void setInk(int ink);
    int ink() const { return m_ink; }
    /// Where the machine is now (work X, Y); nullopt hides the cross.
    void setToolPosition(std::optional<QPointF> workXY);
    std::optional<QPointF> toolPosition() const { return m_tool; }
    /// The scrubber, 0–1 of the shown ink's run: the marker stands where the needle will be.
    void setScrub(double fraction);
    QPointF scrubPosition() const;
    /// Where a work position is drawn, in the canvas's coordinates (for tests).
    QPointF toCanvas(const QPointF& workXY) const;
    QWidget* canvas() const;
    const std::vector<TimedInkPath>& paths() const { return m_paths; }
    QString scrubText() const;

signals:
    /// The paths of the job last given are computed and shown.
    void pathsReady();

private:
    friend class ToolpathCanvas;
    void paintCanvas(class QPainter& p, const QRect& area) const;
    QRectF workBounds() const; // computed with the paths (m_bounds)
    void refreshScrub();
    void onPathsComputed();

    std::shared_ptr<const TattooJob> m_job;
    std::vector<TimedInkPath> m_paths;
    QRectF m_bounds; // the paths' and the design's extent on the bed (work mm)
    std::shared_ptr<const TattooJob> m_pending; // the job being computed
    QFutureWatcher<std::vector<TimedInkPath>> m_watcher;
    int m_ink = 0;
    std::optional<QPointF> m_tool;
    double m_scrub = 0;
    ToolpathCanvas* m_canvas = nullptr;
    QSlider* m_slider = nullptr;
    QLabel* m_scrubLabel = nullptr;
};

} // namespace skinscreen::ui
