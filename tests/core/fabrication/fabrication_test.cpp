#include <skinscreen/fabrication/gcodeinterpreter.h>
#include <skinscreen/fabrication/job.h>
#include <skinscreen/fabrication/timeestimate.h>
#include <skinscreen/machine/grbl.h>
#include <skinscreen/library/library.h>
#include <skinscreen/lut/separationlut.h>
#include <skinscreen/lut/previewpipeline.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace skinscreen;

namespace {

constexpr float N = std::numeric_limits<float>::quiet_NaN();

LiftoffMaps smallMaps() {
    LiftoffMaps m;
    m.width = 5;
    m.height = 3;
    m.inkIds = {"C", "M"};
    m.inkNames = {"Cyan", "Magenta"};
    m.liftoffMm = {{1.0f, 1.0f, 1.2f, N, 0.8f, N, N, N, N, N, 2.0f, 2.0f, 2.0f, 2.0f, 2.0f},
                   {N, N, N, N, N, 0.5f, N, N, N, N, N, N, N, N, N}};
    return m;
}

// The needle's tip along a program, replayed: positions at the end of every motion line.
struct Replay {
    std::vector<std::array<double, 3>> tattooEnds; // with the gun on and XY moving
};

} // namespace

TEST(Fabrication, GoldenJobForASmallDesign) {
    const MachineProfile profile;
    auto job = buildJob(smallMaps(), profile, {1.045, 10, 10}, {});
    ASSERT_TRUE(job.ok()) << job.error().message;
    ASSERT_EQ(job->inks.size(), 2u);
    // One cell per connected part, zig-zagged, the gun running throughout: row 0 left to right
    // (a 2-pixel run at 1.0 mm merged into one move, onto the skin within the first 0.01 mm step,
    // the height change across the edge's two steps at the tattoo feed in X, off the skin within
    // the last step), the 1-pixel gap crossed at the hover height (3 mm), the last pixel of the
    // row; row 1 has no cyan; row 2 right to left after a hover down the right edge. Nothing
    // between goes back to the safe height or spins the gun up again.
    const std::vector<std::string> expected = {
        "(Skin-Screen Studio: ink C Cyan)", "G21 G90 G94", "M5", "G0 Z5", "M0 (MSG,apply C ink)",
        "X10 Y10.095", "M3 S600", "G4 P0.50", "G1 Z3 F1800", "X10.01 Z1", "X10.408 F300", "X10.428 Z1.2 F3000",
        "X10.617 F300", "X10.627 Z3 F1800", "X10.836 F3000", "X10.846 Z0.8 F1800", "X11.035 F300", "X11.045 Z3 F1800",
        "Y10.473 F3000", "X11.035 Z2 F1800", "X10.01 F300", "X10 Z3 F1800", "Z5", "M5", "G0 Z5"};
    EXPECT_EQ(job->inks[0].gcode, expected);
    EXPECT_EQ(job->inks[0].resumePoints, (std::vector<std::size_t>{5}));
    EXPECT_EQ(job->inks[0].pixels, 9u);
    EXPECT_EQ(job->inks[0].rows, 2);
    // The second ink's pause names the cleaning of the first.
    EXPECT_EQ(job->inks[1].gcode[4], "M0 (MSG,clean Cyan, apply M ink)");
    EXPECT_NE(job->inks[1].operatorMessage.find("Wipe off the surplus Cyan"), std::string::npos);
    EXPECT_NE(job->surfaceNote.find("flat"), std::string::npos);
    // Time (GRBL's planner): one spin-up, the 9 pixels at 5 mm/s less the steps on and off
    // the skin, the Z moves and the hovers.
    const MachineTime& t = job->inks[0].time;
    EXPECT_DOUBLE_EQ(t.spinUp, 0.5);
    EXPECT_EQ(t.pauses, 1);
    EXPECT_GT(t.tattooing, (9 * 0.209 - 6 * 0.01) / 5);
    EXPECT_GT(t.hovering, 0);
    EXPECT_GT(t.z, 0);
    EXPECT_NEAR(job->inks[0].estimatedSeconds, t.total(), 1e-9);
    EXPECT_LT(job->inks[0].estimatedSeconds, 5);
    EXPECT_NEAR(job->inks[0].tattooLengthMm, 9 * 0.209 - 3 * 2 * 0.01, 1e-6);
}

TEST(Fabrication, EveryLineIsAcceptedByAGrblParserAndBadLinesAreNot) {
    auto job = buildJob(smallMaps(), MachineProfile{}, {1.045, 10, 10}, {});
    ASSERT_TRUE(job.ok());
    for (const JobInk& i : job->inks)
        for (const std::string& l : i.gcode) {
            auto p = parseGrblLine(l);
            EXPECT_TRUE(p.ok()) << l;
            EXPECT_LT(l.size(), 80u);
        }
    for (const char* bad : {"G1 X1 X2", "G0 G1 X1", "G2 X1 Y1 I1", "M7", "X1.2.3", "T1", "G1 X", "(open comment",
                            "G1 X1 ; ok but", "Q5"}) {
        if (std::string(bad) == "G1 X1 ; ok but") {
            EXPECT_TRUE(parseGrblLine(bad).ok());
            continue;
        }
        EXPECT_FALSE(parseGrblLine(bad).ok()) << bad;
    }
    EXPECT_FALSE(parseGrblLine(std::string(85, 'G')).ok());
    auto msg = parseGrblLine("M0 (MSG,apply C ink)");
    ASSERT_TRUE(msg.ok());
    EXPECT_EQ(msg->message, "apply C ink");
}

