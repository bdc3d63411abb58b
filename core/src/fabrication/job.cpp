#include <skinscreen/fabrication/job.h>
#include "../common/jsonint.h"

#include <skinscreen/fabrication/gcodeinterpreter.h>
#include <skinscreen/io/files.h>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <thread>

namespace skinscreen {

double TattooJob::estimatedSeconds() const {
    double s = 0;
    for (const JobInk& i : inks) s += i.estimatedSeconds;
    return s;
}

MachineTime TattooJob::machineTime() const {
    MachineTime t;
    for (const JobInk& i : inks) t += i.time;
    return t;
}

std::optional<std::array<double, 3>> programEndPosition(const std::vector<std::string>& gcode) {
    GcodeInterpreter gi;
    for (const std::string& line : gcode) (void)gi.execute(line);
    const GcodeState& st = gi.state();
    if (std::isnan(st.x) || std::isnan(st.y) || std::isnan(st.z)) return std::nullopt;
    return std::array<double, 3>{st.x, st.y, st.z};
}

MachineTime estimateJobTime(const TattooJob& job, const MachineProfile& profile) {
    const HeightMap* hm = job.heightMap ? &*job.heightMap : nullptr;
    MachineTime total;
    std::optional<std::array<double, 3>> at;
    for (const JobInk& ink : job.inks) {
        total += estimateMachineTime(ink.gcode, profile, hm, inkCartridgeOffset(job, ink), 15, nullptr, at ? &*at : nullptr);
        if (auto end = programEndPosition(ink.gcode)) at = end;
    }
    return total;
}

MachineTime travelToStart(const TattooJob& job, const MachineProfile& profile, const std::array<double, 3>& position) {
    if (job.inks.empty()) return {};
    const JobInk& ink = job.inks.front();
    // The first ink's lines up to its first move across: from where the machine stands that is
    // the climb (or descent) to the safe height and the travel to the first row; from an unknown
    // position neither is timed, so these lines' time is all the difference.
    std::vector<std::string> head;
    GcodeInterpreter gi;
    for (const std::string& line : ink.gcode) {
        head.push_back(line);
        auto st = gi.execute(line);
        if (st && st->motion() && st->movesXY()) break;
    }
    const HeightMap* hm = job.heightMap ? &*job.heightMap : nullptr;
    const double off = inkCartridgeOffset(job, ink);
    MachineTime from = estimateMachineTime(head, profile, hm, off, 15, nullptr, &position);
    const MachineTime unknown = estimateMachineTime(head, profile, hm, off);
    from.tattooing -= unknown.tattooing, from.hovering -= unknown.hovering, from.travel -= unknown.travel, from.z -= unknown.z;
    from.spinUp -= unknown.spinUp, from.dwell -= unknown.dwell, from.pauses -= unknown.pauses;
    from.tattooLengthMm -= unknown.tattooLengthMm, from.hoverLengthMm -= unknown.hoverLengthMm;
    from.travelLengthMm -= unknown.travelLengthMm;
    return from;
}

std::size_t TattooJob::gcodeBytes() const {
    std::size_t b = 0;
    for (const JobInk& i : inks)
        for (const std::string& l : i.gcode) b += l.size() + 1;
    return b;
}

std::size_t TattooJob::inkedPixels() const {
    std::size_t n = 0;
    for (const JobInk& i : inks) n += i.pixels;
    return n;
}

Result<TattooJob> buildJob(const LiftoffMaps& maps, const MachineProfile& profile, const Placement& placement,
                           const JobOptions& o, const std::atomic<bool>* cancel) {
    ToolpathOptions to;
    to.inkOrder = o.inkOrder;
    to.originXMm = placement.xMm;
    to.originYMm = placement.yMm;
    to.heightMap = o.heightMap;
    auto paths = planToolpaths(maps, profile, to, cancel);
    if (!paths) return paths.error();
    TattooJob job;
    job.profile = profile;
    job.deviceName = o.deviceName;
    job.substrateId = o.substrateId;
    job.strategy = o.strategy;
    job.designSource = o.designSource;
    job.designSha1 = o.designSha1;
    job.columns = maps.width;
    job.rows = maps.height;
    job.placement = placement;
    job.placement.widthMm = maps.width * profile.pixelPitchMm;
    job.heightMm = maps.height * profile.lineSpacingMm;
    if (o.heightMap) {
        job.surface = "height-map";
        job.heightMap = *o.heightMap;
        std::ostringstream os;
        os.precision(3);
        os << "liftoffs are added to the height map '" << o.heightMap->source << "' (" << o.heightMap->nx << " x "
           << o.heightMap->ny << " points, " << o.heightMap->minZ() << " to " << o.heightMap->maxZ() << " mm)";
        job.surfaceNote = os.str();
    } else {
        job.surface = "flat";
        job.surfaceNote = "no height map: assumes a flat surface at Z = 0; set work zero on the skin surface";
    }
    // The operator message names the ink to clean off: the last earlier ink that has pixels.
    const std::size_t n = paths->size();
    std::vector<std::string> previousOf(n);
    for (std::size_t i = 0, named = 0; i < n; ++i) {
        if (named) previousOf[i] = (*paths)[named - 1].inkName;
        if ((*paths)[i].pixels) named = i + 1;
    }
    // Each ink's clock starts where the ink before it (with pixels) left the needle: its last
    // move, as the G-code writes it (to the µm).
    std::vector<std::optional<std::array<double, 3>>> startOf(n);
    for (std::size_t i = 0, last = 0; i < n; ++i) {
        if (last && !(*paths)[last - 1].moves.empty()) {
            const Move& m = (*paths)[last - 1].moves.back();
            auto um = [](double v) { return std::round(v * 1000.0) / 1000.0; };
            startOf[i] = std::array<double, 3>{um(m.x), um(m.y), std::ceil(m.z * 1000.0 - 1e-6) / 1000.0};
        }
        if ((*paths)[i].pixels) last = i + 1;
    }
    std::vector<std::optional<JobInk>> inks(n);
    std::vector<std::optional<Error>> errors(n);
    auto work = [&](std::size_t i) {
        const InkToolpath& p = (*paths)[i];
        if (!p.pixels || (cancel && cancel->load())) return;
        InkProgram prog = gcodeForInk(p, profile, o.heightMap, previousOf[i]);
        if (Status s = checkProgram(prog.lines, profile, o.heightMap, profile.cartridgeOffset(p.inkId)); !s) {
            errors[i] = makeError(ErrorCode::InvalidArgument, SKS_MSG("internal safety check failed for ink %1: %2 (no job written; please report this)", p.inkId, s.error()));
            return;
        }
        JobInk ink;
        ink.id = p.inkId;
        ink.name = p.inkName;
        ink.operatorMessage = prog.operatorMessage;
        ink.gcode = std::move(prog.lines);
        ink.resumePoints = std::move(prog.resumePoints);
        ink.time = estimateMachineTime(ink.gcode, profile, o.heightMap, profile.cartridgeOffset(p.inkId), 15, nullptr,
                                       startOf[i] ? &*startOf[i] : nullptr);
        ink.estimatedSeconds = ink.time.total();
        ink.tattooLengthMm = p.tattooLengthMm;
        ink.travelLengthMm = p.travelLengthMm;
        ink.pixels = p.pixels;
        ink.rows = p.rows;
        inks[i] = std::move(ink);
    };
    // Each ink's G-code, safety check and machine time are independent of the others': one
    // thread per core over the inks (plain std::thread: the core has no Qt, and a handful of
    // inks needs no pool). A full bed's four inks took 2.7 s one after another.
    {
        const std::size_t threads = std::clamp<std::size_t>(std::thread::hardware_concurrency(), 1, std::max<std::size_t>(1, n));
        std::atomic<std::size_t> next{0};
        auto loop = [&] {
            for (std::size_t i; (i = next++) < n;) work(i);
        };
        std::vector<std::thread> pool;
        for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(loop);
        loop();
        for (std::thread& t : pool) t.join();
    }
    if (cancel && cancel->load()) return makeError(ErrorCode::Cancelled, SKS_MSG("cancelled"));
    for (std::size_t i = 0; i < n; ++i) {
        if (errors[i]) return *errors[i];
        if (inks[i]) job.inks.push_back(std::move(*inks[i]));
    }
    if (job.inks.empty())
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("the design needs no ink on this skin (everything is transparent or matches the skin)"));
    return job;
}

