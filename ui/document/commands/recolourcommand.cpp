#include "recolourcommand.h"

namespace skinscreen::ui {

RecolourCommand::RecolourCommand(StudioDocument* document, std::vector<ColourEdit> edits, const QString& text)
    : DocumentValueCommand(document, document->colourEdits(), std::move(edits), text) {}

} // namespace skinscreen::ui
