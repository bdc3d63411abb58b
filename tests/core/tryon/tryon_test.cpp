// The try-on (core/tryon): the design's placement on the photo, the shaded prediction, the pixels
// it must not touch, the bend round a limb and the size from a ruler.
#include <skinscreen/library/library.h>
#include <skinscreen/preview/previewengine.h>
#include <skinscreen/recolour/recolour.h>
#include <skinscreen/tryon/tryon.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

using namespace skinscreen;

namespace {

// Heckbert's closed-form map of the unit square onto a quad (Fundamentals of Texture Mapping,
// 1989, §2.2.3): an independent check of the DLT the try-on solves.
PhotoPoint heckbert(const std::array<PhotoPoint, 4>& q, double s, double t) {
    const double x0 = q[0].x, y0 = q[0].y, x1 = q[1].x, y1 = q[1].y, x2 = q[2].x, y2 = q[2].y, x3 = q[3].x, y3 = q[3].y;
    const double sx = x0 - x1 + x2 - x3, sy = y0 - y1 + y2 - y3;
    const double dx1 = x1 - x2, dx2 = x3 - x2, dy1 = y1 - y2, dy2 = y3 - y2;
    const double den = dx1 * dy2 - dx2 * dy1;
    const double g = (sx * dy2 - dx2 * sy) / den, h = (dx1 * sy - sx * dy1) / den;
    const double a = x1 - x0 + g * x1, b = x3 - x0 + h * x3, c = x0;
    const double d = y1 - y0 + g * y1, e = y3 - y0 + h * y3, f = y0;
    const double w = g * s + h * t + 1;
    return {(a * s + b * t + c) / w, (d * s + e * t + f) / w};
}

const std::array<PhotoPoint, 4> kQuad{{{140.3, 80.6}, {470.1, 120.2}, {430.7, 330.4}, {110.2, 290.9}}};

Lab skinLab(const char* id) {
    const Substrate* s = findSubstrate(id);
    EXPECT_NE(s, nullptr);
    return Mixer(referenceDevice(), *s, Colorimeter()).substrateLab();
}

// A photo of a skin of colour `skin` under a lighting gradient: linear light scaled by 0.55 at
// the left to 1.25 at the right (the right side a little over-lit), 600 × 400.
Image litPhoto(const Lab& skin) {
    const Rgb lin = srgbDecode(clampUnit(labToSrgb(skin)));
    Image img = Image::filled(600, 400, 0, 0, 0, 1);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const double g = 0.55 + 0.7 * (x + 0.5) / img.width;
            float* p = img.pixel(x, y);
            p[0] = float(srgbEncode(std::min(1.0, lin.r * g)));
            p[1] = float(srgbEncode(std::min(1.0, lin.g * g)));
            p[2] = float(srgbEncode(std::min(1.0, lin.b * g)));
        }
    return img;
}
double lightAt(double x) { return 0.55 + 0.7 * x / 600.0; }

// A design of flat colour blocks inside a transparent margin, with a soft (half-alpha) rim.
Image blocks() {
    Image img = Image::filled(160, 100, 0, 0, 0, 0);
    const Rgb colours[4] = {{0.05, 0.05, 0.06}, {0.0, 0.62, 0.85}, {0.98, 0.82, 0.05}, {0.80, 0.10, 0.15}};
    for (int y = 10; y < 90; ++y)
        for (int x = 10; x < 150; ++x) {
            const Rgb& c = colours[(x - 10) / 35];
            float* p = img.pixel(x, y);
            p[0] = float(c.r), p[1] = float(c.g), p[2] = float(c.b);
            p[3] = (x == 10 || x == 149 || y == 10 || y == 89) ? 0.5f : 1.f;
        }
    return img;
}

} // namespace

TEST(TryOn, TheHomographyPutsTheCornersAndEveryPointWhereTheClosedFormSays) {
    auto H = Homography::fromRectangle(300, 200, kQuad);
    ASSERT_TRUE(H) << H.error().message;
    const double uv[4][2] = {{0, 0}, {300, 0}, {300, 200}, {0, 200}};
    for (int i = 0; i < 4; ++i) {
        const PhotoPoint p = H->map(uv[i][0], uv[i][1]);
        EXPECT_NEAR(p.x, kQuad[std::size_t(i)].x, 1e-9);
        EXPECT_NEAR(p.y, kQuad[std::size_t(i)].y, 1e-9);
    }
    const Homography inv = H->inverse();
    for (double s : {0.1, 0.37, 0.5, 0.93})
        for (double t : {0.05, 0.5, 0.71}) {
            const PhotoPoint want = heckbert(kQuad, s, t);
            const PhotoPoint got = H->map(300 * s, 200 * t);
            EXPECT_NEAR(got.x, want.x, 1e-6);
            EXPECT_NEAR(got.y, want.y, 1e-6);
            const PhotoPoint back = inv.map(got.x, got.y);
            EXPECT_NEAR(back.x, 300 * s, 1e-6);
            EXPECT_NEAR(back.y, 200 * t, 1e-6);
        }
}