std::string designHash(const Image& design) {
    OIIO::ImageSpec spec(design.width, design.height, 4, OIIO::TypeDesc::FLOAT);
    OIIO::ImageBuf buf(spec, const_cast<float*>(design.rgba.data()));
    return OIIO::ImageBufAlgo::computePixelHashSHA1(buf);
}

namespace {

using nlohmann::json;

json profileJson(const MachineProfile& p) {
    json offsets = json::object();
    for (const auto& [id, mm] : p.cartridgeZOffsetMm) offsets[id] = mm;
    return {{"name", p.name}, {"bed_mm", {p.bedWidthMm, p.bedHeightMm}}, {"pixel_pitch_mm", p.pixelPitchMm},
            {"line_spacing_mm", p.lineSpacingMm}, {"tattoo_feed_mm_per_min", p.tattooFeedMmPerMin},
            {"max_feed_mm_per_min", p.maxFeedMmPerMin}, {"rapid_mm_per_min", p.rapidMmPerMin},
            {"z_feed_mm_per_min", p.zFeedMmPerMin}, {"z_accel_mm_per_s2", p.zAccelMmPerS2},
            {"xy_accel_mm_per_s2", p.xyAccelMmPerS2}, {"junction_deviation_mm", p.junctionDeviationMm}, {"liftoff_mm", {p.liftoff.minMm, p.liftoff.maxMm}},
            {"safe_height_mm", p.safeHeightMm}, {"hover_height_mm", p.hoverHeightMm}, {"hover_feed_mm_per_min", p.hoverFeedMmPerMin},
            {"hover_max_gap_mm", p.hoverMaxGapMm}, {"max_z_mm", p.maxZMm}, {"z_step_mm", p.zStepMm},
            {"cartridge_z_offset_mm", offsets}, {"gun_spindle_s", p.gunSpindleS}, {"gun_spin_up_s", p.gunSpinUpS}};
}


Result<json> parseJson(std::string_view text, const std::string& src) {
    try {
        return json::parse(text);
    } catch (const json::exception& e) { // parse_error, and out_of_range for a number like 1e400
        return makeError(ErrorCode::ParseError, SKS_MSG("%1: not JSON (%2)", src, e.what()));
    }
}

Result<MachineProfile> profileFromJson(const json& p, const std::string& src) {
    MachineProfile m;
    try {
        m.name = p.at("name").get<std::string>();
        m.bedWidthMm = p.at("bed_mm").at(0).get<double>();
        m.bedHeightMm = p.at("bed_mm").at(1).get<double>();
        m.pixelPitchMm = p.at("pixel_pitch_mm").get<double>();
        m.lineSpacingMm = p.at("line_spacing_mm").get<double>();
        m.tattooFeedMmPerMin = p.at("tattoo_feed_mm_per_min").get<double>();
        m.maxFeedMmPerMin = p.at("max_feed_mm_per_min").get<double>();
        m.rapidMmPerMin = p.at("rapid_mm_per_min").get<double>();
        m.zFeedMmPerMin = p.at("z_feed_mm_per_min").get<double>();
        m.zAccelMmPerS2 = p.at("z_accel_mm_per_s2").get<double>();
        m.xyAccelMmPerS2 = p.at("xy_accel_mm_per_s2").get<double>();
        m.junctionDeviationMm = p.value("junction_deviation_mm", m.junctionDeviationMm); // added later: optional
        m.liftoff = {p.at("liftoff_mm").at(0).get<double>(), p.at("liftoff_mm").at(1).get<double>()};
        m.safeHeightMm = p.at("safe_height_mm").get<double>();
        // Added with hovering: optional, so older profiles and jobs still load.
        m.hoverHeightMm = p.value("hover_height_mm", m.hoverHeightMm);
        m.hoverFeedMmPerMin = p.value("hover_feed_mm_per_min", m.hoverFeedMmPerMin);
        m.hoverMaxGapMm = p.value("hover_max_gap_mm", m.hoverMaxGapMm);
        m.maxZMm = p.at("max_z_mm").get<double>();
        m.zStepMm = p.at("z_step_mm").get<double>();
        for (auto it = p.at("cartridge_z_offset_mm").begin(); it != p.at("cartridge_z_offset_mm").end(); ++it)
            m.cartridgeZOffsetMm.emplace_back(it.key(), it.value().get<double>());
        m.gunSpindleS = detail::integerOf<int>(p.at("gun_spindle_s"));
        m.gunSpinUpS = p.at("gun_spin_up_s").get<double>();
    } catch (const json::exception& e) {
        return makeError(ErrorCode::ParseError, SKS_MSG("%1: machine profile: a field is missing or has the wrong type (%2)", src, e.what()));
    }
    if (Status s = m.validate(); !s) return makeError(ErrorCode::ParseError, SKS_MSG("%1: %2", src, s.error()));
    return m;
}

} // namespace

