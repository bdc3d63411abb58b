#include <skinscreen/fabrication/fabrication.h>

#include <skinscreen/common/numbers.h>

#include <skinscreen/colorimetry/cie.h>
#include <skinscreen/common/csv.h>
#include <skinscreen/km/mixing.h>
#include <skinscreen/lut/separationlut.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>

namespace skinscreen {
namespace {

constexpr float kOff = std::numeric_limits<float>::quiet_NaN();

Error invalid(const Message& m) { return makeError(ErrorCode::InvalidArgument, m); }

bool finitePositive(double v) { return std::isfinite(v) && v > 0; }

// Time of a stop-to-stop move of length d at speed v (mm/s) and acceleration a: a trapezoid, or
// a triangle when the move is too short to reach v.
double moveSeconds(double d, double v, double a) {
    if (d <= 0) return 0;
    if (d < v * v / a) return 2.0 * std::sqrt(d / a);
    return d / v + v / a;
}

} // namespace

double MachineProfile::hoverBreakEvenMm() const {
    // Hovering a gap d costs t_h(d); retracting costs two Z moves between hover and safe height,
    // the spin-up and a rapid t_r(d). Both grow with d; hovering is slower per mm only when the
    // hover feed is below the rapid rate. Bisection on t_h(d) − t_r(d) (monotone in d).
    const double vh = hoverFeedMmPerMin / 60.0, vr = rapidMmPerMin / 60.0;
    const double fixed = 2 * moveSeconds(safeHeightMm - hoverHeightMm, zFeedMmPerMin / 60.0, zAccelMmPerS2) + gunSpinUpS;
    auto excess = [&](double d) { return moveSeconds(d, vh, xyAccelMmPerS2) - (fixed + moveSeconds(d, vr, xyAccelMmPerS2)); };
    if (excess(hoverMaxGapMm) <= 0) return hoverMaxGapMm;
    double lo = 0, hi = hoverMaxGapMm;
    for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (excess(mid) <= 0 ? lo : hi) = mid;
    }
    return lo;
}

double MachineProfile::cartridgeOffset(std::string_view inkId) const {
    for (const auto& [id, mm] : cartridgeZOffsetMm)
        if (id == inkId) return mm;
    return 0.0;
}

Status MachineProfile::validate() const {
    auto need = [](bool ok, const Message& what) { return ok ? Status() : Status(invalid(SKS_MSG_IN("skinscreen", "machine profile: %1").with(what))); };
    for (const Status& s : {need(finitePositive(bedWidthMm) && finitePositive(bedHeightMm) && bedWidthMm <= 2000 && bedHeightMm <= 2000, SKS_MSG_IN("skinscreen", "bed_mm must be two positive sizes up to 2000 mm")),
                            need(pixelPitchMm >= 0.02 && pixelPitchMm <= 5, SKS_MSG_IN("skinscreen", "pixel_pitch_mm must be 0.02-5")),
                            need(lineSpacingMm >= 0.02 && lineSpacingMm <= 5, SKS_MSG_IN("skinscreen", "line_spacing_mm must be 0.02-5")),
                            need(finitePositive(tattooFeedMmPerMin) && finitePositive(maxFeedMmPerMin) && tattooFeedMmPerMin <= maxFeedMmPerMin, SKS_MSG_IN("skinscreen", "tattoo_feed_mm_per_min must be positive and not above max_feed_mm_per_min")),
                            need(finitePositive(rapidMmPerMin) && finitePositive(zFeedMmPerMin) && zFeedMmPerMin <= maxFeedMmPerMin, SKS_MSG_IN("skinscreen", "rapid and Z feeds must be positive, Z feed not above the maximum")),
                            need(finitePositive(zAccelMmPerS2) && finitePositive(xyAccelMmPerS2), SKS_MSG_IN("skinscreen", "accelerations must be positive")),
                            need(std::isfinite(junctionDeviationMm) && junctionDeviationMm >= 0 && junctionDeviationMm <= 1, SKS_MSG_IN("skinscreen", "junction_deviation_mm must be 0-1 mm")),
                            need(liftoff.minMm > 0 && liftoff.maxMm > liftoff.minMm && liftoff.maxMm < 20, SKS_MSG_IN("skinscreen", "liftoff limits must satisfy 0 < min < max < 20 mm")),
                            need(std::isfinite(safeHeightMm) && safeHeightMm > liftoff.maxMm, SKS_MSG_IN("skinscreen", "safe_height_mm must be above the largest liftoff")),
                            need(std::isfinite(hoverHeightMm) && hoverHeightMm >= liftoff.maxMm + 0.5 - 1e-9 && hoverHeightMm < safeHeightMm, SKS_MSG_IN("skinscreen", "hover_height_mm must be at least 0.5 mm above the largest liftoff and below the safe height")),
                            need(finitePositive(hoverFeedMmPerMin) && hoverFeedMmPerMin <= maxFeedMmPerMin, SKS_MSG_IN("skinscreen", "hover_feed_mm_per_min must be positive and not above max_feed_mm_per_min")),
                            need(std::isfinite(hoverMaxGapMm) && hoverMaxGapMm >= 0 && hoverMaxGapMm <= 1000, SKS_MSG_IN("skinscreen", "hover_max_gap_mm must be 0-1000 mm")),
                            need(std::isfinite(maxZMm) && maxZMm >= safeHeightMm, SKS_MSG_IN("skinscreen", "max_z_mm must be at least the safe height")),
                            need(zStepMm >= 0.001 && zStepMm <= 0.1 && zStepMm * 4 < pixelPitchMm, SKS_MSG_IN("skinscreen", "z_step_mm must be 0.001-0.1 mm and well below the pixel pitch")),
                            need(gunSpindleS > 0 && gunSpindleS <= 100000, SKS_MSG_IN("skinscreen", "gun_spindle_s must be 1-100000")),
                            need(gunSpinUpS >= 0 && gunSpinUpS <= 10, SKS_MSG_IN("skinscreen", "gun_spin_up_s must be 0-10 s"))})
        if (!s) return s;
    for (const auto& [id, mm] : cartridgeZOffsetMm)
        if (!std::isfinite(mm) || std::abs(mm) > 1.0)
            return invalid(SKS_MSG_IN("skinscreen", "machine profile: cartridge Z offset of ink '%1' must be within +-1 mm").with(id));
    return {};
}

