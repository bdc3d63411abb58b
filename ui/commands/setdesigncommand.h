#pragma once
// Replaces the design (open, drop, recent file, or a recoloured design later).

#include "../studiodocument.h"

#include <QUndoCommand>

namespace skinscreen::ui {

class SetDesignCommand : public QUndoCommand {
public:
    SetDesignCommand(StudioDocument* document, std::shared_ptr<const Image> design, ProjectDesign source);
    void redo() override;
    void undo() override;

private:
    StudioDocument* m_document;
    std::shared_ptr<const Image> m_new, m_old;
    ProjectDesign m_newSource, m_oldSource;
    std::vector<ColourEdit> m_oldEdits; // the recoloured keys belong to the old design
};

} // namespace skinscreen::ui
