// Functional traces beside the colours: a constant-liftoff conductive trace in its own pass, a
// clearance the colour inks keep, and the resistance estimate R = sheet resistance × length / width.
#include <skinscreen/fabrication/job.h>
#include <skinscreen/fabrication/jobbuilder.h>
#include <skinscreen/library/library.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace skinscreen;

namespace {

// A design of one colour everywhere, and an L-shaped trace mask over it.
Image solid(int w, int h) { return Image::filled(w, h, 0.0f, 0.6f, 0.85f, 1); }
Image lTrace(int w, int h, int thick) {
    Image m = Image::filled(w, h, 1, 1, 1, 0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if ((y >= h / 2 && y < h / 2 + thick && x >= w / 8 && x < w - w / 8) || (x >= w / 8 && x < w / 8 + thick && y >= h / 8 && y < h / 2 + thick)) {
                float* p = m.pixel(x, y);
                p[0] = p[1] = p[2] = 0, p[3] = 1;
            }
    return m;
}

} // namespace

TEST(Trace, ResistanceFollowsLengthOverWidthTimesSheetResistance) {
    // 1000 pixels of 0.209 × 0.189 mm = 39.5 mm²; 0.5 mm wide: 79.0 mm long, 158 squares.
    const TraceFigures f = traceFigures(1000, 0.209, 0.189, 0.5, 12.5);
    EXPECT_NEAR(f.areaMm2, 39.501, 1e-3);
    EXPECT_NEAR(f.lengthMm, 79.002, 1e-3);
    EXPECT_NEAR(f.squares, 158.004, 1e-3);
    EXPECT_NEAR(f.resistanceOhm, 12.5 * 158.004, 1e-2);
    // Twice as wide: the same area holds half the length and a quarter of the squares.
    EXPECT_NEAR(traceFigures(1000, 0.209, 0.189, 1.0, 12.5).resistanceOhm, f.resistanceOhm / 4, 1e-6);
    EXPECT_EQ(traceFigures(1000, 0.209, 0.189, 0.5, 0).resistanceOhm, 0.0);
}

TEST(Trace, TheSkeletonMeasuresATracesLengthWhateverItsWidth) {
    // A horizontal bar 100 pixels long, 1, 3 and 6 rows thick; a diagonal.
    for (int thick : {1, 3, 6}) {
        std::vector<std::uint8_t> on(120 * 20, 0);
        for (int y = 5; y < 5 + thick; ++y)
            for (int x = 10; x < 110; ++x) on[std::size_t(y) * 120 + x] = 1;
        EXPECT_NEAR(skeletonLengthMm(on, 120, 20, 0.2, 0.2), 100 * 0.2, 8 * 0.2) << thick;
    }
    std::vector<std::uint8_t> diag(60 * 60, 0);
    for (int i = 5; i < 55; ++i)
        for (int k = 0; k < 4; ++k) diag[std::size_t(i) * 60 + i + k] = 1; // a 45° trace about 3 pixels wide
    EXPECT_NEAR(skeletonLengthMm(diag, 60, 60, 0.2, 0.2), 50 * 0.2 * std::sqrt(2.0), 1.5);
}

TEST(Trace, TheTraceIsItsOwnPassAtOneLiftoffAndTheColoursKeepTheirClearance) {
    JobRequest r;
    r.device = referenceDevice();
    r.substrate = *findSubstrate("monk-03");
    r.placement = {20, 10, 10};
    const Image design = solid(200, 150);
    for (double clearance : {0.0, 0.6}) {
        TraceRequest t;
        t.mask = lTrace(200, 150, 6);
        t.liftoffMm = 1.3;
        t.lineWidthMm = 0.6;
        t.sheetResistanceOhmPerSquare = 10;
        t.clearanceMm = clearance;
        r.trace = t;
        auto job = buildJobFromDesign(design, r);
        ASSERT_TRUE(job.ok()) << job.error().message;
        ASSERT_TRUE(job->trace.has_value());
        EXPECT_EQ(job->inks.back().id, "E") << "the trace is tattooed last, in its own pass";
        EXPECT_FALSE(job->inks.back().operatorMessage.empty());
        auto maps = liftoffMapsFromJob(*job);
        ASSERT_TRUE(maps.ok()) << maps.error().message;
        const std::size_t e = maps->inkIds.size() - 1;
        ASSERT_EQ(maps->inkIds[e], "E");
        std::size_t tracePixels = 0, colourOnTrace = 0, colourNear = 0;
        const double pitch = job->profile.pixelPitchMm, ls = job->profile.lineSpacingMm;
        for (int y = 0; y < maps->height; ++y)
            for (int x = 0; x < maps->width; ++x) {
                const std::size_t i = std::size_t(y) * maps->width + x;
                const float l = maps->liftoffMm[e][i];
                if (std::isfinite(l)) {
                    ++tracePixels;
                    EXPECT_NEAR(l, 1.3, 1e-3) << "every trace pixel at the chosen liftoff";
                }
                bool colour = false;
                for (std::size_t k = 0; k < e; ++k) colour |= std::isfinite(maps->liftoffMm[k][i]);
                if (!colour) continue;
                if (std::isfinite(l)) ++colourOnTrace;
                // Within the clearance of any trace pixel?
                for (int dy = -4; dy <= 4; ++dy)
                    for (int dx = -4; dx <= 4; ++dx) {
                        const int u = x + dx, v = y + dy;
                        if (u < 0 || v < 0 || u >= maps->width || v >= maps->height) continue;
                        if (std::isfinite(maps->liftoffMm[e][std::size_t(v) * maps->width + u]) &&
                            std::hypot(dx * pitch, dy * ls) <= clearance - 1e-9)
                            ++colourNear;
                    }
            }
        EXPECT_GT(tracePixels, 300u);
        EXPECT_EQ(colourOnTrace, 0u) << "no colour ink on the trace";
        EXPECT_EQ(colourNear, 0u) << "no colour ink within the clearance";
        // The L's centre line: about 14.7 mm across and 5.9 mm up (0.1 mm per design pixel).
        EXPECT_NEAR(job->trace->lengthMm, 20.6, 1.5);
        EXPECT_NEAR(job->trace->resistanceOhm, 10 * job->trace->lengthMm / 0.6, 1e-6);
        EXPECT_NEAR(job->trace->squares, job->trace->lengthMm / 0.6, 1e-9);
        // The job file keeps the trace's figures.
        auto back = parseJobJson(jobToJson(*job), "t.json");
        ASSERT_TRUE(back.ok()) << back.error().message;
        ASSERT_TRUE(back->trace.has_value());
        EXPECT_NEAR(back->trace->resistanceOhm, job->trace->resistanceOhm, 1e-9);
        EXPECT_EQ(back->trace->inkId, "E");
    }
    // A trace on an ink id the colours use, or an empty mask: clear errors.
    TraceRequest bad;
    bad.mask = lTrace(200, 150, 6);
    bad.inkId = "C";
    r.trace = bad;
    EXPECT_FALSE(buildJobFromDesign(design, r).ok());
    bad.inkId = "E";
    bad.mask = Image::filled(200, 150, 1, 1, 1, 1);
    r.trace = bad;
    auto empty = buildJobFromDesign(design, r);
    ASSERT_FALSE(empty.ok());
    EXPECT_NE(empty.error().message.find("nothing to tattoo"), std::string::npos);
}