std::size_t LiftoffMaps::inkedPixels(int ink) const {
    std::size_t n = 0;
    for (float l : liftoffMm[static_cast<std::size_t>(ink)])
        n += std::isnan(l) ? 0 : 1;
    return n;
}

Result<MachineGrid> machineGrid(int w, int h, const Placement& pl, const MachineProfile& profile) {
    if (Status s = profile.validate(); !s) return s.error();
    if (w <= 0 || h <= 0) return invalid(SKS_MSG("the design is empty"));
    if (!finitePositive(pl.widthMm) || !std::isfinite(pl.xMm) || !std::isfinite(pl.yMm))
        return invalid(SKS_MSG("the design needs a positive width in mm and a finite position"));
    MachineGrid g;
    g.heightMm = pl.widthMm * h / w;
    g.columns = static_cast<int>(std::lround(pl.widthMm / profile.pixelPitchMm));
    g.rows = static_cast<int>(std::lround(g.heightMm / profile.lineSpacingMm));
    if (g.columns < 1 || g.rows < 1)
        return invalid(SKS_MSG("the design is smaller than one needle footprint; make it larger"));
    const double wMm = g.columns * profile.pixelPitchMm, hMm = g.rows * profile.lineSpacingMm;
    if (pl.xMm < 0 || pl.yMm < 0 || pl.xMm + wMm > profile.bedWidthMm + 1e-9 || pl.yMm + hMm > profile.bedHeightMm + 1e-9) {
        const auto mm = [](double v) { return Message::number(v, 4); };
        return invalid(SKS_MSG("the design (%1 x %2 mm at %3, %4 mm) does not fit on the %5 x %6 mm bed; make it smaller or move it",
                               mm(wMm), mm(hMm), mm(pl.xMm), mm(pl.yMm), mm(profile.bedWidthMm), mm(profile.bedHeightMm)));
    }
    return g;
}

