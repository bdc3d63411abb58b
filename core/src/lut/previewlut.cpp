#include <skinscreen/lut/previewlut.h>

#include <skinscreen/io/csv.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace skinscreen {
namespace {

// Tetrahedral interpolation of `channels` values at base node pointer p (node stride `stride`
// floats), offsets of the +r, +g, +b neighbours in nodes.
inline void tetraN(const float* base, int stride, int dr, int dg, int db, float fr, float fg, float fb,
                   float* out, int channels);

template <int Channels>
inline void tetra(const float* base, int stride, int dr, int dg, int db, float fr, float fg, float fb,
                  float* out) {
    tetraN(base, stride, dr, dg, db, fr, fg, fb, out, Channels);
}

inline void tetraN(const float* base, int stride, int dr, int dg, int db, float fr, float fg, float fb,
                   float* out, int channels) {
    const int Channels = channels;
    auto at = [&](int off, int c) { return base[off * stride + c]; };
    int o1, o2;
    float w0, w1, w2, w3; // weights of c000, c_o1, c_o2, c111
    if (fr > fg) {
        if (fg > fb) { o1 = dr; o2 = dr + dg; w0 = 1 - fr; w1 = fr - fg; w2 = fg - fb; w3 = fb; }
        else if (fr > fb) { o1 = dr; o2 = dr + db; w0 = 1 - fr; w1 = fr - fb; w2 = fb - fg; w3 = fg; }
        else { o1 = db; o2 = dr + db; w0 = 1 - fb; w1 = fb - fr; w2 = fr - fg; w3 = fg; }
    } else {
        if (fb > fg) { o1 = db; o2 = dg + db; w0 = 1 - fb; w1 = fb - fg; w2 = fg - fr; w3 = fr; }
        else if (fb > fr) { o1 = dg; o2 = dg + db; w0 = 1 - fg; w1 = fg - fb; w2 = fb - fr; w3 = fr; }
        else { o1 = dg; o2 = dr + dg; w0 = 1 - fg; w1 = fg - fr; w2 = fr - fb; w3 = fb; }
    }
    const int o3 = dr + dg + db;
    for (int c = 0; c < Channels; ++c)
        out[c] = w0 * at(0, c) + w1 * at(o1, c) + w2 * at(o2, c) + w3 * at(o3, c);
}

struct Coord {
    int i;
    float f;
};
inline Coord coord(float v, int size) {
    const float x = std::clamp(std::isfinite(v) ? v : 0.f, 0.f, 1.f) * float(size - 1);
    const int i = std::min(static_cast<int>(x), size - 2);
    return {i, x - float(i)};
}

} // namespace

PreviewLut PreviewLut::allocate(int size, int inks) {
    PreviewLut l;
    l.size = size;
    l.inks = inks;
    const std::size_t n = l.nodeCount();
    l.display.assign(n * 3, 0.f);
    l.deltaE00.assign(n, 0.f);
    l.inGamut.assign(n, 0.f);
    l.concentrations.assign(n * static_cast<std::size_t>(inks), 0.f);
    l.liftoffsMm.assign(n * static_cast<std::size_t>(inks), 0.f);
    return l;
}

bool bakeLutSlices(PreviewLut& lut, const PreviewPipeline& pipeline, int bBegin, int bEnd,
                   const std::atomic<bool>* cancel) {
    const int N = lut.size;
    for (int b = bBegin; b < bEnd; ++b) {
        for (int g = 0; g < N; ++g) {
            if (cancel && cancel->load(std::memory_order_relaxed))
                return false;
            for (int r = 0; r < N; ++r) {
                const std::size_t i = (static_cast<std::size_t>(b) * N + g) * N + r;
                const Rgb rgb{r / double(N - 1), g / double(N - 1), b / double(N - 1)};
                const PipelineColour c = pipeline.evaluate(srgbToLab(rgb));
                const Rgb d = clampUnit(labToSrgb(c.predicted));
                lut.display[i * 3 + 0] = float(d.r);
                lut.display[i * 3 + 1] = float(d.g);
                lut.display[i * 3 + 2] = float(d.b);
                lut.deltaE00[i] = float(c.deltaE00);
                lut.inGamut[i] = c.intendedInGamut ? 1.f : 0.f;
                for (int p = 0; p < lut.inks; ++p) {
                    lut.concentrations[i * lut.inks + p] = float(c.concentrations(p));
                    const auto& l = c.liftoffsMm[static_cast<std::size_t>(p)];
                    lut.liftoffsMm[i * lut.inks + p] = l ? float(*l) : 0.f;
                }
            }
        }
    }
    return true;
}