TEST(TryOn, AQuadThatCrossesFoldsOrIsNotANumberIsRefused) {
    std::array<PhotoPoint, 4> crossed = kQuad;
    std::swap(crossed[1], crossed[2]); // a bow tie
    EXPECT_FALSE(Homography::fromRectangle(300, 200, crossed));
    std::array<PhotoPoint, 4> line{{{0, 0}, {10, 0}, {20, 0}, {30, 0}}};
    EXPECT_FALSE(Homography::fromRectangle(300, 200, line));
    std::array<PhotoPoint, 4> nan = kQuad;
    nan[2].x = std::nan("");
    auto bad = Homography::fromRectangle(300, 200, nan);
    ASSERT_FALSE(bad);
    EXPECT_NE(bad.error().message.find("not a number"), std::string::npos);
    // The renderer says so too, and the photo is not touched.
    const Image photo = Image::filled(50, 50, 0.5f, 0.4f, 0.3f, 1.f);
    auto layer = TryOnLayer::asDrawn(Image::filled(10, 10, 0, 0, 0, 1), skinLab("monk-05"));
    ASSERT_TRUE(layer);
    TryOnPlacement p;
    p.corners = crossed;
    EXPECT_FALSE(renderTryOn(photo, *layer, p));
}

TEST(TryOn, TattooedPixelsAreTheShadedPredictionAndEveryOtherPixelIsThePhotosBitForBit) {
    const Lab skin = skinLab("monk-05");
    const Image photo = litPhoto(skin);
    auto design = std::make_shared<const Image>(blocks());
    auto ctx = PreviewContext::create(referenceDevice(), *findSubstrate("monk-05"), MappingStrategy::Direct, 17);
    const PreviewResult pred = computePreview(*ctx, design);
    const Lab bare = ctx->pipeline->substrateLab();
    auto layer = TryOnLayer::fromPrediction(*design, pred.images.predicted, bare);
    ASSERT_TRUE(layer) << layer.error().message;
    // Axis-aligned at 3 photo pixels a design pixel: photo pixel centre (x + 0.5) is design
    // position (x + 0.5 − 60) / 3.
    const TryOnPlacement placement = TryOnPlacement::upright(160, 100, {60 + 240, 50 + 150}, 3.0);
    auto tried = renderTryOn(photo, *layer, placement);
    ASSERT_TRUE(tried) << tried.error().message;
    const Image& out = tried->image;
    ASSERT_EQ(out.width, photo.width);
    std::size_t untouchedChecked = 0, compared = 0, tattooed = 0;
    double sumDe = 0, maxDe = 0;
    for (int y = 0; y < photo.height; ++y)
        for (int x = 0; x < photo.width; ++x) {
            const double u = (x + 0.5 - 60) / 3.0, v = (y + 0.5 - 50) / 3.0;
            const bool inDesign = u >= 0 && u <= 160 && v >= 0 && v <= 100;
            const bool bareMargin = inDesign && (u < 9 || u > 151 || v < 9 || v > 91); // alpha 0 all round the sample
            if (!inDesign || bareMargin) {
                EXPECT_EQ(std::memcmp(out.pixel(x, y), photo.pixel(x, y), 4 * sizeof(float)), 0) << x << "," << y;
                ++untouchedChecked;
                continue;
            }
            // Inside a block, away from its edges: the design pixel's prediction times the light.
            const int du = int(u), dv = int(v);
            if (du < 12 || du > 147 || dv < 12 || dv > 87 || std::abs(std::fmod(u - 10, 35.0) - 17.5) > 16) continue;
            const float* pr = pred.images.predicted.pixel(du, dv);
            const Rgb lin = srgbDecode(Rgb{pr[0], pr[1], pr[2]});
            const double g = lightAt(x + 0.5);
            const Rgb want = srgbEncode(Rgb{std::min(1.0, lin.r * g), std::min(1.0, lin.g * g), std::min(1.0, lin.b * g)});
            const float* o = out.pixel(x, y);
            const double de = deltaE2000(srgbToLab(want), srgbToLab(Rgb{o[0], o[1], o[2]}));
            sumDe += de, maxDe = std::max(maxDe, de), ++compared;
        }
    for (int y = 0; y < photo.height; ++y)
        for (int x = 0; x < photo.width; ++x)
            tattooed += std::memcmp(out.pixel(x, y), photo.pixel(x, y), 4 * sizeof(float)) != 0;
    EXPECT_GT(compared, 80000u);
    EXPECT_GT(untouchedChecked, 100000u);
    EXPECT_LT(sumDe / double(compared), 1.0) << "mean ΔE00 of the tattooed pixels to the shaded prediction";
    EXPECT_LT(maxDe, 2.0);
    // Every pixel that changed is counted as tattooed (the count may include pixels whose ink
    // left them as they were).
    EXPECT_LE(tattooed, tried->tattooedPixels);
    EXPECT_GT(tattooed, std::size_t(0.9 * 141 * 81 * 9));
    // The light carries through the tattoo: the same block is darker on the dim side.
    const float* dim = out.pixel(60 + 3 * 20, 200);
    const float* lit = out.pixel(60 + 3 * 40, 200);
    EXPECT_LT(dim[1] + dim[2], lit[1] + lit[2]);
}