LiftoffMaps liftoffMapsFromDesign(const Image& g, const SeparationLut& lut, const Device& device,
                                  const std::atomic<bool>* cancel, std::vector<std::vector<float>>* concentrations) {
    if (concentrations)
        concentrations->assign(std::size_t(device.inkCount()), std::vector<float>(g.pixelCount(), kOff));
    LiftoffMaps m;
    m.width = g.width;
    m.height = g.height;
    for (const Ink& ink : device.inks) {
        m.inkIds.push_back(ink.id);
        m.inkNames.push_back(ink.name);
        m.liftoffMm.emplace_back(g.pixelCount(), kOff);
    }
    float c[Device::kMaxInks];
    double cd[Device::kMaxInks];
    for (int y = 0; y < g.height; ++y) {
        if (cancel && cancel->load()) break;
        for (int x = 0; x < g.width; ++x) {
            const float* p = g.pixel(x, y);
            if (!(p[3] >= 0.5f)) continue;
            sampleLutConcentrations(lut, p[0], p[1], p[2], c);
            for (int k = 0; k < device.inkCount(); ++k) cd[k] = c[k];
            if (concentrations)
                for (int k = 0; k < device.inkCount(); ++k)
                    (*concentrations)[std::size_t(k)][std::size_t(y) * g.width + x] = c[k];
            const auto l = device.liftoffsFor(std::span<const double>(cd, static_cast<std::size_t>(device.inkCount())));
            for (int k = 0; k < device.inkCount(); ++k)
                if (l[static_cast<std::size_t>(k)])
                    m.liftoffMm[static_cast<std::size_t>(k)][static_cast<std::size_t>(y) * g.width + x] = float(*l[static_cast<std::size_t>(k)]);
        }
    }
    return m;
}

Result<LiftoffMaps> functionalInkMap(const Image& mask, const std::string& inkId, double liftoffMm,
                                     const MachineProfile& profile) {
    if (!(liftoffMm >= profile.liftoff.minMm && liftoffMm <= profile.liftoff.maxMm))
        return invalid(SKS_MSG("the functional-ink liftoff must be within the machine's %1-%2 mm", profile.liftoff.minMm, profile.liftoff.maxMm));
    LiftoffMaps m;
    m.width = mask.width;
    m.height = mask.height;
    m.inkIds = {inkId};
    m.inkNames = {inkId + " (functional)"};
    m.liftoffMm.emplace_back(mask.pixelCount(), kOff);
    for (int y = 0; y < mask.height; ++y)
        for (int x = 0; x < mask.width; ++x) {
            const float* p = mask.pixel(x, y);
            const double lum = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
            if (p[3] >= 0.5f && lum < 0.5)
                m.liftoffMm[0][static_cast<std::size_t>(y) * mask.width + x] = float(liftoffMm);
        }
    return m;
}

double HeightMap::at(double x, double y) const {
    if (nx <= 0 || ny <= 0) return 0;
    const double fx = std::clamp((x - x0) / dx, 0.0, double(nx - 1));
    const double fy = std::clamp((y - y0) / dy, 0.0, double(ny - 1));
    const int i = std::min(int(fx), std::max(0, nx - 2)), j = std::min(int(fy), std::max(0, ny - 2));
    const double tx = nx > 1 ? fx - i : 0, ty = ny > 1 ? fy - j : 0;
    auto Z = [&](int a, int b) { return z[static_cast<std::size_t>(std::min(b, ny - 1)) * nx + std::min(a, nx - 1)]; };
    return (1 - ty) * ((1 - tx) * Z(i, j) + tx * Z(i + 1, j)) + ty * ((1 - tx) * Z(i, j + 1) + tx * Z(i + 1, j + 1));
}

double HeightMap::maxZ() const { return z.empty() ? 0 : *std::max_element(z.begin(), z.end()); }
double HeightMap::minZ() const { return z.empty() ? 0 : *std::min_element(z.begin(), z.end()); }

