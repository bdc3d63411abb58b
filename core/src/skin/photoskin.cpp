#include <skinscreen/skin/photoskin.h>

#include <skinscreen/colorimetry/cie.h>
#include <skinscreen/colorimetry/upsampling.h>

#include <cmath>
#include <sstream>

namespace skinscreen {

Result<Rgb> meanColour(const Image& photo, const PixelBox& box) {
    if (box.width < 1 || box.height < 1 || box.x < 0 || box.y < 0 || box.x + box.width > photo.width ||
        box.y + box.height > photo.height)
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("the picked area lies outside the photo"));
    double sum[3] = {0, 0, 0};
    std::size_t n = 0;
    for (int y = box.y; y < box.y + box.height; ++y)
        for (int x = box.x; x < box.x + box.width; ++x) {
            const float* p = photo.pixel(x, y);
            if (!(p[3] >= 0.5f)) continue;
            const Rgb lin = srgbDecode(Rgb{p[0], p[1], p[2]});
            sum[0] += lin.r;
            sum[1] += lin.g;
            sum[2] += lin.b;
            ++n;
        }
    if (n == 0) return makeError(ErrorCode::InvalidArgument, SKS_MSG("the picked area of the photo is transparent; pick bare skin"));
    return srgbEncode(Rgb{sum[0] / double(n), sum[1] / double(n), sum[2] / double(n)});
}

Result<PhotoSkin> substrateFromPhotoColour(const Rgb& skin, const std::optional<Rgb>& whiteReference, const Device& device,
                                           std::string id, std::string name) {
    for (double v : {skin.r, skin.g, skin.b})
        if (!std::isfinite(v) || v < 0 || v > 1)
            return makeError(ErrorCode::InvalidArgument, SKS_MSG("the picked skin colour is not an sRGB colour (0-1)"));
    Xyz xyz = linearSrgbToXyz(srgbDecode(skin));
    if (whiteReference) {
        const Xyz ref = linearSrgbToXyz(srgbDecode(*whiteReference));
        if (!(ref.Y > 1.0))
            return makeError(ErrorCode::InvalidArgument, SKS_MSG("the white reference is black; click a white or grey card in the photo"));
        // The reference is neutral: its chromaticity, at its own luminance, is the scene white.
        const Xyz source{ref.X / ref.Y * 100.0, 100.0, ref.Z / ref.Y * 100.0};
        xyz = bradfordAdapt(xyz, source, kD65WhiteSrgb);
    }
    const Lab lab = xyzToLab(xyz, kD65WhiteSrgb);
    if (!(lab.L > 1.0))
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("the picked skin is black in the photo (under-exposed?); pick a lit area"));
    const Colorimeter cm; // D65, 2°: the studio's viewing conditions
    auto up = upsampleSigmoidPolynomial(lab, cm);
    if (!up) return up.error();
    std::ostringstream prov;
    prov.precision(3);
    prov << "Picked from a photo" << (whiteReference ? " (white-balanced on a reference in the photo)" : "")
         << ": CIELAB " << lab.L << ", " << lab.a << ", " << lab.b
         << " (D65, 2 deg), turned into a smooth reflectance by Jakob-Hanika sigmoid-polynomial upsampling (residual "
         << up->deltaE00 << " dE00); S of the white base, K = S(1-R)^2/(2R) (method section 6).";
    PhotoSkin out{Substrate::fromReflectance(std::move(id), std::move(name), prov.str(), up->reflectance,
                                             device.base.material.S),
                  lab, up->deltaE00};
    return out;
}

} // namespace skinscreen
