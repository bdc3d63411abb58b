#pragma once
// The studio's main window: a design and its predicted healed appearance on the chosen skin, in
// the chosen gamut-mapping strategy and view mode, computed off the GUI thread.

#include "compareview.h"
#include "previewtask.h"

#include <skinscreen/km/device.h>

#include <QFutureWatcher>
#include <QMainWindow>
#include <QUrl>

#include <map>
#include <memory>

class QAction;
class QComboBox;
class QDockWidget;
class QLabel;
class QMenu;
class QProgressBar;
class QToolButton;
class QUndoStack;

namespace skinscreen::ui {

class CalibrationWizard;
class FabricationDialog;
class MachinePanel;
class GamutPanel;
class SubstrateListModel;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Opens a design file; on failure shows the message and keeps the current design.
    bool openDesign(const QString& path);
    /// Selects a substrate by library id (undoable). Returns false for an unknown id.
    bool selectSubstrate(const QString& id);
    /// Selects the gamut-mapping strategy (undoable).
    void selectStrategy(MappingStrategy strategy);
    /// Loads a device file and makes it current; on failure keeps the current device.
    bool openDevice(const QString& path);
    /// Makes a device current (e.g. a fresh calibration); the preview follows.
    void useDevice(const Device& device);
    const Device& device() const { return m_device; }
    MachinePanel* machinePanel() const { return m_machinePanel; }
    /// Adds a substrate to the skin list (replacing one with its id) and selects it.
    void useSubstrate(const Substrate& substrate);
    /// Tools ▸ Calibrate…: the calibration wizard, non-modal; its result is applied on Finish.
    CalibrationWizard* openCalibrationWizard();
    /// Tools ▸ Prepare Tattoo Job…: size, place and plan the current design (nullptr without one).
    FabricationDialog* openFabricationDialog();
    void setViewMode(CompareView::Mode mode);
    /// 33 (default) or 65: the grid of the baked preview LUT.
    void setLutSize(int size);
    int lutSize() const { return m_lutSize; }

    /// Opens the first supported design among dropped URLs; false if none is one.
    bool openDroppedUrls(const QList<QUrl>& urls);
    /// Whether a drag carrying these URLs should be accepted.
    static bool canAcceptUrls(const QList<QUrl>& urls);

    QString currentSubstrateId() const;
    MappingStrategy currentStrategy() const { return m_strategy; }
    QString designPath() const { return m_designPath; }
    QUndoStack* undoStack() const { return m_undo; }
    CompareView* compareView() const { return m_view; }
    /// True until the shown full-resolution prediction matches the design, skin, strategy and
    /// device.
    bool isPreviewRunning() const;
    /// The full-size preview's settings and table (refined for the design last previewed).
    std::shared_ptr<const PreviewContext> previewContext() const { return m_ctx; }
    /// The last finished full-resolution preview, its overlay, heat map and statistics.
    const QImage& predictedImage() const { return m_predictedImage; }
    const QImage& heatMapImage() const { return m_heatImage; }
    const QImage& outOfGamutImage() const { return m_overlayImage; }
    const PreviewStats& lastStats() const { return m_lastStats; }
    /// How many times a view-sized proxy was shown before the full resolution (for tests).
    int proxyPreviewsShown() const { return m_proxyShown; }
    QStringList recentFiles() const;

signals:
    void previewFinished();

protected:
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;
    void closeEvent(QCloseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;

private:
    friend class SetDesignCommand;
    // Where the preview work stands: a quick 17³ look, then the 33³ table, then full resolution.
    enum class Stage { Idle, QuickBake, QuickApply, FullBake, ProxyApply, FullApply };

    void buildActions();
    void setDesign(std::shared_ptr<const Image> design, const QString& path);
    void applySubstrateRow(int row);
    void applyStrategy(MappingStrategy strategy);
    void schedulePreview();
    void startPreviewJob();
    void onBakeFinished();
    void onApplyFinished();
    void startApply(std::shared_ptr<PreviewContext> ctx, bool onProxy, Stage stage);
    /// The LUT is baked for these settings but refined for another design: refine it for this
    /// one (a copy; the grid is kept), then apply.
    void startRefocus();
    void cancelPreview();
    void exportPreview();
    void exportLut();
    void addRecentFile(const QString& path);
    void rebuildRecentMenu();
    void updateTitle();
    void updateGamutPanel();
    void showError(const QString& title, const QString& message);
    bool busy() const;

    Device m_device;
    quint64 m_deviceVersion = 0;
    std::shared_ptr<const Image> m_design;
    std::shared_ptr<const Image> m_proxy; // view-sized copy of a large design, or null
    QString m_designPath;
    int m_substrateRow = 0;
    MappingStrategy m_strategy = MappingStrategy::Direct;
    int m_lutSize = 33;
    QAction* m_highAccuracy = nullptr;
    bool m_applyingUndo = false;

    SubstrateListModel* m_substrates = nullptr;
    QComboBox* m_substrateBox = nullptr;
    QComboBox* m_strategyBox = nullptr;
    QComboBox* m_viewBox = nullptr;
    CompareView* m_view = nullptr;
    GamutPanel* m_gamutPanel = nullptr;
    MachinePanel* m_machinePanel = nullptr;
    QDockWidget* m_machineDock = nullptr;
    QLabel* m_statsLabel = nullptr;
    QLabel* m_deviceLabel = nullptr;
    QProgressBar* m_progress = nullptr;
    QToolButton* m_cancelButton = nullptr;
    QUndoStack* m_undo = nullptr;
    QMenu* m_recentMenu = nullptr;

    // The context (pipeline + 33³ LUT) for the current skin, strategy and device, reused while
    // only the design changes; its key says what it was built for. A quick 17³ context sharing
    // the pipeline gives a first look within a fraction of a second.
    std::shared_ptr<PreviewContext> m_ctx;
    std::shared_ptr<PreviewContext> m_quickCtx;
    Stage m_stage = Stage::Idle;
    // Gamut descriptors by (device version, substrate row), shared by every strategy.
    std::map<std::pair<quint64, int>, std::shared_ptr<const GamutDescriptor>> m_gamutCache;
    struct Key {
        int substrateRow = -1;
        MappingStrategy strategy = MappingStrategy::Direct;
        quint64 deviceVersion = 0;
        int lutSize = 33;
        bool operator==(const Key&) const = default;
    } m_ctxKey;
    bool m_ctxBaked = false;
    std::shared_ptr<const GamutDescriptor> m_whiteGamut;
    QFuture<void> m_bake;
    QFutureWatcher<void> m_bakeWatcher;
    PreviewJob m_job;
    QFutureWatcher<PreviewStats> m_applyWatcher;
    quint64 m_generation = 0;      // bumped on every change that needs a new preview
    quint64 m_shownGeneration = 0; // the generation the shown full preview was computed for
    quint64 m_jobGeneration = 0;   // the generation the running (or last) work computes
    PreviewStats m_lastStats;
    QImage m_predictedImage, m_heatImage, m_overlayImage;
    int m_proxyShown = 0;
};

/// Converts the core's float RGBA image to QImage (8-bit RGBA).
QImage toQImage(const Image& image);

} // namespace skinscreen::ui