namespace {

Result<HeightMap> gridFromPoints(std::vector<std::array<double, 4>> pts, std::string_view source) {
    // pts: x, y, z, line
    const std::string src(source);
    if (pts.size() < 4)
        return makeError(ErrorCode::ParseError, SKS_MSG("%1: a height map needs at least a 2 x 2 grid of points", src));
    std::vector<double> xs, ys;
    for (const auto& p : pts) { xs.push_back(p[0]); ys.push_back(p[1]); }
    auto uniq = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        std::vector<double> u;
        for (double a : v)
            if (u.empty() || std::abs(a - u.back()) > 1e-6) u.push_back(a);
        return u;
    };
    xs = uniq(xs);
    ys = uniq(ys);
    HeightMap h;
    h.source = src;
    h.nx = int(xs.size());
    h.ny = int(ys.size());
    if (h.nx < 2 || h.ny < 2 || std::size_t(h.nx) * h.ny != pts.size())
        return makeError(ErrorCode::ParseError, SKS_MSG("%1: the points are not a complete regular grid (%2 x positions, %3 y positions, %4 points)", src, xs.size(), ys.size(), pts.size()));
    h.x0 = xs.front();
    h.y0 = ys.front();
    h.dx = (xs.back() - xs.front()) / (h.nx - 1);
    h.dy = (ys.back() - ys.front()) / (h.ny - 1);
    for (int i = 0; i < h.nx; ++i)
        if (std::abs(xs[std::size_t(i)] - (h.x0 + i * h.dx)) > 1e-3 * h.dx)
            return makeError(ErrorCode::ParseError, SKS_MSG("%1: x positions are not evenly spaced", src));
    for (int j = 0; j < h.ny; ++j)
        if (std::abs(ys[std::size_t(j)] - (h.y0 + j * h.dy)) > 1e-3 * h.dy)
            return makeError(ErrorCode::ParseError, SKS_MSG("%1: y positions are not evenly spaced", src));
    h.z.assign(std::size_t(h.nx) * h.ny, std::numeric_limits<double>::quiet_NaN());
    for (const auto& p : pts) {
        const int i = int(std::lround((p[0] - h.x0) / h.dx)), j = int(std::lround((p[1] - h.y0) / h.dy));
        double& z = h.z[std::size_t(j) * h.nx + i];
        if (!std::isnan(z))
            return makeError(ErrorCode::ParseError, SKS_MSG("%1:%2: a second point at the same x, y", src, int(p[3])));
        z = p[2];
    }
    const double span = h.maxZ() - h.minZ();
    if (span > 20)
        return makeError(ErrorCode::ParseError, SKS_MSG("%1: the surface varies by %2 mm; a height map in millimetres should vary by a few mm at most", src, span));
    return h;
}

} // namespace

Result<HeightMap> HeightMap::fromCsv(std::string_view text, std::string_view source) {
    auto t = parseNumericCsv(text, source);
    if (!t) return t.error();
    const int cx = t->column("x_mm") >= 0 ? t->column("x_mm") : t->column("x");
    const int cy = t->column("y_mm") >= 0 ? t->column("y_mm") : t->column("y");
    const int cz = t->column("z_mm") >= 0 ? t->column("z_mm") : t->column("z");
    const std::string src(source);
    if (cx < 0 || cy < 0 || cz < 0)
        return makeError(ErrorCode::ParseError, SKS_MSG_IN("skinscreen", "%1: expected columns x_mm, y_mm, z_mm").with(src));
    std::vector<std::array<double, 4>> pts;
    for (std::size_t r = 0; r < t->rows.size(); ++r) {
        const auto& row = t->rows[r];
        const double x = row[std::size_t(cx)], y = row[std::size_t(cy)], z = row[std::size_t(cz)];
        if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z) || std::abs(z) > 100 || std::abs(x) > 5000 || std::abs(y) > 5000)
            return makeError(ErrorCode::ParseError, SKS_MSG_IN("skinscreen", "%1:%2: x, y and z must be finite millimetres (z within +-100)").with(src, t->lines[r]));
        pts.push_back({x, y, z, double(t->lines[r])});
    }
    return gridFromPoints(std::move(pts), source);
}

Result<HeightMap> HeightMap::fromProbeReports(std::string_view log, std::string_view source) {
    std::vector<std::array<double, 4>> pts;
    int line = 0;
    std::size_t pos = 0;
    while (pos < log.size()) {
        std::size_t end = log.find('\n', pos);
        if (end == std::string_view::npos) end = log.size();
        const std::string_view l = log.substr(pos, end - pos);
        pos = end + 1;
        ++line;
        const std::size_t at = l.find("[PRB:");
        if (at == std::string_view::npos) continue;
        // [PRB:x,y,z:ok], read in the C locale whatever the desktop's.
        const std::string_view body = l.substr(at + 5);
        const std::size_t colon = body.find(':'), close = body.find(']');
        std::optional<double> xyz[3];
        int ok = 0;
        bool wellFormed = colon != std::string_view::npos && close != std::string_view::npos && colon < close;
        if (wellFormed) {
            const std::string_view nums = body.substr(0, colon), flag = body.substr(colon + 1, close - colon - 1);
            std::size_t from = 0;
            for (int k = 0; k < 3 && wellFormed; ++k) {
                const std::size_t comma = k < 2 ? nums.find(',', from) : nums.size();
                wellFormed = comma != std::string_view::npos;
                if (wellFormed) xyz[k] = parseNumber(nums.substr(from, comma - from));
                wellFormed = wellFormed && xyz[k].has_value();
                from = comma + 1;
            }
            wellFormed = wellFormed && (flag == "0" || flag == "1");
            ok = flag == "1";
        }
        if (!wellFormed)
            return makeError(ErrorCode::ParseError, SKS_MSG_IN("skinscreen", "%1:%2: malformed probe report").with(std::string(source), line));
        const double x = *xyz[0], y = *xyz[1], z = *xyz[2];
        if (ok != 1)
            return makeError(ErrorCode::ParseError, SKS_MSG_IN("skinscreen", "%1:%2: the probe did not touch the surface there; check the probe and the grid").with(std::string(source), line));
        pts.push_back({x, y, z, double(line)});
    }
    return gridFromPoints(std::move(pts), source);
}

