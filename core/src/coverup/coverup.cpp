#include <skinscreen/coverup/coverup.h>

#include <skinscreen/colorimetry/color.h>
#include <skinscreen/separation/separator.h>

#include <skinscreen/fabrication/fabrication.h>
#include <skinscreen/lut/separationlut.h>

#include <algorithm>
#include <map>
#include <span>
#include <cmath>
#include <unordered_map>

namespace skinscreen {
namespace {

constexpr float kInked = 1.0f / 512.0f;

std::uint32_t rgb8(const float* p) {
    auto q = [](float v) { return std::uint32_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
    return (q(p[0]) << 16) | (q(p[1]) << 8) | q(p[2]);
}

Rgb toRgb(std::uint32_t v) { return {((v >> 16) & 255) / 255.0, ((v >> 8) & 255) / 255.0, (v & 255) / 255.0}; }

bool inked(const float* p) { return p[3] > kInked && std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]); }

// The old pixel under new pixel (x, y), or nullptr outside the old design.
const float* oldPixel(const Image& old, const CoverupRegistration& r, int x, int y) {
    const int ox = int(std::floor((x + 0.5 - r.dx) / r.scale)), oy = int(std::floor((y + 0.5 - r.dy) / r.scale));
    if (ox < 0 || oy < 0 || ox >= old.width || oy >= old.height) return nullptr;
    return old.pixel(ox, oy);
}


bool hexEqual(const Rgb& a, const Rgb& b) { return hexColour(a) == hexColour(b); }

// Eq. 10 is solved in CIELAB (Gauss–Newton has its Jacobian there); the figure reported is ΔE00,
// whose weighting differs, so the answer is polished in ΔE00 by a projected pattern search
// (steps along each ink, halving), staying within c ≥ lower, c ≤ maxima, Σ c ≤ 1. Hand-written:
// four variables and a non-smooth metric, where a library's set-up would cost more than the search.
Concentrations polishInDeltaE00(const Mixer& mixer, const Lab& target, Concentrations c, const Concentrations& lower,
                                const Concentrations& maxima, double& de) {
    de = deltaE2000(mixer.lab(c), target);
    for (double h = 0.02; h >= 2.5e-4; h *= 0.5) {
        bool improved = true;
        for (int round = 0; round < 40 && improved; ++round) {
            improved = false;
            for (int p = 0; p < c.size(); ++p)
                for (double s : {h, -h}) {
                    Concentrations t = c;
                    t(p) = std::clamp(t(p) + s, lower(p), std::max(lower(p), maxima(p)));
                    if (t.sum() > 1.0 || t(p) == c(p)) continue;
                    const double d = deltaE2000(mixer.lab(t), target);
                    if (d < de - 1e-9) {
                        c = t;
                        de = d;
                        improved = true;
                    }
                }
        }
    }
    return c;
}

} // namespace

Concentrations ruleOfThumb(const Concentrations& old, const Concentrations& sepOld, const Concentrations& sepNew,
                           const Concentrations& maxima) {
    // The ink added, scaled down as a whole when the sum would exceed 1: what is in the skin
    // stays there (an artist cannot take it out), so only the addition shrinks.
    Concentrations add = (sepNew - sepOld).cwiseMax(0.0);
    const double room = std::max(0.0, 1.0 - old.sum());
    if (add.sum() > room) add *= add.sum() > 0 ? room / add.sum() : 0.0;
    return (old + add).cwiseMin(maxima.cwiseMax(old));
}

namespace {

Status checkRegistration(const CoverupRegistration& reg) {
    if (!(reg.scale > 0) || !std::isfinite(reg.scale) || !std::isfinite(reg.dx) || !std::isfinite(reg.dy))
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("the old tattoo's offset and scale must be finite, the scale positive"));
    return {};
}

Status checkSizes(int oldW, int oldH, int w, int h, const CoverupRegistration& reg) {
    if (w <= 0 || h <= 0) return makeError(ErrorCode::InvalidArgument, SKS_MSG("the new design is empty"));
    if (oldW <= 0 || oldH <= 0) return makeError(ErrorCode::InvalidArgument, SKS_MSG("the old tattoo is empty"));
    if (reg.identity() && (oldW != w || oldH != h))
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("the old tattoo is %1 x %2 pixels and the new design %3 x %4: give the old one's offset and scale on the new one", oldW, oldH, w, h));
    return {};
}

