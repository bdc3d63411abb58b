#include <skinscreen/fabrication/timeestimate.h>

#include <skinscreen/fabrication/gcodeinterpreter.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace skinscreen {
namespace {

enum class Category { Tattooing, Hovering, Travel, Z };

struct Block {
    double length = 0, nominal = 0, accel = 0; // mm, mm/s, mm/s²
    double maxEntrySqr = 0;                    // from the junction with the previous block
    bool afterSync = true;                     // the planner was empty before it
    bool beforeSync = false;                   // the planner empties after it
    Category category = Category::Travel;
    std::size_t line = 0;
    bool rapid = false;
    double rate = 0; // the axes' limit along it
};

// GRBL's limit_value_by_axis_maximum: the largest value along `u` no axis exceeds.
double limitByAxes(const std::array<double, 3>& maxima, const std::array<double, 3>& u) {
    double v = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a)
        if (std::abs(u[a]) > 1e-12) v = std::min(v, maxima[a] / std::abs(u[a]));
    return v;
}

double trapezoidSeconds(double L, double v0, double v1, double vn, double a) {
    if (L <= 0) return 0;
    v0 = std::min(v0, vn), v1 = std::min(v1, vn);
    const double da = (vn * vn - v0 * v0) / (2 * a), dd = (vn * vn - v1 * v1) / (2 * a);
    if (da + dd <= L) return (vn - v0) / a + (vn - v1) / a + (L - da - dd) / vn;
    const double vp = std::sqrt(std::max(0.0, (2 * a * L + v0 * v0 + v1 * v1) / 2));
    return std::max(0.0, (vp - v0) / a) + std::max(0.0, (vp - v1) / a);
}

} // namespace

MachineTime& MachineTime::operator+=(const MachineTime& o) {
    tattooing += o.tattooing, hovering += o.hovering, travel += o.travel, z += o.z, spinUp += o.spinUp, dwell += o.dwell;
    pauses += o.pauses;
    tattooLengthMm += o.tattooLengthMm, hoverLengthMm += o.hoverLengthMm, travelLengthMm += o.travelLengthMm;
    return *this;
}

