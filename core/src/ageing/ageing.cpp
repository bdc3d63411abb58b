#include <skinscreen/ageing/ageing.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace skinscreen {
namespace {

constexpr std::size_t kRowsPerItem = 32;
constexpr double kMaxCorrection = 3.0; // CIELAB units

bool rowsInParallel(Executor& executor, int height, const std::function<void(int y0, int y1)>& body, const RunControl& run = {}) {
    const std::size_t items = (std::size_t(height) + kRowsPerItem - 1) / kRowsPerItem;
    return executor.parallelFor(items, [&](std::size_t i) {
        const int y0 = int(i * kRowsPerItem), y1 = std::min(height, int((i + 1) * kRowsPerItem));
        body(y0, y1);
    }, run);
}

int levelsFor(int inks) {
    static constexpr int kLevels[] = {17, 17, 17, 17, 17, 9, 6, 5, 4}; // about 10⁵ nodes at most
    return kLevels[std::clamp(inks, 0, 8)];
}

// The regions of the design the details are judged by: each 4-connected run of pixels with the
// same label (the dominant ink where there is ink, −1 for bare skin).
struct Regions {
    std::vector<int> id; // per pixel
    int count = 0;
};
Regions regionsOf(const std::vector<int>& label, int w, int h) {
    Regions r;
    r.id.assign(label.size(), -1);
    std::vector<std::size_t> stack;
    for (std::size_t start = 0; start < label.size(); ++start) {
        if (r.id[start] >= 0) continue;
        const int region = r.count++;
        r.id[start] = region;
        stack.push_back(start);
        while (!stack.empty()) {
            const std::size_t p = stack.back();
            stack.pop_back();
            const int x = int(p % std::size_t(w)), y = int(p / std::size_t(w));
            const std::size_t nb[4] = {p - 1, p + 1, p - std::size_t(w), p + std::size_t(w)};
            const bool ok[4] = {x > 0, x + 1 < w, y > 0, y + 1 < h};
            for (int k = 0; k < 4; ++k)
                if (ok[k] && r.id[nb[k]] < 0 && label[nb[k]] == label[p]) {
                    r.id[nb[k]] = region;
                    stack.push_back(nb[k]);
                }
        }
    }
    return r;
}

} // namespace

std::string toString(SunExposure sun) {
    switch (sun) {
    case SunExposure::None: return "none";
    case SunExposure::Low: return "low";
    case SunExposure::High: return "high";
    }
    return "low";
}

std::optional<SunExposure> parseSunExposure(std::string_view text) {
    if (text == "none") return SunExposure::None;
    if (text == "low") return SunExposure::Low;
    if (text == "high") return SunExposure::High;
    return std::nullopt;
}

double sunRateFactor(SunExposure sun) {
    switch (sun) {
    case SunExposure::None: return 1.0;
    case SunExposure::Low: return 1.5;
    case SunExposure::High: return 3.0;
    }
    return 1.5;
}

double AgeingSettings::sigmaMm(double years) const {
    if (!spread || !(years > 0)) return 0;
    return sigma10Mm * std::sqrt(years / 10.0);
}

double defaultHalfLifeYears(const Device& device, int ink) {
    Concentrations c = Concentrations::Zero(device.inkCount());
    c(ink) = std::min(1.0, device.maxConcentration(ink));
    const LCh l = labToLch(Mixer(device, device.base, Colorimeter()).lab(c));
    if (l.L < 35) return 80;                 // carbon black and dark inks
    if (l.C < 12) return l.L > 80 ? 25 : 60; // white (titanium dioxide), greys
    const double h = std::fmod(l.h + 360.0, 360.0);
    if (h >= 50 && h < 110) return 12; // yellows and oranges: organic azo pigments fade first
    if (h >= 110 && h < 320) return 40; // greens, cyans, blues (phthalocyanines)
    return 20;                          // reds and magentas
}

double AgeingSettings::halfLife(const Device& device, int ink) const {
    for (const auto& [id, years] : halfLifeYears)
        if (id == device.inks[std::size_t(ink)].id && years > 0) return years;
    if (device.inks[std::size_t(ink)].halfLifeYears > 0) return device.inks[std::size_t(ink)].halfLifeYears;
    return defaultHalfLifeYears(device, ink);
}

