#include <skinscreen/calibration/target.h>

#include <skinscreen/common/numbers.h>
#include <skinscreen/common/text.h>

#include <cmath>
#include <cstdio>
#include <sstream>

namespace skinscreen {

std::string toString(TargetKind kind) {
    switch (kind) {
    case TargetKind::Primaries: return "primaries";
    case TargetKind::Ramps: return "ramps";
    case TargetKind::Skin: return "skin";
    }
    return "?";
}

std::optional<TargetKind> parseTargetKind(std::string_view name) {
    const std::string n = detail::asciiLower(name);
    if (n == "primaries") return TargetKind::Primaries;
    if (n == "ramps") return TargetKind::Ramps;
    if (n == "skin") return TargetKind::Skin;
    return std::nullopt;
}

const TargetPatch* CalibrationTarget::find(std::string_view id) const {
    for (const TargetPatch& p : patches)
        if (p.id == id)
            return &p;
    return nullptr;
}

double CalibrationTarget::widthMm() const {
    double w = 0;
    for (const TargetPatch& p : patches)
        w = std::max(w, p.xMm + layout.patchMm);
    return w;
}

double CalibrationTarget::heightMm() const {
    double h = 0;
    for (const TargetPatch& p : patches)
        h = std::max(h, p.yMm + layout.patchMm);
    return h;
}

double levelLiftoff(const Device& prior, int ink, double share) {
    const double c = share * prior.maxConcentration(ink);
    const auto l = prior.inks[static_cast<std::size_t>(ink)].liftoff.liftoffFor(c, prior.limits);
    const double mm = l ? *l : prior.limits.maxMm;
    return std::round(mm * 100.0) / 100.0; // the machine's Z steps are 10 µm
}

namespace {

Status place(CalibrationTarget& t, int perRow) {
    const TargetLayoutOptions& o = t.layout;
    if (!(o.patchMm >= 2 && o.patchMm <= 50) || !(o.gapMm >= 0 && o.gapMm <= 50) || perRow < 1)
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("calibration target layout: patches must be 2-50 mm with gaps of 0-50 mm"));
    const double pitch = o.patchMm + o.gapMm;
    for (std::size_t i = 0; i < t.patches.size(); ++i) {
        t.patches[i].xMm = o.originXMm + static_cast<double>(i % perRow) * pitch;
        t.patches[i].yMm = o.originYMm + static_cast<double>(i / perRow) * pitch;
    }
    if (o.originXMm < 0 || o.originYMm < 0 || t.widthMm() > o.bedWidthMm || t.heightMm() > o.bedHeightMm) {
        return makeError(ErrorCode::InvalidArgument,
                         SKS_MSG("the %1 target needs %2 x %3 mm but the bed is %4 x %5 mm; use smaller patches or gaps",
                                 toString(t.kind), t.widthMm(), t.heightMm(), o.bedWidthMm, o.bedHeightMm));
    }
    return {};
}

CalibrationTarget emptyTarget(TargetKind kind, const Device& prior, const TargetLayoutOptions& layout) {
    CalibrationTarget t;
    t.kind = kind;
    t.layout = layout;
    for (int p = 0; p < prior.inkCount(); ++p) {
        t.inkIds.push_back(prior.inks[static_cast<std::size_t>(p)].id);
        std::vector<double> levels;
        for (double share : t.coverage)
            levels.push_back(levelLiftoff(prior, p, share));
        t.levelLiftoffsMm.push_back(levels);
    }
    return t;
}

std::string formatMm(double mm) { return formatFixed(mm, 2); }

} // namespace

Result<CalibrationTarget> primariesTarget(const Device& prior, const TargetLayoutOptions& layout) {
    if (Status s = prior.validate(); !s)
        return s.error();
    CalibrationTarget t = emptyTarget(TargetKind::Primaries, prior, layout);
    const int n = prior.inkCount();
    const int maxLevel = static_cast<int>(t.coverage.size());
    // Every tuple of levels with total coverage ≤ 100 %, in lexicographic order (the bare
    // substrate first).
    std::vector<int> lv(static_cast<std::size_t>(n), 0);
    for (;;) {
        int sum = 0;
        for (int v : lv) sum += v;
        if (sum <= maxLevel) {
            TargetPatch p;
            char id[8];
            std::snprintf(id, sizeof id, "P%02zu", t.patches.size() + 1);
            p.id = id;
            p.levels = lv;
            for (int i = 0; i < n; ++i) {
                const int l = lv[static_cast<std::size_t>(i)];
                p.liftoffsMm.push_back(l ? std::optional<double>(t.levelLiftoffsMm[static_cast<std::size_t>(i)][static_cast<std::size_t>(l - 1)])
                                         : std::nullopt);
                if (l) {
                    if (!p.label.empty()) p.label += ' ';
                    p.label += t.inkIds[static_cast<std::size_t>(i)] +
                               std::to_string(static_cast<int>(std::lround(t.coverage[static_cast<std::size_t>(l - 1)] * 100)));
                }
            }
            if (p.label.empty()) p.label = "bare";
            t.patches.push_back(std::move(p));
        }
        int k = n - 1; // next tuple, last ink fastest
        while (k >= 0 && lv[static_cast<std::size_t>(k)] == maxLevel) lv[static_cast<std::size_t>(k--)] = 0;
        if (k < 0) break;
        ++lv[static_cast<std::size_t>(k)];
    }
    if (Status s = place(t, layout.columns); !s)
        return s.error();
    return t;
}

