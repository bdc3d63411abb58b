#include <skinscreen/io/materialio.h>

#include <skinscreen/common/numbers.h>
#include <skinscreen/io/files.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>

namespace skinscreen {
namespace {

using nlohmann::json;

// Carries the file name and a JSON path ("inks[2].K") into every error message.
struct Reader {
    std::string source;

    Error fail(const std::string& path, const Message& what) const {
        return makeError(ErrorCode::ParseError, SKS_MSG_IN("skinscreen", "%1: %2: %3").with(source, path, what));
    }

    Result<const json*> member(const json& obj, const std::string& path, const char* key) const {
        if (!obj.is_object())
            return fail(path, SKS_MSG_IN("skinscreen", "expected an object"));
        auto it = obj.find(key);
        if (it == obj.end())
            return fail(path.empty() ? key : path + "." + key, SKS_MSG_IN("skinscreen", "required field is missing"));
        return &*it;
    }

    Result<std::string> string(const json& obj, const std::string& path, const char* key) const {
        auto m = member(obj, path, key);
        if (!m)
            return m.error();
        if (!(*m)->is_string())
            return fail(join(path, key), SKS_MSG_IN("skinscreen", "expected a string"));
        return (*m)->get<std::string>();
    }

    Result<double> number(const json& obj, const std::string& path, const char* key) const {
        auto m = member(obj, path, key);
        if (!m)
            return m.error();
        if (!(*m)->is_number())
            return fail(join(path, key), SKS_MSG_IN("skinscreen", "expected a number"));
        const double v = (*m)->get<double>();
        if (!std::isfinite(v))
            return fail(join(path, key), SKS_MSG_IN("skinscreen", "is not a finite number"));
        return v;
    }

    Result<Spectrum> spectrum(const json& obj, const std::string& path, const char* key,
                              double maxValue) const {
        auto m = member(obj, path, key);
        if (!m)
            return m.error();
        const std::string p = join(path, key);
        if (!(*m)->is_array())
            return fail(p, SKS_MSG_IN("skinscreen", "expected an array of 36 numbers"));
        if ((*m)->size() != Spectrum::kBands)
            return fail(p, SKS_MSG_IN("skinscreen", "expected 36 values (380–730 nm in 10 nm steps), found %1").with((*m)->size()));
        Spectrum s;
        for (int b = 0; b < Spectrum::kBands; ++b) {
            const json& v = (**m)[static_cast<std::size_t>(b)];
            const std::string pb = p + "[" + std::to_string(b) + "]";
            if (!v.is_number())
                return fail(pb, SKS_MSG_IN("skinscreen", "expected a number (JSON has no NaN; use a finite value)"));
            const double x = v.get<double>();
            if (!std::isfinite(x) || x < 0)
                return fail(pb, SKS_MSG_IN("skinscreen", "must be a finite number ≥ 0, is %1").with(v.dump()));
            if (x > maxValue)
                return fail(pb, SKS_MSG_IN("skinscreen", "is %1, implausibly large").with(v.dump()));
            s[b] = x;
        }
        return s;
    }

    Status header(const json& root, const char* format) const {
        auto f = string(root, "", "format");
        if (!f)
            return f.error();
        if (*f != format)
            return fail("format", SKS_MSG_IN("skinscreen", "is '%1', expected '%2'").with(*f, format));
        auto v = number(root, "", "version");
        if (!v)
            return v.error();
        if (*v != std::floor(*v) || *v < 1)
            return fail("version", SKS_MSG_IN("skinscreen", "must be a positive whole number"));
        if (*v > kMaterialFormatVersion)
            return fail("version", SKS_MSG_IN("skinscreen", "is %1; this build reads up to version %2. Update Skin-Screen Studio.").with(static_cast<int>(*v), kMaterialFormatVersion));
        return grid(root);
    }

    Status grid(const json& root) const {
        auto g = member(root, "", "wavelengths_nm");
        if (!g)
            return g.error();
        auto start = number(**g, "wavelengths_nm", "start");
        auto step = number(**g, "wavelengths_nm", "step");
        auto count = number(**g, "wavelengths_nm", "count");
        if (!start) return start.error();
        if (!step) return step.error();
        if (!count) return count.error();
        if (*start != SpectralGrid::kStartNm || *step != SpectralGrid::kStepNm ||
            *count != SpectralGrid::kBands) {
            return fail("wavelengths_nm", SKS_MSG_IN("skinscreen", "grid is start %1 nm, step %2 nm, count %3; the studio needs "
                                                               "380–730 nm in 10 nm steps (36 bands). Resample the data first "
                                                               "(skinscreen resamples measurement files on import).")
                                              .with(*start, *step, *count));
        }
        return {};
    }