Result<PreviewLut> bakeLut(const PreviewPipeline& pipeline, int size, const std::atomic<bool>* cancel) {
    if (size < 2 || size > 129)
        return makeError(ErrorCode::InvalidArgument, "LUT size must be between 2 and 129, is " + std::to_string(size));
    PreviewLut lut = PreviewLut::allocate(size, pipeline.device().inkCount());
    if (!bakeLutSlices(lut, pipeline, 0, size, cancel))
        return makeError(ErrorCode::Cancelled, "LUT bake cancelled");
    return lut;
}

LutSample sampleLut(const PreviewLut& lut, float r, float g, float b) {
    const int N = lut.size;
    const Coord cr = coord(r, N), cg = coord(g, N), cb = coord(b, N);
    const std::size_t i = (static_cast<std::size_t>(cb.i) * N + cg.i) * N + cr.i;
    LutSample s;
    float rgb[3], de[1], in[1];
    tetra<3>(lut.display.data() + i * 3, 3, 1, N, N * N, cr.f, cg.f, cb.f, rgb);
    tetra<1>(lut.deltaE00.data() + i, 1, 1, N, N * N, cr.f, cg.f, cb.f, de);
    tetra<1>(lut.inGamut.data() + i, 1, 1, N, N * N, cr.f, cg.f, cb.f, in);
    s.r = rgb[0];
    s.g = rgb[1];
    s.b = rgb[2];
    s.deltaE00 = de[0];
    s.inGamut = in[0];
    return s;
}

void sampleLutConcentrations(const PreviewLut& lut, float r, float g, float b, float* out) {
    const int N = lut.size;
    const Coord cr = coord(r, N), cg = coord(g, N), cb = coord(b, N);
    const std::size_t i = (static_cast<std::size_t>(cb.i) * N + cg.i) * N + cr.i;
    tetraN(lut.concentrations.data() + i * lut.inks, lut.inks, 1, N, N * N, cr.f, cg.f, cb.f, out, lut.inks);
}

void applyLutRgb8(const PreviewLut& lut, const std::uint8_t* src, std::uint8_t* dst, std::size_t pixels,
                  int srcChannels, int dstChannels) {
    // 8-bit fast path: the table padded to four floats a node (one SIMD register), per-value
    // tables of node offsets and fractions so the inner loop has no multiplications or
    // divisions, and GCC vector arithmetic for the four-node blend.
    typedef float v4 __attribute__((vector_size(16)));
    const int N = lut.size;
    std::vector<v4> table(lut.nodeCount());
    for (std::size_t i = 0; i < table.size(); ++i)
        table[i] = v4{lut.display[i * 3] * 255.f, lut.display[i * 3 + 1] * 255.f, lut.display[i * 3 + 2] * 255.f, 0.f};
    int offR[256], offG[256], offB[256];
    float frac[256];
    for (int v = 0; v < 256; ++v) {
        const Coord c = coord(v / 255.f, N);
        offR[v] = c.i;
        offG[v] = c.i * N;
        offB[v] = c.i * N * N;
        frac[v] = c.f;
    }
    const int dr = 1, dg = N, db = N * N;
    // Indexed by (fr > fg) | (fg > fb) << 1 | (fr > fb) << 2; entries 3 and 4 cannot occur.
    // first: the corner along the largest fraction; second: along the two largest.
    const int first[8] = {db, db, dg, dr, dr, dr, dg, dr};
    const int second[8] = {db + dg, db + dr, dg + db, dr + dg, dr + dg, dr + db, dg + dr, dr + dg};
    const v4* t = table.data();
    for (std::size_t p = 0; p < pixels; ++p) {
        const std::uint8_t* s = src + p * srcChannels;
        std::uint8_t* d = dst + p * dstChannels;
        const v4* base = t + offR[s[0]] + offG[s[1]] + offB[s[2]];
        const float fr = frac[s[0]], fg = frac[s[1]], fb = frac[s[2]];
        // Branch-free choice of the tetrahedron (photos make the branches unpredictable): the
        // ordering of the three fractions indexes the two intermediate corners.
        const int order = (fr > fg) | ((fg > fb) << 1) | ((fr > fb) << 2);
        const int o1 = first[order], o2 = second[order];
        const float w1 = std::max(fr, std::max(fg, fb)), w3 = std::min(fr, std::min(fg, fb));
        const float w2 = fr + fg + fb - w1 - w3;
        // c = c000 + w1 (c1 − c000) + w2 (c2 − c1) + w3 (c111 − c2), w1 ≥ w2 ≥ w3.
        const v4 c0 = base[0], c1 = base[o1], c2 = base[o2], c3 = base[dr + dg + db];
        const v4 out = c0 + w1 * (c1 - c0) + w2 * (c2 - c1) + w3 * (c3 - c2) + 0.5f;
        d[0] = static_cast<std::uint8_t>(out[0]);
        d[1] = static_cast<std::uint8_t>(out[1]);
        d[2] = static_cast<std::uint8_t>(out[2]);
        if (dstChannels == 4)
            d[3] = srcChannels == 4 ? s[3] : 255;
    }
}

