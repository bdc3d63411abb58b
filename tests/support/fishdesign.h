#pragma once
// A fish like the paper's and the sample's, drawn as renderers draw: a black outline (#111111),
// a cyan body (#00a8e0), a yellow belly (#ffd500) and a white eye, supersampled `samples` ×
// `samples` per pixel (anti-aliased edges, colours blended in encoded sRGB, straight alpha), on a
// transparent background. `tail` adds a tail; `wavy` bends the belly's edge.

#include <skinscreen/io/image.h>

#include <cmath>
#include <memory>
#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

namespace skinscreen::testing {

inline std::shared_ptr<const Image> fishDesign(int w, int h, int samples = 4, bool tail = true, bool wavy = false) {
    auto img = std::make_shared<Image>(Image::filled(w, h, 0, 0, 0, 0));
    const float cyan[3] = {0.f, 168 / 255.f, 224 / 255.f}, yellow[3] = {1.f, 213 / 255.f, 0.f},
                black[3] = {17 / 255.f, 17 / 255.f, 17 / 255.f}, white[3] = {1.f, 1.f, 1.f};
    const double cx = w * 0.45, cy = h * 0.5, rx = w * 0.38, ry = h * 0.36;
    const double outline = 1.0 - std::max(2.5, 0.04 * std::min(rx, ry)) / std::min(rx, ry);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float acc[3] = {0, 0, 0}, cover = 0;
            for (int sy = 0; sy < samples; ++sy)
                for (int sx = 0; sx < samples; ++sx) {
                    const double px = x + (sx + 0.5) / samples, py = y + (sy + 0.5) / samples;
                    const double e = std::hypot((px - cx) / rx, (py - cy) / ry);
                    const double t = (px - (cx + rx * 0.9)) / (w * 0.12);
                    const bool inTail = tail && t > 0 && t < 1 && std::abs(py - cy) < t * h * 0.3;
                    const float* c = nullptr;
                    if (e <= 1.0) {
                        if (e > outline) c = black;
                        else if (std::hypot(px - (cx - rx * 0.6), py - (cy - ry * 0.2)) < h * 0.06) c = white;
                        else if (py > cy + ry * 0.25 + (wavy ? h * 0.013 * std::sin(px * 13.0 / w) : 0.0)) c = yellow;
                        else c = cyan;
                    } else if (inTail) {
                        c = cyan;
                    }
                    if (!c) continue;
                    for (int k = 0; k < 3; ++k) acc[k] += c[k];
                    cover += 1;
                }
            if (cover == 0) continue;
            float* p = img->pixel(x, y);
            for (int k = 0; k < 3; ++k) p[k] = acc[k] / cover;
            p[3] = cover / float(samples * samples);
        }
    return img;
}

} // namespace skinscreen::testing

namespace skinscreen::testing {

/// The colours of fishWithFin(), by index: its `mask` has bit i set where colour i covers part of
/// the pixel.
inline constexpr float kFinFishColours[6][3] = {
    {17 / 255.f, 17 / 255.f, 17 / 255.f},  // 0 black outline
    {0.f, 168 / 255.f, 224 / 255.f},       // 1 cyan body
    {1.f, 213 / 255.f, 0.f},               // 2 yellow belly
    {1.f, 1.f, 1.f},                       // 3 white eye
    {160 / 255.f, 16 / 255.f, 24 / 255.f}, // 4 dark-red dorsal fin
    {0.f, 111 / 255.f, 153 / 255.f},       // 5 dark-blue scales (#006f99)
};

/// The sample's fish with a dark-red fin outlined in black above the body and dark-blue scale
/// strokes on the cyan body, supersampled 4 × 4 (every seam a blend of the colours that meet
/// there). `mask`, if given, receives per pixel the colours that cover it (kFinFishColours).
inline std::shared_ptr<const Image> fishWithFin(int w, int h, std::vector<std::uint8_t>* mask = nullptr) {
    constexpr int samples = 4;
    auto img = std::make_shared<Image>(Image::filled(w, h, 0, 0, 0, 0));
    if (mask) mask->assign(std::size_t(w) * std::size_t(h), 0);
    const double cx = w * 0.45, cy = h * 0.55, rx = w * 0.38, ry = h * 0.32;
    const double outline = 1.0 - std::max(2.5, 0.04 * std::min(rx, ry)) / std::min(rx, ry);
    const double finLine = std::max(2.0, 0.015 * w);
    auto colourAt = [&](double px, double py) -> int {
        const double e = std::hypot((px - cx) / rx, (py - cy) / ry);
        if (e <= 1.0) {
            if (e > outline) return 0;
            if (std::hypot(px - (cx - rx * 0.6), py - (cy - ry * 0.2)) < h * 0.06) return 3;
            if (py > cy + ry * 0.25) return 2;
            for (int s = 0; s < 3; ++s) { // arcs of scales
                const double sx = cx + rx * (0.05 + 0.2 * s), sy = cy - ry * 0.05;
                const double r = std::hypot(px - sx, py - sy);
                if (px > sx && std::abs(r - ry * 0.22) < std::max(1.2, 0.006 * w)) return 5;
            }
            return 1;
        }
        // The fin: a triangle on the body's top, outlined in black.
        const double fx0 = cx - rx * 0.25, fx1 = cx + rx * 0.35, top = cy - ry * 1.55;
        if (px > fx0 && px < fx1 && py < cy) {
            const double u = (px - fx0) / (fx1 - fx0);
            const double ridge = top + (cy - ry - top) * std::abs(2 * u - 1) * 0.8;
            if (py > ridge) {
                const double inside = std::min({py - ridge, (px - fx0), (fx1 - px)});
                return inside < finLine ? 0 : 4;
            }
        }
        return -1;
    };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float acc[3] = {0, 0, 0}, cover = 0;
            std::uint8_t bits = 0;
            for (int sy = 0; sy < samples; ++sy)
                for (int sx = 0; sx < samples; ++sx) {
                    const int c = colourAt(x + (sx + 0.5) / samples, y + (sy + 0.5) / samples);
                    if (c < 0) continue;
                    for (int k = 0; k < 3; ++k) acc[k] += kFinFishColours[c][k];
                    cover += 1;
                    bits |= std::uint8_t(1u << c);
                }
            if (cover == 0) continue;
            float* p = img->pixel(x, y);
            for (int k = 0; k < 3; ++k) p[k] = acc[k] / cover;
            p[3] = cover / float(samples * samples);
            if (mask) (*mask)[std::size_t(y) * std::size_t(w) + std::size_t(x)] = bits;
        }
    return img;
}

/// The fish with noise in its ink and every value on a file depth's own steps (`steps`: 255 for
/// 8 bits, 65535 for 16), as a file of that depth gives them: what the tiles must keep exactly.
inline Image fishOnSteps(int w, int h, float steps, unsigned seed) {
    Image img = *fishDesign(w, h, 3);
    std::mt19937 rng(seed);
    for (std::size_t i = 0; i < img.pixelCount(); ++i) {
        float* p = img.rgba.data() + i * 4;
        if (p[3] > 0)
            for (int c = 0; c < 3; ++c) p[c] = std::clamp(p[c] + float(int(rng() % 21) - 10) / 255.f, 0.f, 1.f);
        for (int c = 0; c < 4; ++c) p[c] = std::round(p[c] * steps) / steps;
    }
    return img;
}

} // namespace skinscreen::testing