std::string machineProfileToJson(const MachineProfile& p) {
    json d = profileJson(p);
    d["format"] = "skinscreen.machine";
    d["version"] = kJobFormatVersion;
    return d.dump(1) + "\n";
}

Result<MachineProfile> parseMachineProfileJson(std::string_view text, std::string_view source) {
    const std::string src(source);
    auto parsed = parseJson(text, src);
    if (!parsed) return parsed.error();
    const json& d = *parsed;
    // Not value("format", ""): a "format" that is not a string threw (found by fuzz_json).
    if (!d.is_object() || !d.contains("format") || !d["format"].is_string() || d["format"].get<std::string>() != "skinscreen.machine")
        return makeError(ErrorCode::ParseError, SKS_MSG("%1: not a Skin-Screen machine profile (format skinscreen.machine)", src));
    return profileFromJson(d, src);
}

Status checkJobWithin(const TattooJob& job, const MachineProfile& allowed) {
    const MachineProfile& p = job.profile;
    auto refuse = [&](const std::string& what) {
        return Status(makeError(ErrorCode::InvalidArgument, SKS_MSG("the job's own machine profile %1 than the machine profile in use ('%2') allows; prepare the job again for this machine", what, allowed.name)));
    };
    constexpr double eps = 1e-9;
    if (p.bedWidthMm > allowed.bedWidthMm + eps || p.bedHeightMm > allowed.bedHeightMm + eps)
        return refuse("has a larger bed (" + formatMm(p.bedWidthMm) + " x " + formatMm(p.bedHeightMm) + " mm, not " +
                      formatMm(allowed.bedWidthMm) + " x " + formatMm(allowed.bedHeightMm) + " mm)");
    if (p.liftoff.minMm < allowed.liftoff.minMm - eps || p.liftoff.maxMm > allowed.liftoff.maxMm + eps)
        return refuse("has wider liftoff limits (" + formatMm(p.liftoff.minMm) + "-" + formatMm(p.liftoff.maxMm) + " mm, not " +
                      formatMm(allowed.liftoff.minMm) + "-" + formatMm(allowed.liftoff.maxMm) + " mm)");
    if (p.maxZMm > allowed.maxZMm + eps) return refuse("has more Z travel (" + formatMm(p.maxZMm) + " mm)");
    if (p.maxFeedMmPerMin > allowed.maxFeedMmPerMin + eps) return refuse("allows a faster feed");
    if (p.safeHeightMm < allowed.safeHeightMm - eps) return refuse("travels lower (safe height " + formatMm(p.safeHeightMm) + " mm)");
    if (p.hoverHeightMm < allowed.hoverHeightMm - eps) return refuse("hovers lower (hover height " + formatMm(p.hoverHeightMm) + " mm)");
    // A cartridge offset is added to every Z of its ink: one smaller than the machine's own
    // (a hand edit, a job from another machine) drives that needle deeper than planned.
    for (const JobInk& ink : job.inks)
        if (p.cartridgeOffset(ink.id) < allowed.cartridgeOffset(ink.id) - 1e-6)
            return refuse("has a smaller cartridge offset for ink " + ink.id + " (" + formatMm(p.cartridgeOffset(ink.id)) +
                          " mm, not " + formatMm(allowed.cartridgeOffset(ink.id)) + " mm: the needle would go deeper)");
    // The moves themselves, against the limits in use (the job's cartridge offsets and surface).
    MachineProfile limits = allowed;
    limits.cartridgeZOffsetMm = p.cartridgeZOffsetMm;
    const HeightMap* hm = job.heightMap ? &*job.heightMap : nullptr;
    for (const JobInk& ink : job.inks)
        if (Status s = checkProgram(ink.gcode, limits, hm, limits.cartridgeOffset(ink.id)); !s)
            return makeError(ErrorCode::InvalidArgument, SKS_MSG("ink %1, against the machine profile in use: %2", ink.id, s.error()));
    return {};
}

