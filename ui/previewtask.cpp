#include "previewtask.h"

#include <QtConcurrent/QtConcurrentMap>

#include <atomic>

namespace skinscreen::ui {

std::shared_ptr<const PreviewContext> PreviewContext::create(const Device& device,
                                                             const Substrate& substrate) {
    auto ctx = std::make_shared<PreviewContext>();
    ctx->device = device;
    ctx->substrate = substrate;
    ctx->mixer = std::make_unique<Mixer>(ctx->device, ctx->substrate, Colorimeter());
    ctx->separator = std::make_unique<Separator>(*ctx->mixer, ctx->device);
    ctx->renderer = std::make_unique<PreviewRenderer>(*ctx->separator);
    return ctx;
}

PreviewJob startPreview(std::shared_ptr<const PreviewContext> context,
                        std::shared_ptr<const Image> design) {
    PreviewJob job;
    job.context = context;
    job.design = design;
    job.output = std::make_shared<Image>(Image::filled(design->width, design->height, 0, 0, 0, 1));
    constexpr int kRowsPerBlock = 16;
    QList<int> blocks;
    for (int y = 0; y < design->height; y += kRowsPerBlock)
        blocks.push_back(y);
    auto out = job.output;
    job.future = QtConcurrent::mappedReduced<PreviewStats>(
        blocks,
        [context, design, out](int y0) {
            PreviewStats s;
            context->renderer->renderRows(*design, *out, y0,
                                          std::min(y0 + kRowsPerBlock, design->height), s);
            return s;
        },
        [](PreviewStats& total, const PreviewStats& part) { total.merge(part); },
        QtConcurrent::UnorderedReduce);
    return job;
}

} // namespace skinscreen::ui
