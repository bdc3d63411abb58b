#include "previewtask.h"
#include "studiopool.h"

#include <QtConcurrent/QtConcurrentMap>
#include <QtConcurrent/QtConcurrentRun>

#include <atomic>

namespace skinscreen::ui {

std::shared_ptr<PreviewContext> PreviewContext::create(const Device& device, const Substrate& substrate,
                                                       MappingStrategy strategy, int lutSize,
                                                       MappingOptions options) {
    auto ctx = std::make_shared<PreviewContext>();
    ctx->device = device;
    ctx->substrate = substrate;
    ctx->strategy = strategy;
    ctx->options = options;
    ctx->lutSize = lutSize;
    ctx->lut = PreviewLut::allocate(lutSize, device.inkCount());
    return ctx;
}

QFuture<void> startLutBake(std::shared_ptr<PreviewContext> ctx) {
    return QtConcurrent::run(studioPool(), [ctx](QPromise<void>& promise) {
        const int n = ctx->lutSize;
        promise.setProgressRange(0, n + 2);
        if (!ctx->whiteGamut) {
            // Build the white sheet's gamut beside the skin's, on another pool thread.
            QFuture<std::shared_ptr<const GamutDescriptor>> white = QtConcurrent::run(studioPool(), [ctx] {
                return std::make_shared<const GamutDescriptor>(GamutDescriptor::fromDevice(ctx->device, ctx->device.base));
            });
            if (!ctx->skinGamut && ctx->strategy != MappingStrategy::Morph)
                ctx->skinGamut = std::make_shared<const GamutDescriptor>(GamutDescriptor::fromDevice(ctx->device, ctx->substrate));
            ctx->whiteGamut = white.result();
        }
        if (!ctx->pipeline)
            ctx->pipeline = std::make_shared<PreviewPipeline>(ctx->device, ctx->substrate, ctx->strategy,
                                                              ctx->options, ctx->skinGamut, ctx->whiteGamut);
        ctx->skinGamut = ctx->pipeline->sharedGamut();
        promise.setProgressValue(2);
        if (!ctx->gridBaked) {
            QList<int> slices;
            for (int b = 0; b < n; ++b)
                slices.push_back(b);
            std::atomic<int> done{0};
            // blockingMap lets this pool thread work on slices too, so nothing waits idle.
            QtConcurrent::blockingMap(studioPool(), slices, [&](int b) {
                if (promise.isCanceled())
                    return;
                bakeLutSlices(ctx->lut, *ctx->pipeline, b, b + 1);
                promise.setProgressValue(2 + ++done);
            });
            if (promise.isCanceled())
                return;
            ctx->gridBaked = true;
        }
        // Local refinement where the grid cannot follow the pipeline (and the design has
        // colours), in chunks of points.
        constexpr std::size_t kPointsPerChunk = 256;
        LutFocus focus;
        LutRefiner::Options options;
        if (ctx->focus) {
            focus = LutFocus::ofImage(*ctx->focus, n);
            options.focus = &focus;
        }
        LutRefiner refiner(ctx->lut, options);
        int progress = 2 + n;
        do {
            QList<std::size_t> chunks;
            for (std::size_t p = 0; p < refiner.pointCount(); p += kPointsPerChunk)
                chunks.push_back(p);
            promise.setProgressRange(0, progress + int(chunks.size()));
            std::atomic<int> chunksDone{0};
            QtConcurrent::blockingMap(studioPool(), chunks, [&](std::size_t p) {
                if (promise.isCanceled())
                    return;
                refiner.evaluate(*ctx->pipeline, p, p + kPointsPerChunk);
                promise.setProgressValue(progress + ++chunksDone);
            });
            progress += int(chunks.size());
        } while (!promise.isCanceled() && refiner.nextStage());
        if (!promise.isCanceled())
            refiner.apply();
    });
}

std::shared_ptr<PreviewContext> refocusedContext(const PreviewContext& baked, std::shared_ptr<const Image> design) {
    auto ctx = std::make_shared<PreviewContext>(baked);
    ctx->focus = std::move(design);
    return ctx;
}

PreviewJob startLutApply(std::shared_ptr<const PreviewContext> ctx, std::shared_ptr<const Image> design) {
    PreviewJob job;
    job.context = ctx;
    job.design = design;
    job.output = std::make_shared<PreviewImages>(); // allocated on the pool: 12 MP zeroed is 0.2 s
    auto out = job.output;
    job.future = QtConcurrent::run(studioPool(), [ctx, design, out](QPromise<PreviewStats>& promise) {
        *out = PreviewImages::allocate(design->width, design->height);
        constexpr int kRowsPerBlock = 32;
        QList<int> blocks;
        for (int y = 0; y < design->height; y += kRowsPerBlock)
            blocks.push_back(y);
        promise.setProgressRange(0, int(blocks.size()));
        const Lab bare = ctx->pipeline->substrateLab();
        std::atomic<int> done{0};
        const PreviewStats total = QtConcurrent::blockingMappedReduced<PreviewStats>(
            studioPool(), blocks,
            [&](int y0) {
                PreviewStats s;
                if (promise.isCanceled()) return s;
                applyLutRows(ctx->lut, bare, *design, y0, std::min(y0 + kRowsPerBlock, design->height), *out, s);
                promise.setProgressValue(++done);
                return s;
            },
            [](PreviewStats& t, const PreviewStats& part) { t.merge(part); }, QtConcurrent::UnorderedReduce);
        promise.addResult(total);
    });
    return job;
}

PreviewJob computePreviewBlocking(std::shared_ptr<PreviewContext> ctx, std::shared_ptr<const Image> design) {
    ctx->focus = design;
    startLutBake(ctx).waitForFinished();
    PreviewJob job = startLutApply(ctx, std::move(design));
    job.future.waitForFinished();
    return job;
}

} // namespace skinscreen::ui
