// Ageing (core/ageing, method §11): the spread and the fading on the ink concentrations, through
// the model on the skin; the details at risk.
#include <skinscreen/ageing/ageing.h>
#include <skinscreen/io/materialio.h>
#include <skinscreen/library/library.h>
#include <skinscreen/preview/previewengine.h>

#include "fishdesign.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace skinscreen;

namespace {

// The preview's table on Monk 05 (baked once for the suite) and the model's colours.
struct Skin {
    std::shared_ptr<PreviewContext> ctx;
    std::unique_ptr<ConcentrationColours> colours;
    Lab lab;
};
const Skin& monk05() {
    static const Skin s = [] {
        Skin k;
        k.ctx = PreviewContext::create(referenceDevice(), *findSubstrate("monk-05"), MappingStrategy::Direct, 17);
        EXPECT_TRUE(bakePreviewLut(*k.ctx, Executor::shared()));
        k.lab = k.ctx->pipeline->substrateLab();
        k.colours = std::make_unique<ConcentrationColours>(Mixer(referenceDevice(), *findSubstrate("monk-05"), Colorimeter()));
        return k;
    }();
    return s;
}

// A transparent design `mmWide` × `mmHigh` at `mmPerPx`, with black vertical bars [x0, x1) mm.
Image bars(double mmWide, double mmHigh, double mmPerPx, const std::vector<std::pair<double, double>>& barsMm) {
    const int w = int(std::lround(mmWide / mmPerPx)), h = int(std::lround(mmHigh / mmPerPx));
    Image img = Image::filled(w, h, 0, 0, 0, 0);
    for (const auto& [a, b] : barsMm)
        for (int y = int(h * 0.2); y < int(h * 0.8); ++y)
            for (int x = int(std::lround(a / mmPerPx)); x < int(std::lround(b / mmPerPx)); ++x) img.pixel(x, y)[3] = 1.f;
    return img;
}

AgeingInput inputOf(const Image& design, double widthMm) {
    auto in = ageingInput(design, monk05().ctx->lut, referenceDevice(), monk05().lab, widthMm);
    EXPECT_TRUE(in) << in.error().message;
    return in ? std::move(in).value() : AgeingInput{};
}

AgedDesign aged(const AgeingInput& in, double years, AgeingSettings s = {}) {
    auto a = ageDesign(in, referenceDevice(), *monk05().colours, years, s);
    EXPECT_TRUE(a) << a.error().message;
    return a ? std::move(a).value() : AgedDesign{};
}

// The second moment (variance, mm²) of ink `i` along x and along y.
std::pair<double, double> spreadMm2(const std::vector<float>& plane, int w, int h, double mmPerPx) {
    double s = 0, sx = 0, sy = 0, sxx = 0, syy = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double v = plane[std::size_t(y) * std::size_t(w) + std::size_t(x)];
            const double X = (x + 0.5) * mmPerPx, Y = (y + 0.5) * mmPerPx;
            s += v, sx += v * X, sy += v * Y, sxx += v * X * X, syy += v * Y * Y;
        }
    const double mx = sx / s, my = sy / s;
    return {sxx / s - mx * mx, syy / s - my * my};
}

int blackInk() {
    const Device& d = referenceDevice();
    for (int i = 0; i < d.inkCount(); ++i)
        if (d.inks[std::size_t(i)].id == "K") return i;
    return d.inkCount() - 1;
}

} // namespace

TEST(Ageing, YearZeroIsTodaysPreview) {
    auto design = skinscreen::testing::fishDesign(320, 200);
    const AgeingInput in = inputOf(*design, 60);
    const AgedDesign a = aged(in, 0);
    PreviewImages today;
    applyPreviewLut(*monk05().ctx, *design, today, Executor::shared());
    double worst = 0;
    for (std::size_t p = 0; p < design->pixelCount(); ++p)
        for (int c = 0; c < 3; ++c) worst = std::max(worst, double(std::abs(a.image.rgba[p * 4 + c] - today.predicted.rgba[p * 4 + c])));
    EXPECT_LT(worst, 0.5 / 255) << "the preview's own colours";
    EXPECT_EQ(a.meanDeltaE00, 0);
    EXPECT_TRUE(a.atRisk.empty());
    for (std::size_t i = 0; i < a.totalBefore.size(); ++i) EXPECT_EQ(a.totalBefore[i], a.totalAfter[i]);
}

