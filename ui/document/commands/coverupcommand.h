#pragma once
// The cover-up's old tattoo and how it lies on the design (Cover-up panel): loading or removing
// the old tattoo, choosing the skin it was planned on, and aligning it (offset, scale, opacity).
// Alignment edits merge while one spin box or slider is moved.

#include "documentvaluecommand.h"

namespace skinscreen::ui {

class CoverupCommand : public DocumentValueCommand<std::optional<ProjectCoverup>> {
public:
    /// `text`: what the Edit menu says ("Load Old Tattoo", "Align Old Tattoo"); `merge`: whether
    /// consecutive commands of this kind merge (alignment).
    CoverupCommand(StudioDocument* document, std::optional<ProjectCoverup> coverup, const QString& text, bool merge = false);

protected:
    void apply(const std::optional<ProjectCoverup>& c) override { document()->setCoverup(c); }
};

} // namespace skinscreen::ui
