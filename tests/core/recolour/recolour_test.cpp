// Click-to-recolour (method §9 Eq. 9, §10): Ou–Luo harmony, key colours and triads, problem hues
// and the harmony optimiser, on a fish like the paper's (black outline, cyan body, yellow belly).
#include <skinscreen/library/library.h>
#include <skinscreen/lut/separationlut.h>
#include <skinscreen/recolour/harmony.h>
#include <skinscreen/recolour/palette.h>
#include <skinscreen/recolour/recolour.h>

#include <gtest/gtest.h>

#include <fishdesign.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <string>
#include <map>
#include <memory>

using namespace skinscreen;

namespace {

std::shared_ptr<const Image> fishDesign(int w = 240, int h = 150) { return skinscreen::testing::fishDesign(w, h); }

struct SkinPreview {
    std::unique_ptr<PreviewPipeline> pipe;
    SeparationLut lut;
    Lab skin;
};

SkinPreview preview(const std::string& skin, const Image* design = nullptr, MappingStrategy st = MappingStrategy::Adapted) {
    SkinPreview s;
    s.pipe = std::make_unique<PreviewPipeline>(referenceDevice(), *findSubstrate(skin), st);
    LutFocus focus;
    if (design) focus = LutFocus::ofImage(*design, 33);
    auto lut = bakeLut(*s.pipe, 33, nullptr, design ? &focus : nullptr);
    EXPECT_TRUE(lut.ok());
    s.lut = std::move(*lut);
    s.skin = s.pipe->substrateLab();
    return s;
}

int keyNear(const DesignPalette& p, const Rgb& c) {
    int best = -1;
    double d = 1e9;
    for (std::size_t k = 0; k < p.keys().size(); ++k)
        if (const double e = deltaE2000(p.keys()[k].lab, srgbToLab(c)); e < d) d = e, best = int(k);
    return d < 3 ? best : -1;
}

} // namespace

TEST(Harmony, OuLuoCheckValuesAndSymmetry) {
    EXPECT_NEAR(ouLuoHarmony({0, 0, 0}, {100, 0, 0}), 0.546, 0.002);
    EXPECT_NEAR(ouLuoHarmony({50, 60, 40}, {50, -50, 40}), -0.936, 0.002);
    EXPECT_NEAR(ouLuoHarmony({60, 20, 20}, {60, 20, 20}), 0.023, 0.002);
    for (const auto& [a, b] : std::vector<std::pair<Lab, Lab>>{{{30, 10, -40}, {80, -5, 60}}, {{50, 60, 40}, {50, -50, 40}},
                                                                {{90, 0, 5}, {20, 40, 10}}})
        EXPECT_NEAR(ouLuoHarmony(a, b), ouLuoHarmony(b, a), 1e-12);
}

TEST(Recolour, KeyColoursOfTheFishAreWhatAnArtistWouldName) {
    const auto fish = fishDesign();
    auto p = DesignPalette::fit(fish);
    ASSERT_TRUE(p.ok()) << p.error().message;
    ASSERT_EQ(p->keys().size(), 4u) << "black, cyan, yellow, white; the anti-aliasing blends are no keys";
    for (const Rgb& c : {Rgb{0, 168 / 255.0, 224 / 255.0}, Rgb{1, 213 / 255.0, 0}, Rgb{17 / 255.0, 17 / 255.0, 17 / 255.0}, Rgb{1, 1, 1}}) {
        const int k = keyNear(*p, c);
        ASSERT_GE(k, 0) << hexColour(c) << " is a key";
        EXPECT_LT(deltaE2000(p->keys()[std::size_t(k)].lab, srgbToLab(c)), 0.5) << "the colour as drawn, not a blend's mean";
    }
    double share = 0;
    for (const KeyColour& k : p->keys()) share += k.share;
    EXPECT_NEAR(share, 1.0, 1e-9);
    EXPECT_GT(p->keys()[0].share, p->keys()[1].share) << "ordered by share";
    // Given a number of keys.
    PaletteOptions two;
    two.keys = 2;
    auto p2 = DesignPalette::fit(fish, two);
    ASSERT_TRUE(p2.ok());
    EXPECT_EQ(p2->keys().size(), 2u);
    // The triad fit, as Color Sails reports it.
    EXPECT_LT(p->shareOver10(), 0.01);
    EXPECT_GE(p->triads().size(), 2u);
    EXPECT_LE(p->triads().size(), 2u);
    // Each pixel's key: a pixel in the middle of the belly is yellow, one outside transparent.
    const int yellow = keyNear(*p, {1, 213 / 255.0, 0});
    EXPECT_EQ(p->keyAt(int(240 * 0.45), int(150 * 0.5 + 150 * 0.36 * 0.6)), yellow);
    EXPECT_EQ(p->keyAt(1, 1), -1);
}

