#pragma once
// The studio's document: everything the artist edits (the design and where it came from, the
// skin and the user's own skins, the device, the mapping strategy, the preview's LUT size, the
// placement on the bed and the machine profile) and the undo stack of those edits, as Tiled's
// Document owns its QUndoStack. Every edit is a command under ui/commands/ acting on the setters
// below; widgets and the preview controller only listen to the signals.
//
// A document saves to and opens from a project file (core/project/project.h); its undo stack's
// clean state is the saved state.

#include "substratelistmodel.h"

#include <skinscreen/io/image.h>
#include <skinscreen/project/project.h>

#include <QObject>
#include <QString>

#include <memory>

class QUndoStack;

namespace skinscreen::ui {

class StudioDocument : public QObject {
    Q_OBJECT
public:
    explicit StudioDocument(QObject* parent = nullptr);
    ~StudioDocument() override;

    // What the artist edits.
    std::shared_ptr<const Image> design() const { return m_design; }
    /// Where the design came from (embedded bytes, linked path, or the sample).
    const ProjectDesign& designSource() const { return m_source; }
    /// What the loader found in the design's file: its colour space (embedded profile, untagged
    /// sRGB, OCIO input space), bit depth, whether its input space can be chosen.
    const ImageInfo& designInfo() const { return m_info; }
    /// The design's file name for titles ("Sample: fish" for the sample).
    QString designName() const;
    /// What the window and its questions call the work: the project's file name once it has
    /// one, else the design's name.
    QString displayName() const;
    const Device& device() const { return m_device; }
    /// Bumped whenever the device changes (caches key on it).
    quint64 deviceVersion() const { return m_deviceVersion; }
    QString substrateId() const { return m_substrateId; }
    const Substrate& substrate() const;
    /// The skins the user added (measured, fitted, picked from a photo), saved with the project.
    const std::vector<Substrate>& userSubstrates() const { return m_userSubstrates; }
    /// The library and the user's skins, for pickers.
    SubstrateListModel* substrateModel() const { return m_model; }
    MappingStrategy strategy() const { return m_strategy; }
    int lutSize() const { return m_lutSize; }
    Placement placement() const { return m_placement; }
    const MachineProfile& machineProfile() const { return m_profile; }
    /// The key colours the artist recoloured (Recolour panel), in the order they were made.
    const std::vector<ColourEdit>& colourEdits() const { return m_colourEdits; }
    /// The old tattoo this design covers (Cover-up panel), or none.
    const std::optional<ProjectCoverup>& coverup() const { return m_coverup; }
    /// The design as the preview, the exports and the tattoo job use it: the design with its
    /// colour edits applied once the recolour controller has rendered them, else the design.
    std::shared_ptr<const Image> effectiveDesign() const;
    /// Whether effectiveDesign() is the recoloured design (false while it is being rendered).
    bool hasRecolouredDesign() const { return m_recoloured != nullptr; }

    QUndoStack* undoStack() const { return m_undo; }

    // The setters the commands call (no undo entry of their own).
    void setDesign(std::shared_ptr<const Image> design, const ProjectDesign& source, const ImageInfo& info = {});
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
    /// The recolour controller's rendering of design() with colourEdits() (null: none). Not an
    /// edit of its own: it follows the edits.
    void setRecolouredDesign(std::shared_ptr<const Image> recoloured, std::shared_ptr<const Image> of);

    // The project file.
    /// The document as a project (the design embedded or linked as it was loaded).
    Project toProject() const;
    /// Replaces the whole document (a project was opened or recovered); clears the undo stack.
    /// `design` is the project's design, already loaded.
    void loadProject(const Project& project, std::shared_ptr<const Image> design, const QString& path, const ImageInfo& info = {});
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
    /// effectiveDesign() changed (a recoloured rendering arrived or went).
    void effectiveDesignChanged();
    /// Any edit, undo or redo (autosave listens).
    void changed();
    void modifiedChanged(bool modified);
    void filePathChanged(const QString& path);

private:
    void touch();

    std::shared_ptr<const Image> m_design;
    ProjectDesign m_source;
    ImageInfo m_info;
    Device m_device;
    quint64 m_deviceVersion = 0;
    QString m_substrateId;
    std::vector<Substrate> m_userSubstrates;
    MappingStrategy m_strategy = MappingStrategy::Direct;
    int m_lutSize = 33;
    Placement m_placement;
    MachineProfile m_profile;
    std::vector<ColourEdit> m_colourEdits;
    std::optional<ProjectCoverup> m_coverup;
    std::shared_ptr<const Image> m_recoloured;
    QString m_filePath;
    SubstrateListModel* m_model = nullptr;
    QUndoStack* m_undo = nullptr;
};

} // namespace skinscreen::ui
