// Cover-ups (method §9, Eq. 10): the plan against the artists' rule of thumb, its constraints,
// and the cases an artist knows (already reachable, the same design again, black under yellow).
#include <skinscreen/colorimetry/cie.h>
#include <skinscreen/coverup/coverup.h>
#include <skinscreen/fabrication/jobbuilder.h>
#include <skinscreen/library/library.h>
#include <skinscreen/separation/separator.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace skinscreen;

namespace {

// Left half `a`, right half `b` (alpha 0 where a colour is null), w × h.
Image halves(int w, int h, const std::optional<Rgb>& a, const std::optional<Rgb>& b) {
    Image img = Image::filled(w, h, 0, 0, 0, 0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const auto& c = x < w / 2 ? a : b;
            if (!c) continue;
            float* p = img.pixel(x, y);
            p[0] = float(c->r), p[1] = float(c->g), p[2] = float(c->b), p[3] = 1;
        }
    return img;
}

struct Skin {
    Skin(const char* id) : substrate(*findSubstrate(id)), mixer(referenceDevice(), substrate, Colorimeter()),
                           pipeline(referenceDevice(), substrate, MappingStrategy::Direct) {}
    Substrate substrate;
    Mixer mixer;
    PreviewPipeline pipeline;
};

Rgb hex(unsigned v) { return {((v >> 16) & 255) / 255.0, ((v >> 8) & 255) / 255.0, (v & 255) / 255.0}; }

} // namespace

TEST(Coverup, RedOverGreenBeatsTheRuleOfThumbWithinTheConstraints) {
    const Skin skin("monk-02");
    const Device& dev = referenceDevice();
    // Old: green over the whole left and right; new: reds and an orange, and red where the old
    // tattoo has no ink.
    Image old = halves(64, 32, hex(0x2e8b3e), hex(0x3a9a50));
    for (int y = 24; y < 32; ++y)
        for (int x = 0; x < 64; ++x) old.pixel(x, y)[3] = 0; // bare skin at the bottom
    const Image fresh = halves(64, 32, hex(0xa04a40), hex(0xb86a50)); // a muted red and a brick, both tattooable here
    auto plan = planCoverup(old, skin.pipeline, fresh, skin.mixer, dev);
    ASSERT_TRUE(plan.ok()) << plan.error().message;
    ASSERT_EQ(plan->pairs.size(), 4u) << "two colour pairs over green, two over bare skin";
    const Separator reference(skin.mixer, dev);
    for (const CoverupPair& pr : plan->pairs) {
        std::printf("%s over %s: plan %.2f, rule %.2f dE00, %zu px\n", pr.oldColour ? "green" : "bare", "red/orange", pr.deltaE,
                    pr.naiveDeltaE, pr.pixels);
        for (int p = 0; p < dev.inkCount(); ++p) {
            EXPECT_GE(pr.plan(p), pr.oldConcentrations(p) - 1e-9) << "ink already in the skin cannot be removed";
            EXPECT_LE(pr.plan(p), dev.maxConcentration(p) + 1e-9);
        }
        EXPECT_LE(pr.plan.sum(), 1.0 + 1e-9);
        EXPECT_LE(pr.deltaE, pr.naiveDeltaE + 0.05) << "never worse than the rule";
        EXPECT_NEAR(deltaE2000(skin.mixer.lab(pr.plan), pr.target), pr.deltaE, 1e-6) << "the figure is the model's";
        // A many-start reference (tight Eq. 10 from 32 starts, each polished the same way in
        // ΔE00) finds nothing more than 0.3 ΔE00 better.
        const Separation tight = reference.separateAbove(pr.target, pr.oldConcentrations, {}, 32, true);
        EXPECT_GT(tight.deltaE00, pr.deltaE - 0.3) << "a many-start reference finds nothing much better";
        if (!pr.oldColour) EXPECT_TRUE(pr.oldConcentrations.isZero());
    }
    std::printf("cover-up mean: plan %.2f, rule %.2f dE00 (margin %.2f); max %.2f vs %.2f\n", plan->meanDeltaE,
                plan->naiveMeanDeltaE, plan->naiveMeanDeltaE - plan->meanDeltaE, plan->maxDeltaE, plan->naiveMaxDeltaE);
    EXPECT_LT(plan->meanDeltaE, plan->naiveMeanDeltaE) << "the plan beats the rule on the mean";
    EXPECT_EQ(plan->inkedPixels, 64u * 32u);
    EXPECT_GT(plan->addedInk, 0.0);
}