TEST(Ageing, WithoutFadingEveryInksTotalIsKeptAndTheSpreadGrowsAsTheRootOfTime) {
    auto design = skinscreen::testing::fishDesign(400, 250); // transparent all round: no ink leaves it
    const AgeingInput in = inputOf(*design, 80);
    AgeingSettings s;
    s.fade = false;
    const AgedDesign a = aged(in, 20, s);
    for (std::size_t i = 0; i < a.totalBefore.size(); ++i) {
        if (a.totalBefore[i] < 1) continue;
        EXPECT_NEAR(a.totalAfter[i] / a.totalBefore[i], 1.0, 0.01) << in.inkIds[i];
    }
    EXPECT_NEAR(s.sigmaMm(10), 0.4, 1e-12);
    EXPECT_NEAR(s.sigmaMm(40), 0.8, 1e-12);
    EXPECT_NEAR(s.sigmaMm(2.5), 0.2, 1e-12);
    // Measured: a dot's ink spreads by σ² (its variance grows by it), four times as much at 20
    // years as at 5.
    const Image dot = bars(20, 20, 0.05, {{9.9, 10.1}});
    const AgeingInput d = inputOf(dot, 20);
    const int k = blackInk();
    const auto before = spreadMm2(d.inks[std::size_t(k)], d.width, d.height, d.pixelMm);
    auto grown = [&](double years) {
        // The spread ageDesign applies to each plane.
        const auto spread = gaussianSpread(d.inks[std::size_t(k)], d.width, d.height, s.sigmaMm(years) / d.pixelMm);
        return spreadMm2(spread, d.width, d.height, d.pixelMm).first - before.first;
    };
    const double at5 = grown(5), at20 = grown(20);
    EXPECT_NEAR(at5, s.sigmaMm(5) * s.sigmaMm(5), 0.02 * at5);
    EXPECT_NEAR(at20 / at5, 4.0, 0.08);
}

TEST(Ageing, FadingLowersEveryInkAndMovesTheColourFurtherEachYear) {
    auto design = skinscreen::testing::fishDesign(320, 200);
    const AgeingInput in = inputOf(*design, 60);
    AgeingSettings s;
    s.spread = false;
    double lastDe = 0;
    std::vector<double> last = aged(in, 0, s).totalAfter;
    for (double years : {2.0, 5.0, 10.0, 20.0}) {
        const AgedDesign a = aged(in, years, s);
        for (std::size_t i = 0; i < last.size(); ++i)
            if (last[i] > 1) EXPECT_LT(a.totalAfter[i], last[i]) << in.inkIds[i] << " at " << years;
        EXPECT_GT(a.meanDeltaE00, lastDe) << years;
        last = a.totalAfter;
        lastDe = a.meanDeltaE00;
    }
    EXPECT_GT(lastDe, 2.0) << "twenty years show";
    // The sun fades faster; yellow before black, by the defaults.
    AgeingSettings high = s, none = s;
    high.sun = SunExposure::High;
    none.sun = SunExposure::None;
    EXPECT_GT(aged(in, 10, high).meanDeltaE00, aged(in, 10, none).meanDeltaE00);
    const Device& dev = referenceDevice();
    int y = -1;
    for (int i = 0; i < dev.inkCount(); ++i)
        if (dev.inks[std::size_t(i)].id == "Y") y = i;
    ASSERT_GE(y, 0);
    EXPECT_LT(defaultHalfLifeYears(dev, y), defaultHalfLifeYears(dev, blackInk()));
    // A half-life given per ink wins over the default.
    AgeingSettings given = s;
    given.halfLifeYears = {{"Y", 1000.0}};
    EXPECT_NEAR(given.remaining(dev, y, 10), std::exp2(-10 * 1.5 / 1000.0), 1e-12);
}

