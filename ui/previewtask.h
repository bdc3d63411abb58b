#pragma once
// Runs the per-pixel preview (core's PreviewRenderer) on Qt's thread pool, in row blocks, with
// progress and cancellation through QFuture. The GUI watches the future; the CLI waits on it.

#include <skinscreen/library/library.h>
#include <skinscreen/preview/previewrenderer.h>

#include <QFuture>

#include <memory>

namespace skinscreen::ui {

/// Everything one preview needs, immutable once built and shared by the worker threads.
struct PreviewContext {
    Device device;
    Substrate substrate;
    std::unique_ptr<Mixer> mixer;
    std::unique_ptr<Separator> separator;
    std::unique_ptr<PreviewRenderer> renderer;

    static std::shared_ptr<const PreviewContext> create(const Device& device, const Substrate& substrate);
};

struct PreviewJob {
    std::shared_ptr<const PreviewContext> context;
    std::shared_ptr<const Image> design;
    std::shared_ptr<Image> output; ///< written by the workers, read after the future finishes
    QFuture<PreviewStats> future;  ///< progress = rows blocks done; cancel() stops early
};

/// Starts a preview of `design`; returns at once.
PreviewJob startPreview(std::shared_ptr<const PreviewContext> context,
                        std::shared_ptr<const Image> design);

} // namespace skinscreen::ui
