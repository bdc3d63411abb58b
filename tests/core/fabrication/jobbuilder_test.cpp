#include <skinscreen/fabrication/jobbuilder.h>
#include <skinscreen/colorimetry/color.h>
#include <skinscreen/km/mixing.h>
#include <skinscreen/library/library.h>

#include <fishdesign.h>

#include <OpenImageIO/imageio.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

using namespace skinscreen;
namespace fs = std::filesystem;

namespace {

Image smallDesign() {
    Image img = Image::filled(40, 24, 0, 0, 0, 0);
    for (int y = 4; y < 20; ++y)
        for (int x = 4; x < 36; ++x) {
            float* p = img.pixel(x, y);
            p[0] = x < 20 ? 0.0f : 0.95f;
            p[1] = x < 20 ? 0.66f : 0.85f;
            p[2] = x < 20 ? 0.88f : 0.1f;
            p[3] = 1;
        }
    return img;
}

std::vector<std::uint16_t> readGrey16(const std::string& path, int& w, int& h) {
    auto in = OIIO::ImageInput::open(path);
    EXPECT_TRUE(in) << path;
    if (!in) return {};
    const OIIO::ImageSpec& spec = in->spec();
    w = spec.width;
    h = spec.height;
    EXPECT_EQ(spec.nchannels, 1);
    EXPECT_EQ(spec.format, OIIO::TypeDesc::UINT16);
    std::vector<std::uint16_t> px(std::size_t(w) * h);
    EXPECT_TRUE(in->read_image(0, 0, 0, 1, OIIO::TypeDesc::UINT16, px.data()));
    return px;
}

} // namespace

TEST(JobBuilder, InkMapsHoldTheJobsLiftoffsAndConcentrationsWithTheirUnits) {
    JobRequest r;
    r.device = referenceDevice();
    r.substrate = *findSubstrate("monk-03");
    r.placement = {8.36, 10, 10}; // 40 machine columns
    DesignSeparation s;
    auto job = buildJobFromDesign(smallDesign(), r, {}, &s);
    ASSERT_TRUE(job.ok()) << job.error().message;
    ASSERT_EQ(s.liftoffs.inkIds.size(), 4u);
    const fs::path dir = fs::temp_directory_path() / ("skinscreen-maps-" + std::to_string(std::random_device{}()));
    auto files = writeInkMaps(s, dir.string(), "fish", "test design on monk-03");
    ASSERT_TRUE(files.ok()) << files.error().message;
    EXPECT_EQ(files->size(), 9u); // 4 inks × 2 maps + legend
    std::size_t inkedTotal = 0;
    for (std::size_t k = 0; k < 4; ++k) {
        const std::string ink = s.liftoffs.inkIds[k];
        int w = 0, h = 0;
        const auto lift = readGrey16((dir / ("fish-" + ink + "-liftoff.tif")).string(), w, h);
        const auto conc = readGrey16((dir / ("fish-" + ink + "-concentration.tif")).string(), w, h);
        ASSERT_EQ(w, s.grid.width);
        ASSERT_EQ(h, s.grid.height);
        for (std::size_t i = 0; i < lift.size(); ++i) {
            const float l = s.liftoffs.liftoffMm[k][i];
            if (std::isfinite(l)) {
                ++inkedTotal;
                EXPECT_NEAR(lift[i] / 10000.0, l, 0.5e-4) << ink << " " << i;
                EXPECT_GE(lift[i] / 10000.0, 0.5 - 1e-4);
                EXPECT_LE(lift[i] / 10000.0, 2.4 + 1e-4);
                EXPECT_NEAR(conc[i] / 65535.0, s.concentrations[k][i], 1.0 / 65535) << ink << " " << i;
            } else {
                EXPECT_EQ(lift[i], 0) << "no ink is 0";
                EXPECT_EQ(conc[i], 0);
            }
        }
    }
    EXPECT_GT(inkedTotal, 100u);
    std::size_t jobPixels = 0;
    for (const JobInk& i : job->inks) jobPixels += i.pixels;
    EXPECT_EQ(inkedTotal, jobPixels) << "the maps are what the job tattoos";
    std::ifstream legend(dir / "fish-legend.txt");
    const std::string text((std::istreambuf_iterator<char>(legend)), {});
    EXPECT_NE(text.find("value / 10000"), std::string::npos);
    EXPECT_NE(text.find("value / 65535"), std::string::npos);
    fs::remove_all(dir);
}

