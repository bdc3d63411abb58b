#pragma once
// The preview engine: one (device, substrate, strategy) baked into a 3D LUT and applied to a
// design, on an Executor with a RunControl. The studio (on its own pool, ui/preview/previewtask.h) and
// every CLI command use it; nothing here knows about Qt.
//
// A bake has three steps: the gamut descriptors and the pipeline (10 % of the progress), the
// grid's blue slices (60 %), and the local refinement where the grid cannot follow the pipeline
// (30 %; it concentrates on the design given as the context's focus). Applying runs over blocks
// of rows and gathers the statistics per block.

#include <skinscreen/common/executor.h>
#include <skinscreen/io/image.h>
#include <skinscreen/lut/iccprofile.h>
#include <skinscreen/lut/previewpipeline.h>
#include <skinscreen/lut/previewstats.h>
#include <skinscreen/lut/separationlut.h>
#include <skinscreen/preview/tiledimage.h>

#include <functional>
#include <memory>
#include <string>

namespace skinscreen {

/// The grid of a sketch's table (PreviewContext::sketch): 13³ nodes, 2,197 against the quick
/// table's 4,913 (BM_FirstTableOfANewSkin: 97 -> 82 ms on Monk 02; the gamut is most of the rest).
inline constexpr int kSketchLutSize = 13;

/// One (device, substrate, strategy) and its LUT. The LUT is written by the bake and read-only
/// once the bake has returned.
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
    /// The same for a design kept in tiles (the studio's), read tile by tile; used when `focus`
    /// is not set.
    std::shared_ptr<const TiledImage> focusTiles;
    /// The level of focusTiles the refinement follows (a coarse one: a large design's quick look).
    int focusLevel = 0;
    /// The substrate's and the white sheet's gamuts: reused when given, else built by the bake.
    std::shared_ptr<const GamutDescriptor> skinGamut;
    std::shared_ptr<const GamutDescriptor> whiteGamut;
    /// A sketch: the gamuts it builds from GamutSamplingOptions::sketch()'s tenth of the
    /// mixtures, and the grid without its refinement (the studio's first look at a skin it has
    /// not seen, in about 0.1 s; its table is for those moments only, its gamuts not to be kept).
    bool sketch = false;

    static std::shared_ptr<PreviewContext> create(const Device& device, const Substrate& substrate,
                                                  MappingStrategy strategy, int lutSize = 33,
                                                  MappingOptions options = {});
};

/// Builds the pipeline and bakes ctx.lut (the grid unless ctx.gridBaked, then the refinement
/// for ctx.focus). False when `run` was cancelled (the LUT is then not to be used).
bool bakePreviewLut(PreviewContext& ctx, Executor& executor, const RunControl& run = {});

/// A copy of a baked context whose refinement is to follow `design` (bake it again to refine:
/// only the refinement runs). The original stays as it is for whoever still reads it.
std::shared_ptr<PreviewContext> refocusedContext(const PreviewContext& baked, std::shared_ptr<const Image> design);
std::shared_ptr<PreviewContext> refocusedContext(const PreviewContext& baked, std::shared_ptr<const TiledImage> design);

/// LutFocus::ofImage of a level of a tiled design (its toImage(level)), its tiles read in parallel.
LutFocus focusOfTiles(const TiledImage& design, int lutSize, Executor& executor = Executor::shared(), const RunControl& run = {},
                      int level = 0);

/// Applies a baked LUT to `design` into `out` (allocated here) and returns the statistics.
/// Cancelled: `out` is partly written and the statistics partial; check `run.cancelled()`.
PreviewStats applyPreviewLut(const PreviewContext& ctx, const Image& design, PreviewImages& out, Executor& executor,
                             const RunControl& run = {});

/// A band of the prediction as streamPreviewLut hands it on: rows [y0, y0 + predicted.height)
/// of the design; the heat map of the same rows when it was asked for.
struct PreviewBand {
    int y0 = 0;
    const Image& predicted;
    const Image* heatMap = nullptr;
};
struct StreamedPreview {
    PreviewStats stats;
    std::size_t outOfGamutPixels = 0;
};
/// applyPreviewLut a band of rows at a time (256: eight of its blocks), each band handed to
/// `sink` in order and then dropped, so that neither the prediction nor its planes are ever held
/// whole (`skinscreen preview` of a 48 MP design). The pixels, the statistics (merged block by
/// block in the same order) and the out-of-gamut count are applyPreviewLut's. An error from the
/// sink stops it and is returned; cancelled: an error of kind Cancelled.
Result<StreamedPreview> streamPreviewLut(const PreviewContext& ctx, const Image& design, bool heatMap,
                                         const std::function<Status(const PreviewBand&)>& sink,
                                         Executor& executor = Executor::shared(), const RunControl& run = {});

/// Bake (refined for `design`) and apply, for the CLI and tests.
struct PreviewResult {
    PreviewImages images;
    PreviewStats stats;
};
PreviewResult computePreview(PreviewContext& ctx, std::shared_ptr<const Image> design, Executor& executor = Executor::shared(),
                             const RunControl& run = {});

/// The ICC output profile of a pipeline, its inverse tables evaluated on `executor`: shared by
/// File ▸ Export ▸ ICC Profile and `skinscreen icc`. Cancelled: an error of kind Cancelled.
struct IccBake {
    std::string bytes;
    std::string description;
    bool whiteIsBareSkin = true; ///< false: inks lighter than the skin set the media white
};
Result<IccBake> bakeIccProfile(const PreviewPipeline& pipeline, const IccProfileOptions& options,
                               Executor& executor = Executor::shared(), const RunControl& run = {});

} // namespace skinscreen