double AgeingSettings::remaining(const Device& device, int ink, double years) const {
    if (!fade || !(years > 0)) return 1.0;
    return std::exp2(-years * sunRateFactor(sun) * fadeScale / halfLife(device, ink));
}

ConcentrationColours::ConcentrationColours(const Mixer& mixer, Executor& executor)
    : m_inks(mixer.inkCount()), m_levels(levelsFor(mixer.inkCount())) {
    std::size_t nodes = 1;
    m_stride.resize(std::size_t(m_inks));
    for (int i = 0; i < m_inks; ++i) {
        m_stride[std::size_t(i)] = nodes;
        nodes *= std::size_t(m_levels);
    }
    m_lab.resize(nodes * 3);
    const std::size_t chunk = 512;
    executor.parallelFor((nodes + chunk - 1) / chunk, [&](std::size_t item) {
        Concentrations c(m_inks);
        for (std::size_t n = item * chunk; n < std::min(nodes, (item + 1) * chunk); ++n) {
            double sum = 0;
            for (int i = 0; i < m_inks; ++i) {
                c(i) = double((n / m_stride[std::size_t(i)]) % std::size_t(m_levels)) / (m_levels - 1);
                sum += c(i);
            }
            if (sum > 1) c /= sum; // outside the simplex: its colour on the face Σc = 1
            const Lab l = mixer.lab(c);
            m_lab[n * 3] = float(l.L), m_lab[n * 3 + 1] = float(l.a), m_lab[n * 3 + 2] = float(l.b);
        }
    });
}

Lab ConcentrationColours::lab(const float* c) const {
    std::size_t base = 0;
    float frac[Device::kMaxInks];
    for (int i = 0; i < m_inks; ++i) {
        const float t = std::clamp(c[i], 0.f, 1.f) * float(m_levels - 1);
        const int i0 = std::min(int(t), m_levels - 2);
        frac[i] = t - float(i0);
        base += std::size_t(i0) * m_stride[std::size_t(i)];
    }
    double acc[3] = {0, 0, 0};
    for (unsigned corner = 0; corner < (1u << m_inks); ++corner) {
        double w = 1;
        std::size_t at = base;
        for (int i = 0; i < m_inks; ++i) {
            if (corner & (1u << i)) w *= frac[i], at += m_stride[std::size_t(i)];
            else w *= 1 - frac[i];
        }
        if (w == 0) continue;
        acc[0] += w * m_lab[at * 3], acc[1] += w * m_lab[at * 3 + 1], acc[2] += w * m_lab[at * 3 + 2];
    }
    return {acc[0], acc[1], acc[2]};
}

Result<AgeingInput> ageingInput(const Image& design, const SeparationLut& lut, const Device& device, const Lab& skin, double widthMm,
                                Executor& executor) {
    if (design.empty()) return makeError(ErrorCode::InvalidArgument, SKS_MSG("there is no design to age"));
    if (!(widthMm > 0) || !std::isfinite(widthMm))
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("ageing needs the design's width on the skin in mm"));
    if (lut.inks != device.inkCount())
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("the preview's table is for another ink set"));
    AgeingInput in;
    in.width = design.width;
    in.height = design.height;
    in.pixelMm = widthMm / design.width;
    in.skin = skin;
    for (const Ink& ink : device.inks) in.inkIds.push_back(ink.id);
    const std::size_t n = design.pixelCount();
    in.inks.assign(std::size_t(device.inkCount()), std::vector<float>(n, 0.f));
    in.today.resize(n * 3);
    const Rgb skinLinear = srgbDecode(clampUnit(labToSrgb(skin)));
    rowsInParallel(executor, design.height, [&](int y0, int y1) {
        float c[Device::kMaxInks];
        for (int y = y0; y < y1; ++y)
            for (int x = 0; x < design.width; ++x) {
                const std::size_t p = std::size_t(y) * std::size_t(design.width) + std::size_t(x);
                const float* px = design.pixel(x, y);
                const float a = std::isfinite(px[3]) ? std::clamp(px[3], 0.f, 1.f) : 0.f;
                Lab today = skin;
                if (a > 0) {
                    const float r = std::isfinite(px[0]) ? px[0] : 0.f, g = std::isfinite(px[1]) ? px[1] : 0.f,
                                b = std::isfinite(px[2]) ? px[2] : 0.f;
                    sampleLutConcentrations(lut, r, g, b, c);
                    for (int i = 0; i < lut.inks; ++i) in.inks[std::size_t(i)][p] = a * c[i];
                    const LutSample s = sampleLut(lut, r, g, b);
                    today = srgbToLab(a < 1 ? overSkin(s.r, s.g, s.b, a, skinLinear) : Rgb{s.r, s.g, s.b}); // as the preview blends it
                }
                in.today[p * 3] = float(today.L), in.today[p * 3 + 1] = float(today.a), in.today[p * 3 + 2] = float(today.b);
            }
    });
    return in;
}

