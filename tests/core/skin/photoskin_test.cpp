#include <skinscreen/colorimetry/cie.h>
#include <skinscreen/km/mixing.h>
#include <skinscreen/library/library.h>
#include <skinscreen/skin/photoskin.h>

#include <gtest/gtest.h>

#include <random>

using namespace skinscreen;

namespace {

// A warm room light (about 4000 K, x 0.381 y 0.377) the camera did not balance for.
const Xyz kWarmWhite{101.0, 100.0, 64.4};

Rgb hexRgb(unsigned v) { return {((v >> 16) & 255) / 255.0, ((v >> 8) & 255) / 255.0, (v & 255) / 255.0}; }

// A photo: bare skin (with a little noise) on the left, a grey card on the right, a transparent
// strip at the top; `cast` renders it as a camera under illuminant A would, unbalanced.
Image photo(const Rgb& skin, bool cast) {
    Image img = Image::filled(80, 40, 0, 0, 0, 1);
    std::mt19937 rng(5);
    std::normal_distribution<double> noise(0, 0.01);
    const Rgb grey = srgbEncode(Rgb{0.35, 0.35, 0.35});
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            Rgb c = x < 50 ? Rgb{skin.r + noise(rng), skin.g + noise(rng), skin.b + noise(rng)} : grey;
            if (cast) {
                const Xyz under = bradfordAdapt(linearSrgbToXyz(srgbDecode(c)), kD65WhiteSrgb, kWarmWhite);
                c = srgbEncode(xyzToLinearSrgb(under));
                EXPECT_TRUE(inUnitCube(c, 1e-6)) << "a clipped photo cannot be balanced exactly";
                c = clampUnit(c);
            }
            float* p = img.pixel(x, y);
            p[0] = float(c.r);
            p[1] = float(c.g);
            p[2] = float(c.b);
            p[3] = y < 4 ? 0.f : 1.f;
        }
    return img;
}

Lab bareSkinLab(const Substrate& s) { return Mixer(referenceDevice(), s, Colorimeter()).substrateLab(); }

} // namespace

TEST(PhotoSkin, TheBareSubstrateShowsTheClickedColour) {
    for (unsigned hex : {0xf3e7dbu, 0xa07e56u, 0x604134u, 0x292420u}) { // Monk 2, 6, 8, 10
        const Rgb skin = hexRgb(hex);
        const Image img = photo(skin, false);
        auto picked = meanColour(img, {10, 10, 20, 20});
        ASSERT_TRUE(picked.ok());
        auto s = substrateFromPhotoColour(*picked, std::nullopt, referenceDevice(), "client", "Client");
        ASSERT_TRUE(s.ok()) << s.error().message;
        EXPECT_LT(deltaE2000(bareSkinLab(s->substrate), srgbToLab(skin)), 1.0) << std::hex << hex;
        EXPECT_LT(s->fitDeltaE00, 0.5);
        EXPECT_EQ(s->substrate.id, "client");
    }
}

TEST(PhotoSkin, AWhiteReferenceUndoesTheColourCast) {
    for (unsigned hex : {0xd7bd96u, 0xa07e56u, 0x604134u}) { // Monk 5, 6, 8 (lighter ones clip in this cast)
        const Rgb skin = hexRgb(hex);
        const Image img = photo(skin, true);
        auto picked = meanColour(img, {5, 8, 40, 30});
        auto grey = meanColour(img, {55, 8, 20, 30});
        ASSERT_TRUE(picked.ok() && grey.ok());
        auto balanced = substrateFromPhotoColour(*picked, *grey, referenceDevice(), "client", "Client");
        ASSERT_TRUE(balanced.ok()) << balanced.error().message;
        EXPECT_LT(deltaE2000(bareSkinLab(balanced->substrate), srgbToLab(skin)), 1.0) << std::hex << hex;
        auto unbalanced = substrateFromPhotoColour(*picked, std::nullopt, referenceDevice(), "client", "Client");
        ASSERT_TRUE(unbalanced.ok());
        EXPECT_GT(deltaE2000(bareSkinLab(unbalanced->substrate), srgbToLab(skin)), 5.0) << "the cast is real";
    }
}

TEST(PhotoSkin, BadPicksAreRefusedWithAReason) {
    const Image img = photo(hexRgb(0xa07e56u), false);
    EXPECT_FALSE(meanColour(img, {70, 10, 20, 5}).ok());   // beyond the right edge
    EXPECT_FALSE(meanColour(img, {-1, 10, 2, 2}).ok());
    auto transparent = meanColour(img, {10, 0, 10, 4});
    ASSERT_FALSE(transparent.ok());
    EXPECT_NE(transparent.error().message.find("transparent"), std::string::npos);
    EXPECT_FALSE(substrateFromPhotoColour({0.5, 0.4, 0.3}, Rgb{0, 0, 0}, referenceDevice(), "a", "a").ok());
    EXPECT_FALSE(substrateFromPhotoColour({0, 0, 0}, std::nullopt, referenceDevice(), "a", "a").ok());
    EXPECT_FALSE(substrateFromPhotoColour({std::nan(""), 0.4, 0.3}, std::nullopt, referenceDevice(), "a", "a").ok());
}
