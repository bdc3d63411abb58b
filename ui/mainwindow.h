#pragma once
// The studio's main window: a design and its predicted appearance on the chosen skin, side by
// side, computed off the GUI thread.

#include "previewtask.h"

#include <skinscreen/km/device.h>

#include <QFutureWatcher>
#include <QMainWindow>
#include <QUrl>

#include <memory>

class QComboBox;
class QLabel;
class QMenu;
class QProgressBar;
class QToolButton;
class QUndoStack;

namespace skinscreen::ui {

class ImageView;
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
    /// Loads a device file and makes it current; on failure keeps the current device.
    bool openDevice(const QString& path);

    /// Opens the first supported design among dropped URLs; false if none is one.
    bool openDroppedUrls(const QList<QUrl>& urls);
    /// Whether a drag carrying these URLs should be accepted.
    static bool canAcceptUrls(const QList<QUrl>& urls);

    QString currentSubstrateId() const;
    QString designPath() const { return m_designPath; }
    QUndoStack* undoStack() const { return m_undo; }
    /// True until the shown prediction matches the current design, skin and device.
    bool isPreviewRunning() const;
    /// The last finished preview and its statistics (for tests and export).
    const QImage& predictedImage() const;
    const PreviewStats& lastStats() const { return m_lastStats; }
    QStringList recentFiles() const;

signals:
    void previewFinished();

protected:
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;
    void closeEvent(QCloseEvent* event) override;

private:
    friend class SetDesignCommand;
    friend class SetSubstrateCommand;

    void buildActions();
    void setDesign(std::shared_ptr<const Image> design, const QString& path);
    void applySubstrateRow(int row);
    void schedulePreview();
    void startPreviewJob();
    void onPreviewFinished();
    void cancelPreview();
    void exportPreview();
    void addRecentFile(const QString& path);
    void rebuildRecentMenu();
    void updateTitle();
    void showError(const QString& title, const QString& message);

    Device m_device;
    std::shared_ptr<const Image> m_design;
    QString m_designPath;
    int m_substrateRow = 0;
    bool m_applyingUndo = false;

    SubstrateListModel* m_substrates = nullptr;
    QComboBox* m_substrateBox = nullptr;
    ImageView* m_original = nullptr;
    ImageView* m_predicted = nullptr;
    QLabel* m_statsLabel = nullptr;
    QLabel* m_deviceLabel = nullptr;
    QProgressBar* m_progress = nullptr;
    QToolButton* m_cancelButton = nullptr;
    QUndoStack* m_undo = nullptr;
    QMenu* m_recentMenu = nullptr;

    PreviewJob m_job;
    QFutureWatcher<PreviewStats> m_watcher;
    quint64 m_generation = 0;      // bumped on every change that needs a new preview
    quint64 m_shownGeneration = 0; // the generation the shown preview was computed for
    quint64 m_jobGeneration = 0;   // the generation the running (or last) job computes
    PreviewStats m_lastStats;
};

/// Converts between the core's float RGBA image and QImage (8-bit RGBA).
QImage toQImage(const Image& image);

} // namespace skinscreen::ui
