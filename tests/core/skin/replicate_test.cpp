// Skin replication: a photo of skin made from the model itself replicates within 0.5 ΔE00, and
// shadows below the gamut's L*min are counted apart.
#include <skinscreen/colorimetry/cie.h>
#include <skinscreen/km/mixing.h>
#include <skinscreen/library/library.h>
#include <skinscreen/skin/replicate.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace skinscreen;

namespace {

// A skin region as the model renders it: the substrate with small, smoothly varying ink
// concentrations (a mottled birthmark), and optionally a black shadow in one corner.
Image modelSkinPhoto(const Substrate& skin, int w, int h, bool shadow) {
    const Mixer mixer(referenceDevice(), skin, Colorimeter());
    Image img = Image::filled(w, h, 0, 0, 0, 1);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double u = double(x) / w, v = double(y) / h;
            Concentrations c(4);
            c << 0.01 + 0.02 * (0.5 + 0.5 * std::sin(6 * u)), 0.03 * v, 0.04 * u * v, 0.015 * (0.5 + 0.5 * std::cos(5 * v));
            Rgb e = labToSrgb(mixer.lab(c));
            if (shadow && x < w / 4 && y < h / 4) e = {0.03, 0.025, 0.02};
            float* p = img.pixel(x, y);
            p[0] = float(e.r), p[1] = float(e.g), p[2] = float(e.b);
        }
    return img;
}

} // namespace

TEST(Replicate, APhotoOfModelSkinReplicatesWithinHalfADeltaE) {
    const Substrate& skin = *findSubstrate("monk-03");
    const Image photo = modelSkinPhoto(skin, 80, 60, false);
    auto r = replicateSkin(photo, referenceDevice(), skin);
    ASSERT_TRUE(r.ok()) << r.error().message;
    std::printf("model skin on monk-03: mean %.3f, std %.3f, max %.3f dE00 over %zu pixels\n", r->stats.mean, r->stats.std, r->stats.max,
                r->stats.pixels);
    EXPECT_EQ(r->stats.pixels, 80u * 60u);
    EXPECT_LT(r->stats.mean, 0.5);
    EXPECT_EQ(r->stats.unreachableShare, 0.0);
    EXPECT_EQ(r->predicted.width, 80);
    // A white-balanced photo of the same skin under a warm light: the reference card brings it back.
    Image warm = photo;
    const Rgb card{0.92, 0.85, 0.70}; // a white card under the warm light
    const Xyz src = linearSrgbToXyz(srgbDecode(card));
    const Xyz srcWhite{src.X / src.Y * 100, 100, src.Z / src.Y * 100};
    for (std::size_t i = 0; i < warm.pixelCount(); ++i) {
        float* p = warm.rgba.data() + 4 * i;
        const Rgb e = srgbEncode(xyzToLinearSrgb(bradfordAdapt(linearSrgbToXyz(srgbDecode(Rgb{p[0], p[1], p[2]})), kD65WhiteSrgb, srcWhite)));
        p[0] = float(std::clamp(e.r, 0.0, 1.0)), p[1] = float(std::clamp(e.g, 0.0, 1.0)), p[2] = float(std::clamp(e.b, 0.0, 1.0));
    }
    ReplicationOptions o;
    o.whiteReference = card;
    auto balanced = replicateSkin(warm, referenceDevice(), skin, o);
    ASSERT_TRUE(balanced.ok());
    double drift = 0;
    for (int i = 0; i < 100; ++i) {
        const float* a = photo.rgba.data() + 4 * std::size_t(i * 47);
        const float* b = balanced->target.rgba.data() + 4 * std::size_t(i * 47);
        drift = std::max(drift, deltaE2000(srgbToLab({a[0], a[1], a[2]}), srgbToLab({b[0], b[1], b[2]})));
    }
    EXPECT_LT(drift, 1.0) << "white balance on the card restores the skin";
    EXPECT_LT(balanced->stats.mean, 1.0);
    EXPECT_FALSE(replicateSkin(photo, referenceDevice(), skin, ReplicationOptions{Rgb{0, 0, 0}}).ok());
}

TEST(Replicate, ShadowsBelowTheGamutsLightnessAreUnreachableAndCountedApart) {
    const Substrate& skin = *findSubstrate("monk-03");
    const Image photo = modelSkinPhoto(skin, 80, 60, true);
    auto r = replicateSkin(photo, referenceDevice(), skin);
    ASSERT_TRUE(r.ok()) << r.error().message;
    std::printf("with a shadow: mean %.2f / %.2f / %.2f overall, %.3f / %.3f / %.3f reachable, %.1f %% unreachable (L*min %.1f)\n",
                r->stats.mean, r->stats.std, r->stats.max, r->stats.meanReachable, r->stats.stdReachable, r->stats.maxReachable,
                100 * r->stats.unreachableShare, r->stats.lightnessMin);
    EXPECT_NEAR(r->stats.unreachableShare, (20.0 * 15.0) / (80.0 * 60.0), 1e-9);
    EXPECT_GT(r->stats.mean, r->stats.meanReachable + 0.5);
    EXPECT_GT(r->stats.max, 5.0);
    EXPECT_LT(r->stats.meanReachable, 0.5);
    std::size_t flagged = 0;
    for (std::uint8_t u : r->unreachable) flagged += u;
    EXPECT_EQ(flagged, 300u);
}