namespace {

// The colour a job's pixel is tattooed with, from its liftoffs read back (Kubelka–Munk on the
// skin, the concentrations of §4).
std::vector<Lab> tattooedColours(const TattooJob& job, const Device& device, const Substrate& skin, std::vector<char>* inked = nullptr) {
    auto maps = liftoffMapsFromJob(job);
    EXPECT_TRUE(maps.ok());
    const Mixer mixer(device, skin, Colorimeter());
    const std::size_t N = std::size_t(maps->width) * maps->height;
    std::vector<Lab> out(N);
    if (inked) inked->assign(N, 0);
    for (std::size_t i = 0; i < N; ++i) {
        Concentrations c = Concentrations::Zero(device.inkCount());
        for (int m = 0; m < maps->inkCount(); ++m) {
            const float l = maps->liftoffMm[std::size_t(m)][i];
            if (std::isnan(l)) continue;
            for (int k = 0; k < device.inkCount(); ++k)
                if (device.inks[std::size_t(k)].id == maps->inkIds[std::size_t(m)]) c(k) = device.inks[std::size_t(k)].liftoff.concentration(l);
            if (inked) (*inked)[i] = 1;
        }
        out[i] = mixer.lab(c);
    }
    return out;
}

} // namespace

// Issue 32: what the machine need not do. On one row of cyan on Monk 08 (where the cyan at the
// largest liftoff is 0.25 ΔE00 from bare skin; on Monk 05 it is 4.4 and stays): a liftoff that
// flickers by a Z step or two (an anti-aliased edge) becomes one height; a one-pixel gap between
// two runs is tattooed at the largest liftoff instead of a lift and a plunge; a faint lone pixel
// the skin does not show is dropped. No pixel moves more than the tolerance (ΔE00), and every
// liftoff stays within the machine's limits. On Monk 05 the faint pixel and the gap stay.
TEST(LiftoffMerge, LeavesOutOnlyWhatTheSkinDoesNotShow) {
    const Device device = referenceDevice();
    const Substrate skin = *findSubstrate("monk-08");
    const MachineProfile profile;
    LiftoffMaps m;
    m.width = 24, m.height = 1;
    for (const auto& ink : device.inks) m.inkIds.push_back(ink.id), m.inkNames.push_back(ink.name);
    const float N = std::numeric_limits<float>::quiet_NaN();
    m.liftoffMm.assign(std::size_t(device.inkCount()), std::vector<float>(24, N));
    int cyan = -1;
    for (int k = 0; k < device.inkCount(); ++k)
        if (device.inks[std::size_t(k)].id == "C") cyan = k;
    ASSERT_GE(cyan, 0);
    auto& C = m.liftoffMm[std::size_t(cyan)];
    // Pixels 0-9 flicker between 1.00 and 1.02 mm; 10 is a one-pixel gap; 11-15 at 1.0 mm; 20 is
    // a lone pixel at the largest liftoff.
    for (int x = 0; x < 10; ++x) C[std::size_t(x)] = x % 2 ? 1.02f : 1.0f;
    for (int x = 11; x < 16; ++x) C[std::size_t(x)] = 1.0f;
    C[20] = 2.4f;
    const LiftoffMaps before = m;
    LiftoffMergeOptions o;
    o.toleranceDeltaE00 = 1.0;
    const LiftoffMergeStats st = mergeLiftoffsForMachine(m, device, skin, profile, o);
    std::printf("runs %zu -> %zu, changes %zu -> %zu, dropped %zu, bridged %zu, levelled %zu, mean %.2f, max %.2f ΔE00\n",
                st.runsBefore, st.runsAfter, st.changesBefore, st.changesAfter, st.droppedPixels, st.bridgedPixels, st.levelledPixels,
                st.meanDeltaE00, st.maxDeltaE00);
    EXPECT_EQ(st.runsBefore, 3u);
    EXPECT_EQ(st.changesBefore, 9u);
    EXPECT_EQ(st.changesAfter, 2u) << "the flicker is one height; the bridge's way up and down are left";
    for (int x = 1; x < 16; ++x)
        if (x != 10) EXPECT_EQ(C[std::size_t(x)], C[0]) << "pixel " << x;
    EXPECT_TRUE(std::isnan(C[20])) << "the lone faint pixel is not worth a run";
    EXPECT_FALSE(std::isnan(C[10])) << "the gap is bridged";
    EXPECT_NEAR(C[10], profile.liftoff.maxMm, 1e-6);
    EXPECT_EQ(st.runsAfter, 1u);
    EXPECT_LE(st.maxDeltaE00, 1.0 + 1e-9);
    for (float l : C)
        if (!std::isnan(l)) EXPECT_TRUE(l >= profile.liftoff.minMm - 1e-6 && l <= profile.liftoff.maxMm + 1e-6) << l;
    // Each pixel against the separation's colour: within the tolerance.
    const Mixer mixer(device, skin, Colorimeter());
    for (int x = 0; x < 24; ++x) {
        Concentrations a = Concentrations::Zero(device.inkCount()), b = a;
        if (!std::isnan(before.liftoffMm[std::size_t(cyan)][std::size_t(x)]))
            a(cyan) = device.inks[std::size_t(cyan)].liftoff.concentration(std::round(before.liftoffMm[std::size_t(cyan)][std::size_t(x)] / 0.01) * 0.01);
        if (!std::isnan(C[std::size_t(x)])) b(cyan) = device.inks[std::size_t(cyan)].liftoff.concentration(C[std::size_t(x)]);
        EXPECT_LE(deltaE2000(mixer.lab(a), mixer.lab(b)), 1.0 + 1e-6) << "pixel " << x;
    }
    // On a lighter skin the same faint cyan shows: nothing dropped or bridged, the flicker levelled.
    {
        LiftoffMaps light = before;
        const LiftoffMergeStats l = mergeLiftoffsForMachine(light, device, *findSubstrate("monk-05"), profile, o);
        EXPECT_EQ(l.droppedPixels + l.bridgedPixels, 0u);
        EXPECT_EQ(l.runsAfter, 3u);
        EXPECT_LT(l.changesAfter, l.changesBefore);
    }
    // A tolerance of 0 leaves the maps as separated.
    LiftoffMaps same = before;
    LiftoffMergeOptions off;
    off.toleranceDeltaE00 = 0;
    mergeLiftoffsForMachine(same, device, skin, profile, off);
    for (std::size_t i = 0; i < 24; ++i) EXPECT_TRUE(std::isnan(same.liftoffMm[std::size_t(cyan)][i]) == std::isnan(before.liftoffMm[std::size_t(cyan)][i]));
}

