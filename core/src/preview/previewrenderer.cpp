#include <skinscreen/preview/previewrenderer.h>

#include <cmath>
#include <unordered_map>

namespace skinscreen {

void PreviewStats::merge(const PreviewStats& o) {
    pixels += o.pixels;
    sumDeltaE00 += o.sumDeltaE00;
    sumSquaredDeltaE00 += o.sumSquaredDeltaE00;
    maxDeltaE00 = std::max(maxDeltaE00, o.maxDeltaE00);
    solves += o.solves;
}

double PreviewStats::stdDeltaE00() const {
    if (pixels == 0)
        return 0.0;
    const double m = meanDeltaE00();
    return std::sqrt(std::max(0.0, sumSquaredDeltaE00 / pixels - m * m));
}

bool PreviewRenderer::renderRows(const Image& design, Image& out, int y0, int y1,
                                 PreviewStats& stats, const std::atomic<bool>* cancel) const {
    const Mixer& mixer = m_separator.mixer();
    const Lab bare = mixer.substrateLab();
    const Rgb bareRgb = clampUnit(labToSrgb(bare));
    struct Cached {
        Separation sep;
        Lab target;
    };
    // Designs repeat colours heavily; cache separations per colour quantised to 12 bits a
    // channel (an error below 0.05 ΔE00), local to this call so no locking is needed.
    std::unordered_map<std::uint64_t, Cached> cache;
    for (int y = y0; y < y1; ++y) {
        if (cancel && cancel->load(std::memory_order_relaxed))
            return false;
        for (int x = 0; x < design.width; ++x) {
            const float* p = design.pixel(x, y);
            float* o = out.pixel(x, y);
            const float alpha = p[3];
            if (!(alpha > 0.f)) {
                o[0] = static_cast<float>(bareRgb.r);
                o[1] = static_cast<float>(bareRgb.g);
                o[2] = static_cast<float>(bareRgb.b);
                o[3] = 1.f;
                continue;
            }
            auto q = [](float v) { return static_cast<std::uint64_t>(std::lround(std::clamp(v, 0.f, 1.f) * 4095.f)); };
            const std::uint64_t key = (q(p[0]) << 24) | (q(p[1]) << 12) | q(p[2]);
            auto it = cache.find(key);
            if (it == cache.end()) {
                const Rgb rgb{(key >> 24) / 4095.0, ((key >> 12) & 4095) / 4095.0, (key & 4095) / 4095.0};
                const Lab target = srgbToLab(rgb);
                it = cache.emplace(key, Cached{m_separator.separate(target), target}).first;
                ++stats.solves;
            }
            const Separation& sep = it->second.sep;
            Lab predicted = sep.predicted;
            if (alpha < 1.f)
                predicted = mixer.lab(sep.concentrations * static_cast<double>(alpha));
            const Rgb rgb = clampUnit(labToSrgb(predicted));
            o[0] = static_cast<float>(rgb.r);
            o[1] = static_cast<float>(rgb.g);
            o[2] = static_cast<float>(rgb.b);
            o[3] = 1.f;
            if (alpha >= 0.5f) {
                const double de = sep.deltaE00;
                stats.pixels += 1;
                stats.sumDeltaE00 += de;
                stats.sumSquaredDeltaE00 += de * de;
                stats.maxDeltaE00 = std::max(stats.maxDeltaE00, de);
            }
        }
    }
    return true;
}

Result<Image> PreviewRenderer::render(const Image& design, PreviewStats* stats,
                                      const std::atomic<bool>* cancel) const {
    Image out = Image::filled(design.width, design.height, 0, 0, 0, 1);
    PreviewStats s;
    if (!renderRows(design, out, 0, design.height, s, cancel))
        return makeError(ErrorCode::Cancelled, "preview cancelled");
    if (stats)
        *stats = s;
    return out;
}

} // namespace skinscreen
