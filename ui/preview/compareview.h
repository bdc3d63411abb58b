#pragma once
// Shows a design and its prediction in one of the studio's view modes: side by side, a split
// slider, a toggle, the out-of-gamut overlay, or the ΔE00 heat map. Zoom (wheel, pinch,
// Ctrl+/−), pan (drag, space-drag, middle-drag, arrow keys), fit and 1:1 act on every pane alike;
// a ruler in mm along the top and left edges shows the design at its physical size on the bed.

#include <QImage>
#include <QWidget>

#include <memory>
#include <utility>

namespace skinscreen::ui {

/// A picture the view draws from the tiles of a pyramid (TilePictures: a design and its
/// prediction at real artwork sizes): each level's tiles ready for the screen, some not made yet.
/// The view draws the level its zoom needs, a coarser level's tile where one is missing, and says
/// what it shows (want()), so that what is missing is made, nearest the view's centre first.
class ViewTiles {
public:
    static constexpr int kTileSize = 256;
    virtual ~ViewTiles() = default;
    virtual int levels() const = 0;
    /// The size of `level` (level 0: the design's).
    virtual QSize levelSize(int level) const = 0;
    /// The level to draw at `scale` screen pixels per design pixel.
    virtual int levelForScale(double scale) const = 0;
    /// Tile (tx, ty) of `level`, ready to draw; null while it is not made.
    virtual QImage tile(int level, int tx, int ty) const = 0;
    /// The view shows `rect` (level 0's pixels) at `scale`: the tiles missing there are wanted.
    virtual void want(double scale, const QRectF& rect) const = 0;
};

/// An image to show and, for a large one, a copy at most kSmallLongSide pixels on its long side
/// that the view draws whenever the image appears no larger than that: scaling 12 MP on every
/// paint would stall the GUI thread. Or, for a large design, tiles (no full-size image at all).
struct ViewImage {
    static constexpr int kSmallLongSide = 2048;
    QImage full, small;
    std::shared_ptr<const ViewTiles> tiles;
    /// Makes `small` when `full` is large (a smooth downscale: call it off the GUI thread).
    static ViewImage of(QImage full);
    static ViewImage ofTiles(std::shared_ptr<const ViewTiles> tiles) { return {{}, {}, std::move(tiles)}; }
    bool isNull() const { return full.isNull() && !tiles; }
    QSize size() const { return tiles ? tiles->levelSize(0) : full.size(); }
    /// What to draw at `onScreen` pixels (not for tiles).
    const QImage& forSize(const QSize& onScreen) const;
};

class CompareView : public QWidget {
    Q_OBJECT
public:
    /// The cover-up modes (issue 31, item 10) show the Cover-up panel's plan on the canvas:
    /// CoverupAlign the old tattoo on the skin under the new design (drag to align it),
    /// CoverupPlan the old tattoo beside the new design as planned (Eq. 10), CoverupRule the plan
    /// beside the artists' rule of thumb.
    enum class Mode { SideBySide, Split, Toggle, OutOfGamut, HeatMap, CoverupAlign, CoverupPlan, CoverupRule };
    Q_ENUM(Mode)

    explicit CompareView(QWidget* parent = nullptr);

    /// The design's size in pixels: what zoom, pan and clicks are measured in. Every image shown
    /// fills the design's place whatever its own size (a recolour preview is a smaller proxy),
    /// so the view stays where it is; a new size (another design) fits the view again.
    void setDesignSize(const QSize& size);
    QSize designSize() const;
    void setOriginal(const ViewImage& image, const QColor& skin);
    void setOriginal(const QImage& image, const QColor& skin) { setOriginal(ViewImage{image, {}, {}}, skin); }
    /// The colour behind the design (the bare skin).
    void setSkin(const QColor& skin);
    /// The prediction, the out-of-gamut overlay and the heat map, all the design's size.
    void setPrediction(const ViewImage& predicted, const ViewImage& overlay, const ViewImage& heatMap);
    void setPrediction(const QImage& predicted, const QImage& overlay, const QImage& heatMap) {
        setPrediction(ViewImage{predicted, {}, {}}, ViewImage{overlay, {}, {}}, ViewImage{heatMap, {}, {}});
    }
    void setMode(Mode mode);
    Mode mode() const { return m_mode; }
    /// Toggle mode: show the original instead of the prediction.
    void setShowingOriginal(bool original);
    bool showingOriginal() const { return m_showOriginal; }
    /// Split mode: where the divider sits, 0 (all prediction) … 1 (all original).
    void setSplit(double fraction);
    double split() const { return m_split; }