TEST(Coverup, NoInkWhereNoneIsNeededAndBlackUnderYellowIsUnreachable) {
    const Skin skin("monk-03");
    const Device& dev = referenceDevice();
    // The same design again: no ink at all.
    const Image same = halves(32, 16, hex(0x2060c0), hex(0xc02040));
    auto again = planCoverup(same, skin.pipeline, same, skin.mixer, dev);
    ASSERT_TRUE(again.ok());
    EXPECT_NEAR(again->addedInk, 0.0, 1e-12);
    for (const CoverupPair& pr : again->pairs) EXPECT_TRUE(pr.noInkNeeded);
    // A colour the old ink already shows gets none.
    const Concentrations oldC = skin.pipeline.evaluate(srgbToLab(hex(0x2060c0))).concentrations;
    const Lab shows = skin.mixer.lab(oldC);
    const Rgb asShown = clampUnit(labToSrgb(shows));
    auto reach = planCoverup(halves(32, 16, hex(0x2060c0), hex(0x2060c0)), skin.pipeline, halves(32, 16, asShown, asShown),
                             skin.mixer, dev);
    ASSERT_TRUE(reach.ok());
    for (const CoverupPair& pr : reach->pairs) EXPECT_TRUE(pr.noInkNeeded) << pr.deltaE;
    // Black under yellow: the plan says it cannot be reached.
    auto black = planCoverup(halves(32, 16, hex(0x111111), hex(0x111111)), skin.pipeline, halves(32, 16, hex(0xffd500), hex(0xffd500)),
                             skin.mixer, dev);
    ASSERT_TRUE(black.ok());
    ASSERT_EQ(black->pairs.size(), 1u);
    EXPECT_FALSE(black->pairs[0].reachable) << black->pairs[0].deltaE;
    EXPECT_EQ(black->unreachablePixels, 32u * 16u);
    // ... and most of that is the old black's doing: on bare skin the yellow comes far closer.
    EXPECT_GT(black->pairs[0].deltaE - black->pairs[0].bareDeltaE, 5.0) << black->pairs[0].bareDeltaE;
    EXPECT_TRUE(black->pairs[0].worseThanBare);
    EXPECT_EQ(black->worseThanBarePixels, 32u * 16u);
}

// Issue 31, item 10: on a dark skin most colours cannot be reached with or without old ink;
// the second figure tells the old ink's effect (worse than on bare skin by more than 5 ΔE00)
// from the skin's own gamut.
TEST(Coverup, TheOldInksEffectIsToldFromTheSkinsGamut) {
    const Skin skin("monk-08");
    const Device& dev = referenceDevice();
    // Old: black on the left half only; new: the same light yellow everywhere, and a black.
    const Image old = halves(40, 20, hex(0x111111), std::nullopt);
    Image fresh = halves(40, 20, hex(0xffe070), hex(0xffe070));
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 40; ++x) {
            float* p = fresh.pixel(x, y);
            p[0] = p[1] = p[2] = float(0x11) / 255.f;
        }
    auto plan = planCoverup(old, skin.pipeline, fresh, skin.mixer, dev);
    ASSERT_TRUE(plan.ok()) << plan.error().message;
    std::size_t yellowOverBlack = 0, yellowOnBare = 0, blackOnBare = 0;
    for (const CoverupPair& pr : plan->pairs) {
        std::printf("%s → %s: %.1f ΔE00 (bare skin %.1f), %zu px%s\n", pr.oldColour ? "black" : "bare", pr.newColour.r > 0.5 ? "yellow" : "black",
                    pr.deltaE, pr.bareDeltaE, pr.pixels, pr.worseThanBare ? ", worse than bare" : "");
        if (!pr.oldColour) EXPECT_DOUBLE_EQ(pr.bareDeltaE, pr.deltaE) << "no old ink: the plan is the bare-skin plan";
        const bool yellow = pr.newColour.r > 0.5;
        if (yellow && pr.oldColour) {
            yellowOverBlack += pr.pixels;
            EXPECT_TRUE(pr.worseThanBare);
        }
        if (!pr.oldColour) EXPECT_FALSE(pr.worseThanBare);
        if (yellow && !pr.oldColour) {
            yellowOnBare += pr.pixels;
            EXPECT_FALSE(pr.reachable) << "Monk 08 cannot show a light yellow at all";
        }
        if (!yellow && !pr.oldColour) blackOnBare += pr.pixels;
    }
    EXPECT_GT(yellowOverBlack, 0u);
    EXPECT_GT(yellowOnBare, 0u);
    EXPECT_GT(blackOnBare, 0u);
    // Only the yellow over the old black is the old ink's doing; the yellow on bare skin is the
    // skin's gamut and counts as unreachable on bare skin too.
    EXPECT_EQ(plan->worseThanBarePixels, yellowOverBlack);
    EXPECT_GE(plan->unreachableOnBareSkinPixels, yellowOnBare);
    EXPECT_GT(plan->unreachablePixels, plan->worseThanBarePixels);
}