TEST(Recolour, AnUneditedTriadReproducesTheDesignExactlyAndEditsMoveOnlyTheirPixels) {
    const auto fish = fishDesign();
    auto p = DesignPalette::fit(fish);
    ASSERT_TRUE(p.ok());
    const Image same = p->render(p->originalColours());
    ASSERT_EQ(same.rgba.size(), fish->rgba.size());
    EXPECT_EQ(std::memcmp(same.rgba.data(), fish->rgba.data(), same.rgba.size() * sizeof(float)), 0) << "bit for bit";
    // Move the yellow vertex by (−0.3, +0.2, +0.25) in encoded sRGB.
    const int yellow = keyNear(*p, {1, 213 / 255.0, 0});
    ASSERT_GE(yellow, 0);
    std::vector<Rgb> edited = p->originalColours();
    const Rgb move{-0.3, 0.1, 0.25};
    edited[std::size_t(yellow)] = {edited[std::size_t(yellow)].r + move.r, edited[std::size_t(yellow)].g + move.g,
                                   edited[std::size_t(yellow)].b + move.b};
    const Image out = p->render(edited);
    int changed = 0, dependent = 0, yellowPixels = 0, followed = 0;
    double maxJump = 0;
    for (int y = 0; y < fish->height; ++y)
        for (int x = 0; x < fish->width; ++x) {
            const float* a = fish->pixel(x, y);
            const float* b = out.pixel(x, y);
            const bool moved = std::memcmp(a, b, 4 * sizeof(float)) != 0;
            const bool dep = p->dependsOn(x, y, yellow);
            changed += moved;
            dependent += dep;
            if (!dep) EXPECT_FALSE(moved) << "pixel " << x << "," << y << " does not depend on the yellow vertex";
            EXPECT_EQ(a[3], b[3]) << "alpha is kept";
            for (int c = 0; c < 3; ++c) maxJump = std::max(maxJump, double(std::abs(b[c] - a[c])));
            if (p->keyAt(x, y) == yellow && a[3] == 1.f) {
                ++yellowPixels;
                followed += std::abs(b[0] - float(edited[std::size_t(yellow)].r)) < 1e-5 &&
                            std::abs(b[2] - float(edited[std::size_t(yellow)].b)) < 1e-5;
            }
        }
    EXPECT_GT(changed, 0);
    EXPECT_LE(changed, dependent);
    EXPECT_LE(maxJump, 0.3 + 1e-6) << "no pixel moves more than the vertex moved";
    EXPECT_GT(yellowPixels, 500);
    EXPECT_GT(followed, yellowPixels * 9 / 10) << "the flat yellow becomes the new vertex colour";
    // Continuity: half the move moves every pixel by half as much (up to clipping).
    std::vector<Rgb> half = p->originalColours();
    half[std::size_t(yellow)] = {half[std::size_t(yellow)].r + move.r / 2, half[std::size_t(yellow)].g + move.g / 2,
                                 half[std::size_t(yellow)].b + move.b / 2};
    const Image mid = p->render(half);
    double maxMid = 0;
    for (std::size_t i = 0; i < mid.rgba.size(); ++i) maxMid = std::max(maxMid, double(std::abs(mid.rgba[i] - fish->rgba[i])));
    EXPECT_LE(maxMid, 0.15 + 1e-6);
}