std::vector<float> gaussianSpread(const std::vector<float>& plane, int w, int h, double sigmaPx, Executor& executor) {
    if (!(sigmaPx > 0)) return plane;
    const int radius = std::max(1, int(std::ceil(4 * sigmaPx))); // at 3σ the variance would be 2.7 % short
    std::vector<float> kernel(std::size_t(2 * radius + 1));
    double sum = 0;
    for (int k = -radius; k <= radius; ++k) sum += kernel[std::size_t(k + radius)] = float(std::exp(-0.5 * k * k / (sigmaPx * sigmaPx)));
    for (float& k : kernel) k = float(k / sum);
    // Separable, zero outside the design: rows, then columns (each row's output in order, so the
    // result does not depend on the threads).
    std::vector<float> across(plane.size(), 0.f), out(plane.size(), 0.f);
    rowsInParallel(executor, h, [&](int y0, int y1) {
        for (int y = y0; y < y1; ++y) {
            const float* src = plane.data() + std::size_t(y) * std::size_t(w);
            float* dst = across.data() + std::size_t(y) * std::size_t(w);
            for (int x = 0; x < w; ++x) {
                const float v = src[x];
                if (v == 0) continue;
                const int k0 = std::max(-radius, -x), k1 = std::min(radius, w - 1 - x);
                for (int k = k0; k <= k1; ++k) dst[x + k] += v * kernel[std::size_t(k + radius)];
            }
        }
    });
    rowsInParallel(executor, h, [&](int y0, int y1) {
        for (int y = y0; y < y1; ++y) {
            float* dst = out.data() + std::size_t(y) * std::size_t(w);
            const int k0 = std::max(-radius, -y), k1 = std::min(radius, h - 1 - y);
            for (int k = k0; k <= k1; ++k) {
                const float kw = kernel[std::size_t(k + radius)];
                const float* src = across.data() + std::size_t(y + k) * std::size_t(w);
                for (int x = 0; x < w; ++x) dst[x] += kw * src[x];
            }
        }
    });
    return out;
}