TEST(Fabrication, TheSafetyCheckCatchesEveryViolation) {
    const MachineProfile p;
    const std::vector<std::string> head = {"G21 G90", "G0 Z5", "G0 X10 Y10"};
    auto with = [&](std::vector<std::string> tail) {
        std::vector<std::string> v = head;
        v.insert(v.end(), tail.begin(), tail.end());
        return v;
    };
    EXPECT_TRUE(checkProgram(with({"M3 S600", "G1 Z1 F120", "G1 X11 F300", "G1 Z5", "M5"}), p, nullptr, 0).ok());
    // Hovering with the gun on at the hover height, onto the skin within one 0.01 mm step.
    EXPECT_TRUE(checkProgram(with({"M3 S600", "G1 Z3 F1800", "G1 X12 F3000", "G1 X12.01 Z1", "G1 X13 F300", "G1 X13.01 Z3 F1800",
                                   "G1 Z5", "M5"}), p, nullptr, 0).ok());
    struct Bad { std::vector<std::string> tail; const char* why; };
    const Bad bad[] = {
        {{"M3 S600", "G1 Z0.4 F120", "M5"}, "minimum liftoff"},
        {{"M3 S600", "G1 Z1 F120", "G1 X11 Z0.3 F300", "M5"}, "minimum liftoff"},
        {{"M3 S600", "G0 X20", "M5"}, "gun on"},
        {{"G1 Z1 F120", "G0 X20"}, "safe height"},
        {{"G0 X400"}, "outside the bed"},
        {{"G0 Y-1"}, "outside the bed"},
        {{"G1 X11 F9000"}, "feed"},
        {{"G0 Z45"}, "Z above"},
        {{"M3 S600", "G1 Z1 F120"}, "ends with the gun on"},
        {{"G91", "G0 X1"}, "incremental"},
        // With the gun on, moving in XY between the largest liftoff and the hover height.
        {{"M3 S600", "G1 Z2.7 F1800", "G1 X12 F300", "G1 Z5", "M5"}, "hover height"},
    };
    for (const Bad& b : bad) {
        const Status s = checkProgram(with(b.tail), p, nullptr, 0);
        ASSERT_FALSE(s.ok()) << b.why;
        EXPECT_NE(s.error().message.find(b.why), std::string::npos) << s.error().message;
    }
    EXPECT_FALSE(checkProgram({"G0 X1 Y1"}, p, nullptr, 0).ok()); // before G21/G90
    EXPECT_FALSE(checkProgram({"G21 G90", "G0 X1 Y1"}, p, nullptr, 0).ok()); // first move not Z
    // A longer cartridge (offset) must be commanded higher.
    EXPECT_FALSE(checkProgram(with({"M3 S600", "G1 Z0.55 F120", "G1 Z5", "M5"}), p, nullptr, 0.1).ok());
}

TEST(Fabrication, InvariantsHoldOnRandomDesignsWithAndWithoutAHeightMap) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0, 1);
    HeightMap hm;
    hm.x0 = 0; hm.y0 = 0; hm.dx = 3; hm.dy = 2; hm.nx = 12; hm.ny = 12;
    for (int i = 0; i < hm.nx * hm.ny; ++i) hm.z.push_back(0.8 * std::sin(i * 0.7) + 0.3);
    hm.source = "test";
    for (int trial = 0; trial < 40; ++trial) {
        MachineProfile p;
        p.cartridgeZOffsetMm = {{"C", 0.1 * (u(rng) - 0.5)}, {"K", 0.05}};
        LiftoffMaps m;
        m.width = 3 + int(u(rng) * 40);
        m.height = 2 + int(u(rng) * 30);
        m.inkIds = {"C", "M", "Y", "K"};
        m.inkNames = m.inkIds;
        const float density = u(rng);
        for (int k = 0; k < 4; ++k) {
            std::vector<float> l(std::size_t(m.width) * m.height);
            for (float& v : l) v = u(rng) < density ? 0.5f + 1.9f * std::floor(u(rng) * 5) / 4 : N;
            m.liftoffMm.push_back(l);
        }
        const bool useMap = trial % 2 == 1;
        JobOptions o;
        o.heightMap = useMap ? &hm : nullptr;
        o.inkOrder = {3, 1, 0, 2};
        const Placement pl{m.width * p.pixelPitchMm, 1 + u(rng) * 20, 1 + u(rng) * 10};
        auto job = buildJob(m, p, pl, o);
        if (!job.ok()) {
            EXPECT_NE(job.error().message.find("no ink"), std::string::npos) << job.error().message;
            continue;
        }
        for (const JobInk& ink : job->inks) {
            // The generator checked itself; check again independently, and replay: every
            // tattooing end point is at or above surface + minimum liftoff at the tip.
            EXPECT_TRUE(checkProgram(ink.gcode, p, o.heightMap, p.cartridgeOffset(ink.id)).ok());
            double x = NAN, y = NAN, z = NAN;
            bool gun = false, g0 = true;
            for (const std::string& line : ink.gcode) {
                auto g = parseGrblLine(line);
                ASSERT_TRUE(g.ok());
                bool moved = false;
                for (auto [w, v] : g->words) {
                    if (w == 'M') gun = v == 3;
                    if (w == 'G' && (v == 0 || v == 1)) g0 = v == 0;
                    if (w == 'X') { x = v; moved = true; }
                    if (w == 'Y') { y = v; moved = true; }
                    if (w == 'Z') { z = v; moved = true; }
                    if (w == 'F') EXPECT_LE(v, p.maxFeedMmPerMin);
                }
                if (!moved) continue;
                EXPECT_FALSE(g0 && gun) << line;
                if (!std::isnan(x)) {
                    EXPECT_GE(x, 0);
                    EXPECT_LE(x, p.bedWidthMm);
                    EXPECT_GE(y, 0);
                    EXPECT_LE(y, p.bedHeightMm);
                    const double surf = o.heightMap ? hm.at(x, y) : 0.0;
                    EXPECT_GE(z - p.cartridgeOffset(ink.id), surf + p.liftoff.minMm - 1e-3) << line; // written to the µm
                }
            }
            EXPECT_FALSE(gun);
        }
    }
}