TEST(Coverup, BadInputGetsAClearError) {
    const Skin skin("monk-03");
    const Image a = halves(32, 16, hex(0x2060c0), std::nullopt), b = halves(40, 16, hex(0xc02040), std::nullopt);
    auto sizes = planCoverup(a, skin.pipeline, b, skin.mixer, referenceDevice());
    ASSERT_FALSE(sizes.ok());
    EXPECT_NE(sizes.error().message.find("offset and scale"), std::string::npos) << sizes.error().message;
    CoverupRegistration r;
    r.dx = 4;
    EXPECT_TRUE(planCoverup(a, skin.pipeline, b, skin.mixer, referenceDevice(), r).ok()) << "registered, sizes may differ";
    r.scale = 0;
    EXPECT_FALSE(planCoverup(a, skin.pipeline, b, skin.mixer, referenceDevice(), r).ok());
}

// The old tattoo from a photo of it healed on this skin: its colours separated on the skin give
// the old ink, bare-skin pixels none; a photo whose border is not this skin is warned about.
TEST(Coverup, APhotoOfTheHealedTattooGivesItsOldInk) {
    const Skin skin("monk-02");
    const Device& dev = referenceDevice();
    Image old = Image::filled(64, 32, 0, 0, 0, 0); // a green patch inside bare skin
    for (int y = 8; y < 24; ++y)
        for (int x = 12; x < 52; ++x) {
            float* p = old.pixel(x, y);
            p[0] = 0x2e / 255.f, p[1] = 0x8b / 255.f, p[2] = 0x3e / 255.f, p[3] = 1;
        }
    const Image fresh = halves(64, 32, hex(0xa04a40), hex(0xa04a40));
    auto byDesign = planCoverup(old, skin.pipeline, fresh, skin.mixer, dev);
    ASSERT_TRUE(byDesign.ok());
    // The photo: what the old design shows healed on the skin, bare skin around it.
    const Image photo = oldInkImage(*oldInkFromDesign(old, skin.pipeline, 64, 32), skin.mixer);
    CoverupOptions o;
    o.oldKind = CoverupOptions::OldKind::Photo;
    auto byPhoto = planCoverup(photo, skin.pipeline, fresh, skin.mixer, dev, {}, o);
    ASSERT_TRUE(byPhoto.ok()) << byPhoto.error().message;
    EXPECT_TRUE(byPhoto->warning.empty()) << byPhoto->warning << " border " << byPhoto->photoBorderDeltaE;
    ASSERT_EQ(byPhoto->pairs.size(), 2u) << "red over the photographed green, red over bare skin";
    for (const CoverupPair& pr : byPhoto->pairs) {
        const CoverupPair* same = nullptr;
        for (const CoverupPair& q : byDesign->pairs)
            if (bool(q.oldColour) == bool(pr.oldColour)) same = &q;
        ASSERT_TRUE(same);
        EXPECT_NEAR(pr.deltaE, same->deltaE, 1.0) << "the photo's old ink plans like the design's";
    }
    // A photo taken on another (dark, Monk 08-like) skin.
    Image white = photo;
    for (int y = 0; y < white.height; ++y)
        for (int x = 0; x < white.width; ++x)
            if (x < 4 || y < 2 || x >= white.width - 4 || y >= white.height - 2) {
                float* p = white.pixel(x, y);
                p[0] = 0x60 / 255.f, p[1] = 0x41 / 255.f, p[2] = 0x34 / 255.f;
            }
    auto warned = planCoverup(white, skin.pipeline, fresh, skin.mixer, dev, {}, o);
    ASSERT_TRUE(warned.ok());
    EXPECT_NE(warned->warning.find("this skin"), std::string::npos) << warned->warning;
}