Result<AgedDesign> ageDesign(const AgeingInput& in, const Device& device, const ConcentrationColours& colours, double years,
                             const AgeingSettings& settings, const AgeingOutputs& outputs, Executor& executor, const RunControl& run,
                             const ConcentrationColours* agedSkin) {
    if (!(years >= 0 && years <= 100))
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("the age must be from 0 to 100 years, not %1").with(years));
    if (!(settings.sigma10Mm >= 0 && settings.sigma10Mm <= 10))
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("the spread after 10 years must be from 0 to 10 mm"));
    if (!(settings.fadeScale >= 0 && settings.fadeScale <= 100))
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("the fade scale must be from 0 to 100"));
    const ConcentrationColours& then = agedSkin ? *agedSkin : colours;
    if (int(in.inks.size()) != device.inkCount() || colours.inks() != device.inkCount() || then.inks() != device.inkCount())
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("the ageing input is for another ink set"));
    const int w = in.width, h = in.height, inks = device.inkCount();
    const std::size_t n = std::size_t(w) * std::size_t(h);
    AgedDesign out;
    out.years = years;
    out.sigmaMm = settings.sigmaMm(years);
    const double sigmaPx = out.sigmaMm / in.pixelMm;
    std::vector<std::vector<float>> aged(static_cast<std::size_t>(inks));
    std::vector<float> kept(static_cast<std::size_t>(inks), 1.f);
    for (int i = 0; i < inks; ++i) {
        if (run.cancelled()) return makeError(ErrorCode::Cancelled, SKS_MSG("the ageing was cancelled"));
        const float keep = kept[std::size_t(i)] = float(settings.remaining(device, i, years));
        std::vector<float> faded = in.inks[std::size_t(i)];
        if (keep != 1.f)
            for (float& v : faded) v *= keep;
        aged[std::size_t(i)] = gaussianSpread(faded, w, h, sigmaPx, executor);
        run.report(0.6 * (i + 1) / inks);
    }
    out.totalBefore.assign(std::size_t(inks), 0);
    out.totalAfter.assign(std::size_t(inks), 0);
    for (int i = 0; i < inks; ++i) {
        out.totalBefore[std::size_t(i)] = std::accumulate(in.inks[std::size_t(i)].begin(), in.inks[std::size_t(i)].end(), 0.0);
        out.totalAfter[std::size_t(i)] = std::accumulate(aged[std::size_t(i)].begin(), aged[std::size_t(i)].end(), 0.0);
    }
    // The colours: today's moved by what the model says the aged ink does.
    out.image = Image::filled(w, h, 0, 0, 0, 1);
    if (outputs.deltaE00) out.deltaE00.assign(n, 0.f);
    std::vector<double> sums((std::size_t(h) + kRowsPerItem - 1) / kRowsPerItem, 0.0);
    std::vector<std::size_t> counts(sums.size(), 0);
    const bool ran = rowsInParallel(executor, h, [&](int y0, int y1) {
        float c0[Device::kMaxInks], c1[Device::kMaxInks];
        double sum = 0;
        std::size_t count = 0;
        for (int y = y0; y < y1; ++y)
            for (int x = 0; x < w; ++x) {
                const std::size_t p = std::size_t(y) * std::size_t(w) + std::size_t(x);
                bool same = !agedSkin, inked = false; // another skin changes every pixel
                for (int i = 0; i < inks; ++i) {
                    c0[i] = in.inks[std::size_t(i)][p];
                    c1[i] = aged[std::size_t(i)][p];
                    same = same && c0[i] == c1[i];
                    inked = inked || c0[i] > 1e-4f || c1[i] > 1e-4f;
                }
                const Lab today{in.today[p * 3], in.today[p * 3 + 1], in.today[p * 3 + 2]};
                Lab now = today;
                if (!same) {
                    // The model's aged colour, moved by how far today's preview is from the model
                    // there (its mapping and table, a fraction of a ΔE00 where the pixel is solid
                    // ink), at most kMaxCorrection: at a design's soft edge the preview blends
                    // light, not ink, and that difference is not carried on.
                    const Lab a = then.lab(c1), b = colours.lab(c0);
                    double dL = today.L - b.L, da = today.a - b.a, db = today.b - b.b;
                    const double size = std::sqrt(dL * dL + da * da + db * db);
                    if (size > kMaxCorrection) dL *= kMaxCorrection / size, da *= kMaxCorrection / size, db *= kMaxCorrection / size;
                    now = {a.L + dL, a.a + da, a.b + db};
                }
                const Rgb rgb = clampUnit(labToSrgb(now));
                float* o = out.image.pixel(x, y);
                o[0] = float(rgb.r), o[1] = float(rgb.g), o[2] = float(rgb.b);
                if (!outputs.deltaE00) continue;
                if (!same) out.deltaE00[p] = float(deltaE2000(today, now)); // the colour, before the display's clipping
                if (inked) sum += out.deltaE00[p], ++count;
            }
        sums[std::size_t(y0) / kRowsPerItem] = sum;
        counts[std::size_t(y0) / kRowsPerItem] = count;
    }, run);
    if (!ran || run.cancelled()) return makeError(ErrorCode::Cancelled, SKS_MSG("the ageing was cancelled"));
    const std::size_t inkedPixels = std::accumulate(counts.begin(), counts.end(), std::size_t(0));
    out.meanDeltaE00 = inkedPixels ? std::accumulate(sums.begin(), sums.end(), 0.0) / double(inkedPixels) : 0.0;
    run.report(0.8);

    // Details at risk, judged where the ink is (concentrations), not by a blur of RGB.
    if (!(sigmaPx > 0) || !outputs.details) return out;
    std::vector<int> label(n, -1);
    for (std::size_t p = 0; p < n; ++p) {
        float total = 0, best = 0;
        int dominant = -1;
        for (int i = 0; i < inks; ++i) {
            const float v = in.inks[std::size_t(i)][p];
            total += v;
            if (v > best) best = v, dominant = i;
        }
        label[p] = total >= 0.25f ? dominant : -1;
    }
    const Regions regions = regionsOf(label, w, h);
    const int ringPx = std::max(2, int(std::ceil(2 * sigmaPx)));
    struct Box {
        int x0 = INT32_MAX, y0 = INT32_MAX, x1 = -1, y1 = -1;
        std::size_t area = 0;
    };
    std::vector<Box> boxes(std::size_t(regions.count));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            Box& b = boxes[std::size_t(regions.id[std::size_t(y) * std::size_t(w) + std::size_t(x)])];
            b.x0 = std::min(b.x0, x), b.y0 = std::min(b.y0, y), b.x1 = std::max(b.x1, x), b.y1 = std::max(b.y1, y);
            ++b.area;
        }
    std::vector<DetailAtRisk> found(std::size_t(regions.count));
    std::vector<char> risky(std::size_t(regions.count), 0);
    executor.parallelFor(std::size_t(regions.count), [&](std::size_t r) {
        const Box& b = boxes[r];
        if (b.area < 2 || b.area > n / 2) return; // a stray pixel; the skin round the whole design
        // The region and the ring of pixels within ringPx of it, in its box grown by ringPx.
        const int bx0 = std::max(0, b.x0 - ringPx), by0 = std::max(0, b.y0 - ringPx);
        const int bx1 = std::min(w - 1, b.x1 + ringPx), by1 = std::min(h - 1, b.y1 + ringPx);
        const int bw = bx1 - bx0 + 1, bh = by1 - by0 + 1;
        std::vector<int> dist(std::size_t(bw) * std::size_t(bh), 0); // inside: city-block distance to outside
        std::vector<char> ring(dist.size(), 0);
        auto at = [&](int x, int y) { return std::size_t(y - by0) * std::size_t(bw) + std::size_t(x - bx0); };
        auto inRegion = [&](int x, int y) { return regions.id[std::size_t(y) * std::size_t(w) + std::size_t(x)] == int(r); };
        for (int y = by0; y <= by1; ++y)
            for (int x = bx0; x <= bx1; ++x) dist[at(x, y)] = inRegion(x, y) ? INT32_MAX / 2 : 0;
        for (int y = by0; y <= by1; ++y)
            for (int x = bx0; x <= bx1; ++x) {
                int& d = dist[at(x, y)];
                if (d == 0) continue;
                d = std::min(d, (x > bx0 ? dist[at(x - 1, y)] : 0) + 1);
                d = std::min(d, (y > by0 ? dist[at(x, y - 1)] : 0) + 1);
            }
        int maxDist = 0;
        for (int y = by1; y >= by0; --y)
            for (int x = bx1; x >= bx0; --x) {
                int& d = dist[at(x, y)];
                if (d == 0) continue;
                d = std::min(d, (x < bx1 ? dist[at(x + 1, y)] : 0) + 1);
                d = std::min(d, (y < by1 ? dist[at(x, y + 1)] : 0) + 1);
                maxDist = std::max(maxDist, d);
                if (d == 1) // on its edge: the ring round it
                    for (int yy = std::max(by0, y - ringPx); yy <= std::min(by1, y + ringPx); ++yy)
                        for (int xx = std::max(bx0, x - ringPx); xx <= std::min(bx1, x + ringPx); ++xx)
                            if (!inRegion(xx, yy)) ring[at(xx, yy)] = 1;
            }
        // What tells the region from its ring: a line's own ink, a gap's absence of any ink.
        int any = -1;
        for (int y = b.y0; y <= b.y1 && any < 0; ++y)
            for (int x = b.x0; x <= b.x1 && any < 0; ++x)
                if (inRegion(x, y)) any = label[std::size_t(y) * std::size_t(w) + std::size_t(x)];
        // After spreading only (method §11): fading dims the whole tattoo alike and takes no
        // detail; the spread of the unfaded ink is the aged plane over what fading kept.
        auto value = [&](const std::vector<std::vector<float>>& planes, std::size_t p) {
            const bool isAged = &planes == &aged;
            auto of = [&](int i) { return double(planes[std::size_t(i)][p]) / (isAged && kept[std::size_t(i)] > 0 ? kept[std::size_t(i)] : 1.f); };
            if (any >= 0) return of(any);
            double t = 0;
            for (int i = 0; i < inks; ++i) t += of(i);
            return t;
        };
        double ringToday = 0, ringAged = 0;
        std::size_t ringCount = 0;
        for (int y = by0; y <= by1; ++y)
            for (int x = bx0; x <= bx1; ++x)
                if (ring[at(x, y)]) {
                    const std::size_t p = std::size_t(y) * std::size_t(w) + std::size_t(x);
                    ringToday += value(in.inks, p), ringAged += value(aged, p);
                    ++ringCount;
                }
        if (ringCount == 0) return;
        ringToday /= double(ringCount), ringAged /= double(ringCount);
        // Its contrast with the ring today (its mean: a few pixels of another shade do not make
        // the region) and aged at its best-kept pixel.
        double today = 0, best = 0;
        for (int y = b.y0; y <= b.y1; ++y)
            for (int x = b.x0; x <= b.x1; ++x) {
                if (!inRegion(x, y)) continue;
                const std::size_t p = std::size_t(y) * std::size_t(w) + std::size_t(x);
                today += std::abs(value(in.inks, p) - ringToday);
                best = std::max(best, std::abs(value(aged, p) - ringAged));
            }
        today /= double(b.area);
        if (!(today >= 0.15) || best >= 0.5 * today) return; // nothing to lose, or it keeps half its contrast
        // Thinner than a tenth of a millimetre: an anti-aliasing seam between two colours, not
        // a detail (no needle draws it: a pixel of the machine grid is 0.21 mm, method §1).
        if (std::max(1, 2 * maxDist - 1) * in.pixelMm < 0.1) return;
        DetailAtRisk& d = found[r];
        d.kind = any >= 0 ? DetailAtRisk::Kind::Line : DetailAtRisk::Kind::Gap;
        d.ink = any >= 0 ? device.inks[std::size_t(any)].id : std::string();
        d.x = b.x0, d.y = b.y0, d.width = b.x1 - b.x0 + 1, d.height = b.y1 - b.y0 + 1;
        d.widthMm = std::max(1, 2 * maxDist - 1) * in.pixelMm;
        d.contrastToday = today;
        d.contrastAged = best;
        risky[r] = 1;
    }, run);
    if (run.cancelled()) return makeError(ErrorCode::Cancelled, SKS_MSG("the ageing was cancelled"));
    for (std::size_t r = 0; r < found.size(); ++r)
        if (risky[r]) out.atRisk.push_back(found[r]);
    run.report(1.0);
    return out;
}