TEST(Fabrication, HeightMapsFromCsvAndProbeReports) {
    auto h = HeightMap::fromCsv("x_mm,y_mm,z_mm\n0,0,0\n10,0,1\n0,10,0.5\n10,10,1.5\n", "surface.csv");
    ASSERT_TRUE(h.ok()) << h.error().message;
    EXPECT_NEAR(h->at(5, 5), 0.75, 1e-12);
    EXPECT_NEAR(h->at(-5, 0), 0.0, 1e-12); // held beyond
    auto missing = HeightMap::fromCsv("x_mm,y_mm,z_mm\n0,0,0\n10,0,1\n0,10,0.5\n", "s.csv");
    ASSERT_FALSE(missing.ok());
    EXPECT_NE(missing.error().message.find("grid"), std::string::npos);
    auto nan = HeightMap::fromCsv("x_mm,y_mm,z_mm\n0,0,0\n10,0,\n0,10,0.5\n10,10,1\n", "s.csv");
    ASSERT_FALSE(nan.ok());
    EXPECT_NE(nan.error().message.find("s.csv:3"), std::string::npos);
    auto probe = HeightMap::fromProbeReports("ok\n[PRB:0.000,0.000,-1.000:1]\nok\n[PRB:5.000,0.000,-1.200:1]\n"
                                             "[PRB:0.000,5.000,-0.900:1]\n[PRB:5.000,5.000,-1.100:1]\n", "probe.log");
    ASSERT_TRUE(probe.ok()) << probe.error().message;
    EXPECT_NEAR(probe->at(2.5, 2.5), -1.05, 1e-9);
    EXPECT_FALSE(HeightMap::fromProbeReports("[PRB:0,0,-1:0]\n", "p.log").ok());
    const auto g = probeGridGcode(0, 0, 10, 10, 3, 3, MachineProfile{});
    EXPECT_EQ(std::count_if(g.begin(), g.end(), [](const std::string& l) { return l.rfind("G38.2", 0) == 0; }), 9);
    // Liftoffs ride on the map: every tattoo Z is surface + liftoff.
    LiftoffMaps m = smallMaps();
    JobOptions o;
    o.heightMap = &*h;
    auto job = buildJob(m, MachineProfile{}, {1.045, 2, 2}, o);
    ASSERT_TRUE(job.ok()) << job.error().message;
    EXPECT_NE(job->surfaceNote.find("surface.csv"), std::string::npos);
    EXPECT_NE(job->inks[0].gcode[3], "G0 Z5"); // safe height above the highest point
}

TEST(Fabrication, RefusesWhatIsUnsafeOrDoesNotFit) {
    const MachineProfile p;
    LiftoffMaps m = smallMaps();
    m.liftoffMm[0][0] = 0.3f;
    auto low = buildJob(m, p, {1.045, 10, 10}, {});
    ASSERT_FALSE(low.ok());
    EXPECT_NE(low.error().message.find("outside the machine's"), std::string::npos);
    EXPECT_FALSE(buildJob(smallMaps(), p, {1.045, 299.5, 10}, {}).ok());
    EXPECT_FALSE(machineGrid(100, 100, {400, 0, 0}, p).ok());
    EXPECT_FALSE(machineGrid(100, 100, {NAN, 0, 0}, p).ok());
    auto g = machineGrid(1500, 900, {299.9, 0, 0}, p); // a full-bed design
    ASSERT_TRUE(g.ok()) << g.error().message;
    EXPECT_EQ(g->columns, 1435);
    EXPECT_EQ(g->rows, 952);
    MachineProfile bad = p;
    bad.safeHeightMm = 1.0; // below the largest liftoff
    EXPECT_FALSE(bad.validate().ok());
    JobOptions twice;
    twice.inkOrder = {0, 0};
    EXPECT_FALSE(buildJob(smallMaps(), p, {1.045, 10, 10}, twice).ok());
}