// Issue 31: recolouring the belly moved the fin's dark-red/black seam and cyan/black seams far
// from it. Each key of a fish with a red fin and dark-blue scales is recoloured in turn: the
// pixels that change are exactly those the key covers a part of (its own, its seams with every
// neighbour, its corners), known from the drawing itself, and no other.
TEST(Recolour, RecolouringAKeyChangesExactlyItsOwnPixelsAndItsSeams) {
    std::vector<std::uint8_t> mask;
    const auto fish = skinscreen::testing::fishWithFin(320, 220, &mask);
    auto p = DesignPalette::fit(fish);
    ASSERT_TRUE(p.ok()) << p.error().message;
    ASSERT_EQ(p->keys().size(), 6u) << "black, cyan, yellow, white, red and dark blue";
    std::array<int, 6> keyOf{};
    for (int c = 0; c < 6; ++c) {
        const auto& col = skinscreen::testing::kFinFishColours[c];
        keyOf[std::size_t(c)] = keyNear(*p, {col[0], col[1], col[2]});
        ASSERT_GE(keyOf[std::size_t(c)], 0) << "colour " << c;
    }
    EXPECT_GT(p->blendedPixels(), std::size_t(fish->pixelCount() / 4)) << "a flat design is blends of its keys";
    for (int c = 0; c < 6; ++c) {
        const int key = keyOf[std::size_t(c)];
        std::vector<Rgb> edited = p->originalColours();
        const Rgb old = edited[std::size_t(key)];
        edited[std::size_t(key)] = {1 - old.r, 1 - old.g, 0.5 + 0.5 * (old.b < 0.5 ? 1 : -1) * 0.8};
        const Image out = p->render(edited);
        int changedOutside = 0, unchangedInside = 0, inside = 0, dependsWrong = 0;
        std::string firstWrong;
        for (int y = 0; y < fish->height; ++y)
            for (int x = 0; x < fish->width; ++x) {
                const bool covers = mask[std::size_t(y) * std::size_t(fish->width) + std::size_t(x)] & (1u << c);
                const bool changed = std::memcmp(fish->pixel(x, y), out.pixel(x, y), 4 * sizeof(float)) != 0;
                inside += covers;
                if (changed != covers && firstWrong.empty())
                    firstWrong = std::to_string(x) + "," + std::to_string(y) + " mask " +
                                 std::to_string(mask[std::size_t(y) * std::size_t(fish->width) + std::size_t(x)]);
                changedOutside += changed && !covers;
                unchangedInside += covers && !changed;
                dependsWrong += p->dependsOn(x, y, key) != covers;
            }
        EXPECT_GT(inside, 30);
        EXPECT_EQ(changedOutside, 0) << "colour " << c << ": pixels it does not cover changed, first " << firstWrong;
        EXPECT_EQ(unchangedInside, 0) << "colour " << c << ": pixels it covers stayed, first " << firstWrong;
        EXPECT_EQ(dependsWrong, 0) << "dependsOn() says what render() does";
    }
}

