#include "iccexport.h"

#include "studiopool.h"

#include <QList>
#include <QtConcurrent/QtConcurrentMap>

#include <algorithm>

namespace skinscreen::ui {

Result<IccBake> bakeIccProfile(const PreviewPipeline& pipeline, const IccProfileOptions& options,
                                   const std::atomic<bool>* cancel, const std::function<void(double)>& progress) {
    IccProfileBuilder builder(pipeline, options);
    if (Status s = builder.validateOptions(); !s)
        return s.error();
    // Chunks of 1024 nodes (about 40 ms each), so that progress moves and a cancel is quick.
    constexpr std::size_t kChunk = 1024;
    const std::size_t nodes = builder.nodeCount();
    QList<std::size_t> chunks;
    for (std::size_t b = 0; b < nodes; b += kChunk)
        chunks << b;
    std::atomic<std::size_t> done{0};
    std::atomic<bool> stopped{false};
    // The chunks run on the worker pool (studiopool.h); this thread only waits for them.
    QtConcurrent::blockingMap(studioWorkerPool(), chunks, [&](std::size_t begin) {
        if (stopped.load() || !builder.evaluate(begin, std::min(nodes, begin + kChunk), cancel)) {
            stopped.store(true);
            return;
        }
        if (progress)
            progress(double(++done) / double(chunks.size()));
    });
    if (stopped.load() || (cancel && cancel->load()))
        return makeError(ErrorCode::Cancelled, "the ICC profile was cancelled");
    auto bytes = builder.build();
    if (!bytes)
        return bytes.error();
    return IccBake{std::move(*bytes), builder.description(), builder.whiteIsBareSkin()};
}

} // namespace skinscreen::ui
