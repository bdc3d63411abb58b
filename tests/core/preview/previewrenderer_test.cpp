#include <skinscreen/library/library.h>
#include <skinscreen/preview/previewrenderer.h>

#include <gtest/gtest.h>

using namespace skinscreen;

TEST(PreviewRenderer, TransparentShowsSkinAndInkIsPredicted) {
    const Device& d = referenceDevice();
    const Substrate& skin = *findSubstrate("monk-05");
    const Mixer mixer(d, skin, Colorimeter());
    const Separator sep(mixer, d);
    const PreviewRenderer renderer(sep);

    Image design = Image::filled(8, 4, 0.1f, 0.1f, 0.1f, 1.f); // near-black ink
    for (int x = 0; x < 4; ++x)
        design.pixel(x, 0)[3] = 0.f; // transparent
    PreviewStats stats;
    auto out = renderer.render(design, &stats);
    ASSERT_TRUE(out.ok());
    const float* bare = out->pixel(0, 0);
    const Rgb expectBare = clampUnit(labToSrgb(mixer.substrateLab()));
    EXPECT_NEAR(bare[0], expectBare.r, 1e-6);
    EXPECT_NEAR(bare[2], expectBare.b, 1e-6);
    const float* ink = out->pixel(5, 2);
    const Lab predicted = srgbToLab({ink[0], ink[1], ink[2]});
    const Lab expected = sep.separate(srgbToLab({0.1, 0.1, 0.1})).predicted;
    EXPECT_LT(deltaE2000(predicted, expected), 0.5); // 8-bit-free float output, clipped only
    EXPECT_EQ(stats.pixels, 28u);
    EXPECT_EQ(stats.solves, 1u);
    EXPECT_GT(stats.meanDeltaE00(), 0.0);
    EXPECT_NEAR(stats.stdDeltaE00(), 0.0, 1e-6);
}

TEST(PreviewRenderer, CancelStopsEarly) {
    const Device& d = referenceDevice();
    const Mixer mixer(d, d.base, Colorimeter());
    const Separator sep(mixer, d);
    const PreviewRenderer renderer(sep);
    std::atomic<bool> cancel{true};
    auto out = renderer.render(Image::filled(4, 4, 1, 0, 0), nullptr, &cancel);
    ASSERT_FALSE(out.ok());
    EXPECT_EQ(out.error().code, ErrorCode::Cancelled);
}