TEST(Fabrication, DesignsBecomeLiftoffMapsAndFunctionalInkMasks) {
    const PreviewPipeline pipe(referenceDevice(), *findSubstrate("monk-03"), MappingStrategy::Direct);
    auto lut = bakeLut(pipe, 9);
    ASSERT_TRUE(lut.ok());
    Image design = Image::filled(40, 20, 0.1f, 0.3f, 0.8f, 1.f);
    for (int y = 0; y < 20; ++y) design.pixel(0, y)[3] = 0.f;
    const Image grid = resampleArea(design, 20, 10);
    EXPECT_NEAR(grid.pixel(5, 5)[2], 0.8f, 1e-5);
    EXPECT_NEAR(grid.pixel(0, 5)[3], 0.5f, 1e-5); // half the footprint is transparent
    const LiftoffMaps maps = liftoffMapsFromDesign(grid, *lut, referenceDevice());
    ASSERT_EQ(maps.inkCount(), 4);
    EXPECT_GT(maps.inkedPixels(0), 150u); // a blue needs cyan
    for (int k = 0; k < 4; ++k)
        for (float l : maps.liftoffMm[std::size_t(k)])
            if (!std::isnan(l)) {
                EXPECT_GE(l, 0.5f);
                EXPECT_LE(l, 2.4f);
            }
    const std::vector<int> order = lightToDarkOrder(referenceDevice());
    EXPECT_EQ(order.front(), 2); // yellow first
    EXPECT_EQ(order.back(), 3);  // black last
    Image mask = Image::filled(10, 4, 1, 1, 1, 1);
    for (int x = 2; x < 8; ++x) { float* p = mask.pixel(x, 1); p[0] = p[1] = p[2] = 0; }
    auto f = functionalInkMap(mask, "Ag", 1.2, MachineProfile{});
    ASSERT_TRUE(f.ok());
    EXPECT_EQ(f->inkedPixels(0), 6u);
    EXPECT_FALSE(functionalInkMap(mask, "Ag", 0.2, MachineProfile{}).ok());
    auto job = buildJob(*f, MachineProfile{}, {2.09, 5, 5}, {});
    ASSERT_TRUE(job.ok());
    EXPECT_EQ(job->inks.size(), 1u);
}

TEST(Fabrication, JobFilesRoundTripAndEditedUnsafeJobsAreRefused) {
    auto job = buildJob(smallMaps(), MachineProfile{}, {1.045, 10, 10}, {});
    ASSERT_TRUE(job.ok());
    job->designSha1 = designHash(Image::filled(2, 2, 0.5f, 0.5f, 0.5f, 1));
    EXPECT_EQ(job->designSha1.size(), 40u);
    const std::string text = jobToJson(*job);
    auto back = parseJobJson(text, "job.json");
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(back->inks[0].gcode, job->inks[0].gcode);
    EXPECT_EQ(back->designSha1, job->designSha1);
    EXPECT_EQ(jobToJson(*back), text);
    std::string unsafe = text;
    const std::size_t at = unsafe.find("\"X10.01 Z1\"");
    ASSERT_NE(at, std::string::npos);
    unsafe.replace(at, 11, "\"X10.01 Z0\"");
    auto refused = parseJobJson(unsafe, "edited.json");
    ASSERT_FALSE(refused.ok());
    EXPECT_NE(refused.error().message.find("minimum liftoff"), std::string::npos);
    EXPECT_FALSE(parseJobJson("{\"format\":\"skinscreen.job\",\"version\":1}", "x.json").ok());
    EXPECT_FALSE(parseJobJson("not json", "x.json").ok());
    const std::string nc = plainGcode(*job);
    std::vector<std::string> lines;
    std::size_t pos = 0;
    while (pos < nc.size()) {
        const std::size_t e = nc.find('\n', pos);
        lines.push_back(nc.substr(pos, e - pos));
        pos = e + 1;
    }
    EXPECT_TRUE(checkProgram(lines, MachineProfile{}, nullptr, 0).ok());
}