TEST(Ageing, AThinLineLosesItsContrastByYearTenAndIsFlaggedWideLinesAndGapsAreNot) {
    // 0.05 mm a pixel: a 0.3 mm line at 5 mm, a 2 mm line at 15 mm, and two 2 mm lines 5 mm
    // apart (a 3 mm gap) at 30 and 35 mm.
    const Image design = bars(50, 15, 0.05, {{5, 5.3}, {15, 17}, {30, 32}, {35, 37}});
    const AgeingInput in = inputOf(design, 50);
    const AgedDesign a = aged(in, 10);
    ASSERT_FALSE(a.atRisk.empty());
    const DetailAtRisk* thin = nullptr;
    for (const DetailAtRisk& d : a.atRisk) {
        const double xMm = (d.x + d.width / 2.0) * in.pixelMm;
        EXPECT_LT(xMm, 10) << "only the thin line is at risk, not one at " << xMm << " mm (" << d.widthMm << " mm wide)";
        if (xMm < 10) thin = &d;
    }
    ASSERT_NE(thin, nullptr);
    EXPECT_EQ(thin->kind, DetailAtRisk::Kind::Line);
    EXPECT_EQ(thin->ink, "K");
    EXPECT_NEAR(thin->widthMm, 0.3, 0.1);
    EXPECT_LT(thin->contrastAged, 0.5 * thin->contrastToday);
    // The wide line keeps far more: its middle is as dark as today, the thin line's is not.
    const int k = blackInk();
    auto peak = [&](double x0, double x1, const std::vector<float>& plane) {
        float best = 0;
        const int y = in.height / 2;
        for (int x = int(x0 / in.pixelMm); x < int(x1 / in.pixelMm); ++x) best = std::max(best, plane[std::size_t(y) * std::size_t(in.width) + std::size_t(x)]);
        return best;
    };
    const auto spread = gaussianSpread(in.inks[std::size_t(k)], in.width, in.height, a.sigmaMm / in.pixelMm);
    const double thinKept = peak(4, 6.3, spread) / peak(4, 6.3, in.inks[std::size_t(k)]);
    const double wideKept = peak(14, 18, spread) / peak(14, 18, in.inks[std::size_t(k)]);
    EXPECT_LT(thinKept, 0.45);
    EXPECT_GT(wideKept, 0.95);
    // At year 1 the thin line is not at risk yet (σ 0.13 mm).
    EXPECT_TRUE(aged(in, 1).atRisk.empty());
}

TEST(Ageing, TheSpreadIsTheSameInMillimetresWhateverThePixelSizeAndInEveryDirection) {
    AgeingSettings s;
    s.fade = false;
    const int k = blackInk();
    std::vector<double> variances;
    for (double mmPerPx : {0.05, 0.1}) {
        const Image dot = bars(20, 20, mmPerPx, {{9.5, 10.5}});
        const AgeingInput in = inputOf(dot, 20);
        const auto before = spreadMm2(in.inks[std::size_t(k)], in.width, in.height, in.pixelMm);
        const auto after = spreadMm2(gaussianSpread(in.inks[std::size_t(k)], in.width, in.height, s.sigmaMm(15) / in.pixelMm), in.width, in.height, in.pixelMm);
        const double gx = after.first - before.first, gy = after.second - before.second;
        EXPECT_NEAR(gx, gy, 0.02 * gx) << "isotropic at " << mmPerPx << " mm a pixel";
        variances.push_back(gx);
    }
    EXPECT_NEAR(variances[0], variances[1], 0.03 * variances[0]);
    EXPECT_NEAR(variances[0], s.sigmaMm(15) * s.sigmaMm(15), 0.03 * variances[0]);
}

TEST(Ageing, BadInputIsRefusedWithAReason) {
    auto design = skinscreen::testing::fishDesign(64, 40);
    EXPECT_FALSE(ageingInput(*design, monk05().ctx->lut, referenceDevice(), monk05().lab, 0));
    EXPECT_FALSE(ageingInput(Image{}, monk05().ctx->lut, referenceDevice(), monk05().lab, 10));
    const AgeingInput in = inputOf(*design, 30);
    auto bad = ageDesign(in, referenceDevice(), *monk05().colours, -1, {});
    ASSERT_FALSE(bad);
    EXPECT_NE(bad.error().message.find("from 0 to 100"), std::string::npos);
    EXPECT_FALSE(ageDesign(in, referenceDevice(), *monk05().colours, std::nan(""), {}));
    AgeingSettings huge;
    huge.sigma10Mm = 50;
    EXPECT_FALSE(ageDesign(in, referenceDevice(), *monk05().colours, 10, huge));
    RunControl run;
    run.cancel();
    auto cancelled = ageDesign(in, referenceDevice(), *monk05().colours, 10, {}, {}, Executor::shared(), run);
    ASSERT_FALSE(cancelled);
    EXPECT_EQ(cancelled.error().code, ErrorCode::Cancelled);
}