std::vector<std::string> probeGridGcode(double x0, double y0, double width, double height, int nx, int ny,
                                        const MachineProfile& profile, double probeDepthMm) {
    std::vector<std::string> g = {"(Skin-Screen surface probe grid)", "G21 G90 G94", "M5"};
    const std::string safe = "G0 Z" + formatFixed(profile.safeHeightMm, 3);
    g.push_back(safe);
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const double x = x0 + (nx > 1 ? width * i / (nx - 1) : 0), y = y0 + (ny > 1 ? height * j / (ny - 1) : 0);
            g.push_back("G0 X" + formatFixed(x, 3) + " Y" + formatFixed(y, 3));
            g.push_back("G38.2 Z" + formatFixed(-probeDepthMm, 3) + " F" + formatFixed(std::min(60.0, profile.zFeedMmPerMin), 0));
            g.push_back(safe);
        }
    return g;
}

std::vector<int> lightToDarkOrder(const Device& device) {
    const Mixer mixer(device, device.base, Colorimeter());
    std::vector<std::pair<double, int>> L;
    for (int k = 0; k < device.inkCount(); ++k) {
        Concentrations c = Concentrations::Zero(device.inkCount());
        c(k) = device.maxConcentration(k);
        L.emplace_back(-mixer.lab(c).L, k);
    }
    std::stable_sort(L.begin(), L.end());
    std::vector<int> order;
    for (auto& [l, k] : L) order.push_back(k);
    return order;
}

