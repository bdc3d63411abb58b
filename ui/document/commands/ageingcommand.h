#pragma once
// The ageing view's age and the model's settings (the Ageing panel): a slider's drag merges
// into one step.

#include "documentvaluecommand.h"

namespace skinscreen::ui {

class AgeingCommand : public DocumentValueCommand<std::optional<ProjectAgeing>> {
public:
    AgeingCommand(StudioDocument* document, std::optional<ProjectAgeing> ageing, const QString& text, bool merge = false)
        : DocumentValueCommand(document, document->ageing(), std::move(ageing), text, merge ? AgeingCommandId : -1) {}

protected:
    void apply(const std::optional<ProjectAgeing>& a) override { document()->setAgeing(a); }
};

} // namespace skinscreen::ui
