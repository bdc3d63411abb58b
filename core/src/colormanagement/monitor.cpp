#include <skinscreen/colormanagement/monitor.h>

#include "lcmssupport.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace skinscreen {

namespace {

using namespace lcmssupport;

std::string saveProfile(cmsHPROFILE p) {
    cmsUInt32Number n = 0;
    if (!cmsSaveProfileToMem(p, nullptr, &n) || n == 0)
        return {};
    std::string out(n, '\0');
    cmsSaveProfileToMem(p, out.data(), &n);
    return out;
}

void setDescription(cmsHPROFILE p, const char* text) {
    cmsMLU* mlu = cmsMLUalloc(nullptr, 1);
    cmsMLUsetASCII(mlu, "en", "US", text);
    cmsWriteTag(p, cmsSigProfileDescriptionTag, mlu);
    cmsMLUfree(mlu);
}

ProfilePtr rgbProfile(const RgbPrimaries& pr, const cmsToneCurve* curve, const char* name) {
    const cmsCIExyY white{pr.xy[6], pr.xy[7], 1.0};
    const cmsCIExyYTRIPLE primaries{{pr.xy[0], pr.xy[1], 1.0}, {pr.xy[2], pr.xy[3], 1.0}, {pr.xy[4], pr.xy[5], 1.0}};
    cmsToneCurve* curves[3] = {const_cast<cmsToneCurve*>(curve), const_cast<cmsToneCurve*>(curve), const_cast<cmsToneCurve*>(curve)};
    ProfilePtr p(cmsCreateRGBProfile(&white, &primaries, curves));
    if (p)
        setDescription(p.get(), name);
    return p;
}

} // namespace

std::string standardIccProfile(StandardRgb space) {
    // IEC 61966-2-1's curve as the ICC parametric type 4: Y = (aX + b)^g for X ≥ d, cX below.
    const double srgbParams[5] = {2.4, 1.0 / 1.055, 0.055 / 1.055, 1.0 / 12.92, 0.04045};
    cmsToneCurve* srgbTrc = cmsBuildParametricToneCurve(nullptr, 4, srgbParams);
    cmsToneCurve* adobeTrc = cmsBuildGamma(nullptr, 563.0 / 256.0); // Adobe RGB (1998) §4.3.1.2
    std::string out;
    switch (space) {
    case StandardRgb::Srgb: {
        ProfilePtr p(cmsCreate_sRGBProfile());
        out = saveProfile(p.get());
        break;
    }
    case StandardRgb::DisplayP3:
        out = saveProfile(rgbProfile(kDisplayP3Primaries, srgbTrc, "Display P3").get());
        break;
    case StandardRgb::AdobeRgb:
        out = saveProfile(rgbProfile(kAdobeRgbPrimaries, adobeTrc, "Adobe RGB (1998)").get());
        break;
    }
    cmsFreeToneCurve(srgbTrc);
    cmsFreeToneCurve(adobeTrc);
    return out;
}

std::string iccProfileDescription(const std::string& bytes) {
    ProfilePtr p(cmsOpenProfileFromMem(bytes.data(), static_cast<cmsUInt32Number>(bytes.size())));
    return p ? describe(p.get()) : std::string();
}

struct MonitorTransform::Impl {
    std::string name;
    std::string profile;
    TransformPtr rgba8;   ///< sRGB → monitor, 8-bit RGBA
    TransformPtr forward; ///< sRGB → monitor, float RGB
    TransformPtr inverse; ///< monitor → sRGB, float RGB
};

MonitorTransform::MonitorTransform() = default;

const std::string& MonitorTransform::profile() const {
    static const std::string none;
    return m_impl ? m_impl->profile : none;
}

const std::string& MonitorTransform::name() const {
    static const std::string srgb = "sRGB";
    return m_impl ? m_impl->name : srgb;
}