std::uint32_t key8(const Rgb& c) {
    auto q = [](double v) { return std::uint32_t(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); };
    return (q(c.r) << 16) | (q(c.g) << 8) | q(c.b);
}

// The old image's distinct inked colours on the new grid; `ink` gives each colour's old ink (or
// nullopt for none: bare skin in a photo).
template <typename InkOf>
Result<OldInk> oldInkOfImage(const Image& old, int w, int h, const CoverupRegistration& reg, OldInk::Source source, InkOf&& ink,
                             const std::atomic<bool>* cancel) {
    if (Status s = checkRegistration(reg); !s) return s.error();
    if (Status s = checkSizes(old.width, old.height, w, h, reg); !s) return s.error();
    OldInk o;
    o.source = source;
    o.width = w;
    o.height = h;
    o.index.assign(std::size_t(w) * h, -1);
    std::unordered_map<std::uint32_t, std::int32_t> entryOf;
    for (int y = 0; y < h; ++y) {
        if (cancel && (y & 63) == 0 && cancel->load()) return makeError(ErrorCode::Cancelled, SKS_MSG("cancelled"));
        for (int x = 0; x < w; ++x) {
            const float* op = oldPixel(old, reg, x, y);
            if (!op || !inked(op)) continue;
            const std::uint32_t k = rgb8(op);
            auto it = entryOf.find(k);
            if (it == entryOf.end()) {
                std::optional<Concentrations> c = ink(toRgb(k));
                std::int32_t e = -1;
                if (c) {
                    e = std::int32_t(o.entries.size());
                    o.entries.push_back({*c, toRgb(k)});
                }
                it = entryOf.emplace(k, e).first;
            }
            o.index[std::size_t(y) * w + x] = it->second;
        }
    }
    return o;
}

} // namespace

Result<OldInk> oldInkFromDesign(const Image& oldDesign, const PreviewPipeline& oldPipeline, int w, int h,
                                const CoverupRegistration& reg, const std::atomic<bool>* cancel) {
    return oldInkOfImage(oldDesign, w, h, reg, OldInk::Source::Design,
                         [&](const Rgb& c) -> std::optional<Concentrations> { return oldPipeline.evaluate(srgbToLab(c)).concentrations; },
                         cancel);
}

Result<OldInk> oldInkFromPhoto(const Image& photo, const Mixer& skin, const Device& device, int w, int h,
                               const CoverupRegistration& reg, const CoverupOptions& options, const std::atomic<bool>* cancel) {
    if (skin.inkCount() != device.inkCount())
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("the skin's mixer and the device have different inks"));
    const Separator bare(skin, device, SeparationOptions::preview());
    const Lab skinLab = skin.substrateLab();
    auto o = oldInkOfImage(photo, w, h, reg, OldInk::Source::Photo,
                           [&](const Rgb& c) -> std::optional<Concentrations> {
                               // Within a few ΔE00 of the bare skin: no old ink there.
                               if (deltaE2000(srgbToLab(c), skinLab) <= options.photoSkinDeltaE) return std::nullopt;
                               return bare.separate(srgbToLab(c)).concentrations; // what the photo shows, on this skin
                           },
                           cancel);
    if (!o) return o;
    // The photo's border (its outer twentieth) is taken as bare skin: it should match the skin.
    double sum = 0;
    std::size_t count = 0;
    const int bx = std::max(1, photo.width / 20), by = std::max(1, photo.height / 20);
    for (int y = 0; y < photo.height; ++y)
        for (int x = 0; x < photo.width; ++x) {
            if (x >= bx && x < photo.width - bx && y >= by && y < photo.height - by) continue;
            const float* q = photo.pixel(x, y);
            if (!inked(q)) continue;
            sum += deltaE2000(srgbToLab({q[0], q[1], q[2]}), skinLab);
            ++count;
        }
    o->photoBorderDeltaE = count ? sum / double(count) : 0.0;
    if (o->photoBorderDeltaE > 8.0)
        o->warning = "the photo's border is " + std::to_string(int(std::lround(o->photoBorderDeltaE))) +
                     " ΔE00 from the chosen skin on average: was it taken on this skin, colour-true (a grey card, no filter)?";
    return o;
}