// Issue 32: the sample fish's job with the merge takes less machine time, with fewer height
// changes, and its prediction as tattooed (the liftoffs read back) stays within 1.0 ΔE00 mean of
// the job without it (the bound); no pixel moves more than the tolerance.
TEST(LiftoffMerge, TheFishAsTattooedStaysWithinOneDeltaEOfItsSeparation) {
    const auto fish = skinscreen::testing::fishDesign(300, 200);
    JobRequest r;
    r.device = referenceDevice();
    r.substrate = *findSubstrate("monk-05");
    r.placement.widthMm = 40;
    JobRequest exact = r;
    exact.merge.toleranceDeltaE00 = 0;
    DesignSeparation sep;
    auto merged = buildJobFromDesign(*fish, r, {}, &sep);
    auto plain = buildJobFromDesign(*fish, exact);
    ASSERT_TRUE(merged.ok()) << merged.error().message;
    ASSERT_TRUE(plain.ok()) << plain.error().message;
    std::vector<char> inkedA, inkedB;
    const auto a = tattooedColours(*plain, r.device, r.substrate, &inkedA), b = tattooedColours(*merged, r.device, r.substrate, &inkedB);
    ASSERT_EQ(a.size(), b.size());
    double sum = 0, worst = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (!inkedA[i] && !inkedB[i]) continue;
        const double d = deltaE2000(a[i], b[i]);
        sum += d, ++n, worst = std::max(worst, d);
    }
    const double mean = sum / double(n);
    std::printf("fish at 40 mm: machine %.1f -> %.1f s; runs %zu -> %zu, height changes %zu -> %zu; as tattooed %.3f ΔE00 mean, %.2f worst\n",
                plain->machineTime().total(), merged->machineTime().total(), sep.merge.runsBefore, sep.merge.runsAfter,
                sep.merge.changesBefore, sep.merge.changesAfter, mean, worst);
    EXPECT_LE(mean, 1.0);
    EXPECT_LE(worst, r.merge.toleranceDeltaE00 + 0.05) << "to the µm the job writes";
    EXPECT_LT(merged->machineTime().total(), plain->machineTime().total());
    EXPECT_LT(sep.merge.changesAfter, sep.merge.changesBefore);
    EXPECT_NEAR(sep.merge.meanDeltaE00, mean, 0.05) << "the merge's own account agrees with the read-back";
}