Result<MonitorTransform> MonitorTransform::fromIccProfile(const std::string& bytes) {
    ProfilePtr monitor(cmsOpenProfileFromMem(bytes.data(), static_cast<cmsUInt32Number>(bytes.size())));
    if (!monitor)
        return makeError(ErrorCode::ParseError, SKS_MSG_IN("skinscreen", "this is not an ICC profile LittleCMS can read; the monitor stays sRGB"));
    const std::string name = describe(monitor.get());
    if (cmsGetColorSpace(monitor.get()) != cmsSigRgbData)
        return makeError(ErrorCode::Unsupported,
                         SKS_MSG_IN("skinscreen", "the ICC profile '%1' is not an RGB profile, so it cannot describe a monitor; the monitor stays sRGB").with(name));
    const auto cls = cmsGetDeviceClass(monitor.get());
    if (cls != cmsSigDisplayClass && cls != cmsSigColorSpaceClass)
        return makeError(ErrorCode::Unsupported,
                         SKS_MSG_IN("skinscreen", "the ICC profile '%1' is not a display profile; choose the monitor's profile (the monitor stays sRGB)").with(name));
    ProfilePtr srgb(cmsCreate_sRGBProfile());
    auto impl = std::make_shared<Impl>();
    impl->name = name.empty() ? std::string("ICC profile") : name;
    impl->profile = bytes;
    const cmsUInt32Number flags = cmsFLAGS_NOCACHE; // shared by worker threads
    // In place and without cmsFLAGS_COPY_ALPHA: LittleCMS leaves the alpha bytes as they are,
    // 15 % faster than copying them (77 against 67 MP/s a thread here).
    impl->rgba8.reset(cmsCreateTransform(srgb.get(), TYPE_RGBA_8, monitor.get(), TYPE_RGBA_8, INTENT_RELATIVE_COLORIMETRIC, flags));
    impl->forward.reset(cmsCreateTransform(srgb.get(), TYPE_RGB_DBL, monitor.get(), TYPE_RGB_DBL, INTENT_RELATIVE_COLORIMETRIC, flags));
    impl->inverse.reset(cmsCreateTransform(monitor.get(), TYPE_RGB_DBL, srgb.get(), TYPE_RGB_DBL, INTENT_RELATIVE_COLORIMETRIC,
                                           flags | cmsFLAGS_NOOPTIMIZE));
    if (!impl->rgba8 || !impl->forward || !impl->inverse)
        return makeError(ErrorCode::Unsupported,
                         SKS_MSG_IN("skinscreen", "LittleCMS cannot convert sRGB to the ICC profile '%1'; the monitor stays sRGB").with(name));
    MonitorTransform t;
    // An sRGB profile by another name: the identity, so that not one pixel moves.
    double worst = 0;
    for (int r = 0; r < 9; ++r)
        for (int g = 0; g < 9; ++g)
            for (int b = 0; b < 9; ++b) {
                const double in[3] = {r / 8.0, g / 8.0, b / 8.0};
                double out[3];
                cmsDoTransform(impl->forward.get(), in, out, 1);
                for (int c = 0; c < 3; ++c)
                    worst = std::max(worst, std::abs(out[c] - in[c]));
            }
    if (worst < 0.5 / 255.0)
        return t;
    t.m_impl = std::move(impl);
    return t;
}

void MonitorTransform::applyRgba8(std::uint8_t* pixels, std::size_t count) const {
    if (!m_impl)
        return;
    // cmsDoTransform takes a 32-bit count; images beyond 4 G pixels go in pieces.
    constexpr std::size_t kChunk = std::size_t(1) << 30;
    for (std::size_t at = 0; at < count; at += kChunk) {
        const std::size_t n = std::min(kChunk, count - at);
        cmsDoTransform(m_impl->rgba8.get(), pixels + at * 4, pixels + at * 4, static_cast<cmsUInt32Number>(n));
    }
}

Rgb MonitorTransform::apply(const Rgb& srgb) const {
    if (!m_impl)
        return srgb;
    const double in[3] = {std::clamp(srgb.r, 0.0, 1.0), std::clamp(srgb.g, 0.0, 1.0), std::clamp(srgb.b, 0.0, 1.0)};
    double out[3];
    cmsDoTransform(m_impl->forward.get(), in, out, 1);
    return {std::clamp(out[0], 0.0, 1.0), std::clamp(out[1], 0.0, 1.0), std::clamp(out[2], 0.0, 1.0)};
}

Rgb MonitorTransform::toSrgb(const Rgb& device) const {
    if (!m_impl)
        return device;
    const double in[3] = {device.r, device.g, device.b};
    double out[3];
    cmsDoTransform(m_impl->inverse.get(), in, out, 1);
    return {out[0], out[1], out[2]};
}

} // namespace skinscreen
