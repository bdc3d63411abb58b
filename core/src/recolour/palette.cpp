#include <skinscreen/recolour/palette.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <unordered_map>

namespace skinscreen {
namespace {

// The colour histogram the fit runs on: 6 bits per channel (steps of 4/255, under 2 ΔE76),
// each bin holding the mean of its pixels, so a flat colour keeps its exact value.
constexpr int kBits = 6;
constexpr int kLevels = 1 << kBits;
constexpr std::uint16_t kTransparent = 0xFFFF;
constexpr float kInkedAlpha = 1.0f / 512.0f;

int binOf(const float* p) {
    auto q = [](float v) { return std::clamp(int(v * kLevels), 0, kLevels - 1); };
    return (q(p[0]) << (2 * kBits)) | (q(p[1]) << kBits) | q(p[2]);
}

bool inked(const float* p) {
    return p[3] > kInkedAlpha && std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]) && std::isfinite(p[3]);
}

// The design's rows as float RGBA, whether it is held as an Image or in tiles (a band of rows
// decoded at a time: a 48 MP design is never held whole as floats for its palette).
class DesignRows {
public:
    DesignRows(const Image* image, const TiledImage* tiles)
        : width(image ? image->width : tiles->width()), height(image ? image->height : tiles->height()), m_image(image) {
        if (!image) m_tiles.emplace(*tiles);
    }
    const float* row(int y) { return m_image ? m_image->pixel(0, y) : m_tiles->row(y); }
    const int width, height;

private:
    const Image* m_image;
    std::optional<TiledRows> m_tiles;
};

struct Bin {
    double w = 0;
    double interior = 0; // share of its pixels whose four neighbours are in the same bin
    Rgb srgb;
    Lab lab;
    int key = -1;
    int blendA = -1, blendB = -1; // an anti-aliasing blend between these two keys
    double modelDistance = 0;     // ΔE76 to the nearest key or two-key blend
};

double dist(const Lab& a, const Lab& b) { return deltaE76(a, b); }

struct KMeans {
    std::vector<Lab> centres;
    double unexplained = 1; // weight share farther than 10 ΔE76 from every key and two-key blend
};

// The keys so far, with what the blends between each two look like: anti-aliasing mixes two keys
// linearly in encoded sRGB, so a blend is a point on the sRGB segment between them, compared in
// CIELAB (a table of 65 points along each segment).
struct Model {
    std::vector<Lab> centres;
    std::vector<Rgb> srgb;
    std::vector<std::vector<Lab>> segment; // [i * K + j], i < j
    explicit Model(const std::vector<Lab>& c) : centres(c) {
        for (const Lab& l : c) srgb.push_back(clampUnit(labToSrgb(l)));
        const std::size_t K = c.size();
        segment.resize(K * K);
        for (std::size_t i = 0; i < K; ++i)
            for (std::size_t j = i + 1; j < K; ++j)
                for (int s = 0; s <= 64; ++s) {
                    const double t = s / 64.0;
                    segment[i * K + j].push_back(srgbToLab({srgb[i].r + t * (srgb[j].r - srgb[i].r), srgb[i].g + t * (srgb[j].g - srgb[i].g),
                                                            srgb[i].b + t * (srgb[j].b - srgb[i].b)}));
                }
    }
};

// Assigns bins to the nearest key and marks blends (a bin much nearer a two-key blend than to
// either key, in the middle of the blend). Returns the share the model leaves unexplained.
double assign(std::vector<Bin>& bins, const std::vector<Lab>& centres, double total) {
    const Model m(centres);
    const std::size_t K = centres.size();
    double unexplained = 0;
    for (Bin& b : bins) {
        double best = std::numeric_limits<double>::max();
        for (std::size_t k = 0; k < K; ++k)
            if (const double d = dist(b.lab, centres[k]); d < best) best = d, b.key = int(k);
        b.blendA = b.blendB = -1;
        double model = best;
        for (std::size_t i = 0; i < K; ++i)
            for (std::size_t j = i + 1; j < K; ++j) {
                const Rgb& a = m.srgb[i];
                const Rgb& c = m.srgb[j];
                const double dx = c.r - a.r, dy = c.g - a.g, dz = c.b - a.b, len2 = dx * dx + dy * dy + dz * dz;
                if (len2 <= 0) continue;
                const double t = ((b.srgb.r - a.r) * dx + (b.srgb.g - a.g) * dy + (b.srgb.b - a.b) * dz) / len2;
                if (!(t > 0.08 && t < 0.92)) continue;
                const double d = dist(b.lab, m.segment[i * K + j][std::size_t(std::lround(t * 64))]);
                // Anti-aliasing is a thin seam between two areas: a colour that also fills areas of
                // its own (its pixels inside them) is a key, even if it lies between two keys.
                if (b.interior < 0.25 && d < 0.5 * best && d < 6.0 && d < model) {
                    model = d;
                    b.blendA = int(i), b.blendB = int(j);
                }
            }
        b.modelDistance = model;
        if (model > 10.0) unexplained += b.w;
    }
    return unexplained / total;
}