TEST(TryOn, APerspectiveQuadPutsAFeatureWhereTheHomographyOfItsCornersSays) {
    // A 5 × 5 black dot at design (212.5, 57.5) in a transparent 300 × 200 design, as drawn on a
    // white photo.
    Image design = Image::filled(300, 200, 0, 0, 0, 0);
    for (int y = 55; y < 60; ++y)
        for (int x = 210; x < 215; ++x) design.pixel(x, y)[3] = 1.f;
    const Image photo = Image::filled(600, 420, 1.f, 1.f, 1.f, 1.f);
    auto layer = TryOnLayer::asDrawn(design, Lab{100, 0, 0});
    ASSERT_TRUE(layer);
    TryOnPlacement placement;
    placement.corners = kQuad;
    auto tried = renderTryOn(photo, *layer, placement);
    ASSERT_TRUE(tried);
    double sx = 0, sy = 0, sw = 0;
    for (int y = 0; y < photo.height; ++y)
        for (int x = 0; x < photo.width; ++x) {
            const double ink = 1.0 - tried->image.pixel(x, y)[0]; // how dark
            if (ink > 0.02) sx += ink * (x + 0.5), sy += ink * (y + 0.5), sw += ink;
        }
    ASSERT_GT(sw, 0);
    const PhotoPoint want = heckbert(kQuad, 212.5 / 300, 57.5 / 200);
    EXPECT_NEAR(sx / sw, want.x, 1.0);
    EXPECT_NEAR(sy / sw, want.y, 1.0);
    // And where the placement says a design point goes.
    const auto at = tryOnDesignToPhoto(placement, 300, 200, 212.5, 57.5);
    ASSERT_TRUE(at);
    EXPECT_NEAR(at->x, want.x, 1e-6);
    EXPECT_NEAR(at->y, want.y, 1e-6);
}

TEST(TryOn, ABendForeshortensTheSidesAndTheRulerGivesTheArcsWidth) {
    // A 100 mm wide design on a 40 mm forearm seen face on: 100 mm of arc is 1.25 rad each side.
    TryOnPlacement p = TryOnPlacement::upright(200, 100, {300, 200}, 2.0); // 400 photo px wide
    p.widthMm = 100;
    p.bend.radiusMm = 40;
    const double theta = 100.0 / (2 * 40);
    // Corners and centre stay; a point a quarter in from the left is where the arc puts it.
    for (const auto& [u, v] : {std::pair{0.0, 0.0}, std::pair{200.0, 100.0}, std::pair{100.0, 50.0}}) {
        const auto at = tryOnDesignToPhoto(p, 200, 100, u, v);
        ASSERT_TRUE(at);
        EXPECT_NEAR(at->x, 100 + 2 * u, 1e-9);
    }
    const auto q = tryOnDesignToPhoto(p, 200, 100, 50, 50);
    ASSERT_TRUE(q);
    const double phi = (50.0 - 100.0) / (200.0 / (2 * theta)); // (u − W/2) / R, R in design px
    EXPECT_NEAR(q->x, 300 + 200 * std::sin(phi) / std::sin(theta), 1e-9);
    EXPECT_LT(q->x, 100 + 2 * 50.0) << "the middle is seen face on, the sides foreshortened: a point a quarter in lies nearer the edge";
    // A ruler of 10 mm per 40 px: the photo shows a 100 mm chord; round a 40 mm radius that is
    // the arc 2R·asin(chord / 2R).
    p.ruler = PhotoRuler{{10, 10}, {50, 10}, 10};
    p.bend.radiusMm = 60;
    EXPECT_NEAR(p.designWidthMm(), 2 * 60 * std::asin(100.0 / 120), 1e-9);
    EXPECT_GT(p.designWidthMm(), 100);
    p.bend.radiusMm = 40; // a 100 mm chord cannot lie on a limb 80 mm across
    EXPECT_EQ(p.designWidthMm(), 0);
    p.bend.radiusMm = 0;
    EXPECT_NEAR(p.designWidthMm(), 100, 1e-9);
    // Wrapping more than half way round is refused, with the radius named.
    p.ruler.reset();
    p.bend.radiusMm = 20;
    auto layer = TryOnLayer::asDrawn(Image::filled(200, 100, 0, 0, 0, 1), Lab{60, 10, 20});
    ASSERT_TRUE(layer);
    auto r = renderTryOn(Image::filled(600, 400, 0.5f, 0.4f, 0.3f, 1.f), *layer, p);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("20 mm"), std::string::npos) << r.error().message;
    p.widthMm = 0;
    p.bend.radiusMm = 40;
    r = renderTryOn(Image::filled(600, 400, 0.5f, 0.4f, 0.3f, 1.f), *layer, p);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("ruler"), std::string::npos);
}