namespace {

// The checks before any planning: the profile, the maps, the bed and Z travel, the ink order
// (empty: the maps' order) and every liftoff within the machine's limits.
Status checkPlanInputs(const LiftoffMaps& maps, const MachineProfile& profile, const ToolpathOptions& o, std::vector<int>& order) {
    if (Status s = profile.validate(); !s) return s;
    if (maps.width <= 0 || maps.height <= 0 || maps.inkCount() == 0)
        return invalid(SKS_MSG("nothing to tattoo: the liftoff maps are empty"));
    const double wMm = maps.width * profile.pixelPitchMm, hMm = maps.height * profile.lineSpacingMm;
    if (o.originXMm < 0 || o.originYMm < 0 || o.originXMm + wMm > profile.bedWidthMm + 1e-9 ||
        o.originYMm + hMm > profile.bedHeightMm + 1e-9)
        return invalid(SKS_MSG("the design does not fit on the bed at its position; make it smaller or move it"));
    if ((o.heightMap ? o.heightMap->maxZ() : 0.0) + profile.safeHeightMm > profile.maxZMm)
        return invalid(SKS_MSG("the safe travel height above the highest surface point exceeds the Z travel (max_z_mm)"));
    order = o.inkOrder;
    if (order.empty()) {
        order.resize(std::size_t(maps.inkCount()));
        std::iota(order.begin(), order.end(), 0);
    }
    std::vector<int> seen(std::size_t(maps.inkCount()), 0);
    for (int k : order)
        if (k < 0 || k >= maps.inkCount() || seen[std::size_t(k)]++)
            return invalid(SKS_MSG("the ink order must name each ink at most once"));
    // Liftoffs: quantised to the machine's Z step (so equal-looking pixels merge into one move)
    // and checked against the machine's limits: never a tattooing move outside them.
    for (int k : order)
        for (std::size_t i = 0; i < maps.liftoffMm[std::size_t(k)].size(); ++i) {
            const float l = maps.liftoffMm[std::size_t(k)][i];
            if (std::isnan(l)) continue;
            const double q = std::round(double(l) / profile.zStepMm) * profile.zStepMm;
            if (!std::isfinite(l) || q < profile.liftoff.minMm - 1e-9 || q > profile.liftoff.maxMm + 1e-9)
                return invalid(SKS_MSG("ink %1, pixel (%2, %3): liftoff %4 mm is outside the machine's %5-%6 mm",
                                       maps.inkIds[std::size_t(k)], i % maps.width, i / maps.width, l, profile.liftoff.minMm,
                                       profile.liftoff.maxMm));
        }
    return {};
}

struct Run { int row, a, b; }; // pixels a..b of a machine row

// The work of one ink in cells: runs of consecutive rows, one run per row, each overlapping
// (8-connected) the one above and nothing else (a boustrophedon decomposition of its inked
// area: a ring becomes its two walls and two caps). Each cell is a zig-zag of its own.
std::vector<std::vector<Run>> cellsOf(const std::vector<float>& L, int width, int height) {
    std::vector<std::vector<Run>> cells;
    std::vector<int> open; // cells continued from the previous row
    for (int r = 0; r < height; ++r) {
        const float* rowL = L.data() + std::size_t(r) * width;
        std::vector<Run> segs;
        for (int x = 0; x < width;) {
            if (std::isnan(rowL[x])) { ++x; continue; }
            int e = x;
            while (e + 1 < width && !std::isnan(rowL[e + 1])) ++e;
            segs.push_back({r, x, e});
            x = e + 1;
        }
        auto touches = [](const Run& p, const Run& q) { return q.a <= p.b + 1 && q.b >= p.a - 1; };
        std::vector<int> next;
        for (const Run& sg : segs) {
            int parent = -1, parents = 0;
            for (int c : open)
                if (touches(cells[std::size_t(c)].back(), sg)) parent = c, ++parents;
            bool only = parents == 1;
            if (only)
                for (const Run& other : segs)
                    if (&other != &sg && touches(cells[std::size_t(parent)].back(), other)) only = false;
            if (only) {
                cells[std::size_t(parent)].push_back(sg);
                next.push_back(parent);
            } else {
                cells.push_back({sg});
                next.push_back(int(cells.size()) - 1);
            }
        }
        open = std::move(next);
    }
    return cells;
}

// One ink's toolpath, move by move: where the needle is, whether the gun runs, and the path's
// lengths and time as it grows.
class InkPlanner {
public:
    InkPlanner(const LiftoffMaps& maps, const MachineProfile& profile, const ToolpathOptions& o, int ink)
        : m_maps(maps), m_p(profile), m_o(o), m_hm(o.heightMap), m_L(maps.liftoffMm[std::size_t(ink)]) {
        m_path.ink = ink;
        m_path.inkId = maps.inkIds[std::size_t(ink)];
        m_path.inkName = ink < int(maps.inkNames.size()) ? maps.inkNames[std::size_t(ink)] : m_path.inkId;
        m_off = profile.cartridgeOffset(m_path.inkId);
        m_safeZ = (m_hm ? m_hm->maxZ() : 0.0) + profile.safeHeightMm;
        m_hoverZ = (m_hm ? m_hm->maxZ() : 0.0) + profile.hoverHeightMm + m_off;
        m_pz = m_safeZ;
    }

    /// Visits the cells nearest first, each from whichever of its four corners is nearest (a
    /// far-apart detail costs one travel, not one per row); false if cancelled.
    bool plan(const std::vector<std::vector<Run>>& cells, const std::atomic<bool>* cancel) {
        countRows(cells);
        std::vector<char> done(cells.size(), 0);
        for (std::size_t visited = 0; visited < cells.size(); ++visited) {
            if (cancel && cancel->load()) return false;
            const double cx = std::isnan(m_px) ? m_o.originXMm : m_px, cy = std::isnan(m_py) ? m_o.originYMm : m_py;
            double best = 1e300;
            std::size_t bestCell = 0;
            bool bestUp = false;
            int bestDir = 1;
            for (std::size_t k = 0; k < cells.size(); ++k) {
                if (done[k]) continue;
                for (bool up : {false, true}) {
                    const Run& start = up ? cells[k].back() : cells[k].front();
                    for (int dir : {1, -1}) {
                        const double sx = dir > 0 ? edge(start.a) : edge(start.b + 1);
                        const double d = std::hypot(sx - cx, rowY(start.row) - cy);
                        if (d < best - 1e-12) best = d, bestCell = k, bestUp = up, bestDir = dir;
                    }
                }
            }
            done[bestCell] = 1;
            const auto& c = cells[bestCell];
            int dir = bestDir;
            for (std::size_t i = 0; i < c.size(); ++i) {
                tattooRun(c[bestUp ? c.size() - 1 - i : i], dir);
                dir = -dir;
            }
        }
        if (m_gunOn) {
            push({MoveKind::Retract, m_px, m_py, m_safeZ, m_p.zFeedMmPerMin, 0, -1});
            push({MoveKind::GunOff, m_px, m_py, m_safeZ, 0, 0, -1});
        }
        return true;
    }
    InkToolpath take() { return std::move(m_path); }

private:
    double quantised(float l) const { return std::round(double(l) / m_p.zStepMm) * m_p.zStepMm; }
    double surf(double x, double y) const { return m_hm ? m_hm->at(x, y) : 0.0; }
    double rowY(int r) const { return m_o.originYMm + (r + 0.5) * m_p.lineSpacingMm; }
    double edge(int c) const { return m_o.originXMm + c * m_p.pixelPitchMm; }

