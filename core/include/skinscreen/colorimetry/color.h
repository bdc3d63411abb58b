#pragma once
// Colour spaces and colour difference: XYZ, CIELAB, LCh, sRGB (IEC 61966-2-1), CIEDE2000
// (Sharma, Wu & Dalal 2005) and Bradford chromatic adaptation (method §10).
// XYZ is scaled so that Y of the perfect white reflector is 100.

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace skinscreen {

struct Xyz {
    double X = 0, Y = 0, Z = 0;
};
struct Lab {
    double L = 0, a = 0, b = 0;
};
struct LCh {
    double L = 0, C = 0, h = 0; ///< h in degrees, [0, 360)
};
/// An RGB triple; whether it is linear or encoded is said by the function that makes it.
struct Rgb {
    double r = 0, g = 0, b = 0;
};

/// The D65 white of the CIE 1931 2° observer as IEC 61966-2-1 defines it (Y = 100).
inline constexpr Xyz kD65WhiteSrgb{95.047, 100.0, 108.883};

Lab xyzToLab(const Xyz& xyz, const Xyz& white);
Xyz labToXyz(const Lab& lab, const Xyz& white);
LCh labToLch(const Lab& lab);
Lab lchToLab(const LCh& lch);

/// XYZ (Y = 100, D65) → linear sRGB (1 = white), and back. Out-of-gamut values are not clipped.
Rgb xyzToLinearSrgb(const Xyz& xyz);
Xyz linearSrgbToXyz(const Rgb& rgb);
/// The sRGB transfer function and its inverse, per channel (IEC 61966-2-1).
double srgbEncode(double linear);
double srgbDecode(double encoded);
Rgb srgbEncode(const Rgb& linear);
Rgb srgbDecode(const Rgb& encoded);
/// Encoded sRGB (0–1) ↔ CIELAB (D65), through the sRGB white kD65WhiteSrgb.
Lab srgbToLab(const Rgb& encoded);
Rgb labToSrgb(const Lab& lab);
/// Whether a linear or encoded RGB is within [0, 1] on every channel (with a small tolerance).
bool inUnitCube(const Rgb& rgb, double tolerance = 1e-9);
Rgb clampUnit(const Rgb& rgb);

/// CIEDE2000 colour difference with parametric factors kL = kC = kH = 1 by default.
/// Symmetric in its arguments, including pairs across the 0°/360° hue boundary.
double deltaE2000(const Lab& a, const Lab& b, double kL = 1.0, double kC = 1.0, double kH = 1.0);
/// CIE 1976 ΔE*ab (Euclidean in CIELAB), for quick nearest-colour searches.
double deltaE76(const Lab& a, const Lab& b);

/// Bradford chromatic adaptation of `xyz` seen under `sourceWhite` to `destinationWhite`
/// (von Kries in the Bradford cone space, method §10).
Xyz bradfordAdapt(const Xyz& xyz, const Xyz& sourceWhite, const Xyz& destinationWhite);

// Design colours as files and people write them.
/// "#rrggbb" to a colour; nullopt if it is not one.
std::optional<Rgb> parseHexColour(std::string_view hex);

/// Hex "#rrggbb" of an encoded sRGB colour (8-bit, rounded).
std::string hexColour(const Rgb& c);
/// The colour rounded to 8-bit values (what a design file can hold).
Rgb round8(const Rgb& c);

} // namespace skinscreen