// A job file's own profile can never widen the machine profile in use; the controller's travel
// must hold the job (issue: a job edited to bed_mm [500, 180] with X400 ran to MPos:400).
TEST(Fabrication, AJobIsCheckedAgainstTheMachineProfileInUseAndTheControllersTravel) {
    auto job = buildJob(smallMaps(), MachineProfile{}, {1.045, 10, 10}, {});
    ASSERT_TRUE(job.ok());
    EXPECT_TRUE(checkJobWithin(*job, MachineProfile{}).ok());
    // Edited: a wider bed and a move to X400 (what checkProgram with the job's own profile accepts).
    TattooJob edited = *job;
    edited.profile.bedWidthMm = 500;
    edited.inks[0].gcode.insert(edited.inks[0].gcode.begin() + 4, "G0 X400");
    auto widened = checkJobWithin(edited, MachineProfile{});
    ASSERT_FALSE(widened.ok());
    EXPECT_NE(widened.error().message.find("larger bed"), std::string::npos) << widened.error().message;
    // Same bed, but the move itself leaves the bed in use.
    TattooJob moved = *job;
    moved.inks[0].gcode.insert(moved.inks[0].gcode.begin() + 4, "G0 X400");
    auto outside = checkJobWithin(moved, MachineProfile{});
    ASSERT_FALSE(outside.ok());
    EXPECT_NE(outside.error().message.find("against the machine profile in use"), std::string::npos) << outside.error().message;
    for (auto edit : {+[](MachineProfile& p) { p.liftoff.minMm = 0.2; }, +[](MachineProfile& p) { p.safeHeightMm = 2.0; },
                      +[](MachineProfile& p) { p.maxZMm = 60; }, +[](MachineProfile& p) { p.maxFeedMmPerMin = 9000; }}) {
        TattooJob e = *job;
        edit(e.profile);
        EXPECT_FALSE(checkJobWithin(e, MachineProfile{}).ok());
    }
    // The controller's own travel ($130-$132) and soft limits ($20).
    const JobExtent ext = jobExtent(*job);
    ASSERT_FALSE(ext.empty);
    EXPECT_NEAR(ext.min[0], 10.0, 1e-9);
    EXPECT_GT(ext.max[2], 4.9); // the safe height
    grbl::Settings s{{20, 1}, {130, 300}, {131, 180}, {132, 30}, {110, 3000}, {111, 3000}, {112, 1800}, {120, 200}, {121, 200}, {122, 1500}};
    auto fine = grbl::checkJobAgainstController(*job, s);
    EXPECT_TRUE(fine.ok());
    EXPECT_TRUE(fine.warnings.empty()) << fine.warnings.front().english();
    auto far = grbl::checkJobAgainstController(moved, s);
    ASSERT_FALSE(far.ok());
    EXPECT_NE(far.refusals.front().english().find("$130"), std::string::npos) << far.refusals.front().english();
    // A work offset that puts the job beyond the travel is caught too.
    EXPECT_FALSE(grbl::checkJobAgainstController(*job, s, std::array<double, 3>{295, 0, 0}).ok());
    // Timing-only differences and missing settings are warnings, not refusals.
    grbl::Settings slow = s;
    slow[120] = 50;
    slow[20] = 0;
    slow.erase(132);
    auto w = grbl::checkJobAgainstController(*job, slow);
    EXPECT_TRUE(w.ok());
    EXPECT_EQ(w.warnings.size(), 3u);
    // $11 below the profile's junction deviation and steps/mm too coarse for the pitch or Z step.
    grbl::Settings coarse = s;
    coarse[11] = 0.002;
    coarse[100] = 40;  // 0.025 mm steps, the pitch needs 0.0209
    coarse[102] = 50;  // 0.02 mm steps, the Z step is 0.01
    coarse[101] = 250; // fine
    auto cw = grbl::checkJobAgainstController(*job, coarse);
    EXPECT_TRUE(cw.ok());
    ASSERT_EQ(cw.warnings.size(), 3u);
    EXPECT_NE(cw.warnings[0].english().find("$11=0.002"), std::string::npos) << cw.warnings[0].english();
    EXPECT_NE(cw.warnings[1].english().find("$100"), std::string::npos) << cw.warnings[1].english();
    EXPECT_NE(cw.warnings[2].english().find("$102"), std::string::npos) << cw.warnings[2].english();
}

// A cartridge offset is added to that ink's every Z: a job whose offset is smaller than the
// machine's own would drive that needle deeper, and is refused; a larger one (shallower) is not.
TEST(Fabrication, AJobCannotDriveANeedleDeeperThroughItsCartridgeOffset) {
    MachineProfile machine;
    machine.cartridgeZOffsetMm = {{"C", 0.1}};
    auto job = buildJob(smallMaps(), machine, {1.045, 10, 10}, {});
    ASSERT_TRUE(job.ok());
    ASSERT_TRUE(checkJobWithin(*job, machine).ok());
    TattooJob deeper = *job;
    deeper.profile.cartridgeZOffsetMm = {{"C", -0.3}};
    auto refused = checkJobWithin(deeper, machine);
    ASSERT_FALSE(refused.ok());
    EXPECT_NE(refused.error().message.find("cartridge offset for ink C"), std::string::npos) << refused.error().message;
    // Against a machine without offsets, a job prepared with a longer needle is not deeper.
    EXPECT_TRUE(checkJobWithin(*job, MachineProfile{}).ok());
    // The profile's junction deviation round-trips, and an old profile without it reads the default.
    MachineProfile jd;
    jd.junctionDeviationMm = 0.02;
    auto back = parseMachineProfileJson(machineProfileToJson(jd), "jd.json");
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_DOUBLE_EQ(back->junctionDeviationMm, 0.02);
    jd.junctionDeviationMm = -1;
    EXPECT_FALSE(jd.validate().ok());
    // A "format" that is not a string is refused with the reason (it threw: found by fuzz_json).
    for (const char* bad : {R"({"format": 5})", R"({"format": null})", R"({"format": ["skinscreen.machine"]})", "{}"}) {
        auto r = parseMachineProfileJson(bad, "bad.json");
        ASSERT_FALSE(r.ok()) << bad;
        EXPECT_NE(r.error().message.find("not a Skin-Screen machine profile"), std::string::npos) << r.error().message;
    }
}

