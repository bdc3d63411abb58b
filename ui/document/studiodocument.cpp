#include "studiodocument.h"

#include "designloader.h"

#include <skinscreen/library/library.h>

#include <QCoreApplication>
#include <QFileInfo>
#include <QUndoStack>

namespace skinscreen::ui {

StudioDocument::StudioDocument(QObject* parent)
    : QObject(parent), m_device(referenceDevice()), m_substrateId(QString::fromLatin1(kDefaultSubstrateId)),
      m_model(new SubstrateListModel(this)), m_undo(new QUndoStack(this)) {
    m_design = std::make_shared<const Image>(sampleDesign());
    connect(m_undo, &QUndoStack::cleanChanged, this, [this](bool clean) { emit modifiedChanged(!clean); });
    connect(m_undo, &QUndoStack::indexChanged, this, [this] { emit changed(); });
}

StudioDocument::~StudioDocument() = default;

QString StudioDocument::designName() const {
    if (m_source.storage == ProjectDesign::Storage::Sample) return tr("Sample: fish");
    return QString::fromStdString(m_source.fileName);
}

QString StudioDocument::displayName() const {
    return m_filePath.isEmpty() ? designName() : QFileInfo(m_filePath).fileName();
}

const Substrate& StudioDocument::substrate() const {
    const int row = m_model->rowOf(m_substrateId);
    return m_model->substrate(row >= 0 ? row : 0);
}

void StudioDocument::setDesign(std::shared_ptr<const Image> design, const ProjectDesign& source, const ImageInfo& info) {
    m_design = std::move(design);
    m_source = source;
    m_info = info;
    m_recoloured.reset();
    emit designChanged();
    emit effectiveDesignChanged();
}

std::shared_ptr<const Image> StudioDocument::effectiveDesign() const {
    return m_recoloured && !m_colourEdits.empty() ? m_recoloured : m_design;
}

void StudioDocument::setColourEdits(const std::vector<ColourEdit>& edits) {
    if (edits == m_colourEdits) return;
    m_colourEdits = edits;
    const bool had = m_recoloured != nullptr;
    m_recoloured.reset(); // stale until the controller renders the new edits
    emit colourEditsChanged();
    if (had) emit effectiveDesignChanged();
}

void StudioDocument::setRecolouredDesign(std::shared_ptr<const Image> recoloured, std::shared_ptr<const Image> of) {
    if (of != m_design) return; // rendered for a design that is gone
    if (m_colourEdits.empty()) recoloured.reset();
    if (recoloured == m_recoloured) return;
    m_recoloured = std::move(recoloured);
    emit effectiveDesignChanged();
}

bool StudioDocument::setSubstrateId(const QString& id) {
    if (m_model->rowOf(id) < 0) return false;
    if (id == m_substrateId) return true;
    m_substrateId = id;
    emit substrateChanged();
    return true;
}

void StudioDocument::putUserSubstrate(const Substrate& substrate) {
    const QString id = QString::fromStdString(substrate.id);
    auto it = std::find_if(m_userSubstrates.begin(), m_userSubstrates.end(), [&](const Substrate& s) { return s.id == substrate.id; });
    if (it != m_userSubstrates.end())
        *it = substrate;
    else
        m_userSubstrates.push_back(substrate);
    m_model->setUserSubstrates(m_userSubstrates);
    emit userSubstratesChanged();
    if (id == m_substrateId) emit substrateChanged(); // the same id, another spectrum
}

void StudioDocument::removeUserSubstrate(const QString& id) {
    const auto before = m_userSubstrates.size();
    std::erase_if(m_userSubstrates, [&](const Substrate& s) { return QString::fromStdString(s.id) == id; });
    if (m_userSubstrates.size() == before) return;
    m_model->setUserSubstrates(m_userSubstrates);
    emit userSubstratesChanged();
    if (m_model->rowOf(m_substrateId) < 0) { // the current skin went with it
        m_substrateId = QString::fromLatin1(kDefaultSubstrateId);
        emit substrateChanged();
    } else if (id == m_substrateId) {
        emit substrateChanged(); // back to the library's skin of that id
    }
}

void StudioDocument::setStrategy(MappingStrategy strategy) {
    if (strategy == m_strategy) return;
    m_strategy = strategy;
    emit strategyChanged();
}

void StudioDocument::setDevice(const Device& device) {
    m_device = device;
    ++m_deviceVersion;
    emit deviceChanged();
}

void StudioDocument::setLutSize(int size) {
    if (size == m_lutSize) return;
    m_lutSize = size;
    emit lutSizeChanged();
}

void StudioDocument::setPlacement(const Placement& placement) {
    m_placement = placement;
    emit placementChanged();
}

void StudioDocument::setCoverup(const std::optional<ProjectCoverup>& coverup) {
    if (coverup == m_coverup) return;
    m_coverup = coverup;
    emit coverupChanged();
}

void StudioDocument::setMachineProfile(const MachineProfile& profile) {
    m_profile = profile;
    emit machineProfileChanged();
}

Project StudioDocument::toProject() const {
    Project p;
    p.design = m_source;
    p.substrateId = m_substrateId.toStdString();
    p.userSubstrates = m_userSubstrates;
    p.device = m_device;
    p.strategy = m_strategy;
    p.lutSize = m_lutSize;
    p.placement = m_placement;
    p.profile = m_profile;
    p.colourEdits = m_colourEdits;
    p.coverup = m_coverup;
    return p;
}

void StudioDocument::loadProject(const Project& project, std::shared_ptr<const Image> design, const QString& path, const ImageInfo& info) {
    m_undo->clear();
    m_userSubstrates = project.userSubstrates;
    m_model->setUserSubstrates(m_userSubstrates);
    m_substrateId = QString::fromStdString(project.substrateId);
    m_device = project.device;
    ++m_deviceVersion;
    m_strategy = project.strategy;
    m_lutSize = project.lutSize;
    m_placement = project.placement;
    m_profile = project.profile;
    m_colourEdits = project.colourEdits;
    m_coverup = project.coverup;
    m_recoloured.reset();
    m_design = std::move(design);
    m_source = project.design;
    m_info = info;
    m_filePath = path;
    emit userSubstratesChanged();
    emit deviceChanged();
    emit substrateChanged();
    emit strategyChanged();
    emit lutSizeChanged();
    emit placementChanged();
    emit machineProfileChanged();
    emit colourEditsChanged();
    emit coverupChanged();
    emit designChanged();
    emit effectiveDesignChanged();
    emit filePathChanged(m_filePath);
    emit modifiedChanged(false);
    emit changed();
}

Status StudioDocument::saveAs(const QString& path) {
    if (Status s = saveProjectFile(path.toStdString(), toProject()); !s) return s;
    const bool wasModified = isModified();
    m_undo->setClean();
    if (path != m_filePath) {
        m_filePath = path;
        emit filePathChanged(m_filePath);
    }
    if (wasModified) emit modifiedChanged(false);
    return {};
}

bool StudioDocument::isModified() const { return !m_undo->isClean(); }

} // namespace skinscreen::ui