    Result<Material> material(const json& obj, const std::string& path) const {
        auto K = spectrum(obj, path, "K", 1e4);
        if (!K)
            return K.error();
        auto S = spectrum(obj, path, "S", 1e4);
        if (!S)
            return S.error();
        return Material{*K, *S};
    }

    Result<Substrate> substrate(const json& obj, const std::string& path) const {
        Substrate s;
        auto id = string(obj, path, "id");
        if (!id) return id.error();
        auto name = string(obj, path, "name");
        if (!name) return name.error();
        auto prov = string(obj, path, "provenance");
        if (!prov) return prov.error();
        auto m = material(obj, path);
        if (!m) return m.error();
        for (int b = 0; b < Spectrum::kBands; ++b)
            if (!(m->S[b] > 0))
                return fail(join(path, "S") + "[" + std::to_string(b) + "]", SKS_MSG_IN("skinscreen", "a substrate must scatter: S must be > 0 at every wavelength"));
        return Substrate{*id, *name, *prov, *m};
    }

    static std::string join(const std::string& path, const char* key) {
        return path.empty() ? std::string(key) : path + "." + key;
    }
};

json spectrumJson(const Spectrum& s) {
    json a = json::array();
    for (int b = 0; b < Spectrum::kBands; ++b) {
        // 9 significant digits keep files readable and round-trip within 1e-9 (std::stod would
        // read "0.123" as 0 on a desktop whose locale writes "0,123").
        a.push_back(*parseNumber(formatSignificant(s[b], 9)));
    }
    return a;
}

json gridJson() {
    return {{"start", SpectralGrid::kStartNm}, {"step", SpectralGrid::kStepNm},
            {"count", SpectralGrid::kBands}};
}

json substrateFields(const Substrate& s) {
    return {{"id", s.id},
            {"name", s.name},
            {"provenance", s.provenance},
            {"K", spectrumJson(s.material.K)},
            {"S", spectrumJson(s.material.S)}};
}

Result<json> parse(std::string_view text, const std::string& source) {
    try {
        return json::parse(text.begin(), text.end());
    } catch (const json::parse_error& e) {
        return makeError(ErrorCode::ParseError, SKS_MSG("%1: not valid JSON (byte %2): %3", source, e.byte, e.what()));    } catch (const json::exception& e) {
        // A number too large for a double (1e400) is out_of_range, not a parse_error (found by
        // fuzz_json; it terminated the studio).
        return makeError(ErrorCode::ParseError, SKS_MSG("%1: not valid JSON: %2", source, e.what()));
    }
}

} // namespace

Result<Substrate> parseSubstrateJson(std::string_view text, std::string_view source) {
    const Reader r{std::string(source)};
    auto root = parse(text, r.source);
    if (!root)
        return root.error();
    if (Status s = r.header(*root, "skinscreen.substrate"); !s)
        return s.error();
    return r.substrate(*root, "");
}

Result<Device> parseDeviceJson(std::string_view text, std::string_view source) {
    const Reader r{std::string(source)};
    auto rootR = parse(text, r.source);
    if (!rootR)
        return rootR.error();
    const json& root = *rootR;
    if (Status s = r.header(root, "skinscreen.device"); !s)
        return s.error();
    Device d;
    auto name = r.string(root, "", "name");
    if (!name) return name.error();
    auto prov = r.string(root, "", "provenance");
    if (!prov) return prov.error();
    d.name = *name;
    d.provenance = *prov;
    auto lim = r.member(root, "", "liftoff_limits_mm");
    if (!lim) return lim.error();
    auto lmin = r.number(**lim, "liftoff_limits_mm", "min");
    if (!lmin) return lmin.error();
    auto lmax = r.number(**lim, "liftoff_limits_mm", "max");
    if (!lmax) return lmax.error();
    if (!(*lmin > 0 && *lmax > *lmin))
        return r.fail("liftoff_limits_mm", SKS_MSG("needs 0 < min < max"));
    d.limits = {*lmin, *lmax};
    auto base = r.member(root, "", "base");
    if (!base) return base.error();
    auto baseS = r.substrate(**base, "base");
    if (!baseS) return baseS.error();
    d.base = *baseS;
    auto inks = r.member(root, "", "inks");
    if (!inks) return inks.error();
    if (!(*inks)->is_array() || (*inks)->empty())
        return r.fail("inks", SKS_MSG("expected a non-empty array of inks"));
    if ((*inks)->size() > static_cast<std::size_t>(Device::kMaxInks))
        return r.fail("inks", SKS_MSG("has %1 inks; at most %2 are supported", (*inks)->size(), Device::kMaxInks));
    for (std::size_t i = 0; i < (*inks)->size(); ++i) {
        const std::string p = "inks[" + std::to_string(i) + "]";
        const json& j = (**inks)[i];
        Ink ink;
        auto id = r.string(j, p, "id");
        if (!id) return id.error();
        auto nm = r.string(j, p, "name");
        if (!nm) return nm.error();
        auto m = r.material(j, p);
        if (!m) return m.error();
        auto lo = r.member(j, p, "liftoff");
        if (!lo) return lo.error();
        const std::string lp = p + ".liftoff";
        auto model = r.string(**lo, lp, "model");
        if (!model) return model.error();
        if (*model != "linear-clamped")
            return r.fail(lp + ".model", SKS_MSG("is '%1'; only 'linear-clamped' is known", *model));
        auto a = r.number(**lo, lp, "intercept");
        if (!a) return a.error();
        auto b = r.number(**lo, lp, "slope_per_mm");
        if (!b) return b.error();
        auto cmax = r.number(**lo, lp, "max_concentration");
        if (!cmax) return cmax.error();
        if (!(*b < 0))
            return r.fail(lp + ".slope_per_mm", SKS_MSG("must be negative (a deeper needle deposits more ink)"));
        if (!(*cmax > 0 && *cmax <= 1))
            return r.fail(lp + ".max_concentration", SKS_MSG("must be in (0, 1]"));
        for (const Ink& other : d.inks)
            if (other.id == *id)
                return r.fail(p + ".id", SKS_MSG("ink id '%1' is used twice", *id));
        ink.id = *id;
        ink.name = *nm;
        ink.material = *m;
        ink.liftoff = {*a, *b, *cmax};
        if (j.contains("half_life_years")) {
            auto t = r.number(j, p, "half_life_years");
            if (!t) return t.error();
            if (!(*t > 0 && *t < 10000)) return r.fail(p + ".half_life_years", SKS_MSG("must be a positive number of years"));
            ink.halfLifeYears = *t;
        }
        d.inks.push_back(std::move(ink));
    }
    if (Status s = d.validate(); !s)
        return makeError(ErrorCode::ParseError, SKS_MSG("%1: %2", r.source, s.error()));
    return d;
}

std::string substrateToJson(const Substrate& s) {
    json j = {{"format", "skinscreen.substrate"}, {"version", kMaterialFormatVersion},
              {"wavelengths_nm", gridJson()}};
    j.update(substrateFields(s));
    return j.dump(2) + "\n";
}

std::string deviceToJson(const Device& d) {
    json inks = json::array();
    for (const Ink& ink : d.inks) {
        inks.push_back({{"id", ink.id},
                        {"name", ink.name},
                        {"K", spectrumJson(ink.material.K)},
                        {"S", spectrumJson(ink.material.S)},
                        {"liftoff",
                         {{"model", "linear-clamped"},
                          {"intercept", ink.liftoff.intercept},
                          {"slope_per_mm", ink.liftoff.slopePerMm},
                          {"max_concentration", ink.liftoff.maxConcentration}}}});
        if (ink.halfLifeYears > 0) inks.back()["half_life_years"] = ink.halfLifeYears;
    }
    json j = {{"format", "skinscreen.device"},
              {"version", kMaterialFormatVersion},
              {"name", d.name},
              {"provenance", d.provenance},
              {"wavelengths_nm", gridJson()},
              {"liftoff_limits_mm", {{"min", d.limits.minMm}, {"max", d.limits.maxMm}}},
              {"base", substrateFields(d.base)},
              {"inks", inks}};
    return j.dump(2) + "\n";
}

Result<Substrate> loadSubstrateFile(const std::string& path) {
    auto text = readUtf8TextFile(path, 16u << 20);
    if (!text)
        return text.error();
    return parseSubstrateJson(*text, path);
}

Result<Device> loadDeviceFile(const std::string& path) {
    auto text = readUtf8TextFile(path, 16u << 20);
    if (!text)
        return text.error();
    return parseDeviceJson(*text, path);
}

Status saveSubstrateFile(const std::string& path, const Substrate& s) {
    return writeFileAtomically(path, substrateToJson(s));
}

Status saveDeviceFile(const std::string& path, const Device& d) {
    return writeFileAtomically(path, deviceToJson(d));
}

} // namespace skinscreen