KMeans kmeans(std::vector<Bin>& bins, int k, double total) {
    KMeans m;
    // Deterministic seeding: the heaviest bin, then the bin farthest from what the keys so far
    // (and their blends) explain, tiny bins discounted (anti-aliasing leaves many small ones).
    std::size_t first = 0;
    for (std::size_t i = 1; i < bins.size(); ++i)
        if (bins[i].w > bins[first].w) first = i;
    m.centres.push_back(bins[first].lab);
    while (int(m.centres.size()) < k) {
        assign(bins, m.centres, total);
        double best = -1;
        std::size_t pick = 0;
        for (std::size_t i = 0; i < bins.size(); ++i) {
            const double s = bins[i].modelDistance * std::min(1.0, bins[i].w / (0.002 * total));
            if (s > best) best = s, pick = i;
        }
        if (best <= 0) break;
        m.centres.push_back(bins[pick].lab);
    }
    for (int it = 0; it < 25; ++it) {
        assign(bins, m.centres, total);
        std::vector<double> w(m.centres.size(), 0), L(m.centres.size(), 0), A(m.centres.size(), 0), B(m.centres.size(), 0);
        for (const Bin& b : bins) {
            if (b.blendA >= 0) continue; // blends do not pull their keys
            w[std::size_t(b.key)] += b.w;
            L[std::size_t(b.key)] += b.w * b.lab.L;
            A[std::size_t(b.key)] += b.w * b.lab.a;
            B[std::size_t(b.key)] += b.w * b.lab.b;
        }
        double moved = 0;
        for (std::size_t c = 0; c < m.centres.size(); ++c) {
            if (w[c] <= 0) continue;
            const Lab n{L[c] / w[c], A[c] / w[c], B[c] / w[c]};
            moved = std::max(moved, dist(n, m.centres[c]));
            m.centres[c] = n;
        }
        if (moved < 0.01) break;
    }
    m.unexplained = assign(bins, m.centres, total);
    return m;
}

Rgb lerp(const Rgb& a, const Rgb& b, double t) { return {a.r + t * (b.r - a.r), a.g + t * (b.g - a.g), a.b + t * (b.b - a.b)}; }

// The cubic Bézier triangle's control points, P[a][b] for exponents (a, b, 3 − a − b).
struct Sail {
    Rgb P[4][4];
};

Sail controlPoints(const Triad& t, const std::array<Rgb, 3>& v) {
    Sail s;
    auto third = [&](int i, int j) { return lerp(v[std::size_t(i)], v[std::size_t(j)], 1.0 / 3.0); };
    s.P[3][0] = v[0];
    s.P[0][3] = v[1];
    s.P[0][0] = v[2];
    s.P[2][1] = third(0, 1);
    s.P[1][2] = third(1, 0);
    s.P[0][2] = third(1, 2); // (0, 2, 1)
    s.P[0][1] = third(2, 1); // (0, 1, 2)
    s.P[2][0] = third(0, 2); // (2, 0, 1)
    s.P[1][0] = third(2, 0); // (1, 0, 2)
    const auto& f = t.focal;
    s.P[1][1] = {f[0] * v[0].r + f[1] * v[1].r + f[2] * v[2].r + t.billow.r,
                 f[0] * v[0].g + f[1] * v[1].g + f[2] * v[2].g + t.billow.g,
                 f[0] * v[0].b + f[1] * v[1].b + f[2] * v[2].b + t.billow.b};
    return s;
}

std::array<float, 3> evaluate(const Sail& s, double b0, double b1, double b2) {
    static constexpr double fact[4] = {1, 1, 2, 6};
    double r = 0, g = 0, b = 0;
    for (int a = 0; a <= 3; ++a)
        for (int c = 0; c + a <= 3; ++c) {
            const int e = 3 - a - c;
            const double basis = 6.0 / (fact[a] * fact[c] * fact[e]) * std::pow(b0, a) * std::pow(b1, c) * std::pow(b2, e);
            if (basis == 0) continue; // a vertex without weight contributes nothing, exactly
            r += basis * s.P[a][c].r;
            g += basis * s.P[a][c].g;
            b += basis * s.P[a][c].b;
        }
    return {float(r), float(g), float(b)};
}

Rgb billowOf(const std::array<Rgb, 3>& v, double w) {
    const double ux = v[1].r - v[0].r, uy = v[1].g - v[0].g, uz = v[1].b - v[0].b;
    const double wx = v[2].r - v[0].r, wy = v[2].g - v[0].g, wz = v[2].b - v[0].b;
    const double nx = uy * wz - uz * wy, ny = uz * wx - ux * wz, nz = ux * wy - uy * wx;
    const double nl = std::sqrt(nx * nx + ny * ny + nz * nz);
    if (nl < 1e-9 || w == 0) return {0, 0, 0};
    const double edge = (std::sqrt(ux * ux + uy * uy + uz * uz) + std::sqrt(wx * wx + wy * wy + wz * wz) +
                         std::hypot(v[2].r - v[1].r, v[2].g - v[1].g, v[2].b - v[1].b)) / 3.0;
    const double s = w * 0.5 * edge / nl;
    return {s * nx, s * ny, s * nz};
}

Lab labOf(const std::array<float, 3>& c) {
    return srgbToLab({std::clamp<double>(c[0], 0, 1), std::clamp<double>(c[1], 0, 1), std::clamp<double>(c[2], 0, 1)});
}

// What a colour is made of: one key, an anti-aliased blend of two (a point on the encoded-sRGB
// segment between them, as renderers compose) or of three (a point of their triangle, where
// three areas meet). Distances are in encoded sRGB, the space the blends are linear in.
struct Blend {
    int size = 0; // 0: no blend of keys explains the colour
    std::array<int, 3> keys{-1, -1, -1};
    std::array<double, 3> weights{0, 0, 0};
    double distance = std::numeric_limits<double>::max();
};

// A colour farther than this from every key and blend is shading or texture, left to the sail.
constexpr double kExplained = 3.0 / 255.0;
// A blend of fewer keys is preferred when it is within 8-bit rounding of a blend of more.
constexpr double kRounding = 1.5 / 255.0;
// An 8-bit design's colours are rounded premultiplied: a pixel of alpha α carries up to
// ±0.5 / (255 α) per channel (its √3 as a distance), so a faint edge pixel's colour is noisy.
double alphaNoise(double alpha) { return std::sqrt(3.0) * 0.5 / (255.0 * std::max(alpha, 1.0 / 255.0)); }

double norm(double x, double y, double z) { return std::sqrt(x * x + y * y + z * z); }

