#include "previewtask.h"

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
    ctx->lut = SeparationLut::allocate(lutSize, device.inkCount());
    return ctx;
}

BackgroundTask<bool> startLutBake(std::shared_ptr<PreviewContext> ctx) {
    return BackgroundTask<bool>::start([ctx](const std::atomic<bool>& cancel, const BackgroundTask<bool>::Progress& progress) {
        const int n = ctx->lutSize;
        if (!ctx->whiteGamut) {
            // Build the white sheet's gamut beside the skin's, on another pool thread.
            QFuture<std::shared_ptr<const GamutDescriptor>> white = QtConcurrent::run(studioWorkerPool(), [ctx] {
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
        // Progress: 10 % the gamut and pipeline, 60 % the grid's blue slices, 30 % the refinement.
        progress(0.1, QString());
        if (!ctx->gridBaked) {
            QList<int> slices;
            for (int b = 0; b < n; ++b)
                slices.push_back(b);
            std::atomic<int> done{0};
            // The slices run on the worker pool (studiopool.h): this task only waits for them.
            QtConcurrent::blockingMap(studioWorkerPool(), slices, [&](int b) {
                if (cancel)
                    return;
                bakeLutSlices(ctx->lut, *ctx->pipeline, b, b + 1);
                progress(0.1 + 0.6 * double(++done) / n, QString());
            });
            if (cancel)
                return false;
            ctx->gridBaked = true;
        }
        // Local refinement where the grid cannot follow the pipeline (and the design has
        // colours, when it has a focus): two stages of chunks, cancellable between chunks.
        LutFocus focus;
        LutRefiner::Options options;
        if (ctx->focus) {
            focus = LutFocus::ofImage(*ctx->focus, n);
            options.focus = &focus;
        }
        LutRefiner refiner(ctx->lut, options);
        constexpr std::size_t kPointsPerChunk = 256;
        int stage = 0;
        do {
            QList<std::size_t> chunks;
            for (std::size_t p = 0; p < refiner.pointCount(); p += kPointsPerChunk)
                chunks.push_back(p);
            std::atomic<int> chunksDone{0};
            QtConcurrent::blockingMap(studioWorkerPool(), chunks, [&](std::size_t p) {
                if (cancel)
                    return;
                refiner.evaluate(*ctx->pipeline, p, p + kPointsPerChunk);
                progress(0.7 + 0.15 * (stage + double(++chunksDone) / std::max<qsizetype>(1, chunks.size())), QString());
            });
            ++stage;
        } while (!cancel && refiner.nextStage());
        if (cancel)
            return false;
        refiner.apply();
        return true;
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
    job.task = BackgroundTask<PreviewStats>::start([ctx, design, out](const std::atomic<bool>& cancel,
                                                                       const BackgroundTask<PreviewStats>::Progress& progress) {
        *out = PreviewImages::allocate(design->width, design->height);
        constexpr int kRowsPerBlock = 32;
        QList<int> blocks;
        for (int y = 0; y < design->height; y += kRowsPerBlock)
            blocks.push_back(y);
        const Lab bare = ctx->pipeline->substrateLab();
        std::atomic<int> done{0};
        return QtConcurrent::blockingMappedReduced<PreviewStats>(
            studioWorkerPool(), blocks,
            [&](int y0) {
                PreviewStats s;
                if (cancel) return s;
                applyLutRows(ctx->lut, bare, *design, y0, std::min(y0 + kRowsPerBlock, design->height), *out, s);
                progress(double(++done) / blocks.size(), QString());
                return s;
            },
            [](PreviewStats& t, const PreviewStats& part) { t.merge(part); }, QtConcurrent::UnorderedReduce);
    });
    return job;
}

PreviewJob computePreviewBlocking(std::shared_ptr<PreviewContext> ctx, std::shared_ptr<const Image> design) {
    ctx->focus = design;
    startLutBake(ctx).waitForFinished();
    PreviewJob job = startLutApply(ctx, std::move(design));
    job.task.waitForFinished();
    return job;
}

} // namespace skinscreen::ui