JobExtent jobExtent(const TattooJob& job) {
    JobExtent e;
    bool seen[3] = {false, false, false};
    for (const JobInk& ink : job.inks)
        for (const std::string& line : ink.gcode) {
            auto g = parseGrblLine(line);
            if (!g || g->empty) continue;
            for (auto [w, v] : g->words) {
                const int a = w == 'X' ? 0 : w == 'Y' ? 1 : w == 'Z' ? 2 : -1;
                if (a < 0) continue;
                e.min[a] = seen[a] ? std::min(e.min[a], v) : v;
                e.max[a] = seen[a] ? std::max(e.max[a], v) : v;
                seen[a] = true;
            }
        }
    e.empty = !(seen[0] && seen[1] && seen[2]);
    return e;
}

Result<MachineProfile> loadMachineProfileFile(const std::string& path) {
    auto text = readUtf8TextFile(path, std::size_t(1) << 20);
    if (!text) return text.error();
    return parseMachineProfileJson(*text, path);
}

std::string jobToJson(const TattooJob& j) {
    json inks = json::array();
    for (const JobInk& i : j.inks)
        inks.push_back({{"id", i.id}, {"name", i.name}, {"operator_message", i.operatorMessage},
                        {"estimated_seconds", i.estimatedSeconds}, {"tattoo_length_mm", i.tattooLengthMm},
                        {"travel_length_mm", i.travelLengthMm}, {"pixels", i.pixels}, {"rows", i.rows},
                        {"time", {{"tattooing_s", i.time.tattooing}, {"hovering_s", i.time.hovering}, {"travel_s", i.time.travel},
                                  {"z_s", i.time.z}, {"spin_up_s", i.time.spinUp}, {"dwell_s", i.time.dwell},
                                  {"operator_pauses", i.time.pauses}}},
                        {"resume_points", i.resumePoints}, {"gcode", i.gcode}});
    json surface = {{"kind", j.surface}, {"note", j.surfaceNote}};
    if (j.heightMap)
        surface["height_map"] = {{"source", j.heightMap->source}, {"x0", j.heightMap->x0}, {"y0", j.heightMap->y0},
                                 {"dx", j.heightMap->dx}, {"dy", j.heightMap->dy}, {"nx", j.heightMap->nx},
                                 {"ny", j.heightMap->ny}, {"z", j.heightMap->z}};
    json doc = {{"format", "skinscreen.job"}, {"version", kJobFormatVersion}, {"profile", profileJson(j.profile)},
                {"device", j.deviceName}, {"substrate", j.substrateId}, {"strategy", j.strategy},
                {"design", {{"source", j.designSource}, {"sha1", j.designSha1}, {"columns", j.columns}, {"rows", j.rows},
                            {"width_mm", j.placement.widthMm}, {"height_mm", j.heightMm},
                            {"origin_mm", {j.placement.xMm, j.placement.yMm}}}},
                {"surface", surface}, {"estimated_seconds", j.estimatedSeconds()}, {"inks", inks}};
    if (j.trace)
        doc["trace"] = {{"ink", j.trace->inkId}, {"liftoff_mm", j.trace->liftoffMm}, {"width_mm", j.trace->widthMm},
                        {"length_mm", j.trace->lengthMm}, {"squares", j.trace->squares},
                        {"sheet_resistance_ohm_per_square", j.trace->sheetResistanceOhmPerSquare},
                        {"resistance_ohm", j.trace->resistanceOhm}, {"clearance_mm", j.trace->clearanceMm}};
    return doc.dump(1) + "\n";
}