// Only the keys in `allowed` (a bit per key) are considered.
Blend explain(const Rgb& c, double alpha, const std::vector<Rgb>& key, std::uint32_t allowed = ~0u) {
    auto in = [allowed](int k) { return (allowed >> k) & 1u; };
    const int K = int(key.size());
    std::array<Blend, 4> best; // by the number of keys
    for (int k = 0; k < K; ++k) {
        if (!in(k)) continue;
        const Rgb& a = key[std::size_t(k)];
        const double d = norm(c.r - a.r, c.g - a.g, c.b - a.b);
        if (d < best[1].distance) best[1] = {1, {k, -1, -1}, {1, 0, 0}, d};
    }
    for (int i = 0; i < K && best[1].distance > kRounding + alphaNoise(alpha); ++i)
        for (int j = i + 1; j < K && in(i); ++j) {
            if (!in(j)) continue;
            const Rgb& a = key[std::size_t(i)];
            const Rgb& b = key[std::size_t(j)];
            const double ex = b.r - a.r, ey = b.g - a.g, ez = b.b - a.b, len2 = ex * ex + ey * ey + ez * ez;
            if (len2 < 1e-12) continue;
            const double t = ((c.r - a.r) * ex + (c.g - a.g) * ey + (c.b - a.b) * ez) / len2;
            if (!(t > 0 && t < 1)) continue;
            const double d = norm(c.r - a.r - t * ex, c.g - a.g - t * ey, c.b - a.b - t * ez);
            if (d < best[2].distance) best[2] = {2, {i, j, -1}, {1 - t, t, 0}, d};
        }
    // Corners: every three keys' triangle, unless fewer keys already explain the colour.
    const double noise = alphaNoise(alpha);
    const double fewer = std::min(best[1].distance, best[2].distance);
    if (fewer > kRounding + noise)
        for (int i = 0; i < K; ++i)
            for (int j = i + 1; j < K && in(i); ++j)
                for (int l = j + 1; l < K && in(j); ++l) {
                    if (!in(l)) continue;
                    const Rgb& a = key[std::size_t(i)];
                    const Rgb& b = key[std::size_t(j)];
                    const Rgb& e = key[std::size_t(l)];
                    const double e1[3] = {b.r - a.r, b.g - a.g, b.b - a.b}, e2[3] = {e.r - a.r, e.g - a.g, e.b - a.b},
                                 r[3] = {c.r - a.r, c.g - a.g, c.b - a.b};
                    auto dot = [](const double* u, const double* v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; };
                    const double a11 = dot(e1, e1), a12 = dot(e1, e2), a22 = dot(e2, e2), det = a11 * a22 - a12 * a12;
                    if (std::abs(det) < 1e-12) continue; // three keys on a line: their blends are pairs
                    const double b1 = dot(e1, r), b2 = dot(e2, r);
                    const double u = (a22 * b1 - a12 * b2) / det, v = (a11 * b2 - a12 * b1) / det, w = 1 - u - v;
                    if (!(u > 0 && v > 0 && w > 0)) continue;
                    const double d = norm(r[0] - u * e1[0] - v * e2[0], r[1] - u * e1[1] - v * e2[1], r[2] - u * e1[2] - v * e2[2]);
                    if (d < best[3].distance) best[3] = {3, {i, j, l}, {w, u, v}, d};
                }
    const double dmin = std::min({best[1].distance, best[2].distance, best[3].distance});
    if (dmin > kExplained + 2 * noise) return {};
    for (int n = 1; n <= 3; ++n)
        if (best[std::size_t(n)].distance <= dmin + kRounding + noise) return best[std::size_t(n)];
    return {};
}

} // namespace

// DesignPalette::fit in its named steps. A friend of DesignPalette: it fills the palette's
// private tables (the keys, triads, sails, mixes and each pixel's stored colour).
class PaletteFit {
public:
    PaletteFit(std::shared_ptr<const Image> image, std::shared_ptr<const TiledImage> tiles, const PaletteOptions& options,
               const std::atomic<bool>* cancel)
        : m_img(image.get(), tiles.get()), m_options(options), m_cancel(cancel) {
        p.m_design = std::move(image);
        p.m_tiles = std::move(tiles);
        p.m_width = m_img.width;
        p.m_height = m_img.height;
        p.m_n = options.subdivisions;
    }

    Result<DesignPalette> run() {
        if (Status s = histogram(); !s) return s.error();
        if (Status s = chooseKeys(); !s) return s.error();
        orderKeysByShare();
        groupTriads();
        if (Status s = shapeSails(); !s) return s.error();
        assignBinsToSails();
        if (Status s = assignPixels(); !s) return s.error();
        return std::move(p);
    }

private:
    class PixelAssignment;

    bool cancelled() const { return m_cancel && m_cancel->load(); }
    static Error cancelledError() { return makeError(ErrorCode::Cancelled, SKS_MSG_IN("skinscreen", "cancelled")); }

    Status histogram();
    Status chooseKeys();
    void orderKeysByShare();
    void groupTriads();
    std::vector<Lab> sailLabs(const Triad& t) const;
    Status shapeSails();
    void assignBinsToSails();
    Status assignPixels();

    DesignPalette p;
    DesignRows m_img;
    PaletteOptions m_options;
    const std::atomic<bool>* m_cancel;
    std::vector<Bin> m_bins;
    std::vector<int> m_binIndex; // histogram bin → m_bins index (−1: empty)
    double m_total = 0;           // inked pixels
    KMeans m_best;
    std::size_t m_perTriad = 0;             // sail colours per triad
    std::vector<std::uint16_t> m_binPoint; // per bin: its nearest sail colour
};

