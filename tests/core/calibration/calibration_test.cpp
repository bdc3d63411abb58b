#include <skinscreen/calibration/fit.h>
#include <skinscreen/calibration/virtuallab.h>
#include <skinscreen/colorimetry/cie.h>
#include <skinscreen/io/cgats.h>
#include <skinscreen/library/library.h>

#include <gtest/gtest.h>

#include <cmath>
#include <set>

using namespace skinscreen;

namespace {

struct Lab3 {
    CalibrationTarget primaries, ramps, skin;
    Lab3() {
        primaries = *primariesTarget(referenceDevice());
        ramps = *rampsTarget(referenceDevice());
        skin = *skinTarget(referenceDevice());
    }
};

const Lab3& targets() {
    static const Lab3 t;
    return t;
}

// Measures a target in the virtual lab and reads it back through the CGATS importer, as a
// user's spectrometer file would come in.
MatchedMeasurements measure(const CalibrationTarget& t, const Substrate& on, const VirtualLabOptions& o,
                            SpectralMeasurements* keep = nullptr) {
    const std::string text = measurementsToCgats(t, simulateMeasurements(t, virtualLabDevice(), on, o), "test");
    auto m = readSpectralMeasurements(text, "lab.txt");
    EXPECT_TRUE(m.ok());
    static std::vector<std::unique_ptr<SpectralMeasurements>> alive;
    alive.push_back(std::make_unique<SpectralMeasurements>(*m));
    if (keep)
        *keep = *m;
    auto mm = matchMeasurements(t, *alive.back(), "lab.txt");
    EXPECT_TRUE(mm.ok());
    return *mm;
}

} // namespace

TEST(CalibrationTarget, PrimariesHoldEveryCombinationUpToFullCoverage) {
    const CalibrationTarget& t = targets().primaries;
    ASSERT_EQ(t.patches.size(), 70u); // C(8, 4): four inks, coverage in 25 % steps, Σ ≤ 100 %
    std::set<std::string> ids;
    int bare = 0, loneStrongest = 0;
    for (const TargetPatch& p : t.patches) {
        EXPECT_TRUE(ids.insert(p.id).second);
        int sum = 0, inks = 0;
        for (int l : p.levels) { sum += l; inks += l ? 1 : 0; }
        EXPECT_LE(sum, 4) << p.id;
        bare += sum == 0;
        loneStrongest += inks == 1 && sum == 4;
        EXPECT_GE(p.xMm, 0);
        EXPECT_LE(p.xMm + 6, 300);
        EXPECT_LE(p.yMm + 6, 180);
    }
    EXPECT_EQ(bare, 1);
    EXPECT_EQ(loneStrongest, 4);
    // Level liftoffs fall as coverage rises; yellow's strongest is where it saturates (1.3 mm).
    for (const auto& lv : t.levelLiftoffsMm)
        for (std::size_t i = 1; i < lv.size(); ++i)
            EXPECT_LT(lv[i], lv[i - 1]);
    EXPECT_NEAR(t.levelLiftoffsMm[0].back(), 0.5, 1e-9);
    EXPECT_NEAR(t.levelLiftoffsMm[2].back(), 1.3, 1e-9);
    // Patches do not overlap: 6 mm with 2 mm gaps.
    EXPECT_NEAR(t.patches[1].xMm - t.patches[0].xMm, 8.0, 1e-9);
}

TEST(CalibrationTarget, RampsSkinAndTemplates) {
    const CalibrationTarget& r = targets().ramps;
    ASSERT_EQ(r.patches.size(), 80u); // 0.5 … 2.4 mm in 0.1 mm steps, four inks
    EXPECT_EQ(r.patches.front().id, "R-C-0.50");
    EXPECT_NEAR(*r.patches[19].liftoffsMm[0], 2.4, 1e-9);
    EXPECT_EQ(targets().skin.patches.size(), 5u);
    for (const CalibrationTarget* t : {&targets().primaries, &r, &targets().skin}) {
        auto table = parseCgats(measurementTemplate(*t), "template");
        ASSERT_TRUE(table.ok()) << table.error().message;
        ASSERT_EQ(table->rows.size(), t->patches.size());
        EXPECT_EQ(table->rows[3][0], t->patches[3].id);
    }
    TargetLayoutOptions tiny;
    tiny.bedWidthMm = 50;
    tiny.bedHeightMm = 20;
    auto bad = primariesTarget(referenceDevice(), tiny);
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().message.find("bed"), std::string::npos);
}

