#include "autosave.h"
#include "errortext.h"

#include "studiodocument.h"
#include "taskwatcher.h"

#include <skinscreen/io/files.h>

#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLockFile>
#include <QStandardPaths>
#include <QUuid>

namespace skinscreen::ui {

namespace {
constexpr int kDefaultPeriodicMs = 3 * 60 * 1000;
constexpr int kDefaultIdleMs = 20 * 1000;

QString metaPathOf(const QString& folder, const QString& id) { return folder + QLatin1Char('/') + id + QStringLiteral(".json"); }
QString lockPathOf(const QString& folder, const QString& id) { return folder + QLatin1Char('/') + id + QStringLiteral(".lock"); }
QString projectPathOf(const QString& folder, const QString& id) {
    return folder + QLatin1Char('/') + id + QLatin1String(kProjectSuffix);
}
} // namespace

Autosave::Autosave(StudioDocument* document, const QString& folder, QObject* parent)
    : QObject(parent), m_doc(document), m_folder(folder),
      m_id(QUuid::createUuid().toString(QUuid::WithoutBraces)) {
    QDir().mkpath(m_folder);
    m_path = projectPathOf(m_folder, m_id);
    m_lock = std::make_unique<QLockFile>(lockPathOf(m_folder, m_id));
    m_lock->setStaleLockTime(0); // stale only when its process is gone, however long it ran
    m_lock->tryLock(0);
    m_periodic.setInterval(kDefaultPeriodicMs);
    m_idle.setInterval(kDefaultIdleMs);
    m_idle.setSingleShot(true);
    connect(&m_periodic, &QTimer::timeout, this, &Autosave::saveInBackground);
    connect(&m_idle, &QTimer::timeout, this, &Autosave::saveInBackground);
    connect(document, &StudioDocument::changed, this, [this] {
        m_dirty = true;
        ++m_changes;
        m_idle.start();
        if (!m_periodic.isActive()) m_periodic.start();
    });
    connect(document, &StudioDocument::modifiedChanged, this, [this](bool modified) {
        if (!modified) discard(); // saved (or back at the saved state): nothing to recover
    });
}

Autosave::~Autosave() { m_saving.waitForFinished(); }

QString Autosave::defaultFolder() {
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/autosave");
}

void Autosave::setIntervals(int periodicMs, int idleMs) {
    m_periodic.setInterval(periodicMs);
    m_idle.setInterval(idleMs);
}

namespace {

// The autosave's two files: the project, then the note that says what it is an edit of.
Status writeAutosave(const std::string& projectPath, const Project& project, const std::string& metaPath, const std::string& meta) {
    if (Status s = saveProjectFile(projectPath, project); !s) return s;
    return writeFileAtomically(metaPath, meta);
}

} // namespace

std::string Autosave::metaJson() const {
    const QJsonObject meta{{QStringLiteral("original"), m_doc->filePath()},
                           {QStringLiteral("design"), m_doc->designName()},
                           {QStringLiteral("saved_at"), QDateTime::currentDateTimeUtc().toString(Qt::ISODate)}};
    return QJsonDocument(meta).toJson().toStdString();
}

bool Autosave::saveNow() {
    m_idle.stop();
    m_saving.waitForFinished();
    if (!m_dirty || !m_doc->isModified()) return true;
    if (Status s = writeAutosave(m_path.toStdString(), m_doc->toProject(), metaPathOf(m_folder, m_id).toStdString(), metaJson()); !s) {
        emit failed(tr("Autosave failed: %1").arg(errorText(s.error())));
        return false;
    }
    m_dirty = false;
    emit saved(m_path);
    return true;
}

void Autosave::saveInBackground() {
    m_idle.stop();
    if (!m_dirty || !m_doc->isModified() || m_saving.isRunning()) return; // a running save: the next timer's turn
    const quint64 changes = m_changes;
    m_saving = BackgroundTask<Status>::start([project = m_doc->toProject(), path = m_path.toStdString(),
                                              metaPath = metaPathOf(m_folder, m_id).toStdString(), meta = metaJson()](const RunControl&) {
        return writeAutosave(path, project, metaPath, meta);
    });
    whenFinished(this, m_saving, [this, changes](const Status& s) {
        if (!s) {
            emit failed(tr("Autosave failed: %1").arg(errorText(s.error())));
            return;
        }
        if (m_changes == changes) m_dirty = false;
        if (m_doc->isModified()) emit saved(m_path);
        else discard(); // saved meanwhile: nothing to recover
    });
}

void Autosave::discard() {
    m_saving.waitForFinished(); // a write under way would bring the files back
    QFile::remove(m_path);
    QFile::remove(metaPathOf(m_folder, m_id));
    m_periodic.stop();
    m_idle.stop();
}

QList<Autosave::Recovery> Autosave::pendingRecoveries(const QString& folder) {
    QList<Recovery> out;
    const QDir dir(folder);
    for (const QFileInfo& meta : dir.entryInfoList({QStringLiteral("*.json")}, QDir::Files, QDir::Time)) {
        const QString id = meta.completeBaseName();
        const QString project = projectPathOf(folder, id);
        if (!QFileInfo::exists(project)) continue;
        QLockFile lock(lockPathOf(folder, id));
        lock.setStaleLockTime(0);
        if (!lock.tryLock(0)) continue; // its studio still runs
        lock.unlock();                  // (removes the stale lock file)
        QFile f(meta.filePath());
        const QJsonObject o = f.open(QIODevice::ReadOnly) ? QJsonDocument::fromJson(f.readAll()).object() : QJsonObject();
        out.push_back({project, o.value(QStringLiteral("original")).toString(), o.value(QStringLiteral("design")).toString(),
                       QDateTime::fromString(o.value(QStringLiteral("saved_at")).toString(), Qt::ISODate)});
    }
    return out;
}

void Autosave::removeRecovery(const Recovery& r) {
    const QFileInfo info(r.autosavePath);
    const QString id = info.fileName().chopped(int(std::char_traits<char>::length(kProjectSuffix)));
    QFile::remove(r.autosavePath);
    QFile::remove(metaPathOf(info.path(), id));
}

} // namespace skinscreen::ui
