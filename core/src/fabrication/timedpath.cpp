#include <skinscreen/fabrication/timedpath.h>

#include <skinscreen/fabrication/gcodeinterpreter.h>

#include <algorithm>
#include <cmath>

namespace skinscreen {

double TimedInkPath::length(LineTime::What what) const {
    double L = 0;
    for (const TimedMove& m : moves)
        if (m.what == what) L += std::hypot(m.to[0] - m.from[0], m.to[1] - m.from[1]);
    return L;
}

std::array<double, 2> TimedInkPath::positionAt(double t) const {
    if (moves.empty()) return {0, 0};
    if (!(t > moves.front().start)) return moves.front().from;
    // The last move that has started by t.
    auto it = std::upper_bound(moves.begin(), moves.end(), t, [](double v, const TimedMove& m) { return v < m.start; });
    const TimedMove& m = *std::prev(it);
    if (t >= m.end || m.end <= m.start) return m.to;
    const double f = (t - m.start) / (m.end - m.start); // the cruise dominates a move: by time is near enough by distance
    return {m.from[0] + f * (m.to[0] - m.from[0]), m.from[1] + f * (m.to[1] - m.from[1])};
}

std::vector<TimedInkPath> timedPathOf(const TattooJob& job, int plannerBlocks) {
    std::vector<TimedInkPath> out;
    const HeightMap* hm = job.heightMap ? &*job.heightMap : nullptr;
    for (const JobInk& ink : job.inks) {
        TimedInkPath path;
        std::vector<LineTime> per;
        estimateMachineTime(ink.gcode, job.profile, hm, inkCartridgeOffset(job, ink), plannerBlocks, &per);
        GcodeInterpreter gi;
        double clock = 0;
        for (std::size_t i = 0; i < ink.gcode.size(); ++i) {
            const double seconds = i < per.size() ? per[i].seconds : 0.0;
            const auto step = gi.execute(ink.gcode[i]);
            if (step && step->motion() && std::isfinite(step->from[0]) && std::isfinite(step->from[1]) &&
                std::isfinite(step->to[0]) && std::isfinite(step->to[1]) &&
                std::hypot(step->to[0] - step->from[0], step->to[1] - step->from[1]) > 1e-9) {
                TimedMove m;
                m.from = {step->from[0], step->from[1]};
                m.to = {step->to[0], step->to[1]};
                m.what = i < per.size() ? per[i].what : LineTime::What::Travel;
                m.start = clock;
                m.end = clock + seconds;
                m.line = i;
                path.moves.push_back(m);
            }
            clock += seconds;
        }
        path.seconds = clock;
        out.push_back(std::move(path));
    }
    return out;
}

} // namespace skinscreen