PreviewImages PreviewImages::allocate(int width, int height) {
    PreviewImages p;
    p.predicted = Image::filled(width, height, 0, 0, 0, 1);
    p.deltaE00.assign(p.predicted.pixelCount(), 0.f);
    p.outOfGamut.assign(p.predicted.pixelCount(), 0);
    return p;
}

void applyLutRows(const PreviewLut& lut, const Lab& bareSkin, const Image& design, int y0, int y1,
                  PreviewImages& out, PreviewStats& stats) {
    const Rgb bare = clampUnit(labToSrgb(bareSkin));
    const Rgb bareLinear = srgbDecode(bare);
    for (int y = y0; y < y1; ++y)
        for (int x = 0; x < design.width; ++x) {
            const float* p = design.pixel(x, y);
            float* o = out.predicted.pixel(x, y);
            const std::size_t i = static_cast<std::size_t>(y) * design.width + x;
            const float a = p[3];
            o[3] = 1.f;
            if (!(a > 0.f)) {
                o[0] = float(bare.r);
                o[1] = float(bare.g);
                o[2] = float(bare.b);
                continue;
            }
            const LutSample s = sampleLut(lut, p[0], p[1], p[2]);
            if (a >= 1.f) {
                o[0] = s.r;
                o[1] = s.g;
                o[2] = s.b;
            } else {
                const Rgb lin = srgbDecode(Rgb{s.r, s.g, s.b});
                o[0] = float(srgbEncode(a * lin.r + (1 - a) * bareLinear.r));
                o[1] = float(srgbEncode(a * lin.g + (1 - a) * bareLinear.g));
                o[2] = float(srgbEncode(a * lin.b + (1 - a) * bareLinear.b));
            }
            if (a >= 0.5f) {
                const double de = std::max(0.f, s.deltaE00);
                out.deltaE00[i] = float(de);
                out.outOfGamut[i] = s.inGamut < 0.5f ? 1 : 0;
                stats.pixels += 1;
                stats.sumDeltaE00 += de;
                stats.sumSquaredDeltaE00 += de * de;
                stats.maxDeltaE00 = std::max(stats.maxDeltaE00, de);
            }
        }
}

Rgb heatColour(double de) {
    // Piecewise-linear through dark blue (0), green (2), yellow (5), red (10).
    struct Stop { double v; double r, g, b; };
    static constexpr Stop stops[] = {{0, 0.05, 0.10, 0.45}, {2, 0.10, 0.70, 0.30},
                                     {5, 0.95, 0.85, 0.10}, {10, 0.85, 0.10, 0.10}};
    if (!(de > 0))
        return {stops[0].r, stops[0].g, stops[0].b};
    for (int k = 0; k < 3; ++k)
        if (de <= stops[k + 1].v) {
            const double t = (de - stops[k].v) / (stops[k + 1].v - stops[k].v);
            return {stops[k].r + t * (stops[k + 1].r - stops[k].r), stops[k].g + t * (stops[k + 1].g - stops[k].g),
                    stops[k].b + t * (stops[k + 1].b - stops[k].b)};
        }
    return {stops[3].r, stops[3].g, stops[3].b};
}

Image heatMapImage(const PreviewImages& images, const Image& design) {
    Image out = Image::filled(design.width, design.height, 0.2f, 0.2f, 0.2f, 1.f);
    for (std::size_t i = 0; i < out.pixelCount(); ++i) {
        if (!(design.rgba[i * 4 + 3] >= 0.5f))
            continue;
        const Rgb c = heatColour(images.deltaE00[i]);
        out.rgba[i * 4 + 0] = float(c.r);
        out.rgba[i * 4 + 1] = float(c.g);
        out.rgba[i * 4 + 2] = float(c.b);
    }
    return out;
}

Status writeCubeFile(const std::string& path, const PreviewLut& lut, const std::string& title) {
    std::ostringstream os;
    os << "# Skin-Screen Studio soft-proof LUT: encoded sRGB in, predicted healed tattoo out\n";
    std::string t = title;
    std::replace(t.begin(), t.end(), '"', '\'');
    os << "TITLE \"" << t << "\"\nLUT_3D_SIZE " << lut.size << "\nDOMAIN_MIN 0 0 0\nDOMAIN_MAX 1 1 1\n";
    char line[64];
    for (std::size_t i = 0; i < lut.nodeCount(); ++i) {
        std::snprintf(line, sizeof line, "%.6f %.6f %.6f\n", lut.display[i * 3], lut.display[i * 3 + 1],
                      lut.display[i * 3 + 2]);
        os << line;
    }
    return writeFileAtomically(path, os.str());
}

} // namespace skinscreen