namespace {

// A job of `design` on `skin` at `widthMm`, as `skinscreen gcode` makes it.
TattooJob jobOf(const Image& design, const char* substrate, double widthMm) {
    JobRequest r;
    r.device = referenceDevice();
    r.substrate = *findSubstrate(substrate);
    r.placement.widthMm = widthMm;
    r.designSource = "old.png";
    auto job = buildJobFromDesign(design, r);
    EXPECT_TRUE(job.ok()) << job.error().message;
    return job.ok() ? *job : TattooJob{};
}

// Green blocks with a bare border, 80 × 48 pixels.
Image greenBlocks() {
    Image old = Image::filled(80, 48, 0, 0, 0, 0);
    for (int y = 6; y < 42; ++y)
        for (int x = 6; x < 74; ++x) {
            float* p = old.pixel(x, y);
            const Rgb c = x < 40 ? hex(0x2e8b3e) : hex(0x3a9a50);
            p[0] = float(c.r), p[1] = float(c.g), p[2] = float(c.b), p[3] = 1;
        }
    return old;
}

} // namespace

// The round trip: a job of this studio as the old tattoo (its G-code read back, each
// liftoff turned into its concentration) plans the same cover-up as the design it was made from.
TEST(Coverup, AJobAsTheOldTattooPlansAsItsDesignDoes) {
    const Skin skin("monk-02");
    const Device& dev = referenceDevice();
    const Image old = greenBlocks();
    const Image fresh = halves(80, 48, hex(0xa04a40), hex(0xb86a50));
    const TattooJob job = jobOf(old, "monk-02", 24.0);
    ASSERT_FALSE(job.inks.empty());
    auto fromJob = oldInkFromJob(job, dev, skin.mixer, 80, 48);
    ASSERT_TRUE(fromJob.ok()) << fromJob.error().message;
    auto fromDesign = oldInkFromDesign(old, skin.pipeline, 80, 48);
    ASSERT_TRUE(fromDesign.ok());
    auto byJob = planCoverup(*fromJob, fresh, skin.mixer, dev);
    auto byDesign = planCoverup(*fromDesign, fresh, skin.mixer, dev);
    ASSERT_TRUE(byJob.ok() && byDesign.ok());
    // Pixel by pixel: the old ink and the plan agree (away from the blocks' edges, where the
    // machine grid mixes two colours).
    std::size_t same = 0, inked = 0, sameOld = 0;
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 80; ++x) {
            const auto& a = byJob->pairs[std::size_t(byJob->pairOf[std::size_t(y) * 80 + x])];
            const auto& b = byDesign->pairs[std::size_t(byDesign->pairOf[std::size_t(y) * 80 + x])];
            ++inked;
            same += (a.plan - b.plan).cwiseAbs().maxCoeff() <= 0.02;
            sameOld += (a.oldConcentrations - b.oldConcentrations).cwiseAbs().maxCoeff() <= 0.01;
        }
    std::printf("job vs design: old ink within 0.01 on %.1f %%, plan within 0.02 on %.1f %% of %zu pixels; mean %.3f vs %.3f dE00\n",
                100.0 * sameOld / inked, 100.0 * same / inked, inked, byJob->meanDeltaE, byDesign->meanDeltaE);
    EXPECT_GE(double(sameOld) / inked, 0.93);
    EXPECT_GE(double(same) / inked, 0.93);
    EXPECT_NEAR(byJob->meanDeltaE, byDesign->meanDeltaE, 0.15);
    EXPECT_NEAR(byJob->maxDeltaE, byDesign->maxDeltaE, 0.5);
}