TEST(CalibrationImport, MatchesBySampleIdAndNamesWhatIsWrong) {
    const CalibrationTarget& t = targets().skin;
    const auto sim = simulateMeasurements(t, virtualLabDevice(), *findSubstrate("monk-05"), VirtualLabOptions::noiseFree());
    std::string text = measurementsToCgats(t, sim, "skin");
    auto ok = readSpectralMeasurements(text, "skin.txt");
    ASSERT_TRUE(ok.ok());
    EXPECT_TRUE(matchMeasurements(t, *ok, "skin.txt").ok());
    // A missing patch: nothing is imported, and the message names the file and the patch.
    SpectralMeasurements missing = *ok;
    missing.samples.erase(missing.samples.begin() + 2);
    auto e1 = matchMeasurements(t, missing, "skin.txt");
    ASSERT_FALSE(e1.ok());
    EXPECT_NE(e1.error().message.find("skin.txt"), std::string::npos);
    EXPECT_NE(e1.error().message.find("S3"), std::string::npos);
    // An id of another target, with its line.
    SpectralMeasurements foreign = *ok;
    foreign.samples[1].id = "P07";
    auto e2 = matchMeasurements(t, foreign, "skin.txt");
    ASSERT_FALSE(e2.ok());
    EXPECT_NE(e2.error().message.find("P07"), std::string::npos);
    EXPECT_NE(e2.error().message.find(":" + std::to_string(foreign.samples[1].line)), std::string::npos);
    // Duplicate ids and NaN are refused by the reader with file and line.
    std::string dup = text;
    dup.replace(dup.find("\nS2 "), 4, "\nS1 ");
    auto e3 = readSpectralMeasurements(dup, "dup.txt");
    ASSERT_FALSE(e3.ok());
    EXPECT_NE(e3.error().message.find("dup.txt:"), std::string::npos);
    std::string nan = text;
    const std::size_t at = nan.find(' ', nan.find("\nS3 ") + 10);
    nan.replace(at + 1, 7, "NaN    ");
    EXPECT_FALSE(readSpectralMeasurements(nan, "nan.txt").ok());
    // Plain CSV, in percent and on a 5 nm grid, gives the same spectra.
    std::string csv = "id";
    for (int nm = 380; nm <= 730; nm += 5) csv += "," + std::to_string(nm);
    csv += "\n";
    for (const SpectralSample& s : sim.samples) {
        csv += s.id;
        for (int nm = 380; nm <= 730; nm += 5) {
            const int b = (nm - 380) / 10;
            const double v = nm % 10 == 0 ? s.reflectance[b] : 0.5 * (s.reflectance[b] + s.reflectance[b + 1]);
            csv += "," + std::to_string(100.0 * v);
        }
        csv += "\n";
    }
    auto c = readSpectralMeasurements(csv, "skin.csv");
    ASSERT_TRUE(c.ok()) << c.error().message;
    EXPECT_EQ(c->scale, 100.0);
    ASSERT_EQ(c->samples.size(), sim.samples.size());
    const Colorimeter cm;
    for (std::size_t i = 0; i < sim.samples.size(); ++i)
        EXPECT_LT(deltaE2000(cm.lab(c->samples[i].reflectance), cm.lab(sim.samples[i].reflectance)), 0.05);
    auto short1 = readSpectralMeasurements("id,380,390\nA,0.5\n", "short.csv");
    ASSERT_FALSE(short1.ok());
    EXPECT_NE(short1.error().message.find("short.csv:2"), std::string::npos);
}