// 1. The histogram of the inked pixels.
Status PaletteFit::histogram() {
    DesignRows& img = m_img;
    std::vector<double> w(std::size_t(kLevels) * kLevels * kLevels, 0.0), sr(w.size(), 0.0), sg(w.size(), 0.0), sb(w.size(), 0.0),
        inner(w.size(), 0.0);
    for (int y = 0; y < img.height; ++y) {
        if ((y & 63) == 0 && cancelled()) return cancelledError();
        // The row and its neighbours once a row (at most two bands of a tiled design: all three
        // stay valid while this row is read).
        const float* above = y > 0 ? img.row(y - 1) : nullptr;
        const float* row = img.row(y);
        const float* below = y + 1 < img.height ? img.row(y + 1) : nullptr;
        for (int x = 0; x < img.width; ++x) {
            const float* px = row + std::size_t(x) * 4;
            if (!inked(px)) continue;
            const int bin = binOf(px);
            w[std::size_t(bin)] += 1;
            auto same = [&](const float* r, int nx) {
                if (!r || nx < 0 || nx >= img.width) return false;
                const float* q = r + std::size_t(nx) * 4;
                return inked(q) && binOf(q) == bin;
            };
            if (same(row, x - 1) && same(row, x + 1) && same(above, x) && same(below, x)) inner[std::size_t(bin)] += 1;
            sr[std::size_t(bin)] += px[0], sg[std::size_t(bin)] += px[1], sb[std::size_t(bin)] += px[2];
            m_total += 1;
        }
    }
    if (m_total == 0) return makeError(ErrorCode::InvalidArgument, SKS_MSG_IN("skinscreen", "the design is fully transparent: there is no colour to recolour"));
    m_binIndex.assign(w.size(), -1);
    for (std::size_t b = 0; b < w.size(); ++b) {
        if (w[b] == 0) continue;
        Bin x;
        x.w = w[b];
        x.interior = inner[b] / w[b];
        x.srgb = {sr[b] / w[b], sg[b] / w[b], sb[b] / w[b]};
        x.lab = srgbToLab(clampUnit(x.srgb));
        m_binIndex[b] = int(m_bins.size());
        m_bins.push_back(x);
    }
    return {};
}

// 2. The keys: the smallest number that explains the design (every pixel within 10 ΔE76 of a
// key or of a blend of two) up to 1 %, or the number asked for. Each key's colour is the colour
// it is drawn in: its heaviest bin (a flat colour exactly), or its mean where no bin dominates
// (shading).
Status PaletteFit::chooseKeys() {
    const int maxKeys = std::min<int>(m_options.keys > 0 ? m_options.keys : m_options.maxKeys, int(m_bins.size()));
    if (m_options.keys > 0) {
        m_best = kmeans(m_bins, maxKeys, m_total);
    } else {
        for (int k = 1; k <= maxKeys; ++k) {
            if (cancelled()) return cancelledError();
            KMeans m = kmeans(m_bins, k, m_total);
            const bool better = k == 1 || m.unexplained < m_best.unexplained - 0.003;
            if (better) m_best = m;
            if (m_best.unexplained < 0.01 || !better) break;
        }
    }
    assign(m_bins, m_best.centres, m_total);
    const std::size_t K = m_best.centres.size();
    std::vector<double> keyWeight(K, 0);
    std::vector<int> heaviest(K, -1);
    for (std::size_t i = 0; i < m_bins.size(); ++i) {
        const Bin& b = m_bins[i];
        keyWeight[std::size_t(b.key)] += b.w;
        if (b.blendA < 0 && (heaviest[std::size_t(b.key)] < 0 || b.w > m_bins[std::size_t(heaviest[std::size_t(b.key)])].w))
            heaviest[std::size_t(b.key)] = int(i);
    }
    for (std::size_t k = 0; k < K; ++k) {
        KeyColour key;
        const int h = heaviest[k];
        if (h >= 0 && dist(m_bins[std::size_t(h)].lab, m_best.centres[k]) < 5.0) {
            key.srgb = clampUnit(m_bins[std::size_t(h)].srgb);
        } else {
            key.srgb = clampUnit(labToSrgb(m_best.centres[k]));
        }
        key.lab = srgbToLab(key.srgb);
        key.share = keyWeight[k] / m_total;
        p.m_keys.push_back(key);
    }
    return {};
}

// The keys by share (the artist's "mostly cyan, some yellow"), and the bins remapped.
void PaletteFit::orderKeysByShare() {
    const std::size_t K = p.m_keys.size();
    std::vector<int> order(K);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return p.m_keys[std::size_t(a)].share > p.m_keys[std::size_t(b)].share; });
    std::vector<KeyColour> sorted;
    for (std::size_t r = 0; r < K; ++r) sorted.push_back(p.m_keys[std::size_t(order[r])]);
    p.m_keys = sorted;
    std::vector<Lab> centres(K);
    for (std::size_t k = 0; k < K; ++k) centres[k] = p.m_keys[k].lab;
    assign(m_bins, centres, m_total);
}

// 3. Triads: keys grouped by how much they blend into each other (up to three a group).
void PaletteFit::groupTriads() {
    const std::size_t K = p.m_keys.size();
    std::vector<std::vector<double>> adj(K, std::vector<double>(K, 0));
    for (const Bin& b : m_bins)
        if (b.blendA >= 0) adj[std::size_t(b.blendA)][std::size_t(b.blendB)] += b.w, adj[std::size_t(b.blendB)][std::size_t(b.blendA)] += b.w;
    std::vector<bool> used(K, false);
    for (std::size_t seed = 0; seed < K; ++seed) {
        if (used[seed]) continue;
        std::vector<int> group{int(seed)};
        used[seed] = true;
        while (group.size() < 3) {
            int pick = -1;
            double score = -1;
            for (std::size_t k = 0; k < K; ++k) {
                if (used[k]) continue;
                double s = 0;
                for (int g : group) s += adj[std::size_t(g)][k];
                // Without blends, the nearer colour (a shade of it) joins.
                s = s * 1000.0 - dist(p.m_keys[k].lab, p.m_keys[seed].lab) * 1e-3;
                if (s > score) score = s, pick = int(k);
            }
            if (pick < 0) break;
            group.push_back(pick);
            used[std::size_t(pick)] = true;
        }
        Triad t;
        for (int v = 0; v < 3; ++v) t.keys[std::size_t(v)] = group[std::min<std::size_t>(std::size_t(v), group.size() - 1)];
        for (int v = 0; v < 3; ++v) t.vertices[std::size_t(v)] = p.m_keys[std::size_t(t.keys[std::size_t(v)])].srgb;
        for (std::size_t v = 0; v < group.size(); ++v) {
            p.m_keys[std::size_t(group[v])].triad = int(p.m_triads.size());
            p.m_keys[std::size_t(group[v])].vertex = int(v);
        }
        p.m_triads.push_back(t);
    }
}

