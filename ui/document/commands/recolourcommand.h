#pragma once
// Recolours key colours of the design (Recolour panel: accept a proposal, pick by hand, or reset
// the colours): the document's list of colour edits from one state to another.

#include "documentvaluecommand.h"

namespace skinscreen::ui {

class RecolourCommand : public DocumentValueCommand<std::vector<ColourEdit>> {
public:
    /// `text`: what the Edit menu says ("Recolour #ffd500 → #30bff7", "Reset Colours").
    RecolourCommand(StudioDocument* document, std::vector<ColourEdit> edits, const QString& text);

protected:
    void apply(const std::vector<ColourEdit>& edits) override { document()->setColourEdits(edits); }
};

} // namespace skinscreen::ui
