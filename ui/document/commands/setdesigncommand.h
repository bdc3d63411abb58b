#pragma once
// Replaces the design (open, drop, recent file), or reads it again in another input colour space.

#include "../studiodocument.h"

#include <QUndoCommand>

namespace skinscreen::ui {

class SetDesignCommand : public QUndoCommand {
public:
    /// `text`: the Edit menu's words; empty: "Open <file name>".
    SetDesignCommand(StudioDocument* document, std::shared_ptr<const TiledImage> design, ProjectDesign source, ImageInfo info = {},
                     const QString& text = {});
    void redo() override;
    void undo() override;

private:
    StudioDocument* m_document;
    std::shared_ptr<const TiledImage> m_new, m_old;
    ProjectDesign m_newSource, m_oldSource;
    ImageInfo m_newInfo, m_oldInfo;
    std::vector<ColourEdit> m_oldEdits; // the recoloured keys belong to the old design
};

} // namespace skinscreen::ui
