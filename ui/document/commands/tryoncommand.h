#pragma once
// The try-on (Tools ▸ Try On…): the client's photo and where the design lies on it. Dragging the
// corners, moving, turning and scaling the design make many small edits that merge while one
// drag goes on.

#include "documentvaluecommand.h"

namespace skinscreen::ui {

class TryOnCommand : public DocumentValueCommand<std::optional<ProjectTryOn>> {
public:
    /// `text`: what the Edit menu says ("Open Try-On Photo", "Place Design on Photo"); `merge`:
    /// whether consecutive placements merge.
    TryOnCommand(StudioDocument* document, std::optional<ProjectTryOn> tryOn, const QString& text, bool merge = false)
        : DocumentValueCommand(document, document->tryOn(), std::move(tryOn), text, merge ? TryOnPlaceCommandId : -1) {}

protected:
    void apply(const std::optional<ProjectTryOn>& t) override { document()->setTryOn(t); }
};

} // namespace skinscreen::ui
