#pragma once
// A fish like the paper's and the sample's, drawn as renderers draw: a black outline (#111111),
// a cyan body (#00a8e0), a yellow belly (#ffd500) and a white eye, supersampled `samples` ×
// `samples` per pixel (anti-aliased edges, colours blended in encoded sRGB, straight alpha), on a
// transparent background. `tail` adds a tail; `wavy` bends the belly's edge.

#include <skinscreen/io/image.h>

#include <cmath>
#include <memory>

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