Result<OldInk> oldInkFromJob(const TattooJob& job, const Device& device, const Mixer& oldSkin, int w, int h,
                             const CoverupRegistration& reg, const std::atomic<bool>* cancel) {
    if (Status s = checkRegistration(reg); !s) return s.error();
    if (w <= 0 || h <= 0) return makeError(ErrorCode::InvalidArgument, SKS_MSG("the new design is empty"));
    if (!job.deviceName.empty() && job.deviceName != device.name)
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("the old job was made for the device '%1' and the cover-up uses '%2': choose the device the old tattoo was made with", job.deviceName, device.name));
    std::vector<int> inkOf; // job ink → device ink
    for (const JobInk& ji : job.inks) {
        int found = -1;
        for (int k = 0; k < device.inkCount(); ++k)
            if (device.inks[std::size_t(k)].id == ji.id) found = k;
        if (found < 0)
            return makeError(ErrorCode::InvalidArgument, SKS_MSG("the old job has an ink '%1' that the device '%2' does not: choose the device the old tattoo was made with", ji.id, device.name));
        inkOf.push_back(found);
    }
    if (oldSkin.inkCount() != device.inkCount())
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("the skin's mixer and the device have different inks"));
    auto maps = liftoffMapsFromJob(job, cancel);
    if (!maps) return maps.error();
    const int cols = maps->width, rows = maps->height;
    const double pitch = job.profile.pixelPitchMm, ls = job.profile.lineSpacingMm;
    const double oldHSquare = rows * ls / pitch; // the old tattoo's height in square pixels one column wide
    if (reg.identity()) {
        // The job's frame on the new design's: the aspects must agree (to a machine row).
        const double expectedH = w * oldHSquare / cols;
        if (std::abs(expectedH - h) > std::max(1.0, 0.02 * h) + double(w) / cols * ls / pitch)
            return makeError(ErrorCode::InvalidArgument, SKS_MSG("the old job is %1 x %2 machine pixels, a different shape from the new design's %3 x %4: give the old one's offset and scale on the new one", cols, rows, w, h));
    }
    OldInk o;
    o.source = OldInk::Source::Job;
    o.width = w;
    o.height = h;
    o.index.assign(std::size_t(w) * h, -1);
    // Per machine pixel, its entry (distinct liftoff combinations, to the µm).
    std::vector<std::int32_t> entryOfPixel(std::size_t(cols) * rows, -1);
    std::map<std::vector<int>, std::int32_t> entryOf;
    const int n = device.inkCount();
    for (std::size_t i = 0; i < entryOfPixel.size(); ++i) {
        if (cancel && (i & 65535) == 0 && cancel->load()) return makeError(ErrorCode::Cancelled, SKS_MSG("cancelled"));
        std::vector<int> key(std::size_t(n), -1);
        bool any = false;
        for (std::size_t j = 0; j < inkOf.size(); ++j) {
            const float l = maps->liftoffMm[j][i];
            if (std::isnan(l)) continue;
            key[std::size_t(inkOf[j])] = int(std::lround(double(l) * 1000.0));
            any = true;
        }
        if (!any) continue;
        auto it = entryOf.find(key);
        if (it == entryOf.end()) {
            Concentrations c = Concentrations::Zero(n);
            for (int k = 0; k < n; ++k)
                if (key[std::size_t(k)] >= 0) c(k) = device.inks[std::size_t(k)].liftoff.concentration(key[std::size_t(k)] / 1000.0);
            const Rgb shown = toRgb(key8(clampUnit(labToSrgb(oldSkin.lab(c)))));
            it = entryOf.emplace(key, std::int32_t(o.entries.size())).first;
            o.entries.push_back({c, shown});
        }
        entryOfPixel[i] = it->second;
    }
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            int c, r;
            if (reg.identity()) {
                c = int(std::floor((x + 0.5) / w * cols));
                r = int(std::floor((y + 0.5) / h * rows));
            } else {
                const double u = (x + 0.5 - reg.dx) / reg.scale, v = (y + 0.5 - reg.dy) / reg.scale;
                c = int(std::floor(u));
                r = int(std::floor(v * pitch / ls));
                if (u < 0 || v < 0) continue;
            }
            if (c < 0 || r < 0 || c >= cols || r >= rows) continue;
            o.index[std::size_t(y) * w + x] = entryOfPixel[std::size_t(r) * cols + c];
        }
    return o;
}

