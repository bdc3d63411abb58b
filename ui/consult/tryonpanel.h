#pragma once
// The Try On panel (Tools ▸ Try On…, and the canvas's "Try on" view mode): the client's photo with
// the predicted tattoo on it (core/tryon) on the canvas (a TryOnView), placed by its corners,
// sized by a ruler or its width, bent round a limb; "As drawn" for comparison; and the client
// proof (File ▸ Export ▸ Client Proof…). The photo and the placement live in the document
// (undoable, saved in the project); the prediction is the preview's table on the project's skin.

#include "taskwatcher.h"

#include <skinscreen/common/result.h>
#include <skinscreen/skin/photoskin.h>
#include <skinscreen/tryon/tryon.h>

#include <QWidget>

#include <memory>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;

namespace skinscreen {
struct PreviewContext;
}

namespace skinscreen::ui {

class StudioDocument;
class PreviewController;
class TryOnView;
class ProgressRow;

class TryOnPanel : public QWidget {
    Q_OBJECT
public:
    /// `view`: the canvas page it drives (the main window's).
    TryOnPanel(StudioDocument* document, PreviewController* preview, TryOnView* view, QWidget* parent = nullptr);
    ~TryOnPanel() override;

    /// Opens a photo (no dialog when `path` is given): embedded in the document, one undo step.
    bool openPhoto(const QString& path = QString());
    /// Writes the client proof (no dialog when `path` is given) on the pool; proofWritten says how it went.
    void exportProof(const QString& path = QString());
    TryOnView* view() const { return m_view; }
    bool hasPhoto() const;
    bool isWorking() const;

    /// The photo the canvas shows (null until it is decoded), and the box of bare skin under the
    /// design's middle (a tenth of the design across): where its skin is picked by default.
    std::shared_ptr<const Image> photo() const { return m_photo; }
    PixelBox skinUnderDesign() const;

signals:
    void proofWritten(const QString& path, const QString& error);
    /// "Pick Skin from This Photo…": the main window opens Skin ▸ Pick from Photo on it.
    void pickSkinRequested();
    void layerReady();

public slots:
    /// The preview's table changed (another skin, strategy, design): the layer again.
    void refreshLayer();

private:
    void syncFromDocument();
    void editPlacement(const TryOnPlacement& p, bool merge);

    StudioDocument* m_doc;
    PreviewController* m_preview;
    TryOnView* m_view;
    QCheckBox* m_asDrawn;
    QDoubleSpinBox* m_width;
    QDoubleSpinBox* m_bend;
    QComboBox* m_axis;
    QLabel* m_status;
    QLabel* m_size;
    ProgressRow* m_progress;
    std::string m_photoSha1; // of the photo the view shows
    std::shared_ptr<const Image> m_photo;
    struct Layer {
        std::shared_ptr<const TryOnLayer> layer;
    };
    std::unique_ptr<TaskWatcher<Result<std::shared_ptr<const Image>>>> m_photoTask;
    std::unique_ptr<TaskWatcher<Layer>> m_layerTask;
    std::unique_ptr<TaskWatcher<Status>> m_proofTask;
    bool m_layerAgain = false;
    bool m_layerStale = true; // no layer made since the last change (made once there is a photo)
    QString m_proofPath;
};

} // namespace skinscreen::ui
