#pragma once
// Prepare Tattoo: the design's physical size and place on the bed, the ink order and the surface
// (height map or flat), then the job is planned off the GUI thread (progress, cancel) and shown:
// the toolpath per ink and the time estimate, before anything goes to the machine. The job can be
// saved (for `skinscreen send` and the machine panel) or exported as plain G-code.

#include <skinscreen/machine/grbl.h>
#include "taskwatcher.h"
#include "fabricationtask.h"

#include <skinscreen/coverup/coverup.h>
#include <skinscreen/preview/tiledimage.h>

#include <QDialog>

#include <memory>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QScrollArea;
class QTabWidget;
class QTimer;

class QFormLayout;
class QVBoxLayout;

namespace skinscreen::ui {

class FabricationDialog : public QDialog {
    Q_OBJECT
public:
    FabricationDialog(std::shared_ptr<const TiledImage> design, const JobRequest& base, QWidget* parent = nullptr);
    ~FabricationDialog() override;

    void setWidthMm(double mm);
    void setInkOrder(const QString& ids);
    bool loadHeightMap(const QString& path, QString* error = nullptr);
    bool loadMachineProfile(const QString& path, QString* error = nullptr);
    /// Functional-ink mode: the design is a mask tattooed with `inkId` at `liftoffMm`.
    void setFunctionalInk(bool on, const QString& inkId = QStringLiteral("K"), double liftoffMm = 1.0);
    /// "C=0.1, K=0.05": per-cartridge needle-length offsets in mm.
    void setCartridgeOffsets(const QString& text);
    /// A functional trace beside the colours (an SVG path or a mask on the design's canvas), its
    /// own pass at one liftoff; shown over the design until the job is prepared.
    bool loadTrace(const QString& path, QString* error = nullptr);
    void setTrace(const Image& mask, const QString& name);
    void clearTrace();
    void setTraceParameters(double widthMm, double sheetResistanceOhmPerSquare, double clearanceMm, double liftoffMm);
    bool hasTrace() const { return m_traceMask.has_value(); }
    /// The design with the trace drawn over it (what the preview pane shows before a job).
    QImage traceOverlay() const { return m_traceOverlay; }
    /// A cover-up: the job is for the plan's added ink only (pixels that need none are skipped);
    /// null: the whole design on bare skin.
    void setCoverupPlan(std::shared_ptr<const CoverupPlan> plan);
    bool isCoverup() const { return m_coverup != nullptr; }
    /// The connected controller's $$ (the Machine panel's; empty: none): the prepared job is also
    /// timed on its rates and accelerations (issue 32), beside the profile's figure.
    void setControllerSettings(grbl::Settings settings) { m_controller = std::move(settings); }
    void prepare();
    void cancel();
    bool isPreparing() const;
    /// The last prepared job (nullptr before, or after a change of settings).
    const TattooJob* job() const { return m_job.get(); }
    QString lastError() const { return m_error; }
    /// The design's height at the width set ("× 37.5 mm high").
    QString heightText() const;
    /// The name the save dialogs suggest (without suffix): the design and the skin.
    void setSuggestedName(const QString& name) { m_suggestedName = name; }
    QString suggestedName() const { return m_suggestedName; }
    /// The LUT grid the job's liftoffs come from (the studio's preview setting: 33 or 65).
    int lutSize() const { return m_base.lutSize; }
    QString summaryText() const;
    bool saveJob(const QString& path, QString* error = nullptr);
    bool exportGcode(const QString& path, QString* error = nullptr);
    /// The ink the job's views show in front (−1: every ink).
    void setPreviewInk(int ink);
    /// The toolpath of the prepared job (what the Toolpath tab shows).
    class ToolpathView* toolpathView() const { return m_toolpath; }
    /// The liftoff maps as drawn in their tab, fitted to it.
    QImage liftoffMapsImage() const;
    /// The size the liftoff maps are drawn at: the tab's viewport.
    QSize mapsSize() const;

signals:
    void prepared(bool ok);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void buildSettingsForm(QFormLayout* form);
    void buildJobPane(QVBoxLayout* right);
    void wireActions();
    QString m_suggestedName;
    void settingsChanged();
    void onFinished();
    void showPreview();
    QImage overlayOfTrace() const;
    JobRequest request() const;

    std::shared_ptr<const TiledImage> m_design;
    std::shared_ptr<const CoverupPlan> m_coverup;
    JobRequest m_base;
    std::optional<HeightMap> m_heightMap;
    std::shared_ptr<TattooJob> m_job;
    grbl::Settings m_controller;
    // The job on the controller (computed with the job, on the pool): the two figures.
    std::shared_ptr<std::optional<grbl::ControllerEstimate>> m_onController;
    TaskWatcher<Result<TattooJob>> m_task{this, [this] { onFinished(); }};
    QString m_error;

    QDoubleSpinBox* m_width = nullptr;
    class QLabel* m_height = nullptr;
    QDoubleSpinBox* m_x = nullptr;
    QDoubleSpinBox* m_y = nullptr;
    QLineEdit* m_order = nullptr;
    QDoubleSpinBox* m_pitch = nullptr;
    QDoubleSpinBox* m_spacing = nullptr;
    QDoubleSpinBox* m_feed = nullptr;
    QLineEdit* m_offsets = nullptr;
    QCheckBox* m_functional = nullptr;
    QLineEdit* m_functionalInk = nullptr;
    QDoubleSpinBox* m_functionalLiftoff = nullptr;
    std::optional<Image> m_traceMask;
    QImage m_traceOverlay; // the design with the trace over it, at the design's size (overlayOfTrace)
    QString m_traceName;
    QLabel* m_traceLabel = nullptr;
    QLineEdit* m_traceInk = nullptr;
    QDoubleSpinBox* m_traceWidth = nullptr;
    QDoubleSpinBox* m_traceLiftoff = nullptr;
    QDoubleSpinBox* m_sheet = nullptr;
    QDoubleSpinBox* m_clearance = nullptr;
    QLabel* m_surface = nullptr;
    QPushButton* m_prepare = nullptr;
    QPushButton* m_save = nullptr;
    QPushButton* m_export = nullptr;
    ProgressRow* m_progress = nullptr;
    QLabel* m_summary = nullptr;
    QComboBox* m_inkView = nullptr;
    QLabel* m_preview = nullptr;
    QTabWidget* m_views = nullptr;
    class ToolpathView* m_toolpath = nullptr;
    QScrollArea* m_mapsArea = nullptr;
    QTimer* m_refit = nullptr;
};

} // namespace skinscreen::ui