Result<AgeingFit> fitAgeing(const AgeingInput& in, const Device& device, const ConcentrationColours& colours, const Image& photo,
                            double years, const AgeingSettings& base, Executor& executor, const RunControl& run) {
    if (photo.width != in.width || photo.height != in.height)
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("the photo of the old tattoo is not on the design's pixels"));
    if (!(years > 0 && years <= 100))
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("the old tattoo's age must be more than 0 and at most 100 years"));
    const std::size_t n = std::size_t(in.width) * std::size_t(in.height);
    // Where the design has ink (and the halo its ink may spread into), and where it has none.
    std::vector<float> total(n, 0.f);
    for (const auto& plane : in.inks)
        for (std::size_t p = 0; p < n; ++p) total[p] += plane[p];
    const double widestPx = 1.5 * std::sqrt(years / 10) / in.pixelMm; // the widest spread tried
    const auto halo = gaussianSpread(total, in.width, in.height, widestPx, executor);
    std::vector<Lab> seen(n);
    for (std::size_t p = 0; p < n; ++p) {
        const float* px = photo.rgba.data() + p * 4;
        seen[p] = srgbToLab(clampUnit(Rgb{px[0], px[1], px[2]}));
    }
    std::vector<std::size_t> tattooed, empty;
    for (std::size_t p = 0; p < n; ++p) {
        if (!(photo.rgba[p * 4 + 3] > 0.5f)) continue;
        if (halo[p] > 0.02f) tattooed.push_back(p);
        if (total[p] == 0) empty.push_back(p);
    }
    if (tattooed.empty()) return makeError(ErrorCode::InvalidArgument, SKS_MSG("the design has no ink to compare with the photo"));
    AgeingFit fit;
    auto misfit = [&](double sigma10, double scale) -> std::optional<double> {
        AgeingSettings s = base;
        s.sigma10Mm = sigma10;
        s.fadeScale = scale;
        s.spread = s.fade = true;
        auto a = ageDesign(in, device, colours, years, s, AgeingOutputs{.deltaE00 = false, .details = false}, executor, run);
        if (!a) return std::nullopt;
        ++fit.evaluations;
        std::vector<Lab> model(n);
        for (std::size_t p = 0; p < n; ++p) {
            const float* o = a->image.rgba.data() + p * 4;
            model[p] = srgbToLab(Rgb{o[0], o[1], o[2]});
        }
        // The photo's light: its mean difference to the model where the design has no ink
        // (the skin there, and whatever ink this trial spreads onto it), taken off first.
        double dL = 0, da = 0, db = 0;
        for (std::size_t p : empty) dL += seen[p].L - model[p].L, da += seen[p].a - model[p].a, db += seen[p].b - model[p].b;
        if (!empty.empty()) dL /= double(empty.size()), da /= double(empty.size()), db /= double(empty.size());
        double sum = 0;
        for (std::size_t p : tattooed) sum += deltaE2000(model[p], Lab{seen[p].L - dL, seen[p].a - da, seen[p].b - db});
        return sum / double(tattooed.size());
    };
    double bestSigma = base.sigma10Mm, bestScale = 1, best = 1e300;
    auto consider = [&](double sigma10, double scale) -> bool {
        auto m = misfit(sigma10, scale);
        if (!m) return false;
        if (*m < best) best = *m, bestSigma = sigma10, bestScale = scale;
        return true;
    };
    const double scales[] = {0.25, 0.35, 0.5, 0.7, 1.0, 1.4, 2.0, 2.8, 4.0};
    for (int i = 0; i <= 15; ++i)
        for (double scale : scales)
            if (!consider(0.1 * i, scale)) return makeError(ErrorCode::Cancelled, SKS_MSG("the fit was cancelled"));
    const double coarseSigma = bestSigma, coarseScale = bestScale;
    for (int i = -4; i <= 4; ++i)
        for (int j = -4; j <= 4; ++j)
            if (!consider(std::max(0.0, coarseSigma + 0.0125 * i), coarseScale * std::pow(1.09, j)))
                return makeError(ErrorCode::Cancelled, SKS_MSG("the fit was cancelled"));
    fit.sigma10Mm = bestSigma;
    fit.fadeScale = bestScale;
    fit.meanDeltaE00 = best;
    AgeingSettings defaults = base;
    defaults.sigma10Mm = 0.4;
    defaults.fadeScale = 1;
    if (auto m = misfit(defaults.sigma10Mm, defaults.fadeScale)) fit.meanDeltaE00Defaults = *m;
    return fit;
}

} // namespace skinscreen
