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

} // namespace skinscreen::ui
