#pragma once
// The studio's main window: builds and wires the widgets. What the artist edits lives in the
// StudioDocument (with its undo stack), the preview's scheduling in the PreviewController, and
// autosave in Autosave; the window shows them and turns menu actions into document commands.

#include "autosave.h"
#include "compareview.h"
#include "documentmanager.h"
#include "previewcontroller.h"
#include "studiodocument.h"

#include <QMainWindow>
#include <QMessageBox>
#include <QUrl>

#include <functional>

class QAction;
class QComboBox;
class QDockWidget;
class QLabel;
class QMenu;
class QProgressBar;
class QStackedWidget;
class QToolButton;
class QUndoStack;

namespace skinscreen::ui {

class CalibrationWizard;
class FabricationDialog;
class MachinePanel;
class GamutPanel;

/// The name a prepared job is saved and listed by: the design's (or project's) base name and the
/// skin ("fish-monk-08").
QString jobBaseName(const QString& designOrProject, const QString& skinId);

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    StudioDocument* document() const { return m_doc; }
    PreviewController* preview() const { return m_preview; }
    Autosave* autosave() const { return m_autosave; }

    /// The file side of the document (open, save, recover, import, export): see DocumentManager.
    DocumentManager* files() const { return m_files; }
    /// A design, a project, or a tattoo job (into the Machine panel, shown).
    bool openFile(const QString& path);
    bool openDesign(const QString& path) { return m_files->openDesign(path); }
    bool openProject(const QString& path) { return m_files->openProject(path); }
    bool saveProject() { return m_files->saveProject(); }
    bool saveProjectAs(const QString& path) { return m_files->saveProjectAs(path); }
    bool offerRecovery(const QString& folder = Autosave::defaultFolder()) { return m_files->offerRecovery(folder); }
    bool recover(const Autosave::Recovery& recovery) { return m_files->recover(recovery); }
    bool maybeSave() { return m_files->maybeSave(); }
    void setPromptAnswer(std::function<QMessageBox::StandardButton(const QString& question)> answer) {
        m_files->setPromptAnswer(std::move(answer));
    }
    bool loadSkinFile(const QString& path) { return m_files->loadSkinFile(path); }
    bool importSkinSpectrum(const QString& path, int sample = 0) { return m_files->importSkinSpectrum(path, sample); }
    QStringList exportInkMaps(const QString& dir) { return m_files->exportInkMaps(dir); }
    /// Recently opened designs and projects, newest first.
    QStringList recentFiles() const { return m_files->recentFiles(); }

    /// Selects a substrate by library id (undoable). Returns false for an unknown id.
    bool selectSubstrate(const QString& id);
    /// Selects the gamut-mapping strategy (undoable).
    void selectStrategy(MappingStrategy strategy);
    /// Loads a device file and makes it current (undoable); on failure keeps the current device.
    bool openDevice(const QString& path);
    /// Makes a device current (e.g. a fresh calibration; undoable); the preview follows.
    void useDevice(const Device& device);
    const Device& device() const { return m_doc->device(); }
    MachinePanel* machinePanel() const { return m_machinePanel; }
    /// Adds a substrate to the document's skins (replacing one with its id) and selects it.
    void useSubstrate(const Substrate& substrate);
    /// Skin ▸ Pick from Photo…: the dialog, non-modal; Use This Skin adds the skin (undoable).
    class SkinFromPhotoDialog* openSkinFromPhoto();
    class SkinPanel* skinPanel() const { return m_skinPanel; }
    class RecolourController* recolour() const { return m_recolour; }
    class RecolourPanel* recolourPanel() const { return m_recolourPanel; }
    class CoverupController* coverup() const { return m_coverup; }
    class CoverupPanel* coverupPanel() const { return m_coverupPanel; }
    /// Tools ▸ Calibrate…: the calibration wizard, non-modal; its result is applied on Finish.
    CalibrationWizard* openCalibrationWizard();
    /// Tools ▸ Ink Lab…: a new ink for the current skin (non-modal).
    class InkLabDialog* openInkLab();
    /// Tools ▸ Try On…: the canvas shows the client's photo with the predicted tattoo (the "Try
    /// on" view mode) and the Try On panel its controls and the client proof.
    class TryOnPanel* openTryOn();
    class TryOnPanel* tryOnPanel() const { return m_tryOnPanel; }
    /// Whether the canvas shows the try-on (the "Try on" view mode) rather than the design.
    bool isShowingTryOn() const;
    /// Tools ▸ Ageing…: the canvas shows today's tattoo beside the aged one (the "Ageing" view
    /// mode) and the Ageing panel its slider, settings and details at risk.
    class AgeingPanel* showAgeing();
    class AgeingPanel* ageingPanel() const { return m_ageingPanel; }
    bool isShowingAgeing() const;
    /// Tools ▸ Replicate Skin…: a photographed skin region on the current skin (non-modal).
    class ReplicateDialog* openReplicateSkin();
    /// Makes an image (PNG bytes) the design, embedded in the project; one undo step with the
    /// strategy (replication separates colorimetrically, HPMINDE).
    /// Puts Preferences' monitor profile in force (sRGB, with `warning`, when it cannot be used).
    void applyMonitorPreference(QString* warning = nullptr);
    class DesignColourButton* designColourButton() const { return m_designColour; }
    void useDesignImage(const QByteArray& png, const QString& fileName, std::optional<MappingStrategy> strategy = std::nullopt);
    /// Tools ▸ Prepare Tattoo Job…: size, place and plan the current design (nullptr without one).
    FabricationDialog* openFabricationDialog();
    void setViewMode(CompareView::Mode mode);
    /// 33 (default) or 65: the grid of the baked preview LUT (undoable).
    void setLutSize(int size);
    int lutSize() const { return m_doc->lutSize(); }

