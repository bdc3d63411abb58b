#include <skinscreen/project/project.h>
#include <skinscreen/common/encoding.h>
#include "../common/jsonint.h"

#include <skinscreen/fabrication/job.h>
#include <skinscreen/io/files.h>
#include <skinscreen/io/materialio.h>
#include <skinscreen/library/library.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <filesystem>

namespace skinscreen {
namespace {

using nlohmann::json;

constexpr const char* kFormat = "skinscreen.project";

std::optional<ProjectDesign::Storage> parseStorage(const std::string& s) {
    if (s == "sample") return ProjectDesign::Storage::Sample;
    if (s == "embedded") return ProjectDesign::Storage::Embedded;
    if (s == "linked") return ProjectDesign::Storage::Linked;
    return std::nullopt;
}

// Embeds a document written by another of the core's writers as a JSON member.
json member(const std::string& text) { return json::parse(text); }

bool isSha1Hex(const std::string& s) {
    return s.size() == 40 && s.find_first_not_of("0123456789abcdef") == std::string::npos;
}

} // namespace

std::string toString(ProjectDesign::Storage s) {
    switch (s) {
    case ProjectDesign::Storage::Sample: return "sample";
    case ProjectDesign::Storage::Embedded: return "embedded";
    case ProjectDesign::Storage::Linked: return "linked";
    }
    return "sample";
}

std::string toString(ProjectCoverup::OldKind k) {
    switch (k) {
    case ProjectCoverup::OldKind::Image: return "image";
    case ProjectCoverup::OldKind::Job: return "job";
    case ProjectCoverup::OldKind::Photo: return "photo";
    }
    return "image";
}

std::optional<ProjectCoverup::OldKind> parseCoverupKind(std::string_view t) {
    if (t == "image") return ProjectCoverup::OldKind::Image;
    if (t == "job") return ProjectCoverup::OldKind::Job;
    if (t == "photo") return ProjectCoverup::OldKind::Photo;
    return std::nullopt;
}

const Substrate* Project::substrate() const {
    for (const Substrate& s : userSubstrates)
        if (s.id == substrateId) return &s;
    return findSubstrate(substrateId);
}

Project newProject(std::string fileName, std::string path, std::string bytes) {
    Project p;
    p.design.storage = ProjectDesign::Storage::Embedded;
    p.design.fileName = std::move(fileName);
    p.design.path = std::move(path);
    p.design.sha1 = sha1Hex(bytes);
    p.design.bytes = std::move(bytes);
    p.substrateId = kDefaultSubstrateId;
    p.device = referenceDevice();
    return p;
}


std::string projectToJson(const Project& p) {
    json design = {{"storage", toString(p.design.storage)}, {"file_name", p.design.fileName},
                   {"path", p.design.path}, {"sha1", p.design.sha1}};
    if (p.design.storage == ProjectDesign::Storage::Embedded) design["data_base64"] = base64Encode(p.design.bytes);
    if (!p.design.inputColourSpace.empty()) {
        design["input_colour_space"] = p.design.inputColourSpace;
        if (!p.design.ocioConfig.empty()) design["ocio_config"] = p.design.ocioConfig;
    }
    json users = json::array();
    for (const Substrate& s : p.userSubstrates) users.push_back(member(substrateToJson(s)));
    json d = {{"format", kFormat},
              {"version", kProjectFormatVersion},
              {"generator", "Skin-Screen Studio"},
              {"design", design},
              {"substrate", p.substrateId},
              {"user_substrates", users},
              {"device", member(deviceToJson(p.device))},
              {"strategy", toString(p.strategy)},
              {"lut_size", p.lutSize},
              {"placement", {{"width_mm", p.placement.widthMm}, {"x_mm", p.placement.xMm}, {"y_mm", p.placement.yMm}}},
              {"profile", member(machineProfileToJson(p.profile))}};
    if (!p.colourEdits.empty()) {
        json edits = json::array();
        for (const ColourEdit& e : p.colourEdits) edits.push_back({{"from", e.from}, {"to", e.to}});
        d["colour_edits"] = edits;
    }
    if (p.coverup) {
        const ProjectCoverup& c = *p.coverup;
        d["coverup"] = {{"old_kind", toString(c.oldKind)}, {"file_name", c.fileName}, {"sha1", c.sha1},
                        {"data_base64", base64Encode(c.bytes)}, {"old_substrate", c.oldSubstrateId},
                        {"offset_px", {c.dx, c.dy}}, {"scale", c.scale}, {"opacity", c.opacity}};
    }
    if (p.tryOn) {
        const ProjectTryOn& t = *p.tryOn;
        json corners = json::array();
        for (const PhotoPoint& c : t.placement.corners) corners.push_back({c.x, c.y});
        json placement = {{"corners_px", corners}, {"width_mm", t.placement.widthMm},
                          {"bend_radius_mm", t.placement.bend.radiusMm},
                          {"bend_axis", t.placement.bend.axis == TryOnBend::Axis::AlongHeight ? "height" : "width"}};
        if (t.placement.ruler)
            placement["ruler"] = {{"a_px", {t.placement.ruler->a.x, t.placement.ruler->a.y}},
                                  {"b_px", {t.placement.ruler->b.x, t.placement.ruler->b.y}},
                                  {"length_mm", t.placement.ruler->lengthMm}};
        d["try_on"] = {{"file_name", t.fileName}, {"sha1", t.sha1}, {"data_base64", base64Encode(t.bytes)},
                       {"placement", placement}, {"as_drawn", t.asDrawn}};
    }
    if (p.ageing) {
        const AgeingSettings& a = p.ageing->settings;
        json halfLives = json::object();
        for (const auto& [id, years] : a.halfLifeYears) halfLives[id] = years;
        d["ageing"] = {{"years", p.ageing->years}, {"sigma10_mm", a.sigma10Mm}, {"sun", toString(a.sun)},
                       {"spread", a.spread}, {"fade", a.fade}, {"fade_scale", a.fadeScale}, {"half_life_years", halfLives}};
        if (!a.agedSkinId.empty()) d["ageing"]["aged_substrate"] = a.agedSkinId;
    }
    return d.dump(1) + "\n";
}

namespace {
// An embedded file's bytes (`data_base64`), checked against the SHA-1 recorded beside them.
Result<std::string> embeddedBytes(const json& j, const std::string& section, const Message& damaged) {
    auto bytes = base64Decode(j.at("data_base64").get<std::string>());
    if (!bytes) return makeError(ErrorCode::ParseError, SKS_MSG("%1.data_base64: %2", section, bytes.error()));
    const std::string sha1 = j.at("sha1").get<std::string>();
    if (!isSha1Hex(sha1) || sha1Hex(*bytes) != sha1) return makeError(ErrorCode::ParseError, damaged);
    return bytes;
}
} // namespace

Result<Project> parseProjectJson(std::string_view text, std::string_view source) {
    const std::string src(source);
    auto fail = [&](const Message& what) { return makeError(ErrorCode::ParseError, SKS_MSG("%1: %2", src, what)); };
    if (text.size() > kMaxProjectBytes) return makeError(ErrorCode::TooLarge, SKS_MSG("%1: larger than any project the studio writes", src));
    json d;
    try {
        d = json::parse(text);
    } catch (const json::exception& e) { // parse_error, and out_of_range for a number like 1e400
        return fail(SKS_MSG("not a project: the JSON is malformed or truncated (%1)", e.what()));
    }
    if (!d.is_object() || d.value("format", std::string()) != kFormat)
        return fail(SKS_MSG("not a Skin-Screen project (format skinscreen.project)"));
    if (!d.contains("version") || !d.at("version").is_number_integer())
        return fail(SKS_MSG("the project has no version"));
    if (const std::int64_t v = d.at("version").get<std::int64_t>(); v > kProjectFormatVersion)
        return makeError(ErrorCode::Unsupported, SKS_MSG("%1: the project was written by a newer Skin-Screen Studio (format version %2); update the studio to open it", src, v));
    else if (v < 1)
        return fail(SKS_MSG("version %1 is not a project version", v));
    Project p;
    try {
        const json& ds = d.at("design");
        const auto storage = parseStorage(ds.at("storage").get<std::string>());
        if (!storage) return fail(SKS_MSG("design.storage must be sample, embedded or linked"));
        p.design.storage = *storage;
        p.design.fileName = ds.at("file_name").get<std::string>();
        p.design.path = ds.at("path").get<std::string>();
        p.design.sha1 = ds.at("sha1").get<std::string>();
        if (p.design.storage != ProjectDesign::Storage::Sample && !isSha1Hex(p.design.sha1))
            return fail(SKS_MSG("design.sha1 is not a SHA-1 in hex"));
        if (p.design.storage == ProjectDesign::Storage::Embedded) {
            auto bytes = base64Decode(ds.at("data_base64").get<std::string>());
            if (!bytes) return fail(SKS_MSG("design.data_base64: %1", bytes.error()));
            if (sha1Hex(*bytes) != p.design.sha1)
                return fail(SKS_MSG("the embedded design is damaged (its SHA-1 is not the one recorded)"));
            p.design.bytes = std::move(bytes).value();
        }
        if (ds.contains("input_colour_space")) {
            p.design.inputColourSpace = ds.at("input_colour_space").get<std::string>();
            if (p.design.inputColourSpace.empty()) return fail(SKS_MSG("design.input_colour_space is empty (leave it out for automatic)"));
        }
        if (ds.contains("ocio_config")) p.design.ocioConfig = ds.at("ocio_config").get<std::string>();
        for (std::size_t i = 0; i < d.at("user_substrates").size(); ++i) {
            auto s = parseSubstrateJson(d.at("user_substrates").at(i).dump(), src + ": user_substrates[" + std::to_string(i) + "]");
            if (!s) return s.error();
            p.userSubstrates.push_back(std::move(s).value());
        }
        p.substrateId = d.at("substrate").get<std::string>();
        auto device = parseDeviceJson(d.at("device").dump(), src + ": device");
        if (!device) return device.error();
        p.device = std::move(device).value();
        const auto strategy = parseMappingStrategy(d.at("strategy").get<std::string>());
        if (!strategy) return fail(SKS_MSG("strategy '%1' is not one the studio knows", d.at("strategy").get<std::string>()));
        p.strategy = *strategy;
        p.lutSize = detail::integerOf<int>(d.at("lut_size"));
        const json& pl = d.at("placement");
        p.placement = {pl.at("width_mm").get<double>(), pl.at("x_mm").get<double>(), pl.at("y_mm").get<double>()};
        auto profile = parseMachineProfileJson(d.at("profile").dump(), src + ": profile");
        if (!profile) return profile.error();
        p.profile = std::move(profile).value();
        if (d.contains("colour_edits")) {
            auto hex = [](const std::string& s) {
                return s.size() == 7 && s[0] == '#' && s.find_first_not_of("0123456789abcdefABCDEF", 1) == std::string::npos;
            };
            const json& edits = d.at("colour_edits");
            for (std::size_t i = 0; i < edits.size(); ++i) {
                ColourEdit e{edits.at(i).at("from").get<std::string>(), edits.at(i).at("to").get<std::string>()};
                if (!hex(e.from) || !hex(e.to))
                    return fail(SKS_MSG("colour_edits[%1]: from and to must be colours like \"#ffd500\"", i));
                p.colourEdits.push_back(e);
            }
        }
        if (d.contains("coverup")) {
            const json& c = d.at("coverup");
            ProjectCoverup cu;
            const auto kind = parseCoverupKind(c.at("old_kind").get<std::string>());
            if (!kind) return fail(SKS_MSG("coverup.old_kind must be image, job or photo"));
            cu.oldKind = *kind;
            cu.fileName = c.at("file_name").get<std::string>();
            cu.sha1 = c.at("sha1").get<std::string>();
            auto bytes = embeddedBytes(c, "coverup", SKS_MSG("the embedded old tattoo is damaged (its SHA-1 is not the one recorded)"));
            if (!bytes) return fail(bytes.error());
            cu.bytes = std::move(bytes).value();
            cu.oldSubstrateId = c.value("old_substrate", std::string());
            cu.dx = c.at("offset_px").at(0).get<double>();
            cu.dy = c.at("offset_px").at(1).get<double>();
            cu.scale = c.at("scale").get<double>();
            cu.opacity = c.value("opacity", 0.5);
            if (!(std::isfinite(cu.dx) && std::isfinite(cu.dy) && std::isfinite(cu.scale) && cu.scale > 0 && cu.scale < 1000))
                return fail(SKS_MSG("coverup: the offset must be finite and the scale a positive number"));
            if (!(cu.opacity >= 0 && cu.opacity <= 1)) return fail(SKS_MSG("coverup.opacity must be from 0 to 1"));
            p.coverup = std::move(cu);
        }
        if (d.contains("try_on")) {
            const json& t = d.at("try_on");
            ProjectTryOn to;
            to.fileName = t.at("file_name").get<std::string>();
            to.sha1 = t.at("sha1").get<std::string>();
            auto bytes = embeddedBytes(t, "try_on", SKS_MSG("the embedded try-on photo is damaged (its SHA-1 is not the one recorded)"));
            if (!bytes) return fail(bytes.error());
            to.bytes = std::move(bytes).value();
            const json& pl = t.at("placement");
            const json& corners = pl.at("corners_px");
            if (!corners.is_array() || corners.size() != 4) return fail(SKS_MSG("try_on.placement.corners_px must hold four [x, y] points"));
            auto point = [](const json& j) { return PhotoPoint{j.at(0).get<double>(), j.at(1).get<double>()}; };
            for (std::size_t i = 0; i < 4; ++i) to.placement.corners[i] = point(corners.at(i));
            to.placement.widthMm = pl.value("width_mm", 0.0);
            to.placement.bend.radiusMm = pl.value("bend_radius_mm", 0.0);
            const std::string axis = pl.value("bend_axis", std::string("height"));
            if (axis != "height" && axis != "width") return fail(SKS_MSG("try_on.placement.bend_axis must be height or width"));
            to.placement.bend.axis = axis == "height" ? TryOnBend::Axis::AlongHeight : TryOnBend::Axis::AlongWidth;
            if (pl.contains("ruler")) {
                const json& r = pl.at("ruler");
                to.placement.ruler = PhotoRuler{point(r.at("a_px")), point(r.at("b_px")), r.at("length_mm").get<double>()};
                if (!(to.placement.ruler->mmPerPixel() > 0))
                    return fail(SKS_MSG("try_on.placement.ruler needs two different ends and a positive length"));
            }
            bool finiteAll = std::isfinite(to.placement.widthMm) && to.placement.widthMm >= 0 &&
                             std::isfinite(to.placement.bend.radiusMm) && to.placement.bend.radiusMm >= 0;
            for (const PhotoPoint& c : to.placement.corners) finiteAll = finiteAll && std::isfinite(c.x) && std::isfinite(c.y);
            if (!finiteAll) return fail(SKS_MSG("try_on.placement: the corners must be finite and the sizes 0 or positive"));
            to.asDrawn = t.value("as_drawn", false);
            p.tryOn = std::move(to);
        }
        if (d.contains("ageing")) {
            const json& a = d.at("ageing");
            ProjectAgeing ag;
            ag.years = a.at("years").get<double>();
            ag.settings.sigma10Mm = a.at("sigma10_mm").get<double>();
            const auto sun = parseSunExposure(a.at("sun").get<std::string>());
            if (!sun) return fail(SKS_MSG("ageing.sun must be none, low or high"));
            ag.settings.sun = *sun;
            ag.settings.spread = a.value("spread", true);
            ag.settings.fade = a.value("fade", true);
            ag.settings.fadeScale = a.value("fade_scale", 1.0);
            ag.settings.agedSkinId = a.value("aged_substrate", std::string());
            if (!(ag.settings.fadeScale >= 0 && ag.settings.fadeScale <= 100)) return fail(SKS_MSG("ageing.fade_scale must be from 0 to 100"));
            if (a.contains("half_life_years"))
                for (const auto& [id, years] : a.at("half_life_years").items()) {
                    const double t = years.get<double>();
                    if (!(t > 0 && t < 10000)) return fail(SKS_MSG("ageing.half_life_years.%1 must be a positive number of years", id));
                    ag.settings.halfLifeYears.emplace_back(id, t);
                }
            if (!(ag.years >= 0 && ag.years <= 100)) return fail(SKS_MSG("ageing.years must be from 0 to 100"));
            if (!(ag.settings.sigma10Mm >= 0 && ag.settings.sigma10Mm <= 10)) return fail(SKS_MSG("ageing.sigma10_mm must be from 0 to 10"));
            p.ageing = std::move(ag);
        }
    } catch (const json::exception& e) {
        return fail(SKS_MSG("a member is missing or has the wrong type (%1)", e.what()));
    }
    if (p.coverup && !p.coverup->oldSubstrateId.empty()) {
        bool known = findSubstrate(p.coverup->oldSubstrateId) != nullptr;
        for (const Substrate& s : p.userSubstrates) known = known || s.id == p.coverup->oldSubstrateId;
        if (!known) return fail(SKS_MSG("coverup.old_substrate '%1' is neither in the library nor in the project", p.coverup->oldSubstrateId));
    }
    if (p.ageing && !p.ageing->settings.agedSkinId.empty()) {
        const std::string& id = p.ageing->settings.agedSkinId;
        bool known = findSubstrate(id) != nullptr;
        for (const Substrate& s : p.userSubstrates) known = known || s.id == id;
        if (!known) return fail(SKS_MSG("ageing.aged_substrate '%1' is neither in the library nor in the project", id));
    }
    if (p.lutSize != 33 && p.lutSize != 65) return fail(SKS_MSG("lut_size must be 33 or 65, is %1", p.lutSize));
    if (!(std::isfinite(p.placement.widthMm) && p.placement.widthMm > 0 && std::isfinite(p.placement.xMm) &&
          std::isfinite(p.placement.yMm)))
        return fail(SKS_MSG("placement: the width must be a positive number of mm and x, y finite"));
    if (!p.substrate()) return fail(SKS_MSG("the skin '%1' is neither in the library nor in the project", p.substrateId));
    return p;
}

Status saveProjectFile(const std::string& path, const Project& project) {
    return writeFileAtomically(path, projectToJson(project));
}

Result<Project> loadProjectFile(const std::string& path) {
    auto text = readUtf8TextFile(path, kMaxProjectBytes);
    if (!text) return text.error();
    return parseProjectJson(*text, path);
}

Result<std::string> projectDesignBytes(const Project& project, const std::string& projectPath, bool* changed) {
    if (changed) *changed = false;
    const ProjectDesign& d = project.design;
    if (d.storage == ProjectDesign::Storage::Embedded) return d.bytes;
    if (d.storage == ProjectDesign::Storage::Sample)
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("the project uses the bundled sample design"));
    namespace fs = std::filesystem;
    std::error_code ec;
    std::string where = d.path;
    if (!fs::exists(where, ec)) { // moved together with the project?
        const fs::path beside = fs::path(projectPath).parent_path() / d.fileName;
        if (!d.fileName.empty() && fs::exists(beside, ec)) where = beside.string();
    }
    if (!fs::exists(where, ec))
        return makeError(ErrorCode::IoError, SKS_MSG("the linked design '%1' is missing: it was at %2. Put it back, or open the design and save the project again", d.fileName, d.path));
    auto bytes = readTextFile(where, std::size_t(64) << 20);
    if (!bytes) return bytes.error();
    if (changed) *changed = sha1Hex(*bytes) != d.sha1;
    return bytes;
}

} // namespace skinscreen
