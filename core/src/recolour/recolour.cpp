#include <skinscreen/recolour/recolour.h>

#include <skinscreen/common/numbers.h>
#include <skinscreen/recolour/harmony.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>

namespace skinscreen {

Lab predictedLab(const SeparationLut& lut, const Rgb& design) {
    const LutSample s = sampleLut(lut, float(design.r), float(design.g), float(design.b));
    return srgbToLab({s.r, s.g, s.b});
}

std::vector<Message> KeyReport::reasonMessages(const ProblemThresholds& t) const {
    const auto de = [](double v, int decimals) { return Message::number(v, decimals + (std::abs(v) >= 10 ? 2 : 1)); };
    std::vector<Message> out;
    for (const std::string& r : reasons) {
        if (r == "invisible")
            out.push_back(SKS_MSG_IN("skinscreen", "invisible: %1 ΔE00 from the bare skin (under %2)").with(de(toSkin, 1), t.invisible));
        else if (r == "shifted")
            out.push_back(SKS_MSG_IN("skinscreen", "shifted: the skin moves it %1 ΔE00 (over %2)").with(de(shift, 1), t.shifted));
        else if (r == "merges")
            out.push_back(SKS_MSG_IN("skinscreen", "merges with key %1: %2 ΔE00 apart (under %3)").with(mergesWith, de(toNearest, 1), t.merges));
    }
    return out;
}

std::string KeyReport::explanation(const ProblemThresholds& t) const {
    std::string out;
    for (const Message& m : reasonMessages(t)) out += (out.empty() ? "" : "; ") + m.english();
    return out;
}

namespace {

// Adobe's black point compensation in XYZ: the design's black (Y = 0) goes to the destination's
// black luminance `blackY` (0–1 of white), white stays white, linearly between.
Lab blackPointCompensated(const Lab& design, double blackY) {
    const Xyz x = labToXyz(design, kD65WhiteSrgb);
    const double k = std::clamp(blackY, 0.0, 0.99);
    const Xyz y{(1 - k) * x.X + k * kD65WhiteSrgb.X, (1 - k) * x.Y + k * kD65WhiteSrgb.Y, (1 - k) * x.Z + k * kD65WhiteSrgb.Z};
    return xyzToLab(y, kD65WhiteSrgb);
}

} // namespace

std::vector<KeyReport> reviewKeys(const std::vector<Rgb>& keyColours, const SeparationLut& lut, const Lab& skin,
                                  const ProblemThresholds& t) {
    std::vector<KeyReport> out(keyColours.size());
    // The darkest the inks make on this skin: where the preview puts black.
    const double blackY = labToXyz(predictedLab(lut, {0, 0, 0}), kD65WhiteSrgb).Y / kD65WhiteSrgb.Y;
    std::vector<bool> meantToShow(keyColours.size());
    for (std::size_t k = 0; k < keyColours.size(); ++k) {
        const Lab drawn = srgbToLab(keyColours[k]);
        out[k].predicted = predictedLab(lut, keyColours[k]);
        out[k].toSkin = deltaE2000(out[k].predicted, skin);
        out[k].shift = deltaE2000(blackPointCompensated(drawn, blackY), out[k].predicted);
        meantToShow[k] = deltaE2000(drawn, skin) >= t.invisible;
    }
    for (std::size_t k = 0; k < out.size(); ++k) {
        double nearest = std::numeric_limits<double>::infinity();
        int who = -1;
        for (std::size_t j = 0; j < out.size(); ++j)
            if (j != k)
                if (const double d = deltaE2000(out[k].predicted, out[j].predicted); d < nearest) nearest = d, who = int(j);
        out[k].toNearest = who >= 0 ? nearest : 0.0;
        if (out[k].toSkin < t.invisible && meantToShow[k]) out[k].reasons.push_back("invisible");
        if (out[k].shift > t.shifted) out[k].reasons.push_back("shifted");
        if (who >= 0 && nearest < t.merges) {
            out[k].mergesWith = who;
            out[k].reasons.push_back("merges");
        }
    }
    return out;
}


std::vector<Rgb> coloursWithEdits(const DesignPalette& palette, const std::vector<ColourEdit>& edits,
                                  std::vector<std::string>* unmatched) {
    std::vector<Rgb> colours = palette.originalColours();
    for (const ColourEdit& e : edits) {
        const auto from = parseHexColour(e.from), to = parseHexColour(e.to);
        int best = -1;
        double d = 3.0;
        if (from && to)
            for (std::size_t k = 0; k < palette.keys().size(); ++k)
                if (const double x = deltaE2000(palette.keys()[k].lab, srgbToLab(*from)); x < d) d = x, best = int(k);
        if (best < 0) {
            if (unmatched) unmatched->push_back(e.from);
            continue;
        }
        colours[std::size_t(best)] = *to;
    }
    return colours;
}

Result<Image> applyColourEdits(std::shared_ptr<const Image> design, const std::vector<ColourEdit>& edits,
                               std::vector<std::string>* unmatched) {
    if (!design) return makeError(ErrorCode::InvalidArgument, SKS_MSG("no design"));
    if (edits.empty()) return *design;
    auto palette = DesignPalette::fit(design);
    if (!palette) return palette.error();
    return palette->render(coloursWithEdits(*palette, edits, unmatched));
}

int firstProblem(const std::vector<KeyReport>& reports) {
    for (const char* reason : {"invisible", "merges", "shifted"})
        for (std::size_t k = 0; k < reports.size(); ++k)
            if (std::find(reports[k].reasons.begin(), reports[k].reasons.end(), reason) != reports[k].reasons.end()) return int(k);
    return -1;
}



SkinGamutSamples sampleGamut(const SeparationLut& lut, int levels) {
    levels = std::clamp(levels, 2, 256);
    SkinGamutSamples g;
    const std::size_t n = std::size_t(levels) * levels * levels;
    g.design.reserve(n);
    g.predicted.reserve(n);
    for (int b = 0; b < levels; ++b)
        for (int gg = 0; gg < levels; ++gg)
            for (int r = 0; r < levels; ++r) {
                auto v = [&](int i) { return std::round(255.0 * i / (levels - 1)) / 255.0; };
                const Rgb c{v(r), v(gg), v(b)};
                g.design.push_back(c);
                g.predicted.push_back(predictedLab(lut, c));
            }
    return g;
}

Result<std::vector<Proposal>> proposeReplacements(const std::vector<Rgb>& keyColours, const std::vector<Lab>& keyDesignLab,
                                                  const std::vector<KeyReport>& reports, int picked,
                                                  const SkinGamutSamples& gamut, const Lab& skin,
                                                  const ProposalOptions& o) {
    const int K = int(keyColours.size());
    if (picked < 0 || picked >= K)
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("key %1 does not exist (the design has %2 key colours, 0-%3)", picked, K, K - 1));
    if (int(reports.size()) != K || int(keyDesignLab.size()) != K)
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("one report and one drawn colour per key are needed"));
    if (!(o.count >= 1 && o.count <= 50) || !std::isfinite(o.tOld) || !std::isfinite(o.tSkin) || o.tOld < 0 || o.tSkin < 0 ||
        !std::isfinite(o.minSeparation) || o.minSeparation < 0 || !(o.minChromaShare >= 0 && o.minChromaShare <= 1))
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("proposals must be 1-50 and the thresholds finite, non-negative ΔE00"));
    const Lab old = keyDesignLab[std::size_t(picked)];
    const auto chroma = [](const Lab& c) { return std::hypot(c.a, c.b); };
    // The chroma a chromatic key's replacement must reach: a share of the most chromatic colour
    // the inks make on this skin that shows (tSkin from it).
    std::vector<double> toSkin(gamut.predicted.size()); // ΔE00 of each gamut sample to the skin, used twice
    for (std::size_t i = 0; i < toSkin.size(); ++i) toSkin[i] = deltaE2000(gamut.predicted[i], skin);
    double minChroma = 0;
    if (o.minChromaShare > 0 && chroma(old) >= o.chromaticKey) {
        for (std::size_t i = 0; i < toSkin.size(); ++i)
            if (toSkin[i] >= o.tSkin) minChroma = std::max(minChroma, chroma(gamut.predicted[i]));
        minChroma *= o.minChromaShare;
    }
    std::size_t dull = 0;
    struct Scored {
        std::size_t i;
        double score, sum;
    };
    std::vector<Scored> ok;
    double bestSkin = 0;
    std::size_t merging = 0;
    for (std::size_t i = 0; i < gamut.predicted.size(); ++i) {
        const Lab& c = gamut.predicted[i];
        const double dSkin = toSkin[i];
        const double dOld = deltaE2000(c, old);
        bestSkin = std::max(bestSkin, dSkin);
        if (dSkin < o.tSkin || dOld < o.tOld) continue; // both required of a proposal (see header)
        // A replacement must look different from what the key shows now (after an applied
        // proposal, that proposal is not its own replacement).
        if (deltaE2000(c, reports[std::size_t(picked)].predicted) < o.minSeparation) continue;
        if (chroma(c) < minChroma) {
            ++dull;
            continue;
        }
        bool contrasts = true;
        for (int k = 0; k < K && contrasts; ++k)
            if (k != picked && deltaE2000(c, reports[std::size_t(k)].predicted) < o.minKeyContrast) contrasts = false;
        if (!contrasts) {
            ++merging;
            continue;
        }
        int pairs = 0;
        double sum = 0;
        const double hs = ouLuoHarmony(c, skin);
        pairs += hs > 0;
        sum += hs;
        for (int k = 0; k < K; ++k) {
            if (k == picked) continue;
            const double h = ouLuoHarmony(c, reports[std::size_t(k)].predicted);
            pairs += h > 0;
            sum += h;
        }
        ok.push_back({i, pairs + o.wNrm * ((dOld >= o.tOld) + (dSkin >= o.tSkin)), sum});
    }
    if (ok.empty()) {
        if (bestSkin < o.tSkin)
            return makeError(ErrorCode::InvalidArgument, SKS_MSG("no colour the inks make on this skin is %1 ΔE00 from it (the farthest is %2): lower --t-skin", formatFixed(o.tSkin, 1), formatFixed(bestSkin, 1)));
        if (merging > 0)
            return makeError(ErrorCode::InvalidArgument, SKS_MSG("every colour the inks make on this skin that is %1 ΔE00 from it and %2 ΔE00 from the old colour looks like another key of the design (under %3 ΔE00 apart): lower --t-skin or --t-old", formatFixed(o.tSkin, 1), formatFixed(o.tOld, 1), formatFixed(o.minKeyContrast, 1)));
        if (dull > 0)
            return makeError(ErrorCode::InvalidArgument, SKS_MSG("every colour the inks make on this skin that is %1 ΔE00 from it and %2 ΔE00 from the old colour is greyer than C*ab %3 (%4 % of the most colourful one): lower --t-skin or --t-old", formatFixed(o.tSkin, 1), formatFixed(o.tOld, 1), formatFixed(minChroma, 1), formatFixed(100 * o.minChromaShare, 0)));
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("no colour the inks make on this skin is both %1 ΔE00 from it and %2 ΔE00 from the old colour: lower --t-old or --t-skin", formatFixed(o.tSkin, 1), formatFixed(o.tOld, 1)));
    }
    std::sort(ok.begin(), ok.end(), [](const Scored& a, const Scored& b) {
        return a.score != b.score ? a.score > b.score : a.sum > b.sum;
    });
    std::vector<Proposal> out;
    for (const Scored& s : ok) {
        const Lab& c = gamut.predicted[s.i];
        bool apart = true;
        for (const Proposal& p : out)
            if (deltaE2000(p.predicted, c) < o.minSeparation) { apart = false; break; }
        if (!apart) continue;
        Proposal p;
        p.design = gamut.design[s.i];
        p.predicted = c;
        p.score = s.score;
        p.harmonySum = s.sum;
        p.harmonySkin = ouLuoHarmony(c, skin);
        p.harmoniousPairs = p.harmonySkin > 0;
        p.harmony.assign(std::size_t(K), std::numeric_limits<double>::quiet_NaN());
        for (int k = 0; k < K; ++k)
            if (k != picked) {
                p.harmony[std::size_t(k)] = ouLuoHarmony(c, reports[std::size_t(k)].predicted);
                p.harmoniousPairs += p.harmony[std::size_t(k)] > 0;
            }
        p.deltaEOld = deltaE2000(c, old);
        p.deltaESkin = deltaE2000(c, skin);
        out.push_back(p);
        if (int(out.size()) == o.count) break;
    }
    return out;
}