    /// Opens the first supported design or project among dropped URLs; false if none is one.
    bool openDroppedUrls(const QList<QUrl>& urls);
    /// Whether a drag carrying these URLs should be accepted.
    static bool canAcceptUrls(const QList<QUrl>& urls);

    QString currentSubstrateId() const { return m_doc->substrateId(); }
    MappingStrategy currentStrategy() const { return m_doc->strategy(); }
    /// The design's file (empty for the sample).
    QString designPath() const { return QString::fromStdString(m_doc->designSource().path); }
    QUndoStack* undoStack() const;
    CompareView* compareView() const { return m_view; }
    /// Help ▸ Keyboard Shortcuts: every menu item's shortcut, read from the menus, and the
    /// canvas's and the machine's keys.
    QString shortcutsText() const;
    void showShortcuts();
    /// Help ▸ User Guide (F1): the guide compiled into the studio.
    void showUserGuide();
    bool isPreviewRunning() const { return m_preview->isRunning(); }
    std::shared_ptr<const PreviewContext> previewContext() const { return m_preview->context(); }
    /// The final preview as whole images (made from its tiles on each call: for tests).
    QImage predictedImage() const { return m_preview->predictedImage(); }
    QImage heatMapImage() const { return m_preview->heatMapImage(); }
    QImage outOfGamutImage() const { return m_preview->outOfGamutImage(); }
    /// Whether a final preview is shown (cheap, unlike predictedImage()).
    bool hasPrediction() const { return m_preview->finalPictures() != nullptr; }
    const PreviewStats& lastStats() const { return m_preview->lastStats(); }
    int proxyPreviewsShown() const { return m_preview->proxyPreviewsShown(); }

signals:
    void previewFinished();

protected:
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;
    void closeEvent(QCloseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;

private:
    std::pair<QAction*, QAction*> buildFileMenu();
    std::pair<QAction*, QAction*> buildEditMenu();
    QMenu* buildViewMenu();
    void buildSkinToolsHelpMenus();
    void buildToolbarAndStatus();
    void wirePreview();
    void wireDocument();
    /// A temporary message in the status bar (after the window is shown, if it is not yet).
    void showStatus(const QString& text, int ms);
    void buildActions();
    void addPanelsAndModes(QMenu* view);
    void addHelpItems(QMenu* help);
    /// The window's geometry and its docks' places, remembered across runs (QSettings).
    void restoreLayout();
    void saveLayout() const;
    void syncSubstrateBox();
    void syncStrategyBox();
    void onDesignChanged();
    void rebuildRecentMenu();
    void updateTitle();
    void showError(const QString& title, const QString& message) { m_files->showError(title, message); }

    StudioDocument* m_doc = nullptr;
    PreviewController* m_preview = nullptr;
    Autosave* m_autosave = nullptr;
    DocumentManager* m_files = nullptr;

    QAction* m_highAccuracy = nullptr;
    QComboBox* m_substrateBox = nullptr;
    QComboBox* m_strategyBox = nullptr;
    QComboBox* m_viewBox = nullptr;
    CompareView* m_view = nullptr;
    GamutPanel* m_gamutPanel = nullptr;
    SkinPanel* m_skinPanel = nullptr;
    RecolourController* m_recolour = nullptr;
    RecolourPanel* m_recolourPanel = nullptr;
    QDockWidget* m_recolourDock = nullptr;
    CoverupController* m_coverup = nullptr;
    CoverupPanel* m_coverupPanel = nullptr;
    class TryOnPanel* m_tryOnPanel = nullptr;
    class TryOnView* m_tryOnView = nullptr;
    QStackedWidget* m_centre = nullptr;
    QDockWidget* m_tryOnDock = nullptr;
    class AgeingPanel* m_ageingPanel = nullptr;
    class AgeingView* m_ageingView = nullptr;
    QDockWidget* m_ageingDock = nullptr;
    QDockWidget* m_coverupDock = nullptr;
    // What the view shows when no recolour preview is hovered.
    ViewImage m_shownOriginal, m_shownPredicted, m_shownOverlay, m_shownHeat;
    // A mid-sized design's display image, made on the pool: waited for when the window goes (it
    // reads the monitor's transform, which does not outlive the application).
    BackgroundTask<ViewImage> m_originalTask;
    void showRecolourPreview(const std::pair<QImage, QImage>& images);
    void endRecolourPreview();
    MachinePanel* m_machinePanel = nullptr;
    QDockWidget* m_machineDock = nullptr;
    QLabel* m_statsLabel = nullptr;
    QLabel* m_deviceLabel = nullptr;
    QProgressBar* m_progress = nullptr;
    class DesignColourButton* m_designColour = nullptr;
    QToolButton* m_cancelButton = nullptr;
    QMenu* m_recentMenu = nullptr;
};

} // namespace skinscreen::ui