std::optional<Concentrations> CoverupPlan::addedAt(int x, int y) const {
    if (x < 0 || y < 0 || x >= width || y >= height) return std::nullopt;
    const std::int32_t k = pairOf[std::size_t(y) * width + x];
    if (k < 0 || pairs[std::size_t(k)].noInkNeeded) return std::nullopt;
    const CoverupPair& pr = pairs[std::size_t(k)];
    return Concentrations((pr.plan - pr.oldConcentrations).cwiseMax(0.0));
}

Result<CoverupPlan> planCoverup(const OldInk& old, const Image& newDesign, const Mixer& skin, const Device& device,
                                const CoverupOptions& options, const RunControl& run) {
    const std::atomic<bool>* cancel = run.cancelFlag();
    if (newDesign.empty()) return makeError(ErrorCode::InvalidArgument, SKS_MSG("the new design is empty"));
    if (old.width != newDesign.width || old.height != newDesign.height || old.index.size() != newDesign.pixelCount())
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("the old ink is not on the new design's grid"));
    if (skin.inkCount() != device.inkCount())
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("the skin's mixer and the device have different inks"));
    for (const OldInk::Entry& e : old.entries)
        if (e.concentrations.size() != device.inkCount())
            return makeError(ErrorCode::InvalidArgument, SKS_MSG("the old tattoo was planned with %1 inks and the cover-up has %2: both must use the same device", e.concentrations.size(), device.inkCount()));
    const int n = device.inkCount();
    Concentrations maxima(n);
    for (int p = 0; p < n; ++p) maxima(p) = std::clamp(device.maxConcentration(p), 0.0, 1.0);
    const Separator bare(skin, device, SeparationOptions::preview()); // the rule separates on bare skin

    CoverupPlan plan;
    plan.width = newDesign.width;
    plan.height = newDesign.height;
    plan.pairOf.assign(newDesign.pixelCount(), -1);
    plan.photoBorderDeltaE = old.photoBorderDeltaE;
    plan.warning = old.warning;
    // 1. The distinct (old, new) pairs.
    std::unordered_map<std::uint64_t, std::int32_t> index;
    for (int y = 0; y < newDesign.height; ++y) {
        if (cancel && (y & 63) == 0 && cancel->load()) return makeError(ErrorCode::Cancelled, SKS_MSG("cancelled"));
        for (int x = 0; x < newDesign.width; ++x) {
            const float* np = newDesign.pixel(x, y);
            if (!inked(np)) continue;
            const std::int32_t e = old.index[std::size_t(y) * newDesign.width + x];
            const std::uint64_t key = (std::uint64_t(std::uint32_t(e + 1)) << 32) | rgb8(np);
            auto [it, added] = index.try_emplace(key, std::int32_t(plan.pairs.size()));
            if (added) {
                CoverupPair pr;
                if (e >= 0) pr.oldColour = old.entries[std::size_t(e)].colour;
                pr.oldConcentrations = e >= 0 ? old.entries[std::size_t(e)].concentrations : Concentrations(Concentrations::Zero(n));
                pr.newColour = toRgb(rgb8(np));
                plan.pairs.push_back(pr);
            }
            plan.pairOf[std::size_t(y) * newDesign.width + x] = it->second;
            ++plan.pairs[std::size_t(it->second)].pixels;
        }
    }
    // 2. Each pair: Eq. 10 and the rule.
    std::unordered_map<std::uint32_t, Concentrations> bareSep;
    auto bareSeparation = [&](const Rgb& c) {
        const std::uint32_t k = key8(c);
        auto it = bareSep.find(k);
        if (it == bareSep.end()) it = bareSep.emplace(k, bare.separate(srgbToLab(c)).concentrations).first;
        return it->second;
    };
    // A job does not record the colours it was drawn with: its old colour is how it shows, so
    // "the same colour again" is only known for a design or a photo.
    const bool oldColourIsDrawn = old.source != OldInk::Source::Job;
    for (std::size_t pi = 0; pi < plan.pairs.size(); ++pi) {
        CoverupPair& pr = plan.pairs[pi];
        if (cancel && cancel->load()) return makeError(ErrorCode::Cancelled, SKS_MSG("cancelled"));
        run.report(double(pi) / double(plan.pairs.size()));
        pr.target = srgbToLab(pr.newColour);
        const Concentrations sepOld = pr.oldColour ? bareSeparation(*pr.oldColour) : Concentrations(Concentrations::Zero(n));
        pr.naive = ruleOfThumb(pr.oldConcentrations, sepOld, bareSeparation(pr.newColour), maxima);
        pr.naivePredicted = skin.lab(pr.naive);
        pr.naiveDeltaE = deltaE2000(pr.naivePredicted, pr.target);
        const Lab oldShows = skin.lab(pr.oldConcentrations);
        // The same colour again, or one the old ink already shows: no ink is added.
        if ((oldColourIsDrawn && pr.oldColour && hexEqual(*pr.oldColour, pr.newColour)) ||
            deltaE2000(oldShows, pr.target) <= options.noInkDeltaE) {
            pr.plan = pr.oldConcentrations;
            pr.predicted = oldShows;
            pr.deltaE = deltaE2000(oldShows, pr.target);
        } else {
            const Separation s = bare.separateAbove(pr.target, pr.oldConcentrations, {pr.naive}, options.starts);
            pr.plan = polishInDeltaE00(skin, pr.target, s.concentrations, pr.oldConcentrations, maxima, pr.deltaE);
            pr.predicted = skin.lab(pr.plan);
        }
        pr.reachable = pr.deltaE <= options.unreachableDeltaE;
        pr.noInkNeeded = (pr.plan - pr.oldConcentrations).cwiseAbs().maxCoeff() < 1e-9;
    }
    // 2b. Each new colour on bare skin, the same solve with no old ink: what the skin alone
    // allows, so that the old ink's effect can be told from the skin's gamut.
    std::unordered_map<std::uint32_t, double> bareDeltaE;
    const Concentrations none = Concentrations::Zero(n);
    for (const CoverupPair& pr : plan.pairs)
        if (!pr.oldColour) bareDeltaE.emplace(key8(pr.newColour), pr.deltaE);
    for (CoverupPair& pr : plan.pairs) {
        if (cancel && cancel->load()) return makeError(ErrorCode::Cancelled, SKS_MSG("cancelled"));
        auto it = bareDeltaE.find(key8(pr.newColour));
        if (it == bareDeltaE.end()) {
            const Concentrations start = bareSeparation(pr.newColour);
            double d = 0;
            const Separation s = bare.separateAbove(pr.target, none, {start}, options.starts);
            polishInDeltaE00(skin, pr.target, s.concentrations, none, maxima, d);
            it = bareDeltaE.emplace(key8(pr.newColour), d).first;
        }
        pr.bareDeltaE = it->second;
        pr.worseThanBare = pr.oldColour && pr.deltaE - pr.bareDeltaE > options.worseThanBareDeltaE;
    }
    // 3. Over the design.
    double sum = 0, naiveSum = 0;
    for (const CoverupPair& pr : plan.pairs) {
        const double w = double(pr.pixels);
        plan.inkedPixels += pr.pixels;
        sum += w * pr.deltaE;
        naiveSum += w * pr.naiveDeltaE;
        plan.maxDeltaE = std::max(plan.maxDeltaE, pr.deltaE);
        plan.naiveMaxDeltaE = std::max(plan.naiveMaxDeltaE, pr.naiveDeltaE);
        if (!pr.reachable) plan.unreachablePixels += pr.pixels;
        if (pr.worseThanBare) plan.worseThanBarePixels += pr.pixels;
        if (!pr.reachable && pr.bareDeltaE > options.unreachableDeltaE) plan.unreachableOnBareSkinPixels += pr.pixels;
        plan.addedInk += w * (pr.plan - pr.oldConcentrations).sum();
        plan.naiveAddedInk += w * (pr.naive - pr.oldConcentrations).cwiseMax(0.0).sum();
    }
    if (plan.inkedPixels > 0) {
        plan.meanDeltaE = sum / double(plan.inkedPixels);
        plan.naiveMeanDeltaE = naiveSum / double(plan.inkedPixels);
    }
    return plan;
}

