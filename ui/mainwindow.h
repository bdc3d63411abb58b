#pragma once
// The studio's main window: builds and wires the widgets. What the artist edits lives in the
// StudioDocument (with its undo stack), the preview's scheduling in the PreviewController, and
// autosave in Autosave; the window shows them and turns menu actions into document commands.

#include "autosave.h"
#include "compareview.h"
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
class QToolButton;
class QUndoStack;

namespace skinscreen::ui {

class CalibrationWizard;
class FabricationDialog;
class MachinePanel;
class GamutPanel;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    StudioDocument* document() const { return m_doc; }
    PreviewController* preview() const { return m_preview; }
    Autosave* autosave() const { return m_autosave; }

    /// Opens a design or a project (by its suffix); on failure shows the message and keeps
    /// what was open.
    bool openFile(const QString& path);
    /// Opens a design file (undoable); on failure shows the message and keeps the current design.
    bool openDesign(const QString& path);
    /// Opens a project, after asking to keep unsaved changes; a corrupt, truncated or newer
    /// project is refused with a message and the open document stays as it was.
    bool openProject(const QString& path);
    /// File ▸ Save: to the project's file, or Save As when it has none. False if not saved.
    bool saveProject();
    /// File ▸ Save As… with a given path (the dialog's answer).
    bool saveProjectAs(const QString& path);
    /// The autosaves a crashed studio left behind, offered one by one (in tests answered by
    /// setPromptAnswer). Returns whether a project was recovered.
    bool offerRecovery(const QString& folder = Autosave::defaultFolder());
    /// Recovers one autosave: the document becomes it, unsaved, with the original's file path.
    bool recover(const Autosave::Recovery& recovery);
    /// Asks before unsaved changes are discarded; true to go on.
    bool maybeSave();
    /// Tests and scripts: answer the studio's questions (save changes? recover?) without a dialog.
    void setPromptAnswer(std::function<QMessageBox::StandardButton(const QString& question)> answer) {
        m_promptAnswer = std::move(answer);
    }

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
    /// Loads a skin (substrate) file into the document's skins and selects it (undoable).
    bool loadSkinFile(const QString& path);
    /// Imports a measured bare-skin spectrum (CGATS, i1Profiler, .ti3; sample `sample` of the
    /// file) as a skin of the document (S of the device's base sheet, K from R: method §6).
    bool importSkinSpectrum(const QString& path, int sample = 0);
    /// Skin ▸ Pick from Photo…: the dialog, non-modal; Use This Skin adds the skin (undoable).
    class SkinFromPhotoDialog* openSkinFromPhoto();
    class SkinPanel* skinPanel() const { return m_skinPanel; }
    /// Tools ▸ Calibrate…: the calibration wizard, non-modal; its result is applied on Finish.
    CalibrationWizard* openCalibrationWizard();
    /// Tools ▸ Prepare Tattoo Job…: size, place and plan the current design (nullptr without one).
    FabricationDialog* openFabricationDialog();
    void setViewMode(CompareView::Mode mode);
    /// 33 (default) or 65: the grid of the baked preview LUT (undoable).
    void setLutSize(int size);
    int lutSize() const { return m_doc->lutSize(); }

    /// File ▸ Export ▸ Ink Maps: per-ink concentration and liftoff maps of the design on the
    /// machine grid at the document's placement, through the preview's table; the files written.
    QStringList exportInkMaps(const QString& dir);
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
    bool isPreviewRunning() const { return m_preview->isRunning(); }
    std::shared_ptr<const PreviewContext> previewContext() const { return m_preview->context(); }
    const QImage& predictedImage() const { return m_preview->predictedImage(); }
    const QImage& heatMapImage() const { return m_preview->heatMapImage(); }
    const QImage& outOfGamutImage() const { return m_preview->outOfGamutImage(); }
    const PreviewStats& lastStats() const { return m_preview->lastStats(); }
    int proxyPreviewsShown() const { return m_preview->proxyPreviewsShown(); }
    /// Recently opened designs and projects, newest first.
    QStringList recentFiles() const;

signals:
    void previewFinished();

protected:
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;
    void closeEvent(QCloseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;

private:
    void buildActions();
    void syncSubstrateBox();
    void syncStrategyBox();
    void onDesignChanged();
    void exportPreview();
    void exportLut();
    void addRecentFile(const QString& path);
    void rebuildRecentMenu();
    void updateTitle();
    void showError(const QString& title, const QString& message);
    QMessageBox::StandardButton ask(const QString& title, const QString& question, QMessageBox::StandardButtons buttons,
                                    QMessageBox::StandardButton fallback);

    StudioDocument* m_doc = nullptr;
    PreviewController* m_preview = nullptr;
    Autosave* m_autosave = nullptr;
    std::function<QMessageBox::StandardButton(const QString&)> m_promptAnswer;

    QAction* m_highAccuracy = nullptr;
    QComboBox* m_substrateBox = nullptr;
    QComboBox* m_strategyBox = nullptr;
    QComboBox* m_viewBox = nullptr;
    CompareView* m_view = nullptr;
    GamutPanel* m_gamutPanel = nullptr;
    SkinPanel* m_skinPanel = nullptr;
    MachinePanel* m_machinePanel = nullptr;
    QDockWidget* m_machineDock = nullptr;
    QLabel* m_statsLabel = nullptr;
    QLabel* m_deviceLabel = nullptr;
    QProgressBar* m_progress = nullptr;
    QToolButton* m_cancelButton = nullptr;
    QMenu* m_recentMenu = nullptr;
};

} // namespace skinscreen::ui
