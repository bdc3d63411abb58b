#pragma once
// The ICC output profile of the preview's (device, skin, strategy), its inverse tables spread
// over the studio's worker pool: shared by File ▸ Export ▸ ICC Profile and `skinscreen icc`.

#include <skinscreen/lut/iccprofile.h>

#include <atomic>
#include <functional>
#include <string>

namespace skinscreen::ui {

/// The profile's bytes. `progress` (0–1) is called from the worker threads (it must be
/// thread-safe, as BackgroundTask's is); Cancelled when `cancel` is set.
struct IccBake {
    std::string bytes;
    std::string description;
    bool whiteIsBareSkin = true; ///< false: inks lighter than the skin set the media white
};
Result<IccBake> bakeIccProfile(const PreviewPipeline& pipeline, const IccProfileOptions& options,
                                   const std::atomic<bool>* cancel = nullptr,
                                   const std::function<void(double)>& progress = {});

} // namespace skinscreen::ui