// The one G-code interpreter: modal state, what each line does, and what GRBL would refuse.
TEST(GcodeInterpreter, TracksTheModalStateAndSaysWhatEachLineDoes) {
    GcodeInterpreter gi;
    auto run = [&](const char* line) {
        auto s = gi.execute(line);
        EXPECT_TRUE(s.ok()) << line << ": " << (s.ok() ? "" : s.error().message);
        return s.ok() ? *s : GcodeStep{};
    };
    EXPECT_EQ(run("(a comment)").kind, GcodeStep::Kind::None);
    run("G21 G90 G94");
    EXPECT_TRUE(gi.state().millimetres && gi.state().absolute);
    EXPECT_FALSE(gi.execute("X1").ok()) << "motion without a motion mode";
    GcodeStep s = run("G0 Z5");
    EXPECT_EQ(s.kind, GcodeStep::Kind::Rapid);
    EXPECT_TRUE(std::isnan(s.from[2]));
    EXPECT_DOUBLE_EQ(s.to[2], 5);
    EXPECT_TRUE(std::isnan(s.to[0])) << "X stays unknown until commanded";
    s = run("X10 Y10.095");
    EXPECT_EQ(s.kind, GcodeStep::Kind::Rapid) << "G0 is modal";
    EXPECT_TRUE(s.movesXY());
    s = run("M0 (MSG,apply C ink)");
    EXPECT_EQ(s.kind, GcodeStep::Kind::Pause);
    EXPECT_EQ(s.message, "apply C ink");
    EXPECT_TRUE(run("M3 S600").spindleChange);
    EXPECT_TRUE(gi.state().gun);
    EXPECT_DOUBLE_EQ(gi.state().spindle, 600);
    s = run("G4 P0.50");
    EXPECT_EQ(s.kind, GcodeStep::Kind::Dwell);
    EXPECT_DOUBLE_EQ(s.seconds, 0.5);
    const GcodeState before = gi.state();
    EXPECT_FALSE(gi.execute("G1 Z1").ok()) << "G1 without a feed rate";
    EXPECT_EQ(gi.state().motion, before.motion) << "a refused line changes nothing";
    s = run("G1 Z1 F120");
    EXPECT_EQ(s.kind, GcodeStep::Kind::Linear);
    EXPECT_FALSE(s.movesXY());
    EXPECT_TRUE(s.gun);
    EXPECT_DOUBLE_EQ(s.feed, 120);
    s = run("X10.408 F300");
    EXPECT_DOUBLE_EQ(s.from[0], 10);
    EXPECT_DOUBLE_EQ(s.to[0], 10.408);
    EXPECT_DOUBLE_EQ(s.to[2], 1);
    s = run("X10.5");
    EXPECT_DOUBLE_EQ(s.feed, 300) << "F is modal";
    run("G91");
    s = run("X0.25 Z-0.5");
    EXPECT_DOUBLE_EQ(s.to[0], 10.75);
    EXPECT_DOUBLE_EQ(s.to[2], 0.5);
    run("G90 M5");
    EXPECT_FALSE(gi.state().gun);
    s = run("G0 Z5 M0");
    EXPECT_EQ(s.kind, GcodeStep::Kind::Rapid);
    EXPECT_TRUE(s.pause) << "M0 after the motion on its line";
    EXPECT_FALSE(gi.execute("G1 X1 F0").ok());
    EXPECT_FALSE(gi.execute("G2 X1").ok()) << "arcs are not in the studio's dialect";
}