Result<TattooJob> parseJobJson(std::string_view text, std::string_view source) {
    const std::string src(source);
    auto parsed = parseJson(text, src);
    if (!parsed) return parsed.error();
    const json& d = *parsed;
    std::string field;
    try {
        field = "format";
        if (d.at("format").get<std::string>() != "skinscreen.job")
            return makeError(ErrorCode::ParseError, SKS_MSG("%1: not a Skin-Screen job file", src));
        field = "version";
        if (detail::integerOf<int>(d.at("version")) > kJobFormatVersion)
            return makeError(ErrorCode::Unsupported, SKS_MSG("%1: written by a newer Skin-Screen Studio (job version %2); update the studio", src, detail::integerOf<int>(d.at("version"))));
        TattooJob j;
        field = "profile";
        auto prof = profileFromJson(d.at("profile"), src);
        if (!prof) return prof.error();
        j.profile = *prof;

        field = "design";
        const json& ds = d.at("design");
        j.designSource = ds.at("source").get<std::string>();
        j.designSha1 = ds.at("sha1").get<std::string>();
        j.columns = detail::integerOf<int>(ds.at("columns"));
        j.rows = detail::integerOf<int>(ds.at("rows"));
        // The machine grid of a whole bed is under 2000 x 2000: a claim of more is not a job
        // anything here wrote, and reading it back would allocate that grid.
        if (j.columns <= 0 || j.rows <= 0 || std::size_t(j.columns) * std::size_t(j.rows) > (std::size_t(1) << 28))
            return makeError(ErrorCode::ParseError, SKS_MSG("%1: design: a machine grid of %2 x %3 pixels is empty or far larger than any bed", src, j.columns, j.rows));
        j.placement = {ds.at("width_mm").get<double>(), ds.at("origin_mm").at(0).get<double>(), ds.at("origin_mm").at(1).get<double>()};
        j.heightMm = ds.at("height_mm").get<double>();
        j.deviceName = d.value("device", "");
        j.substrateId = d.value("substrate", "");
        j.strategy = d.value("strategy", "");
        field = "surface";
        j.surface = d.at("surface").at("kind").get<std::string>();
        j.surfaceNote = d.at("surface").at("note").get<std::string>();
        if (d.at("surface").contains("height_map")) {
            const json& h = d.at("surface").at("height_map");
            HeightMap hm;
            hm.source = h.at("source").get<std::string>();
            hm.x0 = h.at("x0").get<double>(); hm.y0 = h.at("y0").get<double>();
            hm.dx = h.at("dx").get<double>(); hm.dy = h.at("dy").get<double>();
            hm.nx = detail::integerOf<int>(h.at("nx")); hm.ny = detail::integerOf<int>(h.at("ny"));
            hm.z = h.at("z").get<std::vector<double>>();
            if (hm.nx < 2 || hm.ny < 2 || hm.z.size() != std::size_t(hm.nx) * hm.ny)
                return makeError(ErrorCode::ParseError, SKS_MSG("%1: surface.height_map: z must hold nx x ny values", src));
            j.heightMap = hm;
        }
        const json& inks = d.at("inks");
        for (std::size_t k = 0; k < inks.size(); ++k) {
            field = "inks[" + std::to_string(k) + "]";
            const json& i = inks[k];
            JobInk ink;
            ink.id = i.at("id").get<std::string>();
            ink.name = i.at("name").get<std::string>();
            ink.operatorMessage = i.at("operator_message").get<std::string>();
            ink.gcode = i.at("gcode").get<std::vector<std::string>>();
            ink.resumePoints = i.at("resume_points").get<std::vector<std::size_t>>();
            ink.estimatedSeconds = i.at("estimated_seconds").get<double>();
            ink.tattooLengthMm = i.at("tattoo_length_mm").get<double>();
            ink.travelLengthMm = i.at("travel_length_mm").get<double>();
            ink.pixels = detail::integerOf<std::size_t>(i.at("pixels"));
            ink.rows = detail::integerOf<int>(i.at("rows"));
            if (i.contains("time")) { // added with the planner's clock: optional
                const json& tm = i.at("time");
                ink.time.tattooing = tm.value("tattooing_s", 0.0);
                ink.time.hovering = tm.value("hovering_s", 0.0);
                ink.time.travel = tm.value("travel_s", 0.0);
                ink.time.z = tm.value("z_s", 0.0);
                ink.time.spinUp = tm.value("spin_up_s", 0.0);
                ink.time.dwell = tm.value("dwell_s", 0.0);
                ink.time.pauses = (tm.contains("operator_pauses") ? detail::integerOf<int>(tm.at("operator_pauses")) : 0);
            }
            for (std::size_t r : ink.resumePoints)
                if (r >= ink.gcode.size()) return makeError(ErrorCode::ParseError, SKS_MSG("%1: %2.resume_points: past the end of the G-code", src, field));
            // A job file is checked again on load: an edited file must not move the needle
            // outside the safe envelope.
            const HeightMap* hm = j.heightMap ? &*j.heightMap : nullptr;
            if (Status s = checkProgram(ink.gcode, j.profile, hm, j.profile.cartridgeOffset(ink.id)); !s)
                return makeError(ErrorCode::ParseError, SKS_MSG("%1: %2: %3", src, field, s.error()));
            j.inks.push_back(std::move(ink));
        }
        if (j.inks.empty()) return makeError(ErrorCode::ParseError, SKS_MSG("%1: the job has no inks", src));
        if (d.contains("trace")) {
            field = "trace";
            const json& t = d.at("trace");
            JobTrace jt;
            jt.inkId = t.at("ink").get<std::string>();
            jt.liftoffMm = t.at("liftoff_mm").get<double>();
            jt.widthMm = t.at("width_mm").get<double>();
            jt.lengthMm = t.at("length_mm").get<double>();
            jt.squares = t.at("squares").get<double>();
            jt.sheetResistanceOhmPerSquare = t.at("sheet_resistance_ohm_per_square").get<double>();
            jt.resistanceOhm = t.at("resistance_ohm").get<double>();
            jt.clearanceMm = t.at("clearance_mm").get<double>();
            if (std::none_of(j.inks.begin(), j.inks.end(), [&](const JobInk& i) { return i.id == jt.inkId; }))
                return makeError(ErrorCode::ParseError, SKS_MSG("%1: trace.ink '%2' is none of the job's inks", src, jt.inkId));
            j.trace = jt;
        }
        return j;
    } catch (const json::exception& e) {
        return makeError(ErrorCode::ParseError, SKS_MSG("%1: field '%2' is missing or has the wrong type (%3)", src, field, e.what()));
    }
}