std::vector<Lab> PaletteFit::sailLabs(const Triad& t) const {
    const int n = p.m_n;
    const Sail s = controlPoints(t, t.vertices);
    std::vector<Lab> labs;
    labs.reserve(m_perTriad);
    for (const auto& b : p.m_bary) labs.push_back(labOf(evaluate(s, double(b[0]) / n, double(b[1]) / n, double(b[2]) / n)));
    return labs;
}

// 4. The sail's discretisation, (i, j, k) with i + j + k = n, and each triad's inflation and
// focal point: the sail nearest its pixels (a flat sail unless another is clearly nearer).
Status PaletteFit::shapeSails() {
    const int n = p.m_n;
    for (int i = n; i >= 0; --i)
        for (int j = n - i; j >= 0; --j) p.m_bary.push_back({std::uint8_t(i), std::uint8_t(j), std::uint8_t(n - i - j)});
    m_perTriad = p.m_bary.size();
    if (m_perTriad * p.m_triads.size() >= kTransparent) return makeError(ErrorCode::InvalidArgument, SKS_MSG_IN("skinscreen", "too many sail colours"));
    for (std::size_t ti = 0; ti < p.m_triads.size(); ++ti) {
        Triad& t = p.m_triads[ti];
        if (t.keys[0] == t.keys[1] && t.keys[1] == t.keys[2]) continue; // a single key: a point
        std::vector<const Bin*> members;
        for (const Bin& b : m_bins)
            if (p.m_keys[std::size_t(b.key)].triad == int(ti)) members.push_back(&b);
        auto cost = [&](const Triad& c) {
            const std::vector<Lab> labs = sailLabs(c);
            double e = 0;
            for (const Bin* b : members) {
                double d = std::numeric_limits<double>::max();
                for (const Lab& l : labs) d = std::min(d, dist(b->lab, l));
                e += b->w * d;
            }
            return e;
        };
        const double flat = cost(t);
        Triad bestT = t;
        double bestCost = flat;
        const std::array<double, 3> focals[] = {{1.0 / 3, 1.0 / 3, 1.0 / 3}, {0.6, 0.2, 0.2}, {0.2, 0.6, 0.2}, {0.2, 0.2, 0.6}};
        for (double infl : {-1.0, -0.5, 0.0, 0.5, 1.0})
            for (const auto& f : focals) {
                if (infl == 0 && f[0] == 1.0 / 3) continue;
                Triad c = t;
                c.inflation = infl;
                c.focal = f;
                c.billow = billowOf(c.vertices, infl);
                const double e = cost(c);
                if (e < bestCost * 0.99) bestCost = e, bestT = c;
            }
        t = bestT;
        if (cancelled()) return cancelledError();
    }
    return {};
}

// 5. Every bin to its nearest sail colour (over all triads), and its pixels with it.
void PaletteFit::assignBinsToSails() {
    const std::size_t perTriad = m_perTriad;
    const std::vector<std::array<float, 3>> sail = p.sailColours(p.originalColours());
    std::vector<Lab> sailLab(sail.size());
    for (std::size_t i = 0; i < sail.size(); ++i) sailLab[i] = labOf(sail[i]);
    p.m_pointKey.assign(sail.size(), 0);
    for (std::size_t ti = 0; ti < p.m_triads.size(); ++ti)
        for (std::size_t k = 0; k < perTriad; ++k) {
            const auto& b = p.m_bary[k];
            const int v = b[0] >= b[1] && b[0] >= b[2] ? 0 : b[1] >= b[2] ? 1 : 2;
            p.m_pointKey[ti * perTriad + k] = std::int8_t(p.m_triads[ti].keys[std::size_t(v)]);
        }
    m_binPoint.assign(m_bins.size(), 0);
    double over10 = 0, sum = 0;
    for (std::size_t i = 0; i < m_bins.size(); ++i) {
        const Bin& b = m_bins[i];
        // Its own key's triad first (the recolouring follows the key it belongs to), another
        // triad only when clearly nearer.
        const std::size_t own = std::size_t(p.m_keys[std::size_t(b.key)].triad);
        double bestD = std::numeric_limits<double>::max();
        std::size_t bestP = own * perTriad;
        for (std::size_t k = own * perTriad; k < (own + 1) * perTriad; ++k)
            if (const double d = dist(b.lab, sailLab[k]); d < bestD) bestD = d, bestP = k;
        for (std::size_t k = 0; k < sail.size(); ++k)
            if (k / perTriad != own)
                if (const double d = dist(b.lab, sailLab[k]); d < bestD - 2.0) bestD = d, bestP = k;
        m_binPoint[i] = std::uint16_t(bestP);
        const double de = deltaE2000(b.lab, sailLab[bestP]);
        sum += b.w * de;
        if (de > 10.0) over10 += b.w;
    }
    p.m_shareOver10 = over10 / m_total;
    p.m_meanSailDeltaE = sum / m_total;
}