TEST(Calibration, NoiseFreeVirtualLabIsRecovered) {
    const MatchedMeasurements p = measure(targets().primaries, virtualLabDevice().base, VirtualLabOptions::noiseFree());
    const MatchedMeasurements r = measure(targets().ramps, virtualLabDevice().base, VirtualLabOptions::noiseFree());
    auto cal = calibrateDevice(p, &r, referenceDevice(), 5);
    ASSERT_TRUE(cal.ok()) << cal.error().message;
    ASSERT_TRUE(cal->crossValidation);
    const ErrorStats& cv = cal->crossValidation->stats;
    std::printf("noise-free 5-fold CV: mean %.3f std %.3f max %.3f dE00 over %zu held-out patches\n", cv.mean,
                cv.std, cv.max, cv.count);
    EXPECT_LE(cv.mean, 0.5);
    EXPECT_EQ(cv.count, 65u); // 70 minus the bare and the four strongest, kept in every fold
    // Constraints of Eq. 4 hold.
    for (const Ink& ink : cal->device.inks)
        for (int b = 0; b < Spectrum::kBands; ++b) {
            EXPECT_LE(ink.material.S[b], 0.1 + 1e-9);
            EXPECT_GE(ink.material.K[b], 0.0);
        }
    for (const auto& lv : cal->primaries.levelConcentrations)
        for (std::size_t i = 1; i < lv.size(); ++i)
            EXPECT_GE(lv[i], lv[i - 1]);
    // Liftoff slopes within 5 %, and yellow found saturating.
    const Device truth = virtualLabDevice();
    for (int k = 0; k < 4; ++k) {
        const double fitted = cal->device.inks[static_cast<std::size_t>(k)].liftoff.slopePerMm;
        const double real = truth.inks[static_cast<std::size_t>(k)].liftoff.slopePerMm;
        std::printf("ink %s: slope %.4f per mm, truth %.4f (%+.1f %%)\n", truth.inks[static_cast<std::size_t>(k)].id.c_str(),
                    fitted, real, 100 * (fitted / real - 1));
        EXPECT_NEAR(fitted / real, 1.0, 0.05) << truth.inks[static_cast<std::size_t>(k)].id;
    }
    ASSERT_TRUE(cal->ramps);
    EXPECT_GE(cal->ramps->inks[2].saturatedPoints, 8);
    EXPECT_EQ(cal->ramps->inks[0].saturatedPoints <= 1, true);
    // Eq. 6 with those inks: each skin's five patches within 1 ΔE00.
    for (const char* id : {"monk-03", "monk-06", "monk-09"}) {
        const MatchedMeasurements s = measure(targets().skin, *findSubstrate(id), VirtualLabOptions::noiseFree());
        auto skin = fitSkin(s, cal->device, std::string("fit-") + id, id);
        ASSERT_TRUE(skin.ok()) << skin.error().message;
        std::printf("skin %s: mean %.3f max %.3f dE00\n", id, skin->stats.mean, skin->stats.max);
        EXPECT_LE(skin->stats.max, 1.0) << id;
        EXPECT_EQ(skin->errors.size(), 5u);
    }
}

TEST(Calibration, RealisticNoiseStaysNearTheNoiseFloor) {
    VirtualLabOptions o; // spectrometer noise, ±100 µm needle depth
    SpectralMeasurements raw;
    const MatchedMeasurements p = measure(targets().primaries, virtualLabDevice().base, o, &raw);
    // The noise floor: how far the measurements are from what a perfect model predicts.
    const auto ideal = idealMeasurements(targets().primaries, virtualLabDevice(), virtualLabDevice().base);
    const Colorimeter cm;
    double floor = 0;
    for (std::size_t i = 0; i < ideal.samples.size(); ++i)
        floor += deltaE2000(cm.lab(ideal.samples[i].reflectance), cm.lab(raw.samples[i].reflectance)) /
                 static_cast<double>(ideal.samples.size());
    auto cv = crossValidatePrimaries(p, referenceDevice(), 5);
    ASSERT_TRUE(cv.ok()) << cv.error().message;
    std::printf("realistic noise: floor %.3f dE00, 5-fold CV mean %.3f std %.3f max %.3f (x%.2f)\n", floor,
                cv->stats.mean, cv->stats.std, cv->stats.max, cv->stats.mean / floor);
    EXPECT_GT(floor, 0.3); // the noise model is on
    EXPECT_LE(cv->stats.mean, 2.0 * floor); // the stated factor: 2
    // Skins fitted on noisy data still reproduce their patches to ≤ 1 ΔE00 on average.
    auto dev = fitPrimaries(p, referenceDevice());
    ASSERT_TRUE(dev.ok());
    const MatchedMeasurements s = measure(targets().skin, *findSubstrate("monk-06"), o);
    auto skin = fitSkin(s, dev->device, "x", "x");
    ASSERT_TRUE(skin.ok());
    EXPECT_LE(skin->stats.mean, 1.0);
}