TEST(Coverup, AnOldJobMustBeOfThisDeviceAndShape) {
    const Skin skin("monk-02");
    const TattooJob job = jobOf(greenBlocks(), "monk-02", 24.0);
    Device other = referenceDevice();
    other.name = "Another ink set";
    auto wrong = oldInkFromJob(job, other, skin.mixer, 80, 48);
    ASSERT_FALSE(wrong.ok());
    EXPECT_NE(wrong.error().message.find("device"), std::string::npos) << wrong.error().message;
    Device renamed = referenceDevice();
    renamed.inks[0].id = "X";
    auto ink = oldInkFromJob(job, renamed, skin.mixer, 80, 48);
    ASSERT_FALSE(ink.ok());
    EXPECT_NE(ink.error().message.find("ink"), std::string::npos) << ink.error().message;
    auto shape = oldInkFromJob(job, referenceDevice(), skin.mixer, 80, 80);
    ASSERT_FALSE(shape.ok());
    EXPECT_NE(shape.error().message.find("offset and scale"), std::string::npos) << shape.error().message;
    CoverupRegistration r;
    r.dx = 3;
    EXPECT_TRUE(oldInkFromJob(job, referenceDevice(), skin.mixer, 80, 80, r).ok()) << "registered, shapes may differ";
}

// The job for the added ink only: no needle where the old ink already is the new colour, every
// machine pixel within c >= old, c <= the ink maximum, sum <= 1, liftoffs within 0.5-2.4 mm.
TEST(Coverup, TheAddedInkJobSkipsPixelsThatNeedNone) {
    const Skin skin("monk-02");
    const Device& dev = referenceDevice();
    const Image old = halves(80, 48, hex(0x2e8b3e), std::nullopt);  // green left, bare right
    const Image fresh = halves(80, 48, hex(0x2e8b3e), hex(0xa04a40)); // the green kept, red on the bare skin
    auto oldInk = oldInkFromDesign(old, skin.pipeline, 80, 48);
    ASSERT_TRUE(oldInk.ok());
    auto plan = planCoverup(*oldInk, fresh, skin.mixer, dev);
    ASSERT_TRUE(plan.ok());
    MachineProfile profile;
    Placement placement;
    placement.widthMm = 24.0;
    auto job = buildCoverupJob(*plan, dev, profile, placement, {});
    ASSERT_TRUE(job.ok()) << job.error().message;
    EXPECT_TRUE(checkJobWithin(*job, profile).ok());
    auto back = liftoffMapsFromJob(*job);
    ASSERT_TRUE(back.ok()) << back.error().message;
    const int cols = back->width, rows = back->height;
    std::size_t leftInked = 0, rightInked = 0, rightPixels = 0;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const std::size_t i = std::size_t(r) * cols + c;
            const bool left = c < cols / 2 - 1, right = c > cols / 2 + 1;
            // What is in the skin after: the old ink under this machine pixel plus what is added.
            const int dx = std::clamp(int((c + 0.5) * 80 / cols), 0, 79), dy = std::clamp(int((r + 0.5) * 48 / rows), 0, 47);
            const std::int32_t e = oldInk->index[std::size_t(dy) * 80 + dx];
            Concentrations after = e >= 0 ? oldInk->entries[std::size_t(e)].concentrations : Concentrations(Concentrations::Zero(4));
            bool any = false;
            for (int k = 0; k < back->inkCount(); ++k) {
                const float l = back->liftoffMm[std::size_t(k)][i];
                if (std::isnan(l)) continue;
                any = true;
                EXPECT_GE(l, 0.5 - 1e-3);
                EXPECT_LE(l, 2.4 + 1e-3);
                int p = 0;
                while (dev.inks[std::size_t(p)].id != back->inkIds[std::size_t(k)]) ++p;
                after(p) += dev.inks[std::size_t(p)].liftoff.concentration(l);
            }
            for (int p = 0; p < 4; ++p) EXPECT_LE(after(p), dev.maxConcentration(p) + 0.01);
            EXPECT_LE(after.sum(), 1.0 + 0.01);
            if (left) leftInked += any;
            if (right) rightInked += any, ++rightPixels;
        }
    EXPECT_EQ(leftInked, 0u) << "the green that stays needs no needle";
    EXPECT_EQ(rightInked, rightPixels) << "the red on bare skin is tattooed everywhere";
    // The same design again: no job at all, said so.
    auto again = planCoverup(*oldInk, old, skin.mixer, dev);
    ASSERT_TRUE(again.ok());
    auto none = buildCoverupJob(*again, dev, profile, placement, {});
    ASSERT_FALSE(none.ok());
    EXPECT_NE(none.error().message.find("no ink"), std::string::npos) << none.error().message;
}