// 6. Every pixel to what its colour is made of: a key, a seam of two keys or a corner of three
// (stored as that blend, so it follows exactly those keys), else its bin's sail colour. A seam
// is made of the keys on either side of it: a pixel's blend is looked for among the keys whose
// own pixels lie within kNear pixels, then kMiddle and kFar (a seam of black and cyan can also
// be matched by a blend of yellow and the dark blue of the scales far away, as dark blue lies
// near the black–cyan line), and among all keys only when none of those explains it (a hairline
// no pixel of which is its own colour). The blends are quantised (1/64 along a seam, 1/32 in a
// corner; the residual keeps the design exact) and shared; an explanation is cached by the
// colour's 10-bit value, its alpha and the keys around it.
class PaletteFit::PixelAssignment {
public:
    static constexpr int kNear = 2, kMiddle = 8, kFar = 32;

    explicit PixelAssignment(PaletteFit& fit)
        : f(fit), p(fit.p), keyColours(p.originalColours()), allKeys((1u << p.m_keys.size()) - 1u), W(fit.m_img.width),
          H(fit.m_img.height), ring(std::size_t(R) * std::size_t(W), 0) {
        keyPoint.fill(-2);
    }

    Status run() {
        DesignRows& img = f.m_img;
        for (int y = 0; y < std::min(H, kFar); ++y) fillRow(y);
        p.m_point.assign(std::size_t(W) * std::size_t(H), kTransparent);
        for (int y = 0; y < H; ++y) {
            if (y + kFar < H) fillRow(y + kFar);
            if (f.cancelled()) return cancelledError();
            const float* row = img.row(y); // valid through the row: y and y + kFar lie in at most two bands
            for (int x = 0; x < W; ++x) {
                const float* px = row + std::size_t(x) * 4;
                if (!inked(px)) continue;
                const std::uint16_t point = pointFor(x, y, px);
                p.m_point[std::size_t(y) * std::size_t(W) + std::size_t(x)] = point;
                p.m_blendedPixels += point >= p.sailCount();
            }
        }
        return {};
    }

private:
    static std::uint64_t colourKey(const float* px) {
        auto q = [](float v, int levels) { return std::uint64_t(std::clamp(int(std::lround(v * float(levels))), 0, levels)); };
        return (q(px[3], 255) << 30) | (q(px[0], 1023) << 20) | (q(px[1], 1023) << 10) | q(px[2], 1023);
    }

    // The stored colour of a blend (a new mix the first time), or −1 when the table is full.
    int pointOf(const Blend& b) {
        std::array<int, 3> q{0, 0, 0};
        if (b.size == 1) q = {64, 0, 0};
        if (b.size == 2) {
            q[1] = std::clamp(int(std::lround(b.weights[1] * 64)), 1, 63);
            q[0] = 64 - q[1];
        }
        if (b.size == 3) {
            q[0] = std::max(1, int(std::lround(b.weights[0] * 32)));
            q[1] = std::max(1, int(std::lround(b.weights[1] * 32)));
            q[2] = 32 - q[0] - q[1];
            while (q[2] < 1) { // rounding took too much: from the larger of the other two
                --q[q[0] >= q[1] ? 0 : 1];
                ++q[2];
            }
        }
        std::uint32_t packed = std::uint32_t(b.size);
        for (int v = 0; v < 3; ++v) packed = packed * 16 + std::uint32_t(b.keys[std::size_t(v)] + 1);
        for (int v = 0; v < 2; ++v) packed = packed * 128 + std::uint32_t(q[std::size_t(v)]);
        if (auto it = mixIndex.find(packed); it != mixIndex.end()) return it->second;
        const std::size_t index = p.sailCount() + p.m_mixes.size();
        if (index >= kTransparent) return -1; // the table is full: the sail colour it is
        DesignPalette::Mix m;
        const double whole = b.size == 3 ? 32.0 : 64.0;
        int dominant = 0;
        for (int v = 0; v < b.size; ++v) {
            m.keys[std::size_t(v)] = std::int8_t(b.keys[std::size_t(v)]);
            m.weights[std::size_t(v)] = float(q[std::size_t(v)] / whole);
            if (q[std::size_t(v)] > q[std::size_t(dominant)]) dominant = v;
        }
        p.m_mixes.push_back(m);
        p.m_pointKey.push_back(std::int8_t(b.keys[std::size_t(dominant)]));
        mixIndex.emplace(packed, std::uint16_t(index));
        return int(index);
    }

    // A pixel that is a key's own colour (within rounding), or −1.
    int pureKey(const float* px) {
        if (std::equal(px, px + 4, lastPure.begin())) return lastPureKey; // runs of one colour
        std::copy(px, px + 4, lastPure.begin());
        lastPureKey = -1;
        if (!inked(px)) return -1;
        const std::uint64_t c = colourKey(px);
        if (auto it = pureOf.find(c); it != pureOf.end()) return lastPureKey = it->second;
        const double alpha = std::clamp<double>(px[3], 0, 1);
        int key = -1;
        double best = kRounding + alphaNoise(alpha);
        for (std::size_t k = 0; k < keyColours.size(); ++k) {
            const Rgb& a = keyColours[k];
            if (const double d = norm(px[0] - a.r, px[1] - a.g, px[2] - a.b); d <= best) best = d, key = int(k);
        }
        pureOf.emplace(c, std::int8_t(key));
        return lastPureKey = key;
    }

