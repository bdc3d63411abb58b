#pragma once
// LittleCMS handles as owning pointers, and a profile's description: shared by the monitor
// transform (monitor.cpp) and the image loader's embedded profiles (io/image.cpp). Private to
// the core: LittleCMS's types stay out of its public headers.

#include <lcms2.h>

#include <memory>
#include <string>

namespace skinscreen::lcmssupport {

struct ProfileCloser {
    void operator()(void* p) const { if (p) cmsCloseProfile(p); }
};
struct TransformDeleter {
    void operator()(void* t) const { if (t) cmsDeleteTransform(t); }
};
using ProfilePtr = std::unique_ptr<void, ProfileCloser>;
using TransformPtr = std::unique_ptr<void, TransformDeleter>;

/// The profile's 'desc' tag (English), empty when it has none.
inline std::string describe(cmsHPROFILE p) {
    char desc[256] = {};
    cmsGetProfileInfoASCII(p, cmsInfoDescription, "en", "US", desc, sizeof desc);
    return desc;
}

} // namespace skinscreen::lcmssupport
