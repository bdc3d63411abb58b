#include "studiodocument.h"

#include "commands/addsubstratecommand.h"
#include "commands/coverupcommand.h"
#include "commands/tryoncommand.h"
#include "commands/ageingcommand.h"
#include "designloader.h"
#include "previewtask.h"
#include "commands/recolourcommand.h"
#include "commands/setdesigncommand.h"
#include "commands/setdevicecommand.h"
#include "commands/setlutsizecommand.h"
#include "commands/setmachineprofilecommand.h"
#include "commands/setplacementcommand.h"
#include "commands/setstrategycommand.h"
#include "commands/setsubstratecommand.h"

#include <skinscreen/library/library.h>

#include <QCoreApplication>
#include <QFileInfo>
#include <QUndoStack>

namespace skinscreen::ui {

StudioDocument::StudioDocument(QObject* parent)
    : QObject(parent), m_model(new SubstrateListModel(this)), m_undo(new QUndoStack(this)) {
    m_project.device = referenceDevice();
    m_project.substrateId = kDefaultSubstrateId;
    m_project.design.storage = ProjectDesign::Storage::Sample;
    m_design = tiledDesign(sampleDesign());
    connect(m_undo, &QUndoStack::cleanChanged, this, [this](bool clean) { emit modifiedChanged(!clean); });
    connect(m_undo, &QUndoStack::indexChanged, this, [this] { emit changed(); });
}

StudioDocument::~StudioDocument() = default;

std::shared_ptr<const TiledImage> StudioDocument::tiledDesign(const Image& image, const ImageInfo& info) {
    return std::make_shared<const TiledImage>(TiledImage::fromImage(image, sampleDepthFor(info), studioExecutor()));
}

QString StudioDocument::designName() const {
    if (m_project.design.storage == ProjectDesign::Storage::Sample) return tr("Sample: fish");
    return QString::fromStdString(m_project.design.fileName);
}

QString StudioDocument::displayName() const {
    return m_filePath.isEmpty() ? designName() : QFileInfo(m_filePath).fileName();
}

const Substrate& StudioDocument::substrate() const {
    const int row = m_model->rowOf(substrateId());
    return m_model->substrate(row >= 0 ? row : 0);
}

void StudioDocument::setDesign(std::shared_ptr<const TiledImage> design, const ProjectDesign& source, const ImageInfo& info) {
    m_design = std::move(design);
    m_project.design = source;
    m_info = info;
    m_recoloured.reset();
    emit designChanged();
    emit effectiveDesignChanged();
}

std::shared_ptr<const TiledImage> StudioDocument::effectiveDesign() const {
    return m_recoloured && !m_project.colourEdits.empty() ? m_recoloured : m_design;
}

void StudioDocument::setColourEdits(const std::vector<ColourEdit>& edits) {
    if (edits == m_project.colourEdits) return;
    m_project.colourEdits = edits;
    const bool had = m_recoloured != nullptr;
    m_recoloured.reset(); // stale until the controller renders the new edits
    emit colourEditsChanged();
    if (had) emit effectiveDesignChanged();
}

void StudioDocument::setRecolouredDesign(std::shared_ptr<const TiledImage> recoloured, std::shared_ptr<const TiledImage> of) {
    if (of != m_design) return; // rendered for a design that is gone
    if (m_project.colourEdits.empty()) recoloured.reset();
    if (recoloured == m_recoloured) return;
    m_recoloured = std::move(recoloured);
    emit effectiveDesignChanged();
}

bool StudioDocument::setSubstrateId(const QString& id) {
    if (m_model->rowOf(id) < 0) return false;
    if (id == substrateId()) return true;
    m_project.substrateId = id.toStdString();
    emit substrateChanged();
    return true;
}

void StudioDocument::putUserSubstrate(const Substrate& substrate) {
    std::vector<Substrate>& user = m_project.userSubstrates;
    auto it = std::find_if(user.begin(), user.end(), [&](const Substrate& s) { return s.id == substrate.id; });
    if (it != user.end())
        *it = substrate;
    else
        user.push_back(substrate);
    m_model->setUserSubstrates(user);
    emit userSubstratesChanged();
    if (substrate.id == m_project.substrateId) emit substrateChanged(); // the same id, another spectrum
}

void StudioDocument::removeUserSubstrate(const QString& id) {
    std::vector<Substrate>& user = m_project.userSubstrates;
    const auto before = user.size();
    std::erase_if(user, [&](const Substrate& s) { return QString::fromStdString(s.id) == id; });
    if (user.size() == before) return;
    m_model->setUserSubstrates(user);
    emit userSubstratesChanged();
    if (m_model->rowOf(substrateId()) < 0) { // the current skin went with it
        m_project.substrateId = kDefaultSubstrateId;
        emit substrateChanged();
    } else if (id == substrateId()) {
        emit substrateChanged(); // back to the library's skin of that id
    }
}

void StudioDocument::setStrategy(MappingStrategy strategy) {
    if (strategy == m_project.strategy) return;
    m_project.strategy = strategy;
    emit strategyChanged();
}

void StudioDocument::setDevice(const Device& device) {
    m_project.device = device;
    ++m_deviceVersion;
    emit deviceChanged();
}

void StudioDocument::setLutSize(int size) {
    if (size == m_project.lutSize) return;
    m_project.lutSize = size;
    emit lutSizeChanged();
}

void StudioDocument::setPlacement(const Placement& placement) {
    m_project.placement = placement;
    emit placementChanged();
}

void StudioDocument::setTryOn(const std::optional<ProjectTryOn>& tryOn) {
    if (tryOn == m_project.tryOn) return;
    m_project.tryOn = tryOn;
    emit tryOnChanged();
}

void StudioDocument::setAgeing(const std::optional<ProjectAgeing>& ageing) {
    if (ageing == m_project.ageing) return;
    m_project.ageing = ageing;
    emit ageingChanged();
}

void StudioDocument::setCoverup(const std::optional<ProjectCoverup>& coverup) {
    if (coverup == m_project.coverup) return;
    m_project.coverup = coverup;
    emit coverupChanged();
}

void StudioDocument::setMachineProfile(const MachineProfile& profile) {
    m_project.profile = profile;
    emit machineProfileChanged();
}

void StudioDocument::loadProject(const Project& project, std::shared_ptr<const TiledImage> design, const QString& path, const ImageInfo& info) {
    m_undo->clear();
    m_project = project;
    m_model->setUserSubstrates(m_project.userSubstrates);
    ++m_deviceVersion;
    m_recoloured.reset();
    m_design = std::move(design);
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
    emit tryOnChanged();
    emit ageingChanged();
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

void StudioDocument::replaceDesign(std::shared_ptr<const TiledImage> design, const ProjectDesign& source, const ImageInfo& info,
                                   const QString& text) {
    m_undo->push(new SetDesignCommand(this, std::move(design), source, info, text));
}

void StudioDocument::replaceDesign(std::shared_ptr<const TiledImage> design, const ProjectDesign& source, const ImageInfo& info,
                                   std::optional<MappingStrategy> strategy, const QString& strategyName, const QString& text) {
    m_undo->beginMacro(text);
    m_undo->push(new SetDesignCommand(this, std::move(design), source, info));
    if (strategy) chooseStrategy(*strategy, strategyName);
    m_undo->endMacro();
}

void StudioDocument::chooseSkin(const QString& id) {
    if (id != substrateId() && m_model->rowOf(id) >= 0) m_undo->push(new SetSubstrateCommand(this, id));
}

void StudioDocument::addSkin(const Substrate& substrate) { m_undo->push(new AddSubstrateCommand(this, substrate)); }

void StudioDocument::chooseStrategy(MappingStrategy strategy, const QString& strategyName) {
    if (strategy != m_project.strategy) m_undo->push(new SetStrategyCommand(this, strategy, strategyName));
}

void StudioDocument::chooseLutSize(int size) {
    if (size != m_project.lutSize) m_undo->push(new SetLutSizeCommand(this, size));
}

void StudioDocument::useDevice(const Device& device) { m_undo->push(new SetDeviceCommand(this, device)); }

void StudioDocument::useMachineProfile(const MachineProfile& profile) { m_undo->push(new SetMachineProfileCommand(this, profile)); }

void StudioDocument::placeTattoo(const Placement& p) {
    const Placement& cur = m_project.placement;
    if (p.widthMm != cur.widthMm || p.xMm != cur.xMm || p.yMm != cur.yMm) m_undo->push(new SetPlacementCommand(this, p));
}

void StudioDocument::applyColourEdits(std::vector<ColourEdit> edits, const QString& text) {
    if (edits != m_project.colourEdits) m_undo->push(new RecolourCommand(this, std::move(edits), text));
}

void StudioDocument::editTryOn(std::optional<ProjectTryOn> tryOn, const QString& text, bool merge) {
    if (tryOn == m_project.tryOn) return;
    m_undo->push(new TryOnCommand(this, std::move(tryOn), text, merge));
}

void StudioDocument::editAgeing(std::optional<ProjectAgeing> ageing, const QString& text, bool merge) {
    if (ageing == m_project.ageing) return;
    m_undo->push(new AgeingCommand(this, std::move(ageing), text, merge));
}

void StudioDocument::editCoverup(std::optional<ProjectCoverup> coverup, const QString& text, bool merge) {
    m_undo->push(new CoverupCommand(this, std::move(coverup), text, merge));
}

bool StudioDocument::isModified() const { return !m_undo->isClean(); }

} // namespace skinscreen::ui
