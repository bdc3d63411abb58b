#pragma once
// The studio's document: everything the artist edits (the design and where it came from, the
// skin and the user's own skins, the device, the mapping strategy, the preview's LUT size, the
// placement on the bed and the machine profile) and the undo stack of those edits, as Tiled's
// Document owns its QUndoStack. What it edits is one core `Project` (core/project/project.h),
// held as it is saved: nothing is kept twice. The window and the panels ask for an edit by its
// intent (chooseSkin, applyColourEdits, placeTattoo, …); each makes its command under
// document/commands/, which acts on the setters below; widgets and the preview controller only
// listen to the signals.
//
// A document saves to and opens from a project file; its undo stack's clean state is the saved
// state.

#include "substratelistmodel.h"

#include <skinscreen/io/image.h>
#include <skinscreen/preview/tiledimage.h>
#include <skinscreen/project/project.h>

#include <QObject>
#include <QString>

#include <memory>
#include <optional>

class QUndoStack;

namespace skinscreen::ui {

class StudioDocument : public QObject {
    Q_OBJECT
public:
    explicit StudioDocument(QObject* parent = nullptr);
    ~StudioDocument() override;

    // What the artist edits.
    /// The design in tiles at the depth of its file (sampleDepthFor(designInfo())), with its
    /// pyramid: the preview reads it as it is; whoever needs its pixels as floats reads tiles,
    /// bands of rows, fitted() proxies, or (on the pool) toImage().
    std::shared_ptr<const TiledImage> design() const { return m_design; }
    /// A design as the document keeps it, tiled on the calling thread (the open's pool; a test's,
    /// a paste's): at sampleDepthFor(info).
    static std::shared_ptr<const TiledImage> tiledDesign(const Image& image, const ImageInfo& info = {});
    /// Where the design came from (embedded bytes, linked path, or the sample).
    const ProjectDesign& designSource() const { return m_project.design; }
    /// What the loader found in the design's file: its colour space (embedded profile, untagged
    /// sRGB, OCIO input space), bit depth, whether its input space can be chosen.
    const ImageInfo& designInfo() const { return m_info; }
    /// The design's file name for titles ("Sample: fish" for the sample).
    QString designName() const;
    /// What the window and its questions call the work: the project's file name once it has
    /// one, else the design's name.
    QString displayName() const;
    const Device& device() const { return m_project.device; }
    /// Bumped whenever the device changes (caches key on it).
    quint64 deviceVersion() const { return m_deviceVersion; }
    QString substrateId() const { return QString::fromStdString(m_project.substrateId); }
    const Substrate& substrate() const;
    /// The skins the user added (measured, fitted, picked from a photo), saved with the project.
    const std::vector<Substrate>& userSubstrates() const { return m_project.userSubstrates; }
    /// The library and the user's skins, for pickers.
    SubstrateListModel* substrateModel() const { return m_model; }
    MappingStrategy strategy() const { return m_project.strategy; }
    int lutSize() const { return m_project.lutSize; }
    Placement placement() const { return m_project.placement; }
    const MachineProfile& machineProfile() const { return m_project.profile; }
    /// The key colours the artist recoloured (Recolour panel), in the order they were made.
    const std::vector<ColourEdit>& colourEdits() const { return m_project.colourEdits; }
    /// The old tattoo this design covers (Cover-up panel), or none.
    const std::optional<ProjectCoverup>& coverup() const { return m_project.coverup; }
    /// The client's photo and the design's placement on it (Tools ▸ Try On…), or none.
    const std::optional<ProjectTryOn>& tryOn() const { return m_project.tryOn; }
    /// The ageing view's age and settings (the Ageing panel), or none (its defaults).
    const std::optional<ProjectAgeing>& ageing() const { return m_project.ageing; }
    /// The design as the preview, the exports and the tattoo job use it: the design with its
    /// colour edits applied once the recolour controller has rendered them, else the design.
    std::shared_ptr<const TiledImage> effectiveDesign() const;
    /// Whether effectiveDesign() is the recoloured design (false while it is being rendered).
    bool hasRecolouredDesign() const { return m_recoloured != nullptr; }

    QUndoStack* undoStack() const { return m_undo; }

