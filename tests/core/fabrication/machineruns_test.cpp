// The runs that tattoo nothing: the frame (the outline of the tattooed area at the safe height)
// and the air run (the job's route at the safe height), both with the gun off.
#include <skinscreen/fabrication/gcodeinterpreter.h>
#include <skinscreen/fabrication/machineruns.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace skinscreen;

namespace {

// Two inks over two separate blobs (one per corner region), random liftoffs; optionally over a
// height map (a sine bump) with a cartridge offset on the second ink.
TattooJob blobsJob(unsigned seed, bool heightMap) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0, 1);
    LiftoffMaps m;
    m.width = 70, m.height = 50, m.inkIds = {"C", "K"}, m.inkNames = {"Cyan", "Black"};
    for (int k = 0; k < 2; ++k) {
        std::vector<float> l(std::size_t(m.width) * m.height, NAN);
        const double cx = k ? 50 : 18, cy = k ? 34 : 14, r = 9 + 4 * u(rng);
        for (int y = 0; y < m.height; ++y)
            for (int x = 0; x < m.width; ++x)
                if (std::hypot(x - cx, (y - cy) * 1.1) < r && u(rng) < 0.8) l[std::size_t(y) * m.width + x] = 0.5f + 0.4f * std::floor(u(rng) * 5);
        m.liftoffMm.push_back(l);
    }
    MachineProfile p;
    p.cartridgeZOffsetMm = {{"K", 0.35}};
    HeightMap hm;
    JobOptions o;
    if (heightMap) {
        hm.nx = 12, hm.ny = 10, hm.x0 = 0, hm.y0 = 0, hm.dx = 4, hm.dy = 3, hm.source = "test";
        for (int j = 0; j < hm.ny; ++j)
            for (int i = 0; i < hm.nx; ++i) hm.z.push_back(1.5 * std::sin(0.4 * i) * std::cos(0.3 * j));
        o.heightMap = &hm;
    }
    auto job = buildJob(m, p, {m.width * 0.209, 5, 5}, o);
    EXPECT_TRUE(job.ok()) << job.error().message;
    return *job;
}

// The safe height as written: to the µm, rounded up (a height map's maximum is rarely a whole µm).
double safeZ(const TattooJob& j) {
    return std::ceil(((j.heightMap ? j.heightMap->maxZ() : 0.0) + j.profile.safeHeightMm) * 1000.0 - 1e-6) / 1000.0;
}

// Every XY move of a program: its ends, the gun, the feed, and whether Z stayed at `z`.
struct Path {
    std::vector<std::array<double, 2>> xy; // the end of each XY move, in order
    std::vector<double> feeds;
    bool gunEverOn = false, allAtZ = true;
};
Path pathOf(const std::vector<std::string>& lines, double z) {
    Path p;
    GcodeInterpreter gi;
    for (const std::string& l : lines) {
        auto st = gi.execute(l);
        EXPECT_TRUE(st.ok()) << l;
        if (!st) continue;
        p.gunEverOn |= st->gun;
        if (!st->motion() || !st->movesXY()) continue;
        p.xy.push_back({st->to[0], st->to[1]});
        p.feeds.push_back(st->kind == GcodeStep::Kind::Rapid ? -1 : st->feed);
        if (std::abs(st->to[2] - z) > 1e-9 || std::abs(st->from[2] - z) > 1e-9) p.allAtZ = false;
    }
    return p;
}

bool insideConvex(const std::vector<std::array<double, 2>>& h, const std::array<double, 2>& q) {
    for (std::size_t i = 0; i < h.size(); ++i) {
        const auto& a = h[i];
        const auto& b = h[(i + 1) % h.size()];
        if ((b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0]) < -1e-6) return false;
    }
    return true;
}

} // namespace