Status saveJobFile(const std::string& path, const TattooJob& job) { return writeFileAtomically(path, jobToJson(job)); }

Result<TattooJob> loadJobFile(const std::string& path) {
    // A full-bed job of eight inks is under 200 MB; a larger file is not one of ours.
    auto t = readUtf8TextFile(path, 256u << 20);
    if (!t) return t.error();
    return parseJobJson(*t, path);
}

Result<LiftoffMaps> liftoffMapsFromJob(const TattooJob& job, const std::atomic<bool>* cancel) {
    const MachineProfile& p = job.profile;
    if (job.columns <= 0 || job.rows <= 0 || std::size_t(job.columns) * std::size_t(job.rows) > (std::size_t(1) << 28))
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("the job's machine grid (%1 x %2) is empty or too large", job.columns, job.rows));
    LiftoffMaps m;
    m.width = job.columns;
    m.height = job.rows;
    const HeightMap* hm = job.heightMap ? &*job.heightMap : nullptr;
    const double pitch = p.pixelPitchMm, ls = p.lineSpacingMm, x0 = job.placement.xMm, y0 = job.placement.yMm;
    for (const JobInk& ink : job.inks) {
        if (cancel && cancel->load()) return makeError(ErrorCode::Cancelled, SKS_MSG("cancelled"));
        m.inkIds.push_back(ink.id);
        m.inkNames.push_back(ink.name);
        std::vector<float> L(std::size_t(m.width) * m.height, std::numeric_limits<float>::quiet_NaN());
        const double off = p.cartridgeOffset(ink.id);
        GcodeInterpreter gi;
        for (std::size_t n = 0; n < ink.gcode.size(); ++n) {
            auto fail = [&](const Message& why) {
                return makeError(ErrorCode::InvalidArgument, SKS_MSG("ink %1, G-code line %2: %3", ink.id, n + 1, why));
            };
            auto st = gi.execute(ink.gcode[n]);
            if (!st) return fail(st.error());
            if (st->kind != GcodeStep::Kind::Linear || !st->gun || !st->movesXY()) continue;
            const double* a = st->from;
            const double* b = st->to;
            if (std::isnan(a[0]) || std::isnan(a[1]) || std::isnan(a[2])) return fail(SKS_MSG("a tattooing move from an unknown position"));
            // The tip above the surface less the cartridge's extra length, at a point of the move.
            auto liftoffAt = [&](double t) {
                const double x = a[0] + t * (b[0] - a[0]), y = a[1] + t * (b[1] - a[1]);
                return a[2] + t * (b[2] - a[2]) - off - (hm ? hm->at(x, y) : 0.0);
            };
            const bool touches = std::min(liftoffAt(0), liftoffAt(1)) <= p.liftoff.maxMm + 1e-3;
            if (!touches) continue; // a hover: the gun runs, the needle does not reach the skin
            if (std::abs(b[1] - a[1]) > 1e-6) return fail(SKS_MSG("the needle touches the skin on a move that does not follow a machine row"));
            const double rowF = (a[1] - y0) / ls - 0.5;
            const int r = int(std::lround(rowF));
            if (r < 0 || r >= m.height || std::abs(rowF - r) > 0.25) return fail(SKS_MSG("a tattooing move between the job's machine rows"));
            const double lo = std::min(a[0], b[0]), hi = std::max(a[0], b[0]);
            const int c0 = std::max(0, int(std::ceil((lo - x0) / pitch - 0.5))), c1 = std::min(m.width - 1, int(std::floor((hi - x0) / pitch - 0.5)));
            for (int c = c0; c <= c1; ++c) {
                const double cx = x0 + (c + 0.5) * pitch;
                const double t = b[0] == a[0] ? 0.0 : (cx - a[0]) / (b[0] - a[0]);
                const double l = liftoffAt(t);
                if (l > p.liftoff.maxMm + 1e-3) continue;
                L[std::size_t(r) * m.width + c] = float(l);
            }
        }
        m.liftoffMm.push_back(std::move(L));
    }
    return m;
}

std::string plainGcode(const TattooJob& job) {
    std::string s;
    // The header and the surface note wrapped between words, each line within GRBL's buffer.
    for (const std::string& l : gcodeCommentLines("Skin-Screen Studio job: " + std::to_string(job.inks.size()) +
                                                  " inks, design sha1 " + job.designSha1.substr(0, 12)))
        s += l + '\n';
    for (const std::string& l : gcodeCommentLines(job.surfaceNote)) s += l + '\n';
    for (const JobInk& i : job.inks)
        for (const std::string& l : i.gcode) {
            s += l;
            s += '\n';
        }
    s += "M2\n"; // program end: other interpreters (LinuxCNC's rs274) expect one
    return s;
}

} // namespace skinscreen
