#pragma once
// Autosave and crash recovery. While the studio runs, the document is written every few minutes
// and shortly after the artist stops editing (on idle) into the application's data folder, beside
// a lock file the running studio holds (QLockFile: a crashed studio's lock is stale, because its
// process is gone). A clean exit removes both. At the next start, an autosave whose lock is stale
// is a project to offer back.

#include "backgroundtask.h"

#include <skinscreen/common/result.h>

#include <QDateTime>
#include <QObject>
#include <QString>
#include <QTimer>

#include <memory>

class QLockFile;

namespace skinscreen::ui {

class StudioDocument;

class Autosave : public QObject {
    Q_OBJECT
public:
    /// Autosaves of `document` into `folder` (created when missing).
    Autosave(StudioDocument* document, const QString& folder = defaultFolder(), QObject* parent = nullptr);
    ~Autosave() override;

    /// The application's data folder's "autosave" (per user).
    static QString defaultFolder();
    /// Every `periodicMs` while there are unsaved edits, and `idleMs` after the last edit.
    void setIntervals(int periodicMs, int idleMs);
    /// This session's autosave file.
    QString path() const { return m_path; }
    /// Writes the document now if it changed since the last autosave; false on a write error
    /// (the message goes to failed()).
    bool saveNow();
    /// What the timers do: the document as it is now written on the pool (a project file and its
    /// fsync held the window up to 83 ms at 48 MP); at most one write at a time, failures to failed().
    void saveInBackground();
    /// Removes this session's autosave (a clean exit, or nothing left unsaved).
    void discard();

    struct Recovery {
        QString autosavePath; ///< the autosaved project
        QString originalPath; ///< the project it was an edit of (empty: never saved)
        QString designName;
        QDateTime savedAt;
    };
    /// Autosaves in `folder` left behind by a studio that did not exit cleanly.
    static QList<Recovery> pendingRecoveries(const QString& folder = defaultFolder());
    /// Deletes a recovery's files (after it was recovered or declined).
    static void removeRecovery(const Recovery& recovery);

signals:
    void saved(const QString& path);
    void failed(const QString& message);

private:
    std::string metaJson() const;

    StudioDocument* m_doc;
    QString m_folder, m_id, m_path;
    std::unique_ptr<QLockFile> m_lock;
    QTimer m_periodic, m_idle;
    bool m_dirty = false;
    quint64 m_changes = 0; // edits seen; a background save clears m_dirty only if none came since
    BackgroundTask<Status> m_saving;
};

} // namespace skinscreen::ui
