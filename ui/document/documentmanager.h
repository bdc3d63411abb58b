#pragma once
// How the studio's document meets files (after Tiled's DocumentManager): opening designs and
// projects, saving, asking before unsaved changes are lost, offering autosaves back after a
// crash, adding skins from files, exporting, and the recent-files list. The window calls it from
// its actions and shows its messages; tests answer its questions with setPromptAnswer.

#include "autosave.h"

#include <skinscreen/io/image.h>

#include <QMessageBox>
#include <QSize>
#include <QObject>
#include <QString>
#include <QStringList>

#include <functional>
#include <memory>
#include <optional>

class QWidget;

namespace skinscreen::ui {

class PreviewController;
class StudioDocument;

class DocumentManager : public QObject {
    Q_OBJECT
public:
    /// `dialogParent` parents the file and question dialogs.
    DocumentManager(StudioDocument* document, PreviewController* preview, QWidget* dialogParent);

    /// Opens a design or a project (by its suffix); on failure says why and keeps what was open.
    /// The file is read and decoded on the studio's pool while the window stays live (a
    /// progress dialog with Cancel appears if it takes a while); false when it failed, was
    /// cancelled, or another file is still opening.
    bool openFile(const QString& path);
    /// Opens a design (undoable); the document embeds its bytes (up to 32 MB) or links it.
    bool openDesign(const QString& path);
    /// Opens a project, after asking to keep unsaved changes; a corrupt, truncated or newer
    /// project is refused and the open document stays as it was.
    bool openProject(const QString& path);
    /// Whether a file is being read or exported (its progress dialog is up).
    bool isOpening() const { return m_opening; }
    /// File ▸ New Project: after asking to keep unsaved changes, an untitled project on the
    /// sample design with the preferences' settings (as the studio starts).
    bool newProject();
    /// Save: to the project's file, or asks for one. False if not saved.
    bool saveProject();
    bool saveProjectAs(const QString& path);
    /// Asks before unsaved changes are discarded; true to go on.
    bool maybeSave();
    /// The autosaves a crashed studio left behind, offered one by one. True if one was recovered.
    bool offerRecovery(const QString& folder = Autosave::defaultFolder());
    /// The document becomes the autosave, unsaved, with the original's file path.
    bool recover(const Autosave::Recovery& recovery);

    bool loadSkinFile(const QString& path);
    bool importSkinSpectrum(const QString& path, int sample = 0);

    /// File ▸ Export: asks for the file.
    void exportPreview();
    void exportLut();
    /// File ▸ Export ▸ OCIO Config: DIR/config.ocio and its .cube (lut/ocioexport.h), for Krita
    /// and Blender. `dir` empty: asks. Returns the config's path, empty when nothing was written.
    QString exportOcioConfig(const QString& dir = QString());
    /// The tattoo on this skin as an ICC output profile (Krita, Photoshop, GIMP, Affinity soft-proof
    /// with it), built in the background with a progress dialog that can cancel; with `path`, no
    /// file dialog. Says iccProfileExported when written.
    /// `version` 4 or 2 (for ArgyllCMS and other readers of version 2 only); with no path, the
    /// save dialog asks, its file type choosing the version.
    void exportIccProfile(const QString& path = QString(), int version = 4);
    /// The design as recoloured (PNG/TIFF, its size and alpha); with `path`, no dialog.
    bool exportRecolouredDesign(const QString& path = QString());
    /// Ink maps of the document's placement through the preview's table; the files written.
    QStringList exportInkMaps(const QString& dir);

    static QString projectFilter();
    QStringList recentFiles() const;
    void addRecentFile(const QString& path);

    /// Tests and scripts: answer the questions (save changes? recover?) without a dialog.
    void setPromptAnswer(std::function<QMessageBox::StandardButton(const QString& question)> answer) {
        m_promptAnswer = std::move(answer);
    }
    /// A message box, or on the offscreen platform a status message and a log line.
    void showError(const QString& title, const QString& message);
    /// Cancels the file being opened, as the progress dialog's Cancel does (tests).
    void cancelOpening();

signals:
    void statusMessage(const QString& text, int timeoutMs);
    void recentFilesChanged();
    /// `ok` false: it failed or was cancelled (the message said why); nothing was written then.
    void iccProfileExported(const QString& path, bool ok);
    /// While a large design decodes (File ▸ Open): a view-sized proxy of the rows read so far
    /// (the rest transparent), for the canvas to show before the design is open; `designSize` is
    /// the whole design's. A few times a second, and never after the open has ended.
    void designDecoding(std::shared_ptr<const Image> proxy, const QSize& designSize);

private:
    /// Whether the preview an export needs has been computed; if not, says so ("Nothing to export").
    bool previewComputed(bool computed);
    /// Runs `work` on the studio's pool while the event loop goes on (the window paints, the
    /// preview runs), behind a progress dialog with Cancel shown after a moment; nullopt when
    /// cancelled (the work's result, which may still come, is dropped).
    template <typename T, typename Work> std::optional<T> runWhileLive(const QString& label, Work work);
    QMessageBox::StandardButton ask(const QString& title, const QString& question, QMessageBox::StandardButtons buttons,
                                    QMessageBox::StandardButton fallback);

    StudioDocument* m_doc;
    PreviewController* m_preview;
    QWidget* m_parent;
    std::function<QMessageBox::StandardButton(const QString&)> m_promptAnswer;
    bool m_exportingIcc = false;
    bool m_opening = false;
    quint64 m_openSerial = 0; // counts opens: a late proxy of an ended one is dropped
    std::function<void()> m_cancelOpening; // while opening: what the dialog's Cancel does
};

} // namespace skinscreen::ui
