#include <skinscreen/fabrication/machineruns.h>

#include <skinscreen/common/numbers.h>
#include <skinscreen/fabrication/gcode.h>
#include <skinscreen/fabrication/gcodeinterpreter.h>
#include <skinscreen/fabrication/timeestimate.h>

#include <algorithm>
#include <cmath>

namespace skinscreen {
namespace {

// The safe height as the job's G-code writes it: to the µm, rounded up.
double safeZOf(const TattooJob& job) {
    return std::ceil(((job.heightMap ? job.heightMap->maxZ() : 0.0) + job.profile.safeHeightMm) * 1000.0 - 1e-6) / 1000.0;
}

// The derived job: the original's identity (profile, design, placement) with new inks, each
// estimated like a built job's (GRBL's planner) and checked like one.
Result<TattooJob> finish(const TattooJob& job, std::vector<JobInk> inks, const std::string& strategy) {
    TattooJob out = job;
    out.strategy = strategy;
    out.inks = std::move(inks);
    const HeightMap* hm = job.heightMap ? &*job.heightMap : nullptr;
    for (JobInk& ink : out.inks) {
        const double off = inkCartridgeOffset(out, ink);
        if (Status s = checkProgram(ink.gcode, job.profile, hm, off); !s) return s.error();
        ink.time = estimateMachineTime(ink.gcode, job.profile, hm, off);
        ink.estimatedSeconds = ink.time.total();
        ink.tattooLengthMm = 0;
        ink.travelLengthMm = ink.time.travelLengthMm;
        ink.resumePoints.clear();
        ink.pixels = 0;
    }
    return out;
}

} // namespace

std::vector<std::array<double, 2>> tattooedPoints(const TattooJob& job) {
    std::vector<std::array<double, 2>> pts;
    const HeightMap* hm = job.heightMap ? &*job.heightMap : nullptr;
    for (const JobInk& ink : job.inks) {
        const double off = job.profile.cartridgeOffset(ink.id);
        GcodeInterpreter gi;
        for (const std::string& line : ink.gcode) {
            auto st = gi.execute(line);
            if (!st || st->kind != GcodeStep::Kind::Linear || !st->gun || !st->movesXY()) continue;
            const double* a = st->from;
            const double* b = st->to;
            if (std::isnan(a[0]) || std::isnan(a[1]) || std::isnan(a[2])) continue;
            const double tipA = a[2] - off - (hm ? hm->at(a[0], a[1]) : 0.0), tipB = b[2] - off - (hm ? hm->at(b[0], b[1]) : 0.0);
            if (std::min(tipA, tipB) > job.profile.liftoff.maxMm + 1e-3) continue; // hovering
            pts.push_back({a[0], a[1]});
            pts.push_back({b[0], b[1]});
        }
    }
    return pts;
}

std::vector<std::array<double, 2>> convexHull(std::vector<std::array<double, 2>> p) {
    std::sort(p.begin(), p.end());
    p.erase(std::unique(p.begin(), p.end()), p.end());
    if (p.size() < 3) return p;
    auto cross = [](const std::array<double, 2>& o, const std::array<double, 2>& a, const std::array<double, 2>& b) {
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
    };
    std::vector<std::array<double, 2>> h(2 * p.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < p.size(); ++i) { // lower chain
        while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
        h[k++] = p[i];
    }
    for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) { // upper chain
        while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
        h[k++] = p[i];
    }
    h.resize(k - 1); // the last point is the first
    return h;
}

Result<TattooJob> frameJob(const TattooJob& job, FrameShape shape, double feed) {
    if (!(feed > 0)) return makeError(ErrorCode::InvalidArgument, SKS_MSG("the frame's feed must be positive"));
    std::vector<std::array<double, 2>> pts = tattooedPoints(job);
    if (pts.empty()) return makeError(ErrorCode::InvalidArgument, SKS_MSG("the job tattoos nothing: there is no outline to frame"));
    std::vector<std::array<double, 2>> outline;
    if (shape == FrameShape::ConvexHull) {
        outline = convexHull(std::move(pts));
    } else {
        double x0 = pts[0][0], x1 = x0, y0 = pts[0][1], y1 = y0;
        for (const auto& q : pts) x0 = std::min(x0, q[0]), x1 = std::max(x1, q[0]), y0 = std::min(y0, q[1]), y1 = std::max(y1, q[1]);
        outline = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    }
    auto mm = [](double v) { return formatFixed(v, 3); };
    const double f = std::min(feed, job.profile.maxFeedMmPerMin);
    JobInk ink;
    ink.id = "frame";
    ink.name = "Frame";
    ink.gcode = {"(Skin-Screen frame: " + std::string(shape == FrameShape::ConvexHull ? "convex hull" : "bounding box") +
                     ", safe height, gun off)",
                 "G21 G90 G94", "M5", "G0 Z" + mm(safeZOf(job)),
                 "G0 X" + mm(outline[0][0]) + " Y" + mm(outline[0][1])};
    for (std::size_t i = 1; i <= outline.size(); ++i) {
        const auto& q = outline[i % outline.size()];
        ink.gcode.push_back("G1 X" + mm(q[0]) + " Y" + mm(q[1]) + (i == 1 ? " F" + formatFixed(f, 0) : std::string()));
    }
    return finish(job, {std::move(ink)}, "frame");
}

Result<TattooJob> airRunJob(const TattooJob& job) {
    const std::string safe = formatFixed(safeZOf(job), 3);
    std::vector<JobInk> inks;
    for (const JobInk& src : job.inks) {
        JobInk ink = src;
        ink.gcode.clear();
        for (std::size_t n = 0; n < src.gcode.size(); ++n) {
            auto parsed = parseGrblLine(src.gcode[n]);
            if (!parsed)
                return makeError(ErrorCode::InvalidArgument, SKS_MSG("ink %1, G-code line %2: %3", src.id, n + 1, parsed.error()));
            if (parsed->empty) {
                ink.gcode.push_back(src.gcode[n]); // comments and messages as they were
                continue;
            }
            const bool dwell = std::any_of(parsed->words.begin(), parsed->words.end(),
                                           [](const auto& w) { return w.first == 'G' && w.second == 4; });
            if (dwell) continue; // the gun's spin-up: no gun
            std::string out;
            for (auto [w, v] : parsed->words) {
                if ((w == 'M' && v == 3) || w == 'S') continue;
                if (!out.empty()) out += ' ';
                out += w;
                out += w == 'Z' ? safe : w == 'X' || w == 'Y' ? formatFixed(v, 3) : formatShortest(v);
            }
            if (!out.empty()) ink.gcode.push_back(out);
        }
        inks.push_back(std::move(ink));
    }
    return finish(job, std::move(inks), "air");
}

} // namespace skinscreen