TEST(Recolour, OnMonk08TheYellowIsInvisibleAndTheProposalsShow) {
    const auto fish = fishDesign();
    auto p = DesignPalette::fit(fish);
    ASSERT_TRUE(p.ok());
    const SkinPreview s = preview("monk-08", fish.get());
    const std::vector<Rgb> colours = p->originalColours();
    const auto reports = reviewKeys(colours, s.lut, s.skin);
    const int yellow = keyNear(*p, {1, 213 / 255.0, 0});
    ASSERT_GE(yellow, 0);
    for (std::size_t k = 0; k < reports.size(); ++k)
        std::printf("key %zu %s: predicted L %.1f, to skin %.1f, shift %.1f, %s\n", k, hexColour(colours[k]).c_str(),
                    reports[k].predicted.L, reports[k].toSkin, reports[k].shift, reports[k].explanation({}).c_str());
    const auto& yr = reports[std::size_t(yellow)];
    ASSERT_TRUE(yr.problem());
    EXPECT_NE(std::find(yr.reasons.begin(), yr.reasons.end(), "invisible"), yr.reasons.end()) << yr.explanation({});
    EXPECT_LT(yr.toSkin, 10.0);

    const SkinGamutSamples gamut = sampleGamut(s.lut);
    std::vector<Lab> drawn;
    for (const KeyColour& k : p->keys()) drawn.push_back(k.lab);
    ProposalOptions o;
    auto props = proposeReplacements(colours, drawn, reports, yellow, gamut, s.skin, o);
    ASSERT_TRUE(props.ok()) << props.error().message;
    ASSERT_GE(props->size(), 1u); // Monk 08's gamut is small: fewer than 5 colours 10 ΔE00 apart qualify
    ASSERT_LE(props->size(), 5u);
    for (std::size_t i = 0; i < props->size(); ++i) {
        const Proposal& pr = (*props)[i];
        std::printf("proposal %zu %s: predicted (%.1f, %.1f, %.1f), score %.3f, pairs %d, ΔE old %.1f, skin %.1f\n", i,
                    hexColour(pr.design).c_str(), pr.predicted.L, pr.predicted.a, pr.predicted.b, pr.score, pr.harmoniousPairs,
                    pr.deltaEOld, pr.deltaESkin);
        // Reproduced by the preview, and by the exact pipeline.
        EXPECT_LT(deltaE2000(predictedLab(s.lut, pr.design), pr.predicted), 1.0);
        EXPECT_LT(deltaE2000(s.pipe->evaluate(srgbToLab(pr.design)).predicted, pr.predicted), 1.5);
        EXPECT_GE(pr.deltaESkin, o.tSkin);
        EXPECT_GE(pr.deltaEOld, o.tOld);
        for (std::size_t k = 0; k < reports.size(); ++k)
            if (int(k) != yellow) EXPECT_GE(deltaE2000(pr.predicted, reports[k].predicted), o.minKeyContrast) << "keeps the contrasts";
        // The score is Eq. 9 and the harmony counts are what it claims.
        int pairs = ouLuoHarmony(pr.predicted, s.skin) > 0;
        for (std::size_t k = 0; k < reports.size(); ++k)
            if (int(k) != yellow) pairs += ouLuoHarmony(pr.predicted, reports[k].predicted) > 0;
        EXPECT_EQ(pairs, pr.harmoniousPairs);
        EXPECT_NEAR(pr.score, pairs + 2 * o.wNrm, 1e-9);
        if (i > 0) EXPECT_LE(pr.score, (*props)[i - 1].score + 1e-12) << "best first";
        for (std::size_t j = 0; j < i; ++j) EXPECT_GE(deltaE2000(pr.predicted, (*props)[j].predicted), 10.0);
    }
    // A yellow is replaced by a colour, not a grey (issue 31, item 4: on Monk 08 the proposals
    // showed as dull grey beside the cyan body): each is at least 2/3 as colourful as the most
    // colourful colour the inks make on this skin that shows; without the rule the best is greyer.
    double gamutChroma = 0;
    for (const Lab& c : gamut.predicted)
        if (deltaE2000(c, s.skin) >= o.tSkin) gamutChroma = std::max(gamutChroma, std::hypot(c.a, c.b));
    EXPECT_GT(gamutChroma, 20.0) << "Monk 08's inks reach a colourful blue";
    for (const Proposal& pr : *props) EXPECT_GE(std::hypot(pr.predicted.a, pr.predicted.b), gamutChroma * 2 / 3 - 1e-9);
    ProposalOptions anyChroma = o;
    anyChroma.minChromaShare = 0;
    auto greys = proposeReplacements(colours, drawn, reports, yellow, gamut, s.skin, anyChroma);
    ASSERT_TRUE(greys.ok());
    double dullest = 1e9;
    for (const Proposal& pr : *greys) dullest = std::min(dullest, std::hypot(pr.predicted.a, pr.predicted.b));
    EXPECT_LT(dullest, gamutChroma / 2) << "Eq. 9 alone proposes a grey here";
    // Applying the best: every pixel that does not depend on yellow stays bit-identical, and the
    // yellow region previews as the proposal.
    std::vector<Rgb> edited = colours;
    edited[std::size_t(yellow)] = (*props)[0].design;
    const Image out = p->render(edited);
    int checked = 0;
    for (int y = 0; y < fish->height; ++y)
        for (int x = 0; x < fish->width; ++x) {
            if (!p->dependsOn(x, y, yellow))
                ASSERT_EQ(std::memcmp(fish->pixel(x, y), out.pixel(x, y), 4 * sizeof(float)), 0) << x << "," << y;
            if (p->keyAt(x, y) == yellow && fish->pixel(x, y)[3] == 1.f) {
                const float* q = out.pixel(x, y);
                const Lab shown = predictedLab(s.lut, {q[0], q[1], q[2]});
                if (deltaE2000(srgbToLab({fish->pixel(x, y)[0], fish->pixel(x, y)[1], fish->pixel(x, y)[2]}), drawn[std::size_t(yellow)]) < 0.5) {
                    EXPECT_LT(deltaE2000(shown, (*props)[0].predicted), 1.0);
                    ++checked;
                }
            }
        }
    EXPECT_GT(checked, 500);
}