    // The keys whose own pixels lie in a window: the rows within kFar of the row being
    // assigned are kept in a ring, a bit per key for each pixel.
    void fillRow(int y) {
        std::uint16_t* out = ring.data() + std::size_t(y % R) * std::size_t(W);
        const float* row = y < H ? f.m_img.row(y) : nullptr;
        for (int x = 0; x < W; ++x) {
            const int k = row ? pureKey(row + std::size_t(x) * 4) : -1;
            out[x] = k >= 0 ? std::uint16_t(1u << k) : std::uint16_t(0);
        }
    }
    std::uint32_t keysAround(int x, int y, int reach) const {
        std::uint32_t m = 0;
        const int x0 = std::max(0, x - reach), x1 = std::min(W - 1, x + reach);
        for (int r = std::max(0, y - reach); r <= std::min(H - 1, y + reach); ++r) {
            const std::uint16_t* row = ring.data() + std::size_t(r % R) * std::size_t(W);
            for (int c = x0; c <= x1; ++c) m |= row[c];
        }
        return m;
    }

    int pointAmong(const float* px, std::uint32_t keys) {
        const std::uint64_t cacheKey = colourKey(px) | (std::uint64_t(keys) << 38);
        if (auto it = explained.find(cacheKey); it != explained.end()) return it->second;
        const Blend b = explain({px[0], px[1], px[2]}, std::clamp<double>(px[3], 0, 1), keyColours, keys);
        const int point = b.size > 0 ? pointOf(b) : -1;
        explained.emplace(cacheKey, point);
        return point;
    }

    std::uint16_t pointFor(int x, int y, const float* px) {
        // A key's own pixel (its bit in the ring).
        if (const std::uint16_t bit = ring[std::size_t(y % R) * std::size_t(W) + std::size_t(x)]; bit) {
            const int k = std::countr_zero(bit);
            if (keyPoint[std::size_t(k)] == -2) keyPoint[std::size_t(k)] = pointOf({1, {k, -1, -1}, {1, 0, 0}, 0});
            if (keyPoint[std::size_t(k)] >= 0) return std::uint16_t(keyPoint[std::size_t(k)]);
        }
        for (const int reach : {kNear, kMiddle, kFar}) // the keys nearby, then farther, then any
            if (const std::uint32_t keys = keysAround(x, y, reach); keys)
                if (const int point = pointAmong(px, keys); point >= 0) return std::uint16_t(point);
        if (const int point = pointAmong(px, allKeys); point >= 0) return std::uint16_t(point);
        return f.m_binPoint[std::size_t(f.m_binIndex[std::size_t(binOf(px))])];
    }

    PaletteFit& f;
    DesignPalette& p;
    const std::vector<Rgb> keyColours;
    const std::uint32_t allKeys;
    const int W, H;
    static constexpr int R = 2 * kFar + 1;
    std::vector<std::uint16_t> ring;
    std::map<std::uint32_t, std::uint16_t> mixIndex; // (keys, weights) packed
    std::unordered_map<std::uint64_t, std::int8_t> pureOf;
    std::array<float, 4> lastPure{-1, -1, -1, -1};
    int lastPureKey = -1;
    std::unordered_map<std::uint64_t, int> explained; // −1: not explained by those keys
    std::array<int, 16> keyPoint;
};

Status PaletteFit::assignPixels() { return PixelAssignment(*this).run(); }

namespace {
Status checkOptions(const PaletteOptions& options) {
    if (options.maxKeys < 1 || options.maxKeys > 12) return makeError(ErrorCode::InvalidArgument, SKS_MSG_IN("skinscreen", "maxKeys must be 1-12"));
    if (options.keys < 0 || options.keys > 12)
        return makeError(ErrorCode::InvalidArgument, SKS_MSG_IN("skinscreen", "the number of key colours must be 1-12 (or 0: automatic)"));
    if (options.subdivisions < 2 || options.subdivisions > 40) return makeError(ErrorCode::InvalidArgument, SKS_MSG_IN("skinscreen", "subdivisions must be 2-40"));
    return {};
}
} // namespace

Result<DesignPalette> DesignPalette::fit(std::shared_ptr<const Image> design, const PaletteOptions& options,
                                         const std::atomic<bool>* cancel) {
    if (!design || design->empty()) return makeError(ErrorCode::InvalidArgument, SKS_MSG_IN("skinscreen", "the design is empty"));
    if (Status s = checkOptions(options); !s) return s.error();
    return PaletteFit(std::move(design), nullptr, options, cancel).run();
}

Result<DesignPalette> DesignPalette::fit(std::shared_ptr<const TiledImage> design, const PaletteOptions& options,
                                         const std::atomic<bool>* cancel) {
    if (!design || design->empty()) return makeError(ErrorCode::InvalidArgument, SKS_MSG_IN("skinscreen", "the design is empty"));
    if (Status s = checkOptions(options); !s) return s.error();
    return PaletteFit(nullptr, std::move(design), options, cancel).run();
}

std::vector<Rgb> DesignPalette::originalColours() const {
    std::vector<Rgb> c;
    for (const KeyColour& k : m_keys) c.push_back(k.srgb);
    return c;
}

std::vector<std::array<float, 3>> DesignPalette::sailColours(const std::vector<Rgb>& keyColours) const {
    std::vector<std::array<float, 3>> out;
    out.reserve(m_triads.size() * m_bary.size());
    for (const Triad& t : m_triads) {
        std::array<Rgb, 3> v;
        for (std::size_t i = 0; i < 3; ++i) {
            const std::size_t k = std::size_t(t.keys[i]);
            v[i] = k < keyColours.size() ? keyColours[k] : t.vertices[i];
        }
        const Sail s = controlPoints(t, v);
        for (const auto& b : m_bary) out.push_back(evaluate(s, double(b[0]) / m_n, double(b[1]) / m_n, double(b[2]) / m_n));
    }
    return out;
}

int DesignPalette::keyAt(int x, int y) const {
    if (x < 0 || y < 0 || x >= m_width || y >= m_height) return -1;
    const std::uint16_t pt = m_point[std::size_t(y) * m_width + x];
    return pt == kTransparent ? -1 : m_pointKey[pt];
}

