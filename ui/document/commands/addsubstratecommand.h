#pragma once
// Adds one of the user's own skins (loaded, measured, fitted or picked from a photo) to the
// document and makes it the current skin; undo takes it out again (or restores the skin it
// replaced) and goes back to the skin before.

#include "../studiodocument.h"

#include <QUndoCommand>

#include <optional>

namespace skinscreen::ui {

class AddSubstrateCommand : public QUndoCommand {
public:
    AddSubstrateCommand(StudioDocument* document, Substrate substrate);
    void redo() override;
    void undo() override;

private:
    StudioDocument* m_document;
    Substrate m_substrate;
    std::optional<Substrate> m_replaced; // the user skin of that id before, if any
    QString m_previousId;
};

} // namespace skinscreen::ui
