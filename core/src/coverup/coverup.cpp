#include <skinscreen/coverup/coverup.h>

#include <skinscreen/recolour/recolour.h>
#include <skinscreen/separation/separator.h>

#include <algorithm>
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

constexpr std::uint32_t kNoOld = 0xFF000000u;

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

Result<CoverupPlan> planCoverup(const Image& oldDesign, const PreviewPipeline& oldPipeline, const Image& newDesign,
                                const Mixer& skin, const Device& device, const CoverupRegistration& reg,
                                const CoverupOptions& options, const std::atomic<bool>* cancel) {
    if (newDesign.empty()) return makeError(ErrorCode::InvalidArgument, "the new design is empty");
    if (oldDesign.empty()) return makeError(ErrorCode::InvalidArgument, "the old tattoo is empty");
    if (!(reg.scale > 0) || !std::isfinite(reg.scale) || !std::isfinite(reg.dx) || !std::isfinite(reg.dy))
        return makeError(ErrorCode::InvalidArgument, "the old tattoo's offset and scale must be finite, the scale positive");
    if (reg.identity() && (oldDesign.width != newDesign.width || oldDesign.height != newDesign.height))
        return makeError(ErrorCode::InvalidArgument, "the old tattoo is " + std::to_string(oldDesign.width) + " x " +
                                                         std::to_string(oldDesign.height) + " pixels and the new design " +
                                                         std::to_string(newDesign.width) + " x " + std::to_string(newDesign.height) +
                                                         ": give the old one's offset and scale on the new one");
    if (oldPipeline.device().inkCount() != device.inkCount() || skin.inkCount() != device.inkCount())
        return makeError(ErrorCode::InvalidArgument, "the old tattoo was planned with " + std::to_string(oldPipeline.device().inkCount()) +
                                                         " inks and the cover-up has " + std::to_string(device.inkCount()) +
                                                         ": both must use the same device");
    const int n = device.inkCount();
    Concentrations maxima(n);
    for (int p = 0; p < n; ++p) maxima(p) = std::clamp(device.maxConcentration(p), 0.0, 1.0);
    const Separator bare(skin, device, SeparationOptions::preview()); // the rule separates on bare skin

    CoverupPlan plan;
    plan.width = newDesign.width;
    plan.height = newDesign.height;
    plan.pairOf.assign(newDesign.pixelCount(), -1);
    // 1. The distinct (old, new) pairs.
    std::unordered_map<std::uint64_t, std::int32_t> index;
    std::unordered_map<std::uint32_t, bool> photoBare;
    const Lab skinLab = skin.substrateLab();
    if (options.oldKind == CoverupOptions::OldKind::Photo) {
        // The photo's border (its outer twentieth) is taken as bare skin: it should match the skin.
        double sum = 0;
        std::size_t count = 0;
        const int bx = std::max(1, oldDesign.width / 20), by = std::max(1, oldDesign.height / 20);
        for (int y = 0; y < oldDesign.height; ++y)
            for (int x = 0; x < oldDesign.width; ++x) {
                if (x >= bx && x < oldDesign.width - bx && y >= by && y < oldDesign.height - by) continue;
                const float* q = oldDesign.pixel(x, y);
                if (!inked(q)) continue;
                sum += deltaE2000(srgbToLab({q[0], q[1], q[2]}), skinLab);
                ++count;
            }
        plan.photoBorderDeltaE = count ? sum / double(count) : 0.0;
        if (plan.photoBorderDeltaE > 8.0)
            plan.warning = "the photo's border is " + std::to_string(int(std::lround(plan.photoBorderDeltaE))) +
                           " ΔE00 from the chosen skin on average: was it taken on this skin, colour-true (a grey card, no filter)?";
    }
    for (int y = 0; y < newDesign.height; ++y) {
        if (cancel && (y & 63) == 0 && cancel->load()) return makeError(ErrorCode::Cancelled, "cancelled");
        for (int x = 0; x < newDesign.width; ++x) {
            const float* np = newDesign.pixel(x, y);
            if (!inked(np)) continue;
            const float* op = oldPixel(oldDesign, reg, x, y);
            std::uint32_t o = op && inked(op) ? rgb8(op) : kNoOld;
            if (o != kNoOld && options.oldKind == CoverupOptions::OldKind::Photo) {
                auto it = photoBare.find(o);
                if (it == photoBare.end())
                    it = photoBare.emplace(o, deltaE2000(srgbToLab(toRgb(o)), skinLab) <= options.photoSkinDeltaE).first;
                if (it->second) o = kNoOld; // bare skin in the photo: no old ink
            }
            const std::uint64_t key = (std::uint64_t(o) << 32) | rgb8(np);
            auto [it, added] = index.try_emplace(key, std::int32_t(plan.pairs.size()));
            if (added) {
                CoverupPair pr;
                if (o != kNoOld) pr.oldColour = toRgb(o);
                pr.newColour = toRgb(rgb8(np));
                plan.pairs.push_back(pr);
            }
            plan.pairOf[std::size_t(y) * newDesign.width + x] = it->second;
            ++plan.pairs[std::size_t(it->second)].pixels;
        }
    }
    // 2. Each pair: the old ink (the old job's separation), Eq. 10 and the rule.
    std::unordered_map<std::uint32_t, Concentrations> oldInk, bareSep;
    auto bareSeparation = [&](const Rgb& c) {
        const std::uint32_t k = (std::uint32_t(std::lround(c.r * 255)) << 16) | (std::uint32_t(std::lround(c.g * 255)) << 8) |
                                std::uint32_t(std::lround(c.b * 255));
        auto it = bareSep.find(k);
        if (it == bareSep.end()) it = bareSep.emplace(k, bare.separate(srgbToLab(c)).concentrations).first;
        return it->second;
    };
    for (CoverupPair& pr : plan.pairs) {
        if (cancel && cancel->load()) return makeError(ErrorCode::Cancelled, "cancelled");
        pr.target = srgbToLab(pr.newColour);
        pr.oldConcentrations = Concentrations::Zero(n);
        if (pr.oldColour) {
            const Rgb& oc = *pr.oldColour;
            const std::uint32_t k = (std::uint32_t(std::lround(oc.r * 255)) << 16) | (std::uint32_t(std::lround(oc.g * 255)) << 8) |
                                    std::uint32_t(std::lround(oc.b * 255));
            auto it = oldInk.find(k);
            if (it == oldInk.end())
                it = oldInk.emplace(k, options.oldKind == CoverupOptions::OldKind::Photo
                                           ? bare.separate(srgbToLab(oc)).concentrations // what the photo shows, on this skin
                                           : oldPipeline.evaluate(srgbToLab(oc)).concentrations).first;
            pr.oldConcentrations = it->second;
        }
        const Concentrations sepOld = pr.oldColour ? bareSeparation(*pr.oldColour) : Concentrations(Concentrations::Zero(n));
        pr.naive = ruleOfThumb(pr.oldConcentrations, sepOld, bareSeparation(pr.newColour), maxima);
        pr.naivePredicted = skin.lab(pr.naive);
        pr.naiveDeltaE = deltaE2000(pr.naivePredicted, pr.target);
        const Lab oldShows = skin.lab(pr.oldConcentrations);
        // The same colour again, or one the old ink already shows: no ink is added.
        if ((pr.oldColour && hexEqual(*pr.oldColour, pr.newColour)) || deltaE2000(oldShows, pr.target) <= options.noInkDeltaE) {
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
        plan.addedInk += w * (pr.plan - pr.oldConcentrations).sum();
        plan.naiveAddedInk += w * (pr.naive - pr.oldConcentrations).cwiseMax(0.0).sum();
    }
    if (plan.inkedPixels > 0) {
        plan.meanDeltaE = sum / double(plan.inkedPixels);
        plan.naiveMeanDeltaE = naiveSum / double(plan.inkedPixels);
    }
    return plan;
}

Image coverupResultImage(const CoverupPlan& plan, const Mixer& skin, const Image& oldDesign, const PreviewPipeline& oldPipeline,
                         const CoverupRegistration& reg, bool naive) {
    Image out = Image::filled(plan.width, plan.height, 0, 0, 0, 1);
    const Rgb bare = clampUnit(labToSrgb(skin.substrateLab()));
    std::vector<Rgb> pairColour;
    for (const CoverupPair& pr : plan.pairs) pairColour.push_back(clampUnit(labToSrgb(naive ? pr.naivePredicted : pr.predicted)));
    std::unordered_map<std::uint32_t, Rgb> oldShown;
    for (int y = 0; y < plan.height; ++y)
        for (int x = 0; x < plan.width; ++x) {
            float* p = out.pixel(x, y);
            const std::int32_t k = plan.pairOf[std::size_t(y) * plan.width + x];
            Rgb c = bare;
            if (k >= 0) {
                c = pairColour[std::size_t(k)];
            } else if (const float* op = oldPixel(oldDesign, reg, x, y); op && inked(op)) {
                const std::uint32_t key = rgb8(op);
                auto it = oldShown.find(key);
                if (it == oldShown.end())
                    it = oldShown.emplace(key, clampUnit(labToSrgb(skin.lab(oldPipeline.evaluate(srgbToLab(toRgb(key))).concentrations)))).first;
                c = it->second;
            }
            p[0] = float(c.r), p[1] = float(c.g), p[2] = float(c.b);
        }
    return out;
}

} // namespace skinscreen
