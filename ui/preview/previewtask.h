#pragma once
// The studio's preview work: the core's preview engine (core/preview/previewengine.h) as
// background tasks on the studio's pool with progress and cancellation: the bake of the
// (device, substrate, strategy) pipeline into a 3D LUT (its apply is per tile: tilepictures.h).
// The GUI watches the futures.

#include <skinscreen/preview/previewengine.h>

#include "backgroundtask.h"

#include <memory>

namespace skinscreen::ui {

/// The core's executor over the studio's worker pool (studiopool.h).
Executor& studioExecutor();

/// Bakes ctx->lut on the studio's pool (bakePreviewLut); true when it finished.
BackgroundTask<bool> startLutBake(std::shared_ptr<PreviewContext> ctx);

} // namespace skinscreen::ui