    // The edits by their intent: each is one undo step (its command), none when nothing changes.
    /// A new design (opened, dropped, pasted, re-read in another colour space); `text` names
    /// the step ("Open <file name>" when empty).
    void replaceDesign(std::shared_ptr<const TiledImage> design, const ProjectDesign& source, const ImageInfo& info = {},
                       const QString& text = {});
    /// A new design and, when given, the mapping strategy that goes with it, as one step.
    void replaceDesign(std::shared_ptr<const TiledImage> design, const ProjectDesign& source, const ImageInfo& info,
                       std::optional<MappingStrategy> strategy, const QString& strategyName, const QString& text);
    /// The client's skin: a library id or a user skin's; an unknown id changes nothing.
    void chooseSkin(const QString& id);
    /// A skin measured, fitted or picked from a photo joins the project (and is chosen).
    void addSkin(const Substrate& substrate);
    void chooseStrategy(MappingStrategy strategy, const QString& strategyName);
    void chooseLutSize(int size);
    void useDevice(const Device& device);
    void useMachineProfile(const MachineProfile& profile);
    /// Where the tattoo goes on the bed, and how wide.
    void placeTattoo(const Placement& placement);
    /// The key colours recoloured as `edits` say (the whole list; empty resets every colour).
    void applyColourEdits(std::vector<ColourEdit> edits, const QString& text);
    /// The old tattoo a cover-up plans over (none: removed); `merge` folds a drag's steps into one.
    void editCoverup(std::optional<ProjectCoverup> coverup, const QString& text, bool merge = false);
    /// The try-on's photo and placement (one undo step; placements merge while `merge`).
    void editTryOn(std::optional<ProjectTryOn> tryOn, const QString& text, bool merge = false);
    /// The ageing view's age and settings (one undo step; a slider's drag merges).
    void editAgeing(std::optional<ProjectAgeing> ageing, const QString& text, bool merge = false);

    // The setters the commands call (no undo entry of their own).
    void setDesign(std::shared_ptr<const TiledImage> design, const ProjectDesign& source, const ImageInfo& info = {});
    /// False (and nothing changes) for an id that is neither in the library nor a user skin.
    bool setSubstrateId(const QString& id);
    /// Adds a user skin, or replaces the one with its id.
    void putUserSubstrate(const Substrate& substrate);
    void removeUserSubstrate(const QString& id);
    void setStrategy(MappingStrategy strategy);
    void setDevice(const Device& device);
    void setLutSize(int size);
    void setPlacement(const Placement& placement);
    void setMachineProfile(const MachineProfile& profile);
    void setColourEdits(const std::vector<ColourEdit>& edits);
    void setCoverup(const std::optional<ProjectCoverup>& coverup);
    void setTryOn(const std::optional<ProjectTryOn>& tryOn);
    void setAgeing(const std::optional<ProjectAgeing>& ageing);
    /// The recolour controller's rendering of design() with colourEdits() (null: none). Not an
    /// edit of its own: it follows the edits.
    void setRecolouredDesign(std::shared_ptr<const TiledImage> recoloured, std::shared_ptr<const TiledImage> of);

    // The project file.
    /// The document as a project (the design embedded or linked as it was loaded).
    const Project& project() const { return m_project; }
    Project toProject() const { return m_project; }
    /// Replaces the whole document (a project was opened or recovered); clears the undo stack.
    /// `design` is the project's design, already loaded.
    void loadProject(const Project& project, std::shared_ptr<const TiledImage> design, const QString& path, const ImageInfo& info = {});
    /// Saves atomically to `path` and marks the document clean there.
    Status saveAs(const QString& path);
    QString filePath() const { return m_filePath; }
    bool isModified() const;

signals:
    void designChanged();
    void substrateChanged();
    void userSubstratesChanged();
    void strategyChanged();
    void deviceChanged();
    void lutSizeChanged();
    void placementChanged();
    void machineProfileChanged();
    void colourEditsChanged();
    void coverupChanged();
    void tryOnChanged();
    void ageingChanged();
    /// effectiveDesign() changed (a recoloured rendering arrived or went).
    void effectiveDesignChanged();
    /// Any edit, undo or redo (autosave listens).
    void changed();
    void modifiedChanged(bool modified);
    void filePathChanged(const QString& path);

private:
    void touch();

    Project m_project;                    // everything the artist edits, as saved
    std::shared_ptr<const TiledImage> m_design; // m_project.design, decoded
    ImageInfo m_info;
    quint64 m_deviceVersion = 0;
    std::shared_ptr<const TiledImage> m_recoloured;
    QString m_filePath;
    SubstrateListModel* m_model = nullptr;
    QUndoStack* m_undo = nullptr;
};

} // namespace skinscreen::ui