// A job reads back into its liftoff maps: the same pixels inked, each at its liftoff as planned
// (quantised to the Z step, written to the µm), flat or over a height map with cartridge offsets.
TEST(Fabrication, AJobReadsBackIntoItsLiftoffMaps) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(0, 1);
    HeightMap hm;
    hm.x0 = 0; hm.y0 = 0; hm.dx = 3; hm.dy = 2; hm.nx = 14; hm.ny = 12;
    for (int i = 0; i < hm.nx * hm.ny; ++i) hm.z.push_back(0.8 * std::sin(i * 0.7) + 0.3);
    hm.source = "test";
    int checked = 0;
    for (int trial = 0; trial < 24; ++trial) {
        MachineProfile p;
        p.cartridgeZOffsetMm = {{"C", 0.08}, {"K", 0.05}};
        LiftoffMaps m;
        m.width = 3 + int(u(rng) * 40);
        m.height = 2 + int(u(rng) * 30);
        m.inkIds = {"C", "M", "Y", "K"};
        m.inkNames = m.inkIds;
        const float density = 0.2f + 0.7f * u(rng);
        for (int k = 0; k < 4; ++k) {
            std::vector<float> l(std::size_t(m.width) * m.height);
            for (float& v : l) v = u(rng) < density ? 0.5f + 1.9f * u(rng) : N;
            m.liftoffMm.push_back(l);
        }
        JobOptions o;
        o.heightMap = trial % 2 ? &hm : nullptr;
        const Placement pl{m.width * p.pixelPitchMm, 1 + u(rng) * 20, 1 + u(rng) * 10};
        auto job = buildJob(m, p, pl, o);
        ASSERT_TRUE(job.ok()) << job.error().message;
        auto back = liftoffMapsFromJob(*job);
        ASSERT_TRUE(back.ok()) << back.error().message;
        ASSERT_EQ(back->width, m.width);
        ASSERT_EQ(back->height, m.height);
        for (int j = 0; j < back->inkCount(); ++j) {
            int k = 0;
            while (m.inkIds[std::size_t(k)] != back->inkIds[std::size_t(j)]) ++k;
            for (std::size_t i = 0; i < m.liftoffMm[std::size_t(k)].size(); ++i) {
                const float want = m.liftoffMm[std::size_t(k)][i], got = back->liftoffMm[std::size_t(j)][i];
                ASSERT_EQ(std::isnan(want), std::isnan(got)) << "ink " << m.inkIds[std::size_t(k)] << " pixel " << i;
                if (std::isnan(want)) continue;
                const double planned = std::round(want / p.zStepMm) * p.zStepMm;
                // 1 µm: heights are written rounded up to the µm at both ends of a move; over a
                // height map the ends' X, written to the µm, also shift the tip by the slope.
                EXPECT_NEAR(got, planned, o.heightMap ? 1.5e-3 : 1.0e-3 + 1e-6) << "ink " << m.inkIds[std::size_t(k)] << " pixel " << i;
                ++checked;
            }
        }
    }
    EXPECT_GT(checked, 1000);
    // An edited job whose needle touches the skin off a machine row is not read as this studio's.
    auto job = buildJob(smallMaps(), MachineProfile{}, {1.045, 10, 10}, {});
    ASSERT_TRUE(job.ok());
    TattooJob edited = *job;
    auto& g = edited.inks[0].gcode;
    g.insert(g.begin() + 10, "X10.42 Y10.2");
    auto bad = liftoffMapsFromJob(edited);
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().message.find("row"), std::string::npos) << bad.error().message;
}

// The planner's clock (GRBL 1.1): a move from rest to rest is a trapezoid; a straight line split
// in two keeps its speed through the junction; a corner slows by the junction deviation; a dwell
// and a spindle change empty the planner; a pause is counted, not timed.
TEST(MachineTimeEstimate, FollowsGrblsPlanner) {
    MachineProfile p;
    p.xyAccelMmPerS2 = 200;
    const std::vector<std::string> head = {"G21 G90 G94", "G0 Z5", "G0 X10 Y10"};
    auto run = [&](std::vector<std::string> tail) {
        std::vector<std::string> v = head;
        v.insert(v.end(), tail.begin(), tail.end());
        return estimateMachineTime(v, p, nullptr, 0);
    };
    const MachineTime base = run({});
    // 20 mm at 600 mm/min (10 mm/s) with 200 mm/s²: d/v + v/a = 2 + 0.05 s.
    const MachineTime one = run({"G1 X30 F600"});
    EXPECT_NEAR(one.total() - base.total(), 20.0 / 10 + 10.0 / 200, 1e-9);
    const MachineTime split = run({"G1 X20 F600", "G1 X30"});
    EXPECT_NEAR(split.total(), one.total(), 1e-9) << "no slowdown on a straight line";
    const MachineTime corner = run({"G1 X20 F600", "G1 Y20"});
    EXPECT_GT(corner.total(), one.total() + 1e-3) << "a right angle slows down";
    EXPECT_LT(corner.total(), one.total() + 2 * 10.0 / 200) << "but not to a full stop (junction deviation 0.01 mm)";
    const MachineTime stop = run({"G1 X20 F600", "G4 P0.25", "G1 X30"});
    EXPECT_NEAR(stop.total() - one.total(), 0.25 + 10.0 / 200, 1e-9) << "a dwell stops the planner";
    const MachineTime gun = run({"M3 S600", "G4 P0.5", "M5", "M0"});
    EXPECT_DOUBLE_EQ(gun.spinUp, 0.5);
    EXPECT_EQ(gun.pauses, 1);
    // A long line of short moves cannot outrun what the buffer lets it stop from: with one
    // block of lookahead every block must stop; with 15 they flow.
    std::vector<std::string> many;
    for (int i = 1; i <= 200; ++i) many.push_back("G1 X" + formatMm(10 + 0.1 * i) + " F3000");
    const double flowing = estimateMachineTime([&] { auto v = head; v.insert(v.end(), many.begin(), many.end()); return v; }(), p, nullptr, 0, 15).total();
    const double starved = estimateMachineTime([&] { auto v = head; v.insert(v.end(), many.begin(), many.end()); return v; }(), p, nullptr, 0, 1).total();
    EXPECT_GT(starved, 1.5 * flowing);
}