TEST(MachineRuns, TheFrameTracesTheTattooedAreaAtTheSafeHeightWithTheGunOff) {
    for (bool hm : {false, true}) {
        const TattooJob job = blobsJob(21, hm);
        const auto pts = tattooedPoints(job);
        ASSERT_GT(pts.size(), 100u);
        double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
        for (const auto& q : pts) x0 = std::min(x0, q[0]), x1 = std::max(x1, q[0]), y0 = std::min(y0, q[1]), y1 = std::max(y1, q[1]);
        // Bounding box: its four corners, closed, at the safe height, gun off.
        auto box = frameJob(job, FrameShape::BoundingBox);
        ASSERT_TRUE(box.ok()) << box.error().message;
        ASSERT_EQ(box->inks.size(), 1u);
        EXPECT_TRUE(box->inks[0].operatorMessage.empty());
        const Path b = pathOf(box->inks[0].gcode, safeZ(job));
        EXPECT_FALSE(b.gunEverOn);
        EXPECT_TRUE(b.allAtZ) << "hm " << hm;
        ASSERT_EQ(b.xy.size(), 5u); // to the first corner, then four sides
        EXPECT_NEAR(b.xy.front()[0], b.xy.back()[0], 1e-9);
        EXPECT_NEAR(b.xy.front()[1], b.xy.back()[1], 1e-9);
        for (const auto& c : b.xy) {
            EXPECT_TRUE(std::abs(c[0] - x0) < 1e-3 || std::abs(c[0] - x1) < 1e-3) << c[0];
            EXPECT_TRUE(std::abs(c[1] - y0) < 1e-3 || std::abs(c[1] - y1) < 1e-3) << c[1];
        }
        for (std::size_t i = 2; i < b.feeds.size(); ++i) EXPECT_NEAR(b.feeds[i], 1200, 1e-9);
        EXPECT_GT(box->estimatedSeconds(), 0.0);
        // The hull: every tattooed point inside, every vertex a tattooed point, smaller than the box.
        auto hull = frameJob(job, FrameShape::ConvexHull);
        ASSERT_TRUE(hull.ok()) << hull.error().message;
        const Path h = pathOf(hull->inks[0].gcode, safeZ(job));
        EXPECT_FALSE(h.gunEverOn);
        EXPECT_TRUE(h.allAtZ);
        std::vector<std::array<double, 2>> poly(h.xy.begin(), h.xy.end() - 1);
        ASSERT_GE(poly.size(), 4u);
        for (const auto& q : pts) ASSERT_TRUE(insideConvex(poly, q)) << q[0] << ", " << q[1];
        for (const auto& v : poly)
            EXPECT_TRUE(std::any_of(pts.begin(), pts.end(), [&](const auto& q) { return std::hypot(q[0] - v[0], q[1] - v[1]) < 1e-3; }));
        double area = 0;
        for (std::size_t i = 0; i < poly.size(); ++i)
            area += poly[i][0] * poly[(i + 1) % poly.size()][1] - poly[(i + 1) % poly.size()][0] * poly[i][1];
        EXPECT_LT(0.5 * area, 0.8 * (x1 - x0) * (y1 - y0)); // two blobs on a diagonal: the hull is far smaller
        // The frame passes the same check as any job against the profile in use.
        EXPECT_TRUE(checkJobWithin(*hull, job.profile).ok());
    }
    TattooJob empty = blobsJob(21, false);
    for (JobInk& i : empty.inks) i.gcode = {"G21 G90 G94", "M5", "G0 Z5.000"};
    EXPECT_FALSE(frameJob(empty, FrameShape::BoundingBox).ok());
}

TEST(MachineRuns, AnAirRunFollowsTheJobsRouteAtTheSafeHeightWithTheGunOff) {
    for (bool hm : {false, true}) {
        const TattooJob job = blobsJob(22, hm);
        auto air = airRunJob(job);
        ASSERT_TRUE(air.ok()) << air.error().message;
        ASSERT_EQ(air->inks.size(), job.inks.size());
        for (std::size_t k = 0; k < job.inks.size(); ++k) {
            EXPECT_EQ(air->inks[k].operatorMessage, job.inks[k].operatorMessage);
            const Path a = pathOf(air->inks[k].gcode, safeZ(job));
            const Path o = pathOf(job.inks[k].gcode, safeZ(job));
            EXPECT_FALSE(a.gunEverOn);
            EXPECT_TRUE(o.gunEverOn);
            EXPECT_TRUE(a.allAtZ);
            // The same XY route at the same feeds (the moves that only change Z are gone).
            ASSERT_EQ(a.xy.size(), o.xy.size()) << "ink " << k;
            for (std::size_t i = 0; i < a.xy.size(); ++i) {
                ASSERT_NEAR(a.xy[i][0], o.xy[i][0], 1e-9);
                ASSERT_NEAR(a.xy[i][1], o.xy[i][1], 1e-9);
                ASSERT_NEAR(a.feeds[i], o.feeds[i], 1e-9);
            }
            const MachineTime t = air->inks[k].time;
            EXPECT_EQ(t.tattooing, 0.0);
            EXPECT_EQ(t.spinUp, 0.0);
            EXPECT_GT(t.total(), 0.5 * job.inks[k].time.tattooing); // the route at the tattoo feed
        }
        EXPECT_TRUE(checkJobWithin(*air, job.profile).ok());
    }
}