TEST(TryOn, PlacementsMoveTurnAndScaleAboutTheirCentre) {
    const TryOnPlacement p = TryOnPlacement::upright(100, 50, {200, 100}, 1.0);
    EXPECT_NEAR(p.corners[0].x, 150, 1e-12);
    EXPECT_NEAR(p.corners[2].y, 125, 1e-12);
    const TryOnPlacement r = p.rotated(90);
    EXPECT_NEAR(r.corners[0].x, 225, 1e-9); // top-left turns clockwise to the top-right
    EXPECT_NEAR(r.corners[0].y, 50, 1e-9);
    const TryOnPlacement s = p.scaled(2).moved(10, -5);
    EXPECT_NEAR(s.corners[1].x, 310, 1e-9);
    EXPECT_NEAR(s.corners[1].y, 45, 1e-9);
    EXPECT_NEAR(s.centre().x, 210, 1e-9);
}

TEST(TryOn, ACancelledTryOnSaysSoAndAShrunkLayerLooksTheSame) {
    const Lab skin = skinLab("monk-08");
    const Image photo = litPhoto(skin);
    auto layer = TryOnLayer::asDrawn(blocks(), skin);
    ASSERT_TRUE(layer);
    const TryOnPlacement placement = TryOnPlacement::upright(160, 100, {300, 200}, 3.0);
    RunControl run;
    run.cancel();
    auto cancelled = renderTryOn(photo, *layer, placement, Executor::shared(), run);
    ASSERT_FALSE(cancelled);
    EXPECT_EQ(cancelled.error().code, ErrorCode::Cancelled);
    // A layer at half its size, placed by the same corners, gives nearly the same photo.
    auto full = renderTryOn(photo, *layer, placement);
    auto half = renderTryOn(photo, layer->shrunk(80), placement);
    ASSERT_TRUE(full && half);
    double sum = 0;
    std::size_t n = 0;
    for (int y = 60; y < 340; y += 3)
        for (int x = 70; x < 530; x += 3) {
            const float* a = full->image.pixel(x, y);
            const float* b = half->image.pixel(x, y);
            sum += deltaE2000(srgbToLab(Rgb{a[0], a[1], a[2]}), srgbToLab(Rgb{b[0], b[1], b[2]}));
            ++n;
        }
    EXPECT_LT(sum / double(n), 1.5);
}

TEST(ColourName, NamesTheHuesAnArtistWouldSay) {
    auto name = [](double r, double g, double b) { return colourName(srgbToLab(Rgb{r, g, b})).english(); };
    EXPECT_EQ(name(1.0, 0.85, 0.0), "yellow");
    EXPECT_EQ(name(0.02, 0.02, 0.02), "black");
    EXPECT_EQ(name(0.1, 0.2, 0.9), "blue");
    EXPECT_EQ(name(0.85, 0.1, 0.1), "red");
    EXPECT_EQ(name(0.1, 0.7, 0.2), "green");
    EXPECT_EQ(name(0.5, 0.5, 0.5), "grey");
    EXPECT_EQ(name(1.0, 1.0, 1.0), "white");
    EXPECT_EQ(name(0.45, 0.25, 0.1), "brown");
    EXPECT_EQ(name(0.0, 0.0, 1.0), "blue");
    EXPECT_EQ(name(1.0, 0.0, 1.0), "magenta");
    EXPECT_EQ(name(0.0, 0.8, 0.8), "turquoise");
    EXPECT_EQ(name(1.0, 0.55, 0.0), "orange");
}
