#pragma once
// Cover-ups for the studio (core/coverup, method §9, Eq. 10): the document's old tattoo (an image
// of its design, a job file of this studio, or a photo of it healed) is planned under the
// document's design on the client's skin on the pool, with progress and cancel, whenever either
// changes. The outcome holds the plan and its four pictures (old on skin, new as planned, new by
// the rule of thumb, the ΔE00 heat map); Prepare Tattoo Job writes the added ink of the plan.
// Loading, aligning and removing the old tattoo are undoable commands (CoverupCommand).

#include "backgroundtask.h"

#include <skinscreen/coverup/coverup.h>
#include <skinscreen/project/project.h>

#include <QFutureWatcher>
#include <skinscreen/preview/tiledimage.h>

#include <QImage>
#include <QObject>
#include <QTimer>

#include <memory>
#include <optional>

namespace skinscreen::ui {

class StudioDocument;

/// What a plan gives the panel.
struct CoverupOutcome {
    ProjectCoverup setup;                 ///< what was planned
    std::shared_ptr<const TiledImage> design;  ///< the design it was planned for
    std::shared_ptr<const CoverupPlan> plan;
    QImage oldOnSkin, planned, rule, heat; ///< the design's size
    QImage designImage;                   ///< the design as drawn, for the alignment overlay
};

/// Everything a plan needs, taken on the GUI thread.
struct CoverupRequest {
    ProjectCoverup setup;
    std::shared_ptr<const TiledImage> design;
    Device device;
    Substrate skin, oldSkin;
    MappingStrategy strategy = MappingStrategy::Direct;
};

/// Plans a cover-up (blocking; cancellable). The error says what was wrong with the old tattoo.
Result<CoverupOutcome> planStudioCoverup(const CoverupRequest& request, const RunControl& run = {});

/// A cover-up set-up for the file at `path` (its bytes embedded), of `kind` or, when none is given,
/// of the kind its name suggests (a .json file is a job, anything else an image of the design),
/// aligned by default to fill the design's width. The file is decoded once here: a file that is
/// not what it claims is an error that says so.
Result<ProjectCoverup> coverupFromFile(const QString& path, std::optional<ProjectCoverup::OldKind> kind, int designWidth, int designHeight);

class CoverupController : public QObject {
    Q_OBJECT
public:
    explicit CoverupController(StudioDocument* document, QObject* parent = nullptr);
    ~CoverupController() override;

    /// Loads the old tattoo (undoable); false with `error` set when the file cannot be one.
    bool loadOld(const QString& path, std::optional<ProjectCoverup::OldKind> kind = std::nullopt, QString* error = nullptr);
    /// Alignment edits (undoable; consecutive ones merge).
    void setAlignment(double dx, double dy, double scale);
    void setOpacity(double opacity);
    /// The skin the old tattoo was planned on (empty: the client's skin); undoable.
    void setOldSubstrate(const QString& id);
    /// Whether the old image is the design or a photo of the healed tattoo (undoable).
    void setOldKind(ProjectCoverup::OldKind kind);
    void remove();

    /// Until the finished plan has been taken (the watcher's finished() is queued after the work ends).
    bool isPlanning() const { return m_running || m_debounce.isActive(); }
    void cancel();
    /// The last finished plan (null before one, or when the document has no cover-up).
    std::shared_ptr<const CoverupOutcome> outcome() const { return m_outcome; }
    /// Whether outcome() was planned for the document as it is now.
    bool isCurrent() const;
    QString lastError() const { return m_error; }

signals:
    void planningStarted();
    void progress(int permille, const QString& what);
    /// A plan finished (or failed: lastError()), or the cover-up went.
    void outcomeChanged();

private:
    void schedule();
    void start();
    void onFinished();
    CoverupRequest request() const;

    StudioDocument* m_doc;
    QTimer m_debounce;
    BackgroundTask<Result<CoverupOutcome>> m_task;
    QFutureWatcher<Result<CoverupOutcome>> m_watcher;
    std::shared_ptr<const CoverupOutcome> m_outcome;
    QString m_error;
    bool m_again = false; // the document changed while a plan ran
    bool m_running = false;
};

} // namespace skinscreen::ui
