#pragma once
// The artist's monitor: everything the studio draws is encoded sRGB, and a monitor that is not
// sRGB (a wide-gamut Display P3 or Adobe RGB panel, a calibrated one) shows it wrong unless it is
// converted to the monitor's colour space first. MonitorTransform is that conversion, through
// LittleCMS (relative colorimetric, with black-point compensation off: both ends are displays).
//
// An sRGB monitor (the default) is the identity and costs nothing: apply() returns at once. A
// profile that LittleCMS finds equal to sRGB (within half an 8-bit step on a 9³ grid) is treated
// the same, so that an sRGB ICC file chosen in Preferences does not move a single pixel.
//
// Thread-safe: one transform may be applied from any number of threads at once (it is built
// without LittleCMS's per-transform cache).

#include <skinscreen/colorimetry/color.h>
#include <skinscreen/common/result.h>
#include <skinscreen/colormanagement/ocio.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace skinscreen {

/// Standard RGB spaces as ICC profiles (v4, matrix and parametric curves), made with LittleCMS:
/// for Preferences' quick choices, the tests and the docs.
enum class StandardRgb { Srgb, DisplayP3, AdobeRgb };
std::string standardIccProfile(StandardRgb space);

/// The description ('desc') of an ICC profile; empty when it cannot be read.
std::string iccProfileDescription(const std::string& bytes);

class MonitorTransform {
public:
    /// An sRGB monitor: the identity.
    MonitorTransform();
    /// A monitor described by an ICC profile (its bytes). Refuses profiles that are not RGB
    /// display or colour-space profiles, or that LittleCMS cannot build a transform to.
    static Result<MonitorTransform> fromIccProfile(const std::string& bytes);

    bool isIdentity() const { return !m_impl; }
    /// The profile's description, "sRGB" for the identity.
    const std::string& name() const;
    /// The ICC profile's bytes; empty for the identity. Two transforms of the same bytes are the same.
    const std::string& profile() const;

    /// Converts 8-bit RGBA (R, G, B, A bytes, straight alpha; QImage::Format_RGBA8888) in place.
    void applyRgba8(std::uint8_t* pixels, std::size_t count) const;
    /// Encoded sRGB (0–1) → the monitor's device values (0–1, clipped to its gamut).
    Rgb apply(const Rgb& srgb) const;
    /// The monitor's device values → encoded sRGB (not clipped): what a colour on it looks like.
    Rgb toSrgb(const Rgb& device) const;

    struct Impl;

private:
    std::shared_ptr<const Impl> m_impl;
};

} // namespace skinscreen