Message colourName(const Lab& lab) {
    const LCh c = labToLch(lab);
    if (c.L < 18 && c.C < 20) return SKS_MSG("black");
    if (c.C < 8) return c.L > 88 ? SKS_MSG("white") : c.L < 35 ? SKS_MSG("dark grey") : SKS_MSG("grey");
    const double h = std::fmod(c.h + 360.0, 360.0);
    const bool dark = c.L < 40;
    // CIELAB hue angles of the sRGB primaries and secondaries: red 40°, yellow 103°, green 136°,
    // cyan 196°, blue 306°, magenta 328°.
    if (h >= 355 || h < 50) return c.L > 70 ? SKS_MSG("pink") : dark ? SKS_MSG("dark red") : SKS_MSG("red");
    if (h < 75) return c.L < 55 ? SKS_MSG("brown") : SKS_MSG("orange");
    if (h < 108) return c.L < 55 ? SKS_MSG("olive") : SKS_MSG("yellow");
    if (h < 130) return SKS_MSG("yellow-green");
    if (h < 170) return dark ? SKS_MSG("dark green") : SKS_MSG("green");
    if (h < 235) return SKS_MSG("turquoise");
    if (h < 314) return c.L < 22 ? SKS_MSG("dark blue") : SKS_MSG("blue"); // sRGB's blue itself is L* 32
    if (h < 324) return SKS_MSG("violet");
    if (c.L < 45) return SKS_MSG("purple");
    return SKS_MSG("magenta");
}

} // namespace skinscreen