// The studio fits the palette to its design in 8-bit tiles, read a band of rows at a time, and
// renders the recoloured design into tiles (issue 29: a 48 MP design's recolouring was a second
// float image of 768 MB): the same palette as of the whole image, every pixel's key the same, and
// the recoloured tiles the whole render's at 8 bits, unedited pixels bit for bit.
TEST(Recolour, APaletteOfTheTiledDesignIsTheWholeOnesAndRendersIntoTiles) {
    // Taller than two tile rows, so that the fit's reach of 32 rows crosses the bands' edges.
    const auto tiles = std::make_shared<const TiledImage>(TiledImage::fromImage(*fishDesign(700, 600), SampleDepth::UInt8));
    const auto fish = std::make_shared<const Image>(tiles->toImage()); // the same 8-bit values, whole
    auto whole = DesignPalette::fit(fish);
    auto tiled = DesignPalette::fit(tiles);
    ASSERT_TRUE(whole.ok() && tiled.ok());
    EXPECT_EQ(tiled->tiles(), tiles.get());
    EXPECT_EQ(tiled->image(), nullptr);
    ASSERT_EQ(tiled->keys().size(), whole->keys().size());
    for (std::size_t k = 0; k < whole->keys().size(); ++k) EXPECT_EQ(hexColour(tiled->keys()[k].srgb), hexColour(whole->keys()[k].srgb));
    EXPECT_EQ(tiled->triads().size(), whole->triads().size());
    EXPECT_EQ(tiled->blendedPixels(), whole->blendedPixels());
    EXPECT_DOUBLE_EQ(tiled->shareOver10(), whole->shareOver10());
    for (int y = 0; y < fish->height; ++y)
        for (int x = 0; x < fish->width; ++x) ASSERT_EQ(tiled->keyAt(x, y), whole->keyAt(x, y)) << x << "," << y;
    std::vector<Rgb> edited = whole->originalColours();
    edited[1] = {0.85, 0.2, 0.55};
    const TiledImage recoloured = tiled->renderTiled(edited);
    EXPECT_EQ(recoloured.depth(), SampleDepth::UInt8) << "at the design's own depth";
    const Image want = TiledImage::fromImage(whole->render(edited), SampleDepth::UInt8).toImage(), got = recoloured.toImage();
    ASSERT_EQ(std::memcmp(want.rgba.data(), got.rgba.data(), want.rgba.size() * sizeof(float)), 0);
    std::size_t changed = 0;
    for (int y = 0; y < fish->height; ++y)
        for (int x = 0; x < fish->width; ++x) {
            const bool same = std::memcmp(got.pixel(x, y), fish->pixel(x, y), 4 * sizeof(float)) == 0;
            if (!tiled->dependsOn(x, y, 1)) ASSERT_TRUE(same) << x << "," << y;
            changed += !same;
        }
    EXPECT_GT(changed, 1000u);
    // Rows of an Image-fitted palette go into a band as well; a cancelled render leaves no image.
    Image band = Image::filled(fish->width, 40, 0, 0, 0, 0);
    whole->renderRows(edited, 300, 340, band, 300);
    const Image all = whole->render(edited);
    EXPECT_EQ(std::memcmp(band.rgba.data(), all.pixel(0, 300), band.rgba.size() * sizeof(float)), 0);
    RunControl stop;
    stop.cancel();
    EXPECT_TRUE(tiled->renderTiled(edited, std::nullopt, Executor::shared(), stop).empty());
}