Result<CalibrationTarget> rampsTarget(const Device& prior, double stepMm, const TargetLayoutOptions& layout) {
    if (Status s = prior.validate(); !s)
        return s.error();
    if (!(stepMm >= 0.01 && stepMm <= 1.0))
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("the ramp step must be 0.01-1 mm"));
    CalibrationTarget t = emptyTarget(TargetKind::Ramps, prior, layout);
    const int steps = static_cast<int>(std::floor((prior.limits.maxMm - prior.limits.minMm) / stepMm + 1e-6)) + 1;
    for (int i = 0; i < prior.inkCount(); ++i)
        for (int k = 0; k < steps; ++k) {
            TargetPatch p;
            const double mm = std::round((prior.limits.minMm + k * stepMm) * 100.0) / 100.0;
            p.id = "R-" + t.inkIds[static_cast<std::size_t>(i)] + "-" + formatMm(mm);
            p.label = t.inkIds[static_cast<std::size_t>(i)] + " " + formatMm(mm);
            p.levels.assign(static_cast<std::size_t>(prior.inkCount()), 0);
            p.liftoffsMm.assign(static_cast<std::size_t>(prior.inkCount()), std::nullopt);
            p.levels[static_cast<std::size_t>(i)] = static_cast<int>(t.coverage.size());
            p.liftoffsMm[static_cast<std::size_t>(i)] = mm;
            t.patches.push_back(std::move(p));
        }
    if (Status s = place(t, steps); !s)
        return s.error();
    return t;
}

Result<CalibrationTarget> skinTarget(const Device& prior, const TargetLayoutOptions& layout) {
    if (Status s = prior.validate(); !s)
        return s.error();
    CalibrationTarget t = emptyTarget(TargetKind::Skin, prior, layout);
    const int n = prior.inkCount();
    for (int i = -1; i < n; ++i) {
        TargetPatch p;
        p.id = "S" + std::to_string(i + 2);
        p.levels.assign(static_cast<std::size_t>(n), 0);
        p.liftoffsMm.assign(static_cast<std::size_t>(n), std::nullopt);
        if (i < 0) {
            p.id = "S1";
            p.label = "bare";
        } else {
            p.levels[static_cast<std::size_t>(i)] = static_cast<int>(t.coverage.size());
            p.liftoffsMm[static_cast<std::size_t>(i)] = t.levelLiftoffsMm[static_cast<std::size_t>(i)].back();
            p.label = t.inkIds[static_cast<std::size_t>(i)] + "100";
        }
        t.patches.push_back(std::move(p));
    }
    if (Status s = place(t, n + 1); !s)
        return s.error();
    return t;
}

Result<CalibrationTarget> makeTarget(TargetKind kind, const Device& prior, const TargetLayoutOptions& layout) {
    switch (kind) {
    case TargetKind::Primaries: return primariesTarget(prior, layout);
    case TargetKind::Ramps: return rampsTarget(prior, 0.1, layout);
    case TargetKind::Skin: return skinTarget(prior, layout);
    }
    return makeError(ErrorCode::InvalidArgument, SKS_MSG("unknown target kind"));
}

std::string measurementTemplate(const CalibrationTarget& t) {
    std::ostringstream os;
    os << "CGATS.17\n"
       << "ORIGINATOR \"Skin-Screen Studio\"\n"
       << "DESCRIPTOR \"Skin-Screen " << toString(t.kind) << " calibration target\"\n"
       << "KEYWORD \"SKINSCREEN_TARGET\"\nSKINSCREEN_TARGET \"" << toString(t.kind) << "\"\n"
       << "KEYWORD \"PATCH_MM\"\nPATCH_MM " << t.layout.patchMm << "\n"
       << "NUMBER_OF_FIELDS " << 5 + t.inkCount() << "\nBEGIN_DATA_FORMAT\n"
       << "SAMPLE_ID SAMPLE_NAME X_MM Y_MM COVERAGE";
    for (const std::string& ink : t.inkIds)
        os << " LIFTOFF_" << ink;
    os << "\nEND_DATA_FORMAT\nNUMBER_OF_SETS " << t.patches.size() << "\nBEGIN_DATA\n";
    for (const TargetPatch& p : t.patches) {
        int cov = 0;
        for (int l : p.levels)
            if (l) cov += static_cast<int>(std::lround(t.coverage[static_cast<std::size_t>(l - 1)] * 100));
        os << p.id << " \"" << p.label << "\" " << formatMm(p.xMm) << ' ' << formatMm(p.yMm) << ' ' << cov;
        for (const auto& l : p.liftoffsMm)
            os << ' ' << (l ? formatMm(*l) : std::string("off"));
        os << '\n';
    }
    os << "END_DATA\n";
    return os.str();
}

} // namespace skinscreen