    /// Screen pixels per design pixel: the fitted scale until the artist zooms.
    double zoom() const;
    bool isFitted() const { return m_fit; }
    /// Zooms to `factor` (1 = one screen pixel per design pixel) about the view's centre.
    void setZoom(double factor);
    void zoomIn();
    void zoomOut();
    void fitToWindow();
    void actualSize() { setZoom(1.0); }
    /// The design pixel shown at the centre of each pane.
    QPointF centre() const;
    /// Moves the view by `delta` screen pixels (a drag, an arrow key).
    void panBy(const QPointF& delta);
    /// The design's physical width on the bed (the ruler's scale); 0 hides the ruler.
    void setPhysicalWidthMm(double mm);
    /// The ruler's labels in inches instead of mm (Preferences).
    void setRulerInches(bool inches);
    bool rulerInches() const { return m_inches; }
    double physicalWidthMm() const { return m_widthMm; }
    /// The ruler's tick step, in mm, for a scale of `pixelsPerMm`: 1, 2 or 5 × 10^k, ticks at
    /// least 8 screen pixels apart.
    static double rulerStepMm(double pixelsPerMm);

    /// Marks over the design and the prediction (the Recolour panel's problem keys): a mask of
    /// any size (its opaque pixels), stretched over the design and hatched at the screen's
    /// resolution, so that the hatching stays two pixels wide at every zoom and never looks like
    /// part of the design; null for none.
    void setMarks(const QImage& marks);
    bool hasMarks() const { return !m_marks.isNull(); }
    /// Whether the marks are drawn (View ▸ Problem Marks).
    void setMarksVisible(bool visible);
    bool marksVisible() const { return m_marksVisible; }
    /// The vertical ruler's label and tick columns, in x within its strip (for tests): disjoint.
    std::pair<std::pair<int, int>, std::pair<int, int>> verticalRulerColumns() const;
    /// The cover-up's pictures, all the design's size: the old tattoo on the skin (aligned), the
    /// new design as planned and by the rule of thumb, and the new design as drawn (drawn over
    /// the old tattoo at `opacity` in CoverupAlign). Null images: no cover-up.
    void setCoverup(const ViewImage& oldOnSkin, const ViewImage& planned, const ViewImage& rule, const QImage& design, double opacity);
    bool hasCoverup() const { return !m_coOld.isNull(); }
    /// CoverupAlign: how far the old tattoo is being dragged now, in design pixels (0 when not).
    QPointF alignDrag() const { return m_alignDrag; }
    /// The design image shown (a recolour preview while one is hovered).
    const ViewImage& originalImage() const { return m_original; }
    /// The design pixel under a point of the view (in either pane), or (−1, −1) off the design.
    QPoint designPixelAt(const QPointF& viewPoint) const;

    QSize sizeHint() const override { return {960, 600}; }

signals:
    /// A click (press and release without a drag) on a pixel of the design or the prediction.
    void pixelClicked(const QPoint& designPixel);
    /// CoverupAlign: the old tattoo was dragged by `delta` design pixels (on release).
    void oldTattooDragged(const QPointF& delta);

protected:
    bool event(QEvent* event) override;
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void keyReleaseEvent(QKeyEvent* event) override;

private:
    QRect fitted(const QRect& area, const QSize& image) const;
    QRect paneBody(const QRect& area) const;
    QRect firstPaneBody() const;
    bool twoPanes() const { return m_mode == Mode::SideBySide || m_mode == Mode::CoverupPlan || m_mode == Mode::CoverupRule; }
    void drawCoverupAlign(class QPainter& p);
    double fitScale() const;
    void zoomAbout(double factor, const QPointF& screenPoint);
    void drawRuler(class QPainter& p, const QRect& body, const QRect& image);
    void drawMarks(class QPainter& p, const QRect& visible, const QRect& image);
    void drawPane(class QPainter& p, const QRect& area, const ViewImage& img, const QString& caption);
    /// Draws `img` over `target` (the whole design's place on screen), clipped to `visible`.
    void drawImage(class QPainter& p, const QRect& target, const QRect& visible, const ViewImage& img) const;

    ViewImage m_original, m_predicted, m_overlay, m_heat;
    ViewImage m_coOld, m_coPlanned, m_coRule;
    QImage m_coDesign;
    double m_coOpacity = 0.5;
    QPointF m_alignDrag; // design pixels, while (and after) dragging until the new plan arrives
    bool m_aligning = false;
    QColor m_skin;
    Mode m_mode = Mode::SideBySide;
    bool m_showOriginal = false;
    double m_split = 0.5;
    bool m_fit = true;
    double m_zoom = 1.0;      // when not fitted
    QPointF m_centre;         // design pixel at the pane centre, when not fitted
    double m_widthMm = 0;
    bool m_inches = false;
    bool m_spaceHeld = false;
    bool m_panning = false;
    QPointF m_lastPos;
    QPointF m_pressPos;
    bool m_clickCandidate = false;
    QImage m_marks;
    bool m_marksVisible = true;
    QSize m_designSize; // empty: the original's (or the prediction's) own size
};

} // namespace skinscreen::ui
