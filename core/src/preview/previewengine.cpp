#include <skinscreen/preview/previewengine.h>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <vector>

namespace skinscreen {

std::shared_ptr<PreviewContext> PreviewContext::create(const Device& device, const Substrate& substrate, MappingStrategy strategy,
                                                       int lutSize, MappingOptions options) {
    auto ctx = std::make_shared<PreviewContext>();
    ctx->device = device;
    ctx->substrate = substrate;
    ctx->strategy = strategy;
    ctx->options = options;
    ctx->lutSize = lutSize;
    ctx->lut = SeparationLut::allocate(lutSize, device.inkCount());
    return ctx;
}

namespace {

// The substrate's and the white sheet's gamut descriptors (side by side: each takes about as
// long; each one's mapping core a hue sector an item), and the pipeline over them. False if
// cancelled: the context keeps none of it.
bool buildPipeline(PreviewContext& ctx, Executor& executor, const RunControl& run) {
    GamutSamplingOptions sampling = ctx.sketch ? GamutSamplingOptions::sketch() : GamutSamplingOptions{};
    sampling.cancel = run.cancelFlag();
    // Every strategy needs the skin's (the out-of-gamut flags); Morph maps on the white sheet's.
    const bool needWhite = !ctx.whiteGamut, needSkin = !ctx.skinGamut && !ctx.pipeline;
    if (needWhite || needSkin) {
        std::shared_ptr<const GamutDescriptor> built[2];
        const Substrate* on[2] = {needWhite ? &ctx.device.base : &ctx.substrate, &ctx.substrate};
        executor.parallelFor(needWhite && needSkin ? 2 : 1, [&](std::size_t k) {
            built[k] = std::make_shared<const GamutDescriptor>(GamutDescriptor::fromDevice(ctx.device, *on[k], sampling, executor));
        });
        if (run.cancelled()) return false; // partial descriptors
        if (needWhite) ctx.whiteGamut = built[0];
        if (needSkin) ctx.skinGamut = built[needWhite ? 1 : 0];
    }
    if (!ctx.pipeline)
        ctx.pipeline = std::make_shared<PreviewPipeline>(ctx.device, ctx.substrate, ctx.strategy, ctx.options, ctx.skinGamut, ctx.whiteGamut);
    ctx.skinGamut = ctx.pipeline->sharedGamut();
    return !run.cancelled();
}

// The grid, a blue slice an item.
bool bakeGrid(PreviewContext& ctx, Executor& executor, const RunControl& run) {
    const int n = ctx.lutSize;
    std::atomic<int> done{0};
    const bool ok = executor.parallelFor(std::size_t(n), [&](std::size_t b) {
        bakeLutSlices(ctx.lut, *ctx.pipeline, int(b), int(b) + 1, run.cancelFlag());
        run.report(double(++done) / n);
    }, run);
    return ok && !run.cancelled();
}

// Local refinement where the grid cannot follow the pipeline (and the design has colours, when
// it has a focus): stages of chunks, cancellable between chunks.
bool refine(PreviewContext& ctx, Executor& executor, const RunControl& run) {
    LutFocus focus;
    LutRefiner::Options options;
    if (ctx.focus) {
        focus = LutFocus::ofImage(*ctx.focus, ctx.lutSize);
        options.focus = &focus;
    } else if (ctx.focusTiles) {
        focus = focusOfTiles(*ctx.focusTiles, ctx.lutSize, executor, run,
                             std::clamp(ctx.focusLevel, 0, ctx.focusTiles->empty() ? 0 : ctx.focusTiles->levels() - 1));
        if (run.cancelled()) return false;
        options.focus = &focus;
    }
    LutRefiner refiner(ctx.lut, options);
    constexpr std::size_t kPointsPerChunk = 256;
    int stage = 0;
    do {
        const std::size_t chunks = (refiner.pointCount() + kPointsPerChunk - 1) / kPointsPerChunk;
        std::atomic<int> chunksDone{0};
        executor.parallelFor(chunks, [&](std::size_t c) {
            refiner.evaluate(*ctx.pipeline, c * kPointsPerChunk, (c + 1) * kPointsPerChunk, run.cancelFlag());
            run.report(0.5 * (stage + double(++chunksDone) / double(std::max<std::size_t>(1, chunks))));
        }, run);
        ++stage;
    } while (!run.cancelled() && refiner.nextStage());
    if (run.cancelled()) return false;
    refiner.apply();
    return true;
}

} // namespace

bool bakePreviewLut(PreviewContext& ctx, Executor& executor, const RunControl& run) {
    // Progress: 10 % the gamut and pipeline, 60 % the grid's blue slices, 30 % the refinement.
    if (!buildPipeline(ctx, executor, run)) return false;
    run.report(0.1);
    if (!ctx.gridBaked) {
        if (!bakeGrid(ctx, executor, run.part(0.1, 0.7))) return false;
        ctx.gridBaked = true;
    }
    if (ctx.sketch) return true; // a first look: the grid is enough (and the refinement's focus alone is 44 ms at 12 MP)
    return refine(ctx, executor, run.part(0.7, 1.0));
}

std::shared_ptr<PreviewContext> refocusedContext(const PreviewContext& baked, std::shared_ptr<const Image> design) {
    auto ctx = std::make_shared<PreviewContext>(baked);
    ctx->focus = std::move(design);
    return ctx;
}

std::shared_ptr<PreviewContext> refocusedContext(const PreviewContext& baked, std::shared_ptr<const TiledImage> design) {
    auto ctx = std::make_shared<PreviewContext>(baked);
    ctx->focus.reset();
    ctx->focusTiles = std::move(design);
    ctx->focusLevel = 0; // the whole design
    return ctx;
}

LutFocus focusOfTiles(const TiledImage& design, int lutSize, Executor& executor, const RunControl& run, int level) {
    LutFocus total = LutFocus::empty(lutSize);
    if (design.empty() || lutSize < 2) return total;
    // A footprint per tile row (cells are only ever set, so their union is the whole's).
    std::vector<LutFocus> rows(std::size_t(design.tilesY(level)));
    executor.parallelFor(rows.size(), [&](std::size_t ty) {
        rows[ty] = LutFocus::empty(lutSize);
        Image tile;
        for (int tx = 0; tx < design.tilesX(level); ++tx) {
            design.readTile(level, tx, int(ty), tile);
            rows[ty].add(tile);
        }
    }, run);
    for (const LutFocus& r : rows)
        for (std::size_t c = 0; c < r.used.size(); ++c) total.used[c] |= r.used[c];
    return total;
}

PreviewStats applyPreviewLut(const PreviewContext& ctx, const Image& design, PreviewImages& out, Executor& executor,
                             const RunControl& run) {
    out = PreviewImages::allocate(design.width, design.height);
    constexpr int kRowsPerBlock = 32;
    const std::size_t blocks = std::size_t((design.height + kRowsPerBlock - 1) / kRowsPerBlock);
    const Lab bare = ctx.pipeline->substrateLab();
    // Per block, merged in block order afterwards: the statistics do not depend on which thread
    // finished first.
    std::vector<PreviewStats> parts(blocks);
    std::atomic<int> done{0};
    executor.parallelFor(blocks, [&](std::size_t k) {
        const int y0 = int(k) * kRowsPerBlock;
        applyLutRows(ctx.lut, bare, design, y0, std::min(y0 + kRowsPerBlock, design.height), out, parts[k]);
        run.report(double(++done) / double(blocks));
    }, run);
    PreviewStats total;
    for (const PreviewStats& s : parts) total.merge(s);
    return total;
}

Result<StreamedPreview> streamPreviewLut(const PreviewContext& ctx, const Image& design, bool heatMap,
                                         const std::function<Status(const PreviewBand&)>& sink, Executor& executor,
                                         const RunControl& run) {
    constexpr int kRowsPerBlock = 32; // applyPreviewLut's blocks: the same partial sums, merged in the same order
    constexpr int kBlocksPerBand = 8;
    constexpr int kBand = kRowsPerBlock * kBlocksPerBand;
    const Lab bare = ctx.pipeline->substrateLab();
    StreamedPreview total;
    PreviewImages band = PreviewImages::allocate(design.width, std::min(kBand, std::max(design.height, 1)));
    Image heat;
    for (int y0 = 0; y0 < design.height; y0 += kBand) {
        if (run.cancelled()) return makeError(ErrorCode::Cancelled, SKS_MSG("the preview was cancelled"));
        const int rows = std::min(kBand, design.height - y0);
        if (rows != band.predicted.height) {
            band = PreviewImages::allocate(design.width, rows); // the last band
        } else {
            // Only pixels with ink get these planes: the last band's must not stay.
            std::fill(band.deltaE00.begin(), band.deltaE00.end(), 0.f);
            std::fill(band.outOfGamut.begin(), band.outOfGamut.end(), std::uint8_t(0));
        }
        const std::size_t blocks = std::size_t((rows + kRowsPerBlock - 1) / kRowsPerBlock);
        std::vector<PreviewStats> parts(blocks);
        executor.parallelFor(blocks, [&](std::size_t k) {
            const int b0 = y0 + int(k) * kRowsPerBlock;
            applyLutRows(ctx.lut, bare, design, b0, std::min(b0 + kRowsPerBlock, y0 + rows), band, parts[k], y0);
        });
        for (const PreviewStats& p : parts) total.stats.merge(p);
        for (std::uint8_t v : band.outOfGamut) total.outOfGamutPixels += v;
        if (heatMap) heat = heatMapRows(band.deltaE00, design, y0, rows);
        if (Status s = sink(PreviewBand{y0, band.predicted, heatMap ? &heat : nullptr}); !s) return s.error();
        run.report(double(y0 + rows) / double(design.height));
    }
    return total;
}

PreviewResult computePreview(PreviewContext& ctx, std::shared_ptr<const Image> design, Executor& executor, const RunControl& run) {
    ctx.focus = design;
    PreviewResult r;
    if (!bakePreviewLut(ctx, executor, run.part(0.0, 0.8))) return r;
    r.stats = applyPreviewLut(ctx, *design, r.images, executor, run.part(0.8, 1.0));
    return r;
}

Result<IccBake> bakeIccProfile(const PreviewPipeline& pipeline, const IccProfileOptions& options, Executor& executor,
                               const RunControl& run) {
    IccProfileBuilder builder(pipeline, options);
    if (Status s = builder.validateOptions(); !s) return s.error();
    // Chunks of 1024 nodes (about 40 ms each), so that progress moves and a cancel is quick.
    constexpr std::size_t kChunk = 1024;
    const std::size_t nodes = builder.nodeCount();
    const std::size_t chunks = (nodes + kChunk - 1) / kChunk;
    std::atomic<std::size_t> done{0};
    executor.parallelFor(chunks, [&](std::size_t c) {
        if (builder.evaluate(c * kChunk, std::min(nodes, (c + 1) * kChunk), run.cancelFlag()))
            run.report(double(++done) / double(chunks));
    }, run);
    if (run.cancelled()) return makeError(ErrorCode::Cancelled, SKS_MSG("the ICC profile was cancelled"));
    auto bytes = builder.build();
    if (!bytes) return bytes.error();
    return IccBake{std::move(*bytes), builder.description(), builder.whiteIsBareSkin()};
}

} // namespace skinscreen
