#pragma once
// OpenColorIO at the studio's two edges.
//
// In: a design from a colour-managed pipeline (EXR, 16-bit TIFF) is in some colour space of an
// OCIO config; OcioConfig converts it to the studio's working space, encoded sRGB (everything
// from the gamut mapping on takes that, method §7). The config is a small built-in one (below),
// the one $OCIO names, or one the artist opens.
//
// Out: lut/ocioexport.h puts the studio's soft-proof into a config other tools read.
//
// Built-in config (OCIO v2; reference space linear Rec.709, D65):
//   sRGB            IEC 61966-2-1 encoded (the working space; role default, color_picking)
//   Linear Rec.709  the reference (role scene_linear); EXR data is taken as this unless told
//   Display P3      P3 primaries, D65, the sRGB curve (Apple's displays)
//   ACEScg          AP1 primaries, linear, the ACES white (Bradford-adapted to D65)
//   ACES2065-1      AP0, linear (role aces_interchange, so that any ACES-based config converts
//                   to this one through OCIO's interchange roles)
// The matrices are computed from the primaries (rgbToXyzMatrix), not typed in.

#include <skinscreen/common/result.h>

#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace skinscreen {

inline constexpr const char* kOcioSrgb = "sRGB";
inline constexpr const char* kOcioLinearRec709 = "Linear Rec.709";
inline constexpr const char* kOcioDisplayP3 = "Display P3";
inline constexpr const char* kOcioAcescg = "ACEScg";
inline constexpr const char* kOcioAces2065 = "ACES2065-1";

/// Chromaticities of an RGB space: red, green, blue and white (x, y).
struct RgbPrimaries {
    std::array<double, 8> xy; ///< rx ry gx gy bx by wx wy
};
inline constexpr RgbPrimaries kRec709Primaries{{0.64, 0.33, 0.30, 0.60, 0.15, 0.06, 0.3127, 0.3290}};
inline constexpr RgbPrimaries kDisplayP3Primaries{{0.680, 0.320, 0.265, 0.690, 0.150, 0.060, 0.3127, 0.3290}};
inline constexpr RgbPrimaries kAdobeRgbPrimaries{{0.64, 0.33, 0.21, 0.71, 0.15, 0.06, 0.3127, 0.3290}};
inline constexpr RgbPrimaries kAp1Primaries{{0.713, 0.293, 0.165, 0.830, 0.128, 0.044, 0.32168, 0.33767}};
inline constexpr RgbPrimaries kAp0Primaries{{0.7347, 0.2653, 0.0, 1.0, 0.0001, -0.0770, 0.32168, 0.33767}};

/// Row-major 3 × 3: linear RGB of `p` → XYZ (Y of white = 1).
std::array<double, 9> rgbToXyzMatrix(const RgbPrimaries& p);
/// Row-major 3 × 3: linear RGB of `from` → linear RGB of `to`, Bradford-adapting white to white.
std::array<double, 9> rgbToRgbMatrix(const RgbPrimaries& from, const RgbPrimaries& to);

/// An OpenColorIO config to read designs through. Cheap to copy (shares the config).
class OcioConfig {
public:
    /// The built-in config (above).
    static OcioConfig builtin();
    /// A config file (.ocio); errors say what OCIO found wrong and that the built-in one remains.
    static Result<OcioConfig> fromFile(const std::string& path);
    /// The config $OCIO names; an error when it is unset or cannot be read.
    static Result<OcioConfig> fromEnvironment();
    /// What $OCIO says; empty when it is unset.
    static std::string environmentPath();

    bool isBuiltin() const;
    /// The file it was read from; empty for the built-in config.
    const std::string& path() const;
    /// Colour spaces a design can be in: every active, non-data colour space, in the config's order.
    std::vector<std::string> inputSpaces() const;
    /// Whether `name` is a colour space (or an alias or role of one) of this config.
    bool hasSpace(const std::string& name) const;
    /// The space untagged float data is taken as: the scene_linear role's, else "Linear Rec.709".
    std::string sceneLinearSpace() const;
    /// The config's colour space that is the studio's working space (encoded sRGB), found by its
    /// usual names (sRGB, sRGB - Texture, srgb_tx, …); empty when it has none, in which case
    /// conversions go through the aces_interchange role to the built-in sRGB.
    std::string workingSpace() const;
    /// Converts straight RGBA pixels (alpha kept) from `space` to encoded sRGB, in place.
    /// Values are not clipped: loadImage clips after.
    Status toWorkingSpace(float* rgba, std::size_t pixels, const std::string& space) const;

    struct Impl;

private:
    explicit OcioConfig(std::shared_ptr<const Impl> impl) : m_impl(std::move(impl)) {}
    std::shared_ptr<const Impl> m_impl;
};

} // namespace skinscreen
