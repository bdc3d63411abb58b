#pragma once
// A client's skin picked from a photo: the mean colour of the bare skin the artist clicked (or
// boxed) in the photo, optionally white-balanced against a white or grey reference in the same
// photo, becomes a substrate: a smooth reflectance by spectral upsampling (Jakob–Hanika, method
// §10) completed to K and S as method §6 says (S of the device's white base sheet,
// K = S (1 − R)² / (2 R)). The bare substrate then shows the picked colour.

#include <skinscreen/common/result.h>
#include <skinscreen/colorimetry/color.h>
#include <skinscreen/io/image.h>
#include <skinscreen/km/device.h>

#include <optional>
#include <string>

namespace skinscreen {

/// A region of a photo, in pixels (x, y of the top-left corner; a click is 1 × 1 or a small box).
struct PixelBox {
    int x = 0, y = 0, width = 1, height = 1;
};

/// The mean encoded-sRGB colour of a box of a photo (averaged in linear light, opaque pixels
/// only). Fails for a box outside the photo or with no opaque pixel.
Result<Rgb> meanColour(const Image& photo, const PixelBox& box);

struct PhotoSkin {
    Substrate substrate;
    Lab pickedLab;     ///< the skin colour after white balance (D65), what the substrate shows
    double fitDeltaE00 = 0; ///< the upsampled reflectance's residual against pickedLab
};

/// The substrate of a skin colour from a photo. With `whiteReference` (the photo's colour of a
/// white or grey card), the photo's white point is adapted to D65 by Bradford first: the
/// reference's chromaticity becomes neutral, its lightness (exposure) is kept.
Result<PhotoSkin> substrateFromPhotoColour(const Rgb& skin, const std::optional<Rgb>& whiteReference, const Device& device,
                                           std::string id, std::string name);

} // namespace skinscreen