Result<CoverupPlan> planCoverup(const Image& oldDesign, const PreviewPipeline& oldPipeline, const Image& newDesign,
                                const Mixer& skin, const Device& device, const CoverupRegistration& reg,
                                const CoverupOptions& options, const RunControl& run) {
    const std::atomic<bool>* cancel = run.cancelFlag();
    if (newDesign.empty()) return makeError(ErrorCode::InvalidArgument, SKS_MSG("the new design is empty"));
    if (oldPipeline.device().inkCount() != device.inkCount() || skin.inkCount() != device.inkCount())
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("the old tattoo was planned with %1 inks and the cover-up has %2: both must use the same device", oldPipeline.device().inkCount(), device.inkCount()));
    auto old = options.oldKind == CoverupOptions::OldKind::Photo
                   ? oldInkFromPhoto(oldDesign, skin, device, newDesign.width, newDesign.height, reg, options, cancel)
                   : oldInkFromDesign(oldDesign, oldPipeline, newDesign.width, newDesign.height, reg, cancel);
    if (!old) return old.error();
    return planCoverup(*old, newDesign, skin, device, options, run);
}

Image oldInkImage(const OldInk& old, const Mixer& skin) {
    Image out = Image::filled(old.width, old.height, 0, 0, 0, 1);
    const Rgb bare = clampUnit(labToSrgb(skin.substrateLab()));
    std::vector<Rgb> shown;
    for (const OldInk::Entry& e : old.entries) shown.push_back(clampUnit(labToSrgb(skin.lab(e.concentrations))));
    for (std::size_t i = 0; i < old.index.size(); ++i) {
        const Rgb& c = old.index[i] >= 0 ? shown[std::size_t(old.index[i])] : bare;
        float* p = out.rgba.data() + 4 * i;
        p[0] = float(c.r), p[1] = float(c.g), p[2] = float(c.b);
    }
    return out;
}