bool DesignPalette::dependsOn(int x, int y, int key) const {
    if (x < 0 || y < 0 || x >= m_width || y >= m_height) return false;
    const std::uint16_t pt = m_point[std::size_t(y) * m_width + x];
    if (pt == kTransparent) return false;
    if (pt >= sailCount()) {
        const Mix& m = m_mixes[pt - sailCount()];
        for (std::size_t v = 0; v < 3; ++v)
            if (m.keys[v] == key && m.weights[v] > 0) return true;
        return false;
    }
    const std::size_t perTriad = m_bary.size();
    const Triad& t = m_triads[pt / perTriad];
    const auto& b = m_bary[pt % perTriad];
    for (std::size_t v = 0; v < 3; ++v)
        if (t.keys[v] == key && b[v] > 0) return true;
    return false;
}

namespace {

void applyDelta(const float* src, float* dst, const std::array<float, 3>& delta) {
    if (delta[0] == 0 && delta[1] == 0 && delta[2] == 0) {
        std::copy(src, src + 4, dst);
        return;
    }
    for (int c = 0; c < 3; ++c) dst[c] = std::clamp(src[c] + delta[std::size_t(c)], 0.0f, 1.0f);
    dst[3] = src[3];
}

} // namespace

std::vector<std::array<float, 3>> DesignPalette::pointColours(const std::vector<Rgb>& keyColours) const {
    std::vector<std::array<float, 3>> out = sailColours(keyColours);
    out.reserve(out.size() + m_mixes.size());
    for (const Mix& m : m_mixes) {
        double r = 0, g = 0, b = 0;
        for (std::size_t v = 0; v < 3; ++v) {
            if (m.keys[v] < 0) continue;
            const std::size_t k = std::size_t(m.keys[v]);
            const Rgb& c = k < keyColours.size() ? keyColours[k] : m_keys[k].srgb;
            r += m.weights[v] * c.r, g += m.weights[v] * c.g, b += m.weights[v] * c.b;
        }
        out.push_back({float(r), float(g), float(b)});
    }
    return out;
}

std::vector<std::array<float, 3>> DesignPalette::pointChanges(const std::vector<Rgb>& keyColours) const {
    const auto before = pointColours(originalColours());
    const auto after = pointColours(keyColours);
    std::vector<std::array<float, 3>> delta(before.size());
    for (std::size_t i = 0; i < before.size(); ++i)
        for (int c = 0; c < 3; ++c) delta[i][std::size_t(c)] = after[i][std::size_t(c)] - before[i][std::size_t(c)];
    return delta;
}

void DesignPalette::renderRow(const std::vector<std::array<float, 3>>& delta, int y, const float* srcRow, float* dstRow) const {
    const std::uint16_t* points = m_point.data() + std::size_t(y) * std::size_t(m_width);
    for (int x = 0; x < m_width; ++x) {
        const float* src = srcRow + 4 * std::size_t(x);
        float* dst = dstRow + 4 * std::size_t(x);
        const std::uint16_t pt = points[x];
        if (pt == kTransparent) std::copy(src, src + 4, dst);
        else applyDelta(src, dst, delta[pt]);
    }
}

void DesignPalette::renderRows(const std::vector<Rgb>& keyColours, int y0, int y1, Image& out, int outY0) const {
    const auto delta = pointChanges(keyColours);
    DesignRows rows(m_design.get(), m_tiles.get());
    for (int y = std::max(0, y0); y < std::min(y1, m_height); ++y) renderRow(delta, y, rows.row(y), out.pixel(0, y - outY0));
}

Image DesignPalette::render(const std::vector<Rgb>& keyColours) const {
    Image out;
    out.width = m_width;
    out.height = m_height;
    out.rgba.resize(std::size_t(m_width) * std::size_t(m_height) * 4);
    renderRows(keyColours, 0, m_height, out);
    return out;
}

TiledImage DesignPalette::renderTiled(const std::vector<Rgb>& keyColours, std::optional<SampleDepth> depth, Executor& executor,
                                      const RunControl& run) const {
    const SampleDepth d = depth ? *depth : m_tiles ? m_tiles->depth() : SampleDepth::Float32;
    const auto delta = pointChanges(keyColours);
    Image source; // the design's band, for a tiled design
    // A band (a tile row, 256 rows) at a time, its rows in parallel pieces.
    return TiledImage::fromBands(m_width, m_height, d, [&](int y0, int rows, Image& band) {
        if (m_tiles) m_tiles->readRows(y0, rows, source);
        constexpr int kPiece = 32;
        return executor.parallelFor(std::size_t((rows + kPiece - 1) / kPiece), [&](std::size_t k) {
            for (int y = y0 + int(k) * kPiece; y < std::min(y0 + rows, y0 + (int(k) + 1) * kPiece); ++y)
                renderRow(delta, y, m_tiles ? source.pixel(0, y - y0) : m_design->pixel(0, y), band.pixel(0, y - y0));
        }, run);
    }, executor, run);
}

void DesignPalette::renderProxy(const std::vector<Rgb>& keyColours, const Image& proxy, Image& out) const {
    const auto delta = pointChanges(keyColours);
    out.width = proxy.width;
    out.height = proxy.height;
    out.rgba.resize(proxy.rgba.size());
    for (int y = 0; y < proxy.height; ++y) {
        const int sy = std::min(m_height - 1, int((y + 0.5) * m_height / proxy.height));
        for (int x = 0; x < proxy.width; ++x) {
            const int sx = std::min(m_width - 1, int((x + 0.5) * m_width / proxy.width));
            const std::uint16_t pt = m_point[std::size_t(sy) * m_width + sx];
            const float* src = proxy.pixel(x, y);
            float* dst = out.pixel(x, y);
            if (pt == kTransparent) std::copy(src, src + 4, dst);
            else applyDelta(src, dst, delta[pt]);
        }
    }
}

} // namespace skinscreen