TEST(Ageing, AnInksHalfLifeComesFromTheDeviceFile) {
    Device d = referenceDevice();
    d.inks[0].halfLifeYears = 7.5;
    auto back = parseDeviceJson(deviceToJson(d), "d.json");
    ASSERT_TRUE(back) << back.error().message;
    EXPECT_EQ(back->inks[0].halfLifeYears, 7.5);
    EXPECT_EQ(back->inks[1].halfLifeYears, 0);
    EXPECT_EQ(AgeingSettings{}.halfLife(*back, 0), 7.5);
    std::string text = deviceToJson(d);
    text.replace(text.find("\"half_life_years\": 7.5"), 22, "\"half_life_years\": -3");
    auto refused = parseDeviceJson(text, "d.json");
    ASSERT_FALSE(refused);
    EXPECT_NE(refused.error().message.find("half_life_years"), std::string::npos);
}

TEST(Ageing, TheSpreadAndFadeOfAnOldTattooAreFittedFromItsPhoto) {
    // The "photo": the fish aged 12 years with σ₁₀ 0.6 mm and twice the fading, under a light
    // 4 L* dimmer and a little warm (which the fit must not take for ageing).
    auto design = skinscreen::testing::fishDesign(240, 150);
    const AgeingInput in = inputOf(*design, 40);
    AgeingSettings truth;
    truth.sigma10Mm = 0.6;
    truth.fadeScale = 2.0;
    Image photo = aged(in, 12, truth).image;
    for (std::size_t p = 0; p < photo.pixelCount(); ++p) {
        Lab l = srgbToLab(Rgb{photo.rgba[p * 4], photo.rgba[p * 4 + 1], photo.rgba[p * 4 + 2]});
        const Rgb c = clampUnit(labToSrgb(Lab{l.L - 4, l.a + 1.5, l.b + 2}));
        photo.rgba[p * 4] = float(c.r), photo.rgba[p * 4 + 1] = float(c.g), photo.rgba[p * 4 + 2] = float(c.b);
    }
    auto fit = fitAgeing(in, referenceDevice(), *monk05().colours, photo, 12, AgeingSettings{});
    ASSERT_TRUE(fit) << fit.error().message;
    EXPECT_NEAR(fit->sigma10Mm, 0.6, 0.06);
    EXPECT_NEAR(fit->fadeScale, 2.0, 0.35);
    EXPECT_LT(fit->meanDeltaE00, 1.0);
    EXPECT_GT(fit->meanDeltaE00Defaults, fit->meanDeltaE00 + 1.0) << "the defaults fit it worse";
    // Bad input: another grid, no age.
    EXPECT_FALSE(fitAgeing(in, referenceDevice(), *monk05().colours, Image::filled(10, 10, 0, 0, 0, 1), 12, {}));
    EXPECT_FALSE(fitAgeing(in, referenceDevice(), *monk05().colours, photo, 0, {}));
}

TEST(Ageing, TheSkinIsLeftAsItIsUnlessAnotherIsAskedFor) {
    // The same ink on a darker skin at that age (a tan): the bare skin is that skin's, the ink
    // is coloured on it; without it the bare skin stays today's.
    auto design = skinscreen::testing::fishDesign(160, 100);
    const AgeingInput in = inputOf(*design, 30);
    const Substrate* tan = findSubstrate("monk-07");
    ASSERT_NE(tan, nullptr);
    const Mixer tanned(referenceDevice(), *tan, Colorimeter());
    const ConcentrationColours then(tanned);
    AgeingSettings s;
    s.agedSkinId = "monk-07";
    auto a = ageDesign(in, referenceDevice(), *monk05().colours, 5, s, {}, Executor::shared(), {}, &then);
    ASSERT_TRUE(a) << a.error().message;
    const float* corner = a->image.pixel(0, 0); // bare skin, far from the ink
    EXPECT_LT(deltaE2000(srgbToLab(Rgb{corner[0], corner[1], corner[2]}), tanned.substrateLab()), 1.0);
    const AgedDesign same = aged(in, 5);
    const float* c2 = same.image.pixel(0, 0);
    EXPECT_LT(deltaE2000(srgbToLab(Rgb{c2[0], c2[1], c2[2]}), monk05().lab), 0.5);
    // At year 0 with another skin the tattoo is today's ink on that skin, not today's preview.
    auto zero = ageDesign(in, referenceDevice(), *monk05().colours, 0, s, {}, Executor::shared(), {}, &then);
    ASSERT_TRUE(zero);
    EXPECT_GT(zero->meanDeltaE00, 2.0);
}