Image coverupResultImage(const CoverupPlan& plan, const Mixer& skin, const OldInk& old, bool naive) {
    Image out = oldInkImage(old, skin);
    std::vector<Rgb> pairColour;
    for (const CoverupPair& pr : plan.pairs) pairColour.push_back(clampUnit(labToSrgb(naive ? pr.naivePredicted : pr.predicted)));
    for (std::size_t i = 0; i < plan.pairOf.size() && i < out.pixelCount(); ++i) {
        const std::int32_t k = plan.pairOf[i];
        if (k < 0) continue;
        const Rgb& c = pairColour[std::size_t(k)];
        float* p = out.rgba.data() + 4 * i;
        p[0] = float(c.r), p[1] = float(c.g), p[2] = float(c.b);
    }
    return out;
}

Image coverupHeatMap(const CoverupPlan& plan, const Mixer& skin) {
    Image out = Image::filled(plan.width, plan.height, 0, 0, 0, 1);
    const Rgb bare = clampUnit(labToSrgb(skin.substrateLab()));
    const Rgb dim{bare.r * 0.35, bare.g * 0.35, bare.b * 0.35};
    std::vector<Rgb> pairColour;
    for (const CoverupPair& pr : plan.pairs) pairColour.push_back(heatColour(pr.deltaE));
    for (std::size_t i = 0; i < plan.pairOf.size(); ++i) {
        const std::int32_t k = plan.pairOf[i];
        const Rgb& c = k >= 0 ? pairColour[std::size_t(k)] : dim;
        float* p = out.rgba.data() + 4 * i;
        p[0] = float(c.r), p[1] = float(c.g), p[2] = float(c.b);
    }
    return out;
}