TEST(Recolour, OnTheWhiteSheetTheFishHasNoProblemKeys) {
    const auto fish = fishDesign();
    auto p = DesignPalette::fit(fish);
    ASSERT_TRUE(p.ok());
    const SkinPreview s = preview("white-silicone", fish.get());
    const auto reports = reviewKeys(p->originalColours(), s.lut, s.skin);
    for (std::size_t k = 0; k < reports.size(); ++k)
        EXPECT_FALSE(reports[k].problem()) << "key " << k << " " << hexColour(p->keys()[k].srgb) << ": " << reports[k].explanation({});
}

TEST(Recolour, BadInputGetsAClearError) {
    // Fully transparent.
    auto empty = std::make_shared<Image>(Image::filled(32, 32, 0.5f, 0.5f, 0.5f, 0.f));
    auto e = DesignPalette::fit(empty);
    ASSERT_FALSE(e.ok());
    EXPECT_NE(e.error().message.find("transparent"), std::string::npos);
    // One colour: one key, which can still be recoloured.
    auto flat = std::make_shared<Image>(Image::filled(32, 32, 1.f, 213 / 255.f, 0.f, 1.f));
    auto one = DesignPalette::fit(flat);
    ASSERT_TRUE(one.ok()) << one.error().message;
    EXPECT_EQ(one->keys().size(), 1u);
    EXPECT_EQ(std::memcmp(one->render(one->originalColours()).rgba.data(), flat->rgba.data(), flat->rgba.size() * 4), 0);
    EXPECT_EQ(one->render({{0, 0, 1}}).pixel(3, 3)[2], 1.f);
    // NaNs count as transparent.
    auto nan = std::make_shared<Image>(Image::filled(8, 8, NAN, 0, 0, 1));
    EXPECT_FALSE(DesignPalette::fit(nan).ok());
    // A key out of range and thresholds no colour can meet.
    const SkinPreview s = preview("monk-08");
    const auto reports = reviewKeys(one->originalColours(), s.lut, s.skin);
    const SkinGamutSamples g = sampleGamut(s.lut, 9);
    auto bad = proposeReplacements(one->originalColours(), {one->keys()[0].lab}, reports, 3, g, s.skin);
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().message.find("does not exist"), std::string::npos) << bad.error().message;
    ProposalOptions far;
    far.tSkin = 95;
    auto none = proposeReplacements(one->originalColours(), {one->keys()[0].lab}, reports, 0, g, s.skin, far);
    ASSERT_FALSE(none.ok());
    EXPECT_NE(none.error().message.find("--t-skin"), std::string::npos) << none.error().message;
    // With one key, the harmony is with the skin alone.
    auto alone = proposeReplacements(one->originalColours(), {one->keys()[0].lab}, reports, 0, g, s.skin);
    ASSERT_TRUE(alone.ok()) << alone.error().message;
    EXPECT_LE((*alone)[0].harmoniousPairs, 1);
}