    void countRows(const std::vector<std::vector<Run>>& cells) {
        std::vector<char> rowUsed(std::size_t(m_maps.height), 0);
        for (const auto& c : cells)
            for (const Run& rn : c) rowUsed[std::size_t(rn.row)] = 1;
        m_path.rows = 0;
        for (char u : rowUsed) m_path.rows += u;
    }

    void push(Move m) {
        const double d = std::isnan(m_px) ? 0.0 : std::sqrt((m.x - m_px) * (m.x - m_px) + (m.y - m_py) * (m.y - m_py) + (m.z - m_pz) * (m.z - m_pz));
        if (m.kind == MoveKind::Tattoo) {
            // The tattooed line's length (in XY); the time follows the feed along the path.
            m_path.tattooLengthMm += std::isnan(m_px) ? 0.0 : std::hypot(m.x - m_px, m.y - m_py);
            m_path.estimatedSeconds += d / (m.feed / 60.0);
        } else if (m.kind == MoveKind::Travel || m.kind == MoveKind::Hover) {
            m_path.travelLengthMm += d;
            m_path.estimatedSeconds += moveSeconds(d, (m.kind == MoveKind::Hover ? m.feed : m_p.rapidMmPerMin) / 60.0, m_p.xyAccelMmPerS2);
        } else if (m.kind == MoveKind::Plunge || m.kind == MoveKind::Retract) {
            m_path.travelLengthMm += d;
            m_path.estimatedSeconds += moveSeconds(d, m_p.zFeedMmPerMin / 60.0, m_p.zAccelMmPerS2);
        } else if (m.kind == MoveKind::GunOn || m.kind == MoveKind::Dwell) {
            m_path.estimatedSeconds += m.seconds;
        }
        if (m.kind == MoveKind::Travel || m.kind == MoveKind::Plunge || m.kind == MoveKind::Tattoo || m.kind == MoveKind::Retract ||
            m.kind == MoveKind::Hover) {
            m_px = m.x, m_py = m.y, m_pz = m.z;
        }
        m_path.moves.push_back(m);
    }

    // A tattoo move to (x1, y) at liftoff l, split where the height map's grid lines cross it
    // (bilinear is linear in x along a row between them, so each piece is exact).
    void tattooTo(double x1, double y, double l, int row) {
        if (m_hm && m_hm->nx > 1) {
            const double x0 = m_px;
            const double lo = std::min(x0, x1), hi = std::max(x0, x1);
            std::vector<double> cuts;
            for (int i = 0; i < m_hm->nx; ++i) {
                const double gx = m_hm->x0 + i * m_hm->dx;
                if (gx > lo + 1e-9 && gx < hi - 1e-9) cuts.push_back(gx);
            }
            if (x1 < x0) std::reverse(cuts.begin(), cuts.end());
            for (double c : cuts) push({MoveKind::Tattoo, c, y, surf(c, y) + l + m_off, m_p.tattooFeedMmPerMin, 0, row});
        }
        push({MoveKind::Tattoo, x1, y, surf(x1, y) + l + m_off, m_p.tattooFeedMmPerMin, 0, row});
    }

