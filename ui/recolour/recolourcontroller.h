#pragma once
// Click-to-recolour for the studio (core/recolour): fits the design's key colours and triads on
// the pool whenever the design changes, renders the design with the document's colour edits (the
// design the preview, the exports and the job then use), reviews the keys against the preview's
// table when it is baked, and proposes harmonious replacements for the key the artist picks
// (Eq. 9). Accepting one, picking a colour by hand or resetting are undoable commands. A
// view-sized proxy of the design previews a proposal or a dragged colour at interactive rates.

#include "backgroundtask.h"

#include <skinscreen/recolour/recolour.h>

#include <QFutureWatcher>
#include <QImage>
#include <QObject>

#include <memory>
#include <optional>

namespace skinscreen::ui {

class PreviewController;
class StudioDocument;

class RecolourController : public QObject {
    Q_OBJECT
public:
    RecolourController(StudioDocument* document, PreviewController* preview, QObject* parent = nullptr);
    ~RecolourController() override;

    /// The fitted palette of the current design (null while it is fitted).
    std::shared_ptr<const DesignPalette> palette() const { return m_palette; }
    /// The keys' colours now: as drawn, with the document's edits.
    std::vector<Rgb> currentColours() const;
    /// Each key against the preview's table (empty until a preview has been baked).
    const std::vector<KeyReport>& reports() const { return m_reports; }
    Lab skinLab() const { return m_skin; }
    /// The key of a design pixel, −1 for a transparent one or before the fit.
    int keyAt(const QPoint& designPixel) const;

    /// Picks a key and proposes replacements for it (empty, with lastError(), when none can be).
    void pick(int key);
    int picked() const { return m_picked; }
    const std::vector<Proposal>& proposals() const { return m_proposals; }
    QString lastError() const { return m_error; }
    ProposalOptions proposalOptions() const { return m_options; }
    void setProposalOptions(const ProposalOptions& options);

    /// Accepts proposal `index` for the picked key (one undoable command).
    bool accept(int index);
    /// Paints a key with a colour (undoable); the colour is taken as it is.
    void setKeyColour(int key, const Rgb& colour);
    /// The design colour, among what the inks make on this skin, whose prediction is nearest to
    /// `wanted` as it should look (the manual picker is limited to the skin's gamut).
    std::optional<Proposal> nearestInGamut(const Rgb& wanted) const;
    /// Back to the design's own colours (undoable).
    void resetColours();

    /// The view-sized proxy of the design with `colours` and its prediction on the skin, for a
    /// hovered proposal or a colour being dragged (fast: a proxy of at most `longSide` pixels).
    std::pair<QImage, QImage> previewColours(const std::vector<Rgb>& colours) const;
    /// The same for proposal `index` applied to the picked key.
    std::pair<QImage, QImage> previewProposal(int index) const;
    /// previewColours on the pool, for a drag or a hover: livePreviewReady follows. A request
    /// made while one is computed waits and replaces any waiting before it (the latest colour
    /// wins), so a fast drag never queues up work and the GUI thread never computes.
    void requestLivePreview(const std::vector<Rgb>& colours);
    void requestProposalPreview(int index);
    /// The drag or hover ended: what is computed or waiting is dropped, never shown.
    void endLivePreview();

    /// The pixels of problem keys (view-sized, opaque there, transparent elsewhere): the view
    /// hatches them at its own resolution.
    QImage problemMarks() const { return m_marks; }
    bool isFitting() const { return m_fit.isRunning(); }

signals:
    void livePreviewReady(const QImage& design, const QImage& predicted);
    void paletteChanged();
    void reportsChanged();
    void proposalsChanged();
    void marksChanged(const QImage& marks);
    void statusText(const QString& text);

private:
    void onDesignChanged();
    void onEditsChanged();
    void onPreviewFinished();
    void render();
    void review();
    void makeMarks();

    StudioDocument* m_doc;
    PreviewController* m_preview;
    std::shared_ptr<const TiledImage> m_fitFor;      // the design the palette is (being) fitted for
    std::shared_ptr<const DesignPalette> m_palette;
    std::shared_ptr<const Image> m_proxy;       // the design, view-sized
    /// A fitted palette with its design's view-sized proxy (both made on the pool: a 48 MP
    /// design's downscale held the GUI thread for 0.38 s).
    struct Fitted {
        std::shared_ptr<const DesignPalette> palette;
        std::shared_ptr<const Image> proxy;
    };
    BackgroundTask<Fitted> m_fit;
    QFutureWatcher<Fitted> m_fitWatcher;
    void startLivePreview(std::vector<Rgb> colours);
    /// The current colours with proposal `index` on the picked key (none without one).
    std::optional<std::vector<Rgb>> proposalColours(int index) const;
    BackgroundTask<std::pair<QImage, QImage>> m_live;
    QFutureWatcher<std::pair<QImage, QImage>> m_liveWatcher;
    std::optional<std::vector<Rgb>> m_liveWaiting; // the latest colours asked for while one is computed
    bool m_liveWanted = false;                     // false once the drag or hover ended
    BackgroundTask<std::shared_ptr<const TiledImage>> m_render;
    QFutureWatcher<std::shared_ptr<const TiledImage>> m_renderWatcher;
    std::vector<ColourEdit> m_renderEdits;      // what the running render applies
    std::vector<KeyReport> m_reports;
    Lab m_skin;
    std::shared_ptr<const void> m_gamutOf;      // the context the gamut samples were taken from
    mutable SkinGamutSamples m_gamut;
    int m_picked = -1;
    std::vector<Proposal> m_proposals;
    ProposalOptions m_options;
    QString m_error;
    QImage m_marks;
};

} // namespace skinscreen::ui
