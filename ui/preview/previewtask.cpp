#include "previewtask.h"

namespace skinscreen::ui {

Executor& studioExecutor() {
    // The pieces a task splits its work into (a bake's slices, an apply's row blocks) go to the
    // worker pool, not to the pool the task itself runs on (studiopool.h says why).
    static Executor executor(studioWorkerPool()->maxThreadCount(),
                             [](std::function<void()> piece) {
                                 studioWorkerPool()->start([piece = std::move(piece)] {
                                     yieldToTheGuiThread();
                                     piece();
                                 });
                             });
    return executor;
}

BackgroundTask<bool> startLutBake(std::shared_ptr<PreviewContext> ctx) {
    return BackgroundTask<bool>::start([ctx](const RunControl& run) { return bakePreviewLut(*ctx, studioExecutor(), run); });
}

PreviewJob startLutApply(std::shared_ptr<const PreviewContext> ctx, std::shared_ptr<const Image> design) {
    PreviewJob job;
    job.context = ctx;
    job.design = design;
    job.output = std::make_shared<PreviewImages>(); // allocated on the pool: 12 MP zeroed is 0.2 s
    job.task = BackgroundTask<PreviewStats>::start([ctx, design, out = job.output](const RunControl& run) {
        return applyPreviewLut(*ctx, *design, *out, studioExecutor(), run);
    });
    return job;
}

} // namespace skinscreen::ui