MachineTime estimateMachineTime(const std::vector<std::string>& lines, const MachineProfile& profile, const HeightMap* hm,
                                double cartridgeOffsetMm, int plannerBlocks, std::vector<LineTime>* perLine,
                                const std::array<double, 3>* start) {
    MachineTime t;
    if (perLine) perLine->assign(lines.size(), LineTime{});
    const std::array<double, 3> maxRate{profile.rapidMmPerMin / 60.0, profile.rapidMmPerMin / 60.0, profile.zFeedMmPerMin / 60.0};
    const std::array<double, 3> accel{profile.xyAccelMmPerS2, profile.xyAccelMmPerS2, profile.zAccelMmPerS2};
    const double jd = profile.junctionDeviationMm;
    std::vector<Block> blocks;
    blocks.reserve(lines.size());
    std::array<double, 3> prevUnit{0, 0, 0};
    double prevNominal = 0;
    bool sync = true, lastWasGunOn = false;
    GcodeInterpreter gi;
    if (start) gi.setPosition((*start)[0], (*start)[1], (*start)[2]);
    for (std::size_t ln = 0; ln < lines.size(); ++ln) {
        auto st = gi.execute(lines[ln]);
        if (!st) continue; // a program that passed checkProgram has none
        const bool spindleChange = st->spindleChange;
        if (spindleChange || st->kind == GcodeStep::Kind::Dwell || st->kind == GcodeStep::Kind::Pause || st->pause) {
            if (!blocks.empty()) blocks.back().beforeSync = true;
            sync = true;
        }
        if (st->kind == GcodeStep::Kind::Dwell) {
            (lastWasGunOn ? t.spinUp : t.dwell) += st->seconds;
            if (perLine)
                (*perLine)[ln] = {float(st->seconds), lastWasGunOn ? LineTime::What::SpinUp : LineTime::What::Dwell, false};
        }
        if (st->kind == GcodeStep::Kind::Pause || st->pause) ++t.pauses;
        if (spindleChange) lastWasGunOn = st->gun;
        else if (st->kind != GcodeStep::Kind::None) lastWasGunOn = false;
        if (!st->motion()) continue;
        const double* a = st->from;
        const double* b = st->to;
        if (std::isnan(a[0]) || std::isnan(a[1]) || std::isnan(a[2]) || std::isnan(b[0]) || std::isnan(b[1]) || std::isnan(b[2])) {
            sync = true; // from an unknown position: nothing to plan it against
            continue;
        }
        const std::array<double, 3> d{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
        const double L = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        if (L < 1e-9) continue;
        const std::array<double, 3> u{d[0] / L, d[1] / L, d[2] / L};
        Block blk;
        blk.length = L;
        blk.line = ln;
        blk.rapid = st->kind == GcodeStep::Kind::Rapid;
        const double rapid = limitByAxes(maxRate, u);
        blk.nominal = st->kind == GcodeStep::Kind::Rapid ? rapid : std::min(st->feed / 60.0, rapid);
        blk.rate = rapid;
        blk.accel = limitByAxes(accel, u);
        const double xy = std::hypot(d[0], d[1]);
        const double tip = std::max(a[2], b[2]) - cartridgeOffsetMm - (hm ? hm->at(b[0], b[1]) : 0.0);
        if (xy <= profile.skinTransitionMm() && std::abs(d[2]) > 1e-9) blk.category = Category::Z;
        else if (!st->gun || st->kind == GcodeStep::Kind::Rapid) blk.category = Category::Travel;
        else if (tip <= profile.liftoff.maxMm + 1e-3) blk.category = Category::Tattooing;
        else blk.category = Category::Hovering;
        if (blk.category == Category::Tattooing) t.tattooLengthMm += xy;
        else if (blk.category == Category::Hovering) t.hoverLengthMm += xy;
        else if (blk.category == Category::Travel) t.travelLengthMm += L;
        blk.afterSync = sync;
        if (sync) {
            blk.maxEntrySqr = 0;
        } else {
            // GRBL 1.1's junction speed from the junction deviation (planner.c, plan_buffer_line).
            const double cosTheta = -(prevUnit[0] * u[0] + prevUnit[1] * u[1] + prevUnit[2] * u[2]);
            double junctionSqr;
            if (cosTheta > 0.999999) {
                junctionSqr = 0; // a reversal
            } else if (cosTheta < -0.999999) {
                junctionSqr = std::numeric_limits<double>::infinity(); // straight on
            } else {
                std::array<double, 3> ju{u[0] - prevUnit[0], u[1] - prevUnit[1], u[2] - prevUnit[2]};
                const double n = std::sqrt(ju[0] * ju[0] + ju[1] * ju[1] + ju[2] * ju[2]);
                for (double& c : ju) c /= n;
                const double ja = limitByAxes(accel, ju);
                const double sinHalf = std::sqrt(0.5 * (1.0 - cosTheta));
                junctionSqr = ja * jd * sinHalf / (1.0 - sinHalf);
            }
            blk.maxEntrySqr = std::min({junctionSqr, prevNominal * prevNominal, blk.nominal * blk.nominal});
        }
        sync = false;
        prevUnit = u;
        prevNominal = blk.nominal;
        blocks.push_back(blk);
    }
    if (!blocks.empty()) blocks.back().beforeSync = true;
    // Entry speeds: forward from the block before, backward from a stop at the end of what the
    // planner holds when the block starts (its buffer, or the next synchronisation).
    const std::size_t n = blocks.size(), B = std::size_t(std::max(1, plannerBlocks));
    std::vector<double> entrySqr(n + 1, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        double e = blocks[i].maxEntrySqr;
        if (i > 0 && !blocks[i].afterSync)
            e = std::min(e, entrySqr[i - 1] + 2 * blocks[i - 1].accel * blocks[i - 1].length);
        else
            e = 0;
        std::size_t j = i;
        while (j + 1 < n && j + 1 < i + B && !blocks[j].beforeSync) ++j;
        double exitSqr = 0; // the last block held must stop
        for (std::size_t k = j + 1; k-- > i + 1;) exitSqr = std::min(blocks[k].maxEntrySqr, exitSqr + 2 * blocks[k].accel * blocks[k].length);
        e = std::min(e, exitSqr + 2 * blocks[i].accel * blocks[i].length);
        entrySqr[i] = e;
    }
    for (std::size_t i = 0; i < n; ++i) {
        const Block& b = blocks[i];
        const double v0 = std::sqrt(entrySqr[i]);
        const double v1 = (b.beforeSync || i + 1 == n) ? 0.0 : std::sqrt(entrySqr[i + 1]);
        const double s = trapezoidSeconds(b.length, v0, v1, b.nominal, b.accel);
        LineTime::What what = LineTime::What::Travel;
        switch (b.category) {
        case Category::Tattooing: t.tattooing += s, what = LineTime::What::Tattooing; break;
        case Category::Hovering: t.hovering += s, what = LineTime::What::Hovering; break;
        case Category::Travel: t.travel += s; break;
        case Category::Z: t.z += s, what = LineTime::What::Z; break;
        }
        if (perLine)
            (*perLine)[b.line] = {float(s), what, b.rapid, float(b.length), float(b.nominal), float(b.rate), float(v0), float(v1),
                                  float(b.accel)};
    }
    return t;
}

namespace {

// A line's share at the overrides (fractions), added `weight` times into `t`.
void addLine(MachineTime& t, const LineTime& l, double feed, double rapid, double weight) {
    double s = l.seconds;
    const double k = l.rapid ? rapid : feed;
    if (l.length > 0 && l.accel > 0 && k != 1.0) {
        // GRBL scales the programmed speed (a G0's is the axes' rate) and keeps it within the rates.
        const double vn = std::min(double(l.nominal) * k, double(l.rate));
        s = trapezoidSeconds(l.length, std::min<double>(l.entry, vn), std::min<double>(l.exit, vn), vn, l.accel);
    }
    s *= weight;
    switch (l.what) {
    case LineTime::What::Nothing: break;
    case LineTime::What::Tattooing: t.tattooing += s; break;
    case LineTime::What::Hovering: t.hovering += s; break;
    case LineTime::What::Travel: t.travel += s; break;
    case LineTime::What::Z: t.z += s; break;
    case LineTime::What::SpinUp: t.spinUp += s; break;
    case LineTime::What::Dwell: t.dwell += s; break;
    }
}

double overrideFraction(double pct) { return std::clamp(pct, 1.0, 1000.0) / 100.0; }

} // namespace

MachineTime remainingTime(const std::vector<LineTime>& perLine, std::size_t from, double feedPct, double rapidPct) {
    MachineTime t;
    const double feed = overrideFraction(feedPct), rapid = overrideFraction(rapidPct);
    for (std::size_t i = from; i < perLine.size(); ++i) addLine(t, perLine[i], feed, rapid, 1.0);
    return t;
}

MachineTime remainingTimeAlong(const std::vector<LineTime>& perLine, double along, double feedPct, double rapidPct) {
    if (!(along > 0)) return remainingTime(perLine, 0, feedPct, rapidPct);
    const auto i = static_cast<std::size_t>(along);
    if (i >= perLine.size()) return {};
    MachineTime t = remainingTime(perLine, i + 1, feedPct, rapidPct);
    // Within a move the time is taken as proportional to the distance (its cruise dominates a
    // row; the trapezoid's ends are a fraction of a second).
    addLine(t, perLine[i], overrideFraction(feedPct), overrideFraction(rapidPct), 1.0 - (along - double(i)));
    return t;
}

Message durationText(double s) {
    const long total = std::lround(s);
    if (total < 60) return SKS_MSG("%1 s", total);
    const long h = total / 3600, m = (total % 3600) / 60;
    if (h == 0) return SKS_MSG("%1 min", m);
    return SKS_MSG("%1 h %2 min", h, m);
}

} // namespace skinscreen