Result<LiftoffMaps> coverupLiftoffMaps(const CoverupPlan& plan, const Device& device, const MachineProfile& profile,
                                       const Placement& placement, std::vector<std::vector<float>>* concentrations) {
    if (plan.width <= 0 || plan.height <= 0) return makeError(ErrorCode::InvalidArgument, SKS_MSG("the cover-up plan is empty"));
    auto grid = machineGrid(plan.width, plan.height, placement, profile);
    if (!grid) return grid.error();
    const int cols = grid->columns, rows = grid->rows, n = device.inkCount();
    for (const CoverupPair& pr : plan.pairs)
        if (pr.plan.size() != n) return makeError(ErrorCode::InvalidArgument, SKS_MSG("the cover-up was planned for another device"));
    const float off = std::numeric_limits<float>::quiet_NaN();
    LiftoffMaps m;
    m.width = cols;
    m.height = rows;
    for (const Ink& ink : device.inks) {
        m.inkIds.push_back(ink.id);
        m.inkNames.push_back(ink.name);
        m.liftoffMm.emplace_back(std::size_t(cols) * rows, off);
    }
    if (concentrations) concentrations->assign(std::size_t(n), std::vector<float>(std::size_t(cols) * rows, off));
    // The added ink per pair, once.
    std::vector<Concentrations> add;
    for (const CoverupPair& pr : plan.pairs)
        add.push_back(pr.noInkNeeded ? Concentrations(Concentrations::Zero(n)) : Concentrations((pr.plan - pr.oldConcentrations).cwiseMax(0.0)));
    std::vector<double> sum(static_cast<std::size_t>(n), 0.0);
    for (int r = 0; r < rows; ++r) {
        const int y0 = int(std::ceil(double(r) * plan.height / rows - 0.5)), y1 = int(std::ceil(double(r + 1) * plan.height / rows - 0.5));
        for (int c = 0; c < cols; ++c) {
            const int x0 = int(std::ceil(double(c) * plan.width / cols - 0.5)), x1 = int(std::ceil(double(c + 1) * plan.width / cols - 0.5));
            std::fill(sum.begin(), sum.end(), 0.0);
            int count = 0, inkedCount = 0;
            auto take = [&](int x, int y) {
                ++count;
                const std::int32_t k = plan.pairOf[std::size_t(y) * plan.width + x];
                if (k < 0) return;
                ++inkedCount;
                for (int p = 0; p < n; ++p) sum[std::size_t(p)] += add[std::size_t(k)](p);
            };
            if (x1 > x0 && y1 > y0) {
                for (int y = std::max(0, y0); y < std::min(plan.height, y1); ++y)
                    for (int x = std::max(0, x0); x < std::min(plan.width, x1); ++x) take(x, y);
            } else {
                take(std::clamp(int((c + 0.5) * plan.width / cols), 0, plan.width - 1), std::clamp(int((r + 0.5) * plan.height / rows), 0, plan.height - 1));
            }
            if (inkedCount == 0 || count == 0) continue;
            double cd[Device::kMaxInks];
            for (int p = 0; p < n; ++p) cd[p] = sum[std::size_t(p)] / count;
            const auto l = device.liftoffsFor(std::span<const double>(cd, std::size_t(n)));
            const std::size_t i = std::size_t(r) * cols + c;
            for (int p = 0; p < n; ++p) {
                if (!l[std::size_t(p)]) continue;
                m.liftoffMm[std::size_t(p)][i] = float(*l[std::size_t(p)]);
                if (concentrations) (*concentrations)[std::size_t(p)][i] = float(cd[p]);
            }
        }
    }
    return m;
}

Result<TattooJob> buildCoverupJob(const CoverupPlan& plan, const Device& device, const MachineProfile& profile,
                                  const Placement& placement, const JobOptions& options, const std::atomic<bool>* cancel) {
    auto maps = coverupLiftoffMaps(plan, device, profile, placement);
    if (!maps) return maps.error();
    std::size_t inked = 0;
    for (int k = 0; k < maps->inkCount(); ++k) inked += maps->inkedPixels(k);
    if (inked == 0)
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("the cover-up adds no ink anywhere: the old tattoo already shows the new design as closely as the inks can"));
    JobOptions o = options;
    if (o.inkOrder.empty()) o.inkOrder = lightToDarkOrder(device);
    if (o.deviceName.empty()) o.deviceName = device.name;
    if (o.strategy.empty()) o.strategy = "coverup";
    return buildJob(*maps, profile, placement, o, cancel);
}

Result<TattooJob> buildCoverupJob(const CoverupPlan& plan, const Image& newDesign, const JobRequest& r, const RunControl& run) {
    if (r.functionalInk || r.trace)
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("a cover-up job tattoos the plan's added colour ink: functional inks and traces are jobs of their own"));
    auto order = parseInkOrder(r.inkOrder, r.device);
    if (!order) return order.error();
    JobOptions o;
    o.inkOrder = *order;
    o.heightMap = r.heightMap ? &*r.heightMap : nullptr;
    o.designSource = r.designSource;
    o.designSha1 = designHash(newDesign);
    o.deviceName = r.device.name;
    o.substrateId = r.substrate.id;
    o.strategy = "coverup";
    return buildCoverupJob(plan, r.device, r.profile, r.placement, o, run.cancelFlag());
}

} // namespace skinscreen