    // Onto the run's first pixel: from the hover height across a short gap with the gun running,
    // else (the first run, or a gap past the break-even length) up to the safe height, across
    // with the gun off, the gun on and down to hover over the run's edge.
    void approach(double xa, double y, int row) {
        const double gap = std::isnan(m_px) ? 1e300 : std::hypot(xa - m_px, y - m_py);
        if (!m_gunOn || gap > m_p.hoverBreakEvenMm()) {
            if (m_gunOn) {
                push({MoveKind::Retract, m_px, m_py, m_safeZ, m_p.zFeedMmPerMin, 0, row});
                push({MoveKind::GunOff, m_px, m_py, m_safeZ, 0, 0, row});
                m_gunOn = false;
            }
            push({MoveKind::Travel, xa, y, m_safeZ, 0, 0, row});
            push({MoveKind::GunOn, xa, y, m_safeZ, 0, m_p.gunSpinUpS, row});
            m_gunOn = true;
            push({MoveKind::Retract, xa, y, m_hoverZ, m_p.zFeedMmPerMin, 0, row}); // down to hover, over the run's edge
        } else if (std::abs(m_px - xa) > 1e-9 || std::abs(m_py - y) > 1e-9) {
            push({MoveKind::Hover, xa, y, m_hoverZ, m_p.hoverFeedMmPerMin, 0, row});
        }
    }

    // One run of a cell's zig-zag, in direction dir: onto its first pixel within the first
    // machine step, the pixels with their height changes across pixel edges (method §1), and up
    // to hover within the last step.
    void tattooRun(const Run& rn, int dir) {
        const double step = m_p.zStepMm;
        const double y = rowY(rn.row);
        const int first = dir > 0 ? rn.a : rn.b, last = dir > 0 ? rn.b : rn.a;
        const double xa = dir > 0 ? edge(rn.a) : edge(rn.b + 1);
        const double xb = dir > 0 ? edge(rn.b + 1) : edge(rn.a);
        const float* rowL = m_L.data() + std::size_t(rn.row) * m_maps.width;
        approach(xa, y, rn.row);
        double l = quantised(rowL[first]);
        const double x1 = xa + dir * step;
        push({MoveKind::Plunge, x1, y, surf(x1, y) + l + m_off, m_p.zFeedMmPerMin, 0, rn.row});
        for (int c = first;;) {
            int e = c; // run of equal (quantised) liftoff
            while (e != last && quantised(rowL[e + dir]) == l) e += dir;
            m_path.pixels += std::size_t(std::abs(e - c) + 1);
            const double exitX = dir > 0 ? edge(e + 1) : edge(e);
            // Hold until the last step of the run of equal height.
            tattooTo(exitX - dir * step, y, l, rn.row);
            if (e == last) break;
            const double ln = quantised(rowL[e + dir]);
            const double xn = exitX + dir * step;
            // Across the edge the needle keeps the tattoo feed in X (the feed is along the path,
            // so it is raised by the path's slope; GRBL holds Z to its maximum rate): the two
            // steps get no more ink than any other, and a height change costs what the Z axis
            // needs, not its length at 5 mm/s.
            const double zn = surf(xn, y) + ln + m_off, dz = zn - m_pz, dxy = std::hypot(xn - m_px, y - m_py);
            const double slopeFeed = dxy > 0 ? m_p.tattooFeedMmPerMin * std::sqrt(dxy * dxy + dz * dz) / dxy : m_p.tattooFeedMmPerMin;
            push({MoveKind::Tattoo, xn, y, zn, std::min(m_p.maxFeedMmPerMin, std::round(slopeFeed)), 0, rn.row});
            l = ln;
            c = e + dir;
        }
        push({MoveKind::Retract, xb, y, m_hoverZ, m_p.zFeedMmPerMin, 0, rn.row}); // up within the last step
    }

    const LiftoffMaps& m_maps;
    const MachineProfile& m_p;
    const ToolpathOptions& m_o;
    const HeightMap* m_hm;
    const std::vector<float>& m_L;
    InkToolpath m_path;
    double m_off = 0, m_safeZ = 0, m_hoverZ = 0;
    double m_px = std::numeric_limits<double>::quiet_NaN(), m_py = m_px, m_pz = 0;
    bool m_gunOn = false;
};

} // namespace

Result<std::vector<InkToolpath>> planToolpaths(const LiftoffMaps& maps, const MachineProfile& profile,
                                               const ToolpathOptions& o, const std::atomic<bool>* cancel) {
    std::vector<int> order;
    if (Status s = checkPlanInputs(maps, profile, o, order); !s) return s.error();
    std::vector<InkToolpath> out;
    for (int k : order) {
        if (cancel && cancel->load()) return makeError(ErrorCode::Cancelled, SKS_MSG("job generation cancelled"));
        InkPlanner planner(maps, profile, o, k);
        if (!planner.plan(cellsOf(maps.liftoffMm[std::size_t(k)], maps.width, maps.height), cancel))
            return makeError(ErrorCode::Cancelled, SKS_MSG("job generation cancelled"));
        out.push_back(planner.take());
    }
    return out;
}

} // namespace skinscreen
