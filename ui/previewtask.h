#pragma once
// The studio's preview work on Qt's thread pool, in two phases with QFuture progress and
// cancellation: bake the (device, substrate, strategy) pipeline into a 3D LUT, in blue slices;
// then apply the LUT to the design, in row blocks. The GUI watches the futures; the CLI waits.

#include <skinscreen/lut/separationlut.h>

#include "backgroundtask.h"

#include <QFuture>

#include <memory>

namespace skinscreen::ui {

/// One (device, substrate, strategy) and its LUT. The LUT is written by the bake workers and
/// read-only after the bake future finishes.
struct PreviewContext {
    Device device;
    Substrate substrate;
    MappingStrategy strategy = MappingStrategy::Direct;
    MappingOptions options;
    int lutSize = 33;
    /// Built by the bake unless given (it samples the gamut, which takes a moment), then
    /// read-only; contexts of different LUT sizes for one setting share it.
    std::shared_ptr<PreviewPipeline> pipeline;
    SeparationLut lut;
    /// Set once the grid is baked: a bake of a copy of this context for another design then
    /// only redoes the refinement.
    bool gridBaked = false;
    /// The design the refinement concentrates on (LutFocus); none: the whole cube.
    std::shared_ptr<const Image> focus;
    /// The substrate's and the white sheet's gamuts: reused when given, else built by the bake.
    std::shared_ptr<const GamutDescriptor> skinGamut;
    std::shared_ptr<const GamutDescriptor> whiteGamut;

    static std::shared_ptr<PreviewContext> create(const Device& device, const Substrate& substrate,
                                                  MappingStrategy strategy, int lutSize = 33,
                                                  MappingOptions options = {});
};

/// Builds the pipeline and bakes ctx->lut on the pool (the grid unless ctx->gridBaked, then
/// the refinement for ctx->focus); progress counts blue slices and refinement chunks, cancel()
/// stops at the next one.
BackgroundTask<bool> startLutBake(std::shared_ptr<PreviewContext> ctx);

/// A copy of a baked context whose refinement is to follow `design` (bake it again to refine:
/// only the refinement runs). The original stays as it is for whoever still reads it.
std::shared_ptr<PreviewContext> refocusedContext(const PreviewContext& baked, std::shared_ptr<const Image> design);

struct PreviewJob {
    std::shared_ptr<const PreviewContext> context;
    std::shared_ptr<const Image> design;
    std::shared_ptr<PreviewImages> output; ///< read after the task finishes
    BackgroundTask<PreviewStats> task;
};

/// Applies a baked LUT to `design` (returns at once).
PreviewJob startLutApply(std::shared_ptr<const PreviewContext> ctx, std::shared_ptr<const Image> design);

/// Bake (refined for `design`) and apply on the pool, waiting for both (for the CLI and tests).
PreviewJob computePreviewBlocking(std::shared_ptr<PreviewContext> ctx, std::shared_ptr<const Image> design);

} // namespace skinscreen::ui
