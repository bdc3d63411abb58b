#include "coverupcommand.h"

namespace skinscreen::ui {

CoverupCommand::CoverupCommand(StudioDocument* document, std::optional<ProjectCoverup> coverup, const QString& text, bool merge)
    : DocumentValueCommand(document, document->coverup(), std::move(coverup), text, merge ? CoverupAlignCommandId : -1) {}

} // namespace skinscreen::ui