TEST(Calibration, ReportsNonConvergenceAndCancellation) {
    const MatchedMeasurements p = measure(targets().primaries, virtualLabDevice().base, VirtualLabOptions::noiseFree());
    CalibrationOptions o;
    o.maxIterations = 2;
    auto f = fitPrimaries(p, referenceDevice(), o);
    ASSERT_FALSE(f.ok());
    EXPECT_EQ(f.error().code, ErrorCode::NotConverged);
    EXPECT_NE(f.error().message.find("unchanged"), std::string::npos);
    CalibrationOptions c;
    c.run.cancel(); // cancelled before it starts
    auto g = fitPrimaries(p, referenceDevice(), c);
    ASSERT_FALSE(g.ok());
    EXPECT_EQ(g.error().code, ErrorCode::Cancelled);
    // Ramps measured on the wrong target are refused before any fit.
    EXPECT_FALSE(fitRamps(p, referenceDevice()).ok());
}

TEST(Calibration, LiftoffModelFindsThePlateau) {
    std::vector<double> l, c, c2;
    for (int i = 0; i < 20; ++i) {
        l.push_back(0.5 + 0.1 * i);
        c.push_back(std::min(0.45, 0.45 - 0.39 * (l.back() - 1.3)));
        c2.push_back(0.6 - 0.25 * l.back());
    }
    int sat = -1;
    auto m = fitLiftoffModel(l, c, 0.5, &sat);
    ASSERT_TRUE(m);
    EXPECT_GE(sat, 8); // 0.5 … 1.2 mm, and 1.3 mm lies on both pieces
    EXPECT_LE(sat, 9);
    EXPECT_NEAR(m->slopePerMm, -0.39, 1e-6);
    EXPECT_NEAR(m->maxConcentration, 0.45, 1e-6);
    auto n = fitLiftoffModel(l, c2, 0.5, &sat);
    ASSERT_TRUE(n);
    EXPECT_EQ(sat, 0);
    EXPECT_NEAR(n->slopePerMm, -0.25, 1e-9);
    EXPECT_NEAR(n->maxConcentration, 0.475, 1e-9);
    std::vector<double> rising = {0.1, 0.2, 0.3};
    EXPECT_FALSE(fitLiftoffModel({0.5, 1.0, 1.5}, rising, 0.5));
}

// The wizard and the CLI share one flow: a ramps set that does not match its target is an error
// naming the file (the wizard used to drop it silently), and nothing is fitted.
TEST(Calibration, AMismatchedRampsFileIsAnErrorInTheSharedFlow) {
    const Device& prior = referenceDevice();
    const SpectralMeasurements primaries = simulateMeasurements(targets().primaries, virtualLabDevice(), virtualLabDevice().base,
                                                                VirtualLabOptions::noiseFree());
    const SpectralMeasurements skin = simulateMeasurements(targets().skin, virtualLabDevice(), virtualLabDevice().base,
                                                           VirtualLabOptions::noiseFree());
    const NamedMeasurements p{&primaries, "primaries.txt"}, wrong{&skin, "skin-set-by-mistake.txt"};
    CalibrationOptions o;
    auto r = calibrateDeviceFromMeasurements(p, &wrong, prior, 0, o);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("skin-set-by-mistake.txt"), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find("ramps"), std::string::npos) << r.error().message;
    const NamedMeasurements noPrimaries{&skin, "wrong-primaries.txt"};
    auto q = calibrateDeviceFromMeasurements(noPrimaries, nullptr, prior, 0, o);
    ASSERT_FALSE(q.ok());
    EXPECT_NE(q.error().message.find("wrong-primaries.txt"), std::string::npos) << q.error().message;
}