// Issue 32: the job's clock from where the machine stands. Each ink starts where the one before
// left the needle (its first travel timed, not skipped), and the travel from a position to the
// first row is the climb to the safe height and the move across, each from rest to rest.
TEST(MachineTimeEstimate, TheJobsTimeIncludesTheTravelBetweenInksAndToTheStart) {
    const MachineProfile p;
    auto job = buildJob(smallMaps(), p, {1.045, 10, 10}, {});
    ASSERT_TRUE(job.ok()) << job.error().message;
    ASSERT_EQ(job->inks.size(), 2u);
    // The second ink's first travel (from where the cyan ended, at the safe height) is timed.
    const MachineTime alone = estimateMachineTime(job->inks[1].gcode, p, nullptr, 0);
    EXPECT_GT(job->inks[1].time.travel, alone.travel + 1e-3);
    EXPECT_NEAR(job->inks[1].time.total(), estimateJobTime(*job, p).total() - job->inks[0].time.total(), 1e-9);
    const auto end0 = programEndPosition(job->inks[0].gcode);
    ASSERT_TRUE(end0);
    EXPECT_DOUBLE_EQ((*end0)[2], 5.0) << "an ink ends at the safe height";
    // From (0, 0, 0): up 5 mm at Z's 30 mm/s and 1500 mm/s², then to (10, 10.095) with each axis
    // within its 50 mm/s and 200 mm/s² (GRBL's limits per axis: more along the diagonal).
    auto trapezoid = [](double L, double v, double a) { return L >= v * v / a ? L / v + v / a : 2 * std::sqrt(L / a); };
    const double diag = std::hypot(10, 10.095), along = std::max(10.0, 10.095) / diag;
    const double up = trapezoid(5, 1800 / 60.0, 1500), across = trapezoid(diag, 3000 / 60.0 / along, 200 / along);
    const MachineTime t = travelToStart(*job, p, {0, 0, 0});
    EXPECT_NEAR(t.z + t.travel, up + across, 1e-6);
    EXPECT_NEAR(t.tattooing + t.hovering + t.spinUp + t.dwell, 0.0, 1e-9) << "nothing but the travel";
    // Already above the first row at the safe height: nothing to travel.
    EXPECT_NEAR(travelToStart(*job, p, {10, 10.095, 5}).total(), 0.0, 1e-9);
    // On a controller with GRBL's stock Z ($112=600 mm/min, $122=50 mm/s²) the climb is slower.
    MachineProfile stock = p;
    stock.zFeedMmPerMin = 600, stock.zAccelMmPerS2 = 50;
    EXPECT_NEAR(travelToStart(*job, stock, {0, 0, 0}).z, trapezoid(5, 10, 50), 1e-6);
}

// Issue 32: the exported .nc ends with a program end and wraps its comments between words
// within GRBL's 80-character line (LinuxCNC's rs274 said "File ended with no percent sign or
// program end"; a note was cut mid-word: "set work zero on the s)").
TEST(Fabrication, TheExportedProgramEndsWithM2AndWrapsItsCommentsBetweenWords) {
    auto job = buildJob(smallMaps(), MachineProfile{}, {1.045, 10, 10}, {});
    ASSERT_TRUE(job.ok());
    const std::string nc = plainGcode(*job);
    std::vector<std::string> lines;
    for (std::size_t pos = 0; pos < nc.size();) {
        const std::size_t e = nc.find('\n', pos);
        lines.push_back(nc.substr(pos, e - pos));
        pos = e + 1;
    }
    ASSERT_FALSE(lines.empty());
    EXPECT_EQ(lines.back(), "M2");
    for (const std::string& l : lines) EXPECT_LT(l.size(), 80u) << l;
    // The note's lines follow the header, up to the first ink's own comment.
    ASSERT_EQ(lines[0].rfind("(Skin-Screen Studio job: 2 inks", 0), 0u) << lines[0];
    std::string comments;
    for (std::size_t i = 1; i < lines.size() && lines[i].rfind("(Skin-Screen Studio: ink", 0) != 0; ++i) {
        ASSERT_TRUE(lines[i].front() == '(' && lines[i].back() == ')') << lines[i];
        comments += (comments.empty() ? "" : " ") + lines[i].substr(1, lines[i].size() - 2);
    }
    std::string words; // the note as a comment can hold it: '(' ')' are word breaks, ';' a comma
    for (char c : job->surfaceNote) {
        const bool gap = c == '(' || c == ')' || c == ' ';
        if (c == ';') words += ',';
        if (!gap && c != ';') words += c;
        else if (!words.empty() && words.back() != ' ') words += ' ';
    }
    EXPECT_GT(job->surfaceNote.size(), 77u) << "the note needs two lines";
    EXPECT_EQ(comments, words) << "every word of the note, none cut";
    EXPECT_TRUE(checkProgram(lines, MachineProfile{}, nullptr, 0).ok());
    // The wrapping itself: between words, a word longer than a line split, forbidden bytes out.
    EXPECT_EQ(gcodeCommentLines("set work zero on the skin surface", 20),
              (std::vector<std::string>{"(set work zero on)", "(the skin surface)"}));
    EXPECT_EQ(gcodeCommentLines("a (b) c;d", 79), (std::vector<std::string>{"(a b c, d)"}));
    EXPECT_EQ(gcodeCommentLines(std::string(30, 'x'), 12), (std::vector<std::string>{"(xxxxxxxxxx)", "(xxxxxxxxxx)", "(xxxxxxxxxx)"}));
    EXPECT_TRUE(gcodeCommentLines("   ").empty());
}
