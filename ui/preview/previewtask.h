#pragma once
// The studio's preview work: the core's preview engine (core/preview/previewengine.h) as
// background tasks on the studio's pool, in two phases with progress and cancellation: bake the
// (device, substrate, strategy) pipeline into a 3D LUT, then apply it to the design. The GUI
// watches the futures.

#include <skinscreen/preview/previewengine.h>

#include "backgroundtask.h"

#include <memory>

namespace skinscreen::ui {

/// The core's executor over the studio's worker pool (studiopool.h).
Executor& studioExecutor();

/// Bakes ctx->lut on the studio's pool (bakePreviewLut); true when it finished.
BackgroundTask<bool> startLutBake(std::shared_ptr<PreviewContext> ctx);

struct PreviewJob {
    std::shared_ptr<const PreviewContext> context;
    std::shared_ptr<const Image> design;
    std::shared_ptr<PreviewImages> output; ///< read after the task finishes
    BackgroundTask<PreviewStats> task;
};

/// Applies a baked LUT to `design` (returns at once).
PreviewJob startLutApply(std::shared_ptr<const PreviewContext> ctx, std::shared_ptr<const Image> design);

} // namespace skinscreen::ui
