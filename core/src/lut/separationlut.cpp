#include <skinscreen/lut/separationlut.h>

#include <skinscreen/common/numbers.h>
#include <skinscreen/io/files.h>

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

// The cell an encoded sRGB colour samples (named by its lowest node) and where in it.
struct CellPos {
    std::size_t cell;
    float fr, fg, fb;
};
inline CellPos locate(float r, float g, float b, int size) {
    const Coord cr = coord(r, size), cg = coord(g, size), cb = coord(b, size);
    return {(static_cast<std::size_t>(cb.i) * size + cg.i) * size + cr.i, cr.f, cg.f, cb.f};
}

} // namespace

SeparationLut SeparationLut::allocate(int size, int inks) {
    SeparationLut l;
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

namespace {

// One colour of the pipeline at an encoded sRGB input, as the grid stores it.
PipelineColour evaluateAt(const PreviewPipeline& pipeline, double r, double g, double b) {
    return pipeline.evaluate(srgbToLab(Rgb{r, g, b}));
}
Rgb displayOf(const PipelineColour& c) { return clampUnit(labToSrgb(c.predicted)); }

// A colour in block layout: display (3), ΔE00, in-gamut, concentrations.
void storeBlockValues(const PipelineColour& c, int inks, float* out) {
    const Rgb d = displayOf(c);
    out[0] = float(d.r);
    out[1] = float(d.g);
    out[2] = float(d.b);
    out[3] = float(c.deltaE00);
    out[4] = c.intendedInGamut ? 1.f : 0.f;
    for (int p = 0; p < inks; ++p)
        out[5 + p] = float(c.concentrations(p));
}

// The grid's tetrahedral interpolation, in block layout, inside the cell with lowest node i:
// the first `channels` values (3: the display colour; 5: with ΔE00 and in-gamut; all by default).
void interpolateGridCell(const SeparationLut& lut, std::size_t i, float fr, float fg, float fb, float* out,
                         int channels = -1) {
    const int N = lut.size;
    tetra<3>(lut.display.data() + i * 3, 3, 1, N, N * N, fr, fg, fb, out);
    if (channels == 3)
        return;
    tetra<1>(lut.deltaE00.data() + i, 1, 1, N, N * N, fr, fg, fb, out + 3);
    tetra<1>(lut.inGamut.data() + i, 1, 1, N, N * N, fr, fg, fb, out + 4);
    if (channels == 5)
        return;
    tetraN(lut.concentrations.data() + i * lut.inks, lut.inks, 1, N, N * N, fr, fg, fb, out + 5, lut.inks);
}

// Where a fraction of a refined cell falls among its `split` sub-cells.
inline Coord subCoord(float f, int split) {
    const float x = f * float(split);
    const int j = std::min(static_cast<int>(x), split - 1);
    return {j, x - float(j)};
}

// Tetrahedral interpolation of the first `channels` block values at (fr, fg, fb) in the cell
// with lowest node `cell`, from its refined block if it has one. False if it has none.
inline bool sampleBlock(const SeparationLut& lut, std::size_t cell, float fr, float fg, float fb, int first,
                        int channels, float* out) {
    if (lut.cellBlock.empty())
        return false;
    const std::int32_t block = lut.cellBlock[cell];
    if (block < 0)
        return false;
    const SeparationLut::Block& info = lut.blockInfo[static_cast<std::size_t>(block)];
    const int side = info.split + 1;
    const Coord sr = subCoord(fr, info.split), sg = subCoord(fg, info.split), sb = subCoord(fb, info.split);
    const int stride = lut.blockStride();
    const float* p = lut.blocks.data() + info.offset +
                     static_cast<std::size_t>((sb.i * side + sg.i) * side + sr.i) * stride + first;
    tetraN(p, stride, 1, side, side * side, sr.f, sg.f, sb.f, out, channels);
    return true;
}

} // namespace

bool bakeLutSlices(SeparationLut& lut, const PreviewPipeline& pipeline, int bBegin, int bEnd,
                   const std::atomic<bool>* cancel) {
    const int N = lut.size;
    for (int b = bBegin; b < bEnd; ++b) {
        for (int g = 0; g < N; ++g) {
            if (cancel && cancel->load(std::memory_order_relaxed))
                return false;
            for (int r = 0; r < N; ++r) {
                const std::size_t i = (static_cast<std::size_t>(b) * N + g) * N + r;
                const PipelineColour c = evaluateAt(pipeline, r / double(N - 1), g / double(N - 1), b / double(N - 1));
                const Rgb d = displayOf(c);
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

LutRefiner::LutRefiner(SeparationLut& lut, Options options) : m_lut(lut), m_options(options) {
    const int N = lut.size;
    if (N < 3)
        return;
    const std::size_t n = lut.nodeCount();
    const LutFocus* focus = options.focus && options.focus->size == N ? options.focus : nullptr;
    m_deepRefineDeltaE = focus ? options.focusDeepRefineDeltaE : options.deepRefineDeltaE;
    auto index = [N](int r, int g, int b) { return (static_cast<std::size_t>(b) * N + g) * N + r; };
    // How badly a node's two neighbours along a line predict it: linear interpolation over twice
    // the grid step. Over one step the miss is a quarter of that where the pipeline is smooth, up
    // to a half at a kink. Below kNegligible (encoded sRGB, per channel) the miss is well under
    // 1 ΔE00 even among the darkest colours, and the conversions are skipped: most of the cube.
    constexpr float kNegligible = 0.004f;
    auto miss = [&](std::size_t lo, std::size_t mid, std::size_t hi) {
        const float* d = lut.display.data();
        float m[3], worst = 0;
        for (int c = 0; c < 3; ++c) {
            m[c] = 0.5f * (d[lo * 3 + c] + d[hi * 3 + c]);
            worst = std::max(worst, std::abs(m[c] - d[mid * 3 + c]));
        }
        if (worst < kNegligible)
            return 0.0;
        return deltaE2000(srgbToLab(Rgb{d[mid * 3], d[mid * 3 + 1], d[mid * 3 + 2]}), srgbToLab(Rgb{m[0], m[1], m[2]}));
    };
    std::vector<float> bend(n, 0.f);
    for (int b = 1; b < N - 1; ++b)
        for (int g = 1; g < N - 1; ++g)
            for (int r = 1; r < N - 1; ++r) {
                const std::size_t i = index(r, g, b);
                bend[i] = float(std::max({miss(i - 1, i, i + 1), miss(index(r, g - 1, b), i, index(r, g + 1, b)),
                                          miss(index(r, g, b - 1), i, index(r, g, b + 1)),
                                          miss(index(r - 1, g - 1, b - 1), i, index(r + 1, g + 1, b + 1))}));
            }
    // Stage 1: the cells with a bent corner (nodes on the cube's faces have no second
    // difference, so a cell there counts its inner corners), split in 2, the most bent first
    // while the budget lasts.
    const int C = N - 1;
    std::vector<std::pair<float, std::uint32_t>> bentCells;
    for (int b = 0; b < C; ++b)
        for (int g = 0; g < C; ++g)
            for (int r = 0; r < C; ++r) {
                const std::size_t cell = index(r, g, b);
                if (focus && !focus->covers(cell))
                    continue;
                float worst = 0;
                for (int k = 0; k < 8; ++k)
                    worst = std::max(worst, bend[index(r + (k & 1), g + ((k >> 1) & 1), b + (k >> 2))]);
                if (worst > (focus ? m_options.focusCandidateDeltaE : m_options.candidateDeltaE))
                    bentCells.emplace_back(worst, static_cast<std::uint32_t>(cell));
            }
    std::stable_sort(bentCells.begin(), bentCells.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
    // Stage 1 may take 60 % of the budget; the rest is kept for the cells that halving leaves
    // far off (measured: with the whole budget for stage 1, nothing was left to split in 4,
    // and Monk 06's HPMINDE p99 went from 0.95 to 1.02).
    m_budget = static_cast<std::size_t>(m_options.pointBudget * double(n));
    const auto firstBudget = static_cast<std::size_t>(0.6 * double(m_budget));
    for (const auto& [worst, cell] : bentCells) {
        if (m_points.size() >= firstBudget)
            break;
        m_candidates.push_back(cell);
        addSubNodes(cell, 2);
    }
    m_values.assign(m_points.size() * static_cast<std::size_t>(lut.blockStride()), 0.f);
}

template <typename F>
void LutRefiner::forEachSubNode(std::uint32_t cell, int split, F&& f) const {
    const int N = m_lut.size;
    const int r0 = int(cell % N), g0 = int(cell / N % N), b0 = int(cell / (std::size_t(N) * N));
    const int unit = kMaxSplit / split;
    for (int z = 0; z <= split; ++z)
        for (int y = 0; y <= split; ++y)
            for (int x = 0; x <= split; ++x) {
                const bool corner = (x == 0 || x == split) && (y == 0 || y == split) && (z == 0 || z == split);
                f(x, y, z, corner, r0 * kMaxSplit + x * unit, g0 * kMaxSplit + y * unit, b0 * kMaxSplit + z * unit);
            }
}

void LutRefiner::addSubNodes(std::uint32_t cell, int split) {
    forEachSubNode(cell, split, [&](int, int, int, bool corner, int fr, int fg, int fb) {
        if (!corner) // corners are grid nodes
            pointAt(fr, fg, fb);
    });
}

std::uint64_t LutRefiner::keyOf(int fr, int fg, int fb) const {
    const std::uint64_t fine = static_cast<std::uint64_t>(kMaxSplit) * (m_lut.size - 1) + 1;
    return (static_cast<std::uint64_t>(fb) * fine + static_cast<std::uint64_t>(fg)) * fine + static_cast<std::uint64_t>(fr);
}

std::uint32_t LutRefiner::pointAt(int fr, int fg, int fb) {
    auto [it, inserted] = m_pointOf.try_emplace(keyOf(fr, fg, fb), static_cast<std::uint32_t>(m_points.size()));
    if (inserted)
        m_points.push_back({std::uint16_t(fr), std::uint16_t(fg), std::uint16_t(fb)});
    return it->second;
}

bool LutRefiner::evaluate(const PreviewPipeline& pipeline, std::size_t begin, std::size_t end,
                          const std::atomic<bool>* cancel) {
    const double step = 1.0 / (double(m_lut.size - 1) * kMaxSplit);
    const int stride = m_lut.blockStride();
    end = std::min(end, pointCount());
    for (std::size_t k = begin; k < end; ++k) {
        if (cancel && (k - begin) % 64 == 0 && cancel->load(std::memory_order_relaxed))
            return false;
        const std::size_t p = m_stageBegin + k;
        const auto& q = m_points[p];
        storeBlockValues(evaluateAt(pipeline, q[0] * step, q[1] * step, q[2] * step), m_lut.inks,
                         m_values.data() + p * stride);
    }
    return true;
}

bool LutRefiner::nextStage() {
    if (m_stage != 1)
        return false;
    m_stage = 2;
    const int stride = m_lut.blockStride();
    m_stageBegin = m_points.size();
    std::vector<std::pair<double, std::size_t>> deep; // miss, index into m_refined
    for (std::uint32_t cell : m_candidates) {
        // How far the halved cell's exact sub-nodes are from the grid's interpolation there.
        double worst = 0;
        forEachSubNode(cell, 2, [&](int x, int y, int z, bool corner, int fr, int fg, int fb) {
            if (corner)
                return;
            const float* exact = m_values.data() + std::size_t(m_pointOf.at(keyOf(fr, fg, fb))) * stride;
            float grid[3];
            interpolateGridCell(m_lut, cell, x * 0.5f, y * 0.5f, z * 0.5f, grid, 3);
            worst = std::max(worst, deltaE2000(srgbToLab(Rgb{exact[0], exact[1], exact[2]}),
                                               srgbToLab(Rgb{grid[0], grid[1], grid[2]})));
        });
        if (!(worst > m_options.refineDeltaE))
            continue;
        if (worst > m_deepRefineDeltaE)
            deep.emplace_back(worst, m_refined.size());
        m_refined.emplace_back(cell, 2);
    }
    // Split in 4 where halving is far off, the worst first while the budget lasts.
    std::stable_sort(deep.begin(), deep.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
    for (const auto& [worst, k] : deep) {
        if (m_points.size() >= m_budget)
            break;
        m_refined[k].second = 4;
        addSubNodes(m_refined[k].first, 4);
    }
    m_values.resize(m_points.size() * static_cast<std::size_t>(stride), 0.f);
    return pointCount() > 0;
}

void LutRefiner::apply() {
    SeparationLut& lut = m_lut;
    lut.cellBlock.clear();
    lut.blockInfo.clear();
    lut.blocks.clear();
    if (m_refined.empty())
        return;
    const int stride = lut.blockStride();
    lut.cellBlock.assign(lut.nodeCount(), -1);
    std::size_t floats = 0;
    for (const auto& [cell, split] : m_refined)
        floats += std::size_t(split + 1) * (split + 1) * (split + 1) * stride;
    lut.blocks.reserve(floats);
    for (const auto& refined : m_refined) {
        // Named copies, not a structured binding: clang 14 (the fuzz preset) cannot capture one.
        const std::uint32_t cell = refined.first;
        const int split = refined.second;
        lut.cellBlock[cell] = static_cast<std::int32_t>(lut.blockInfo.size());
        lut.blockInfo.push_back({lut.blocks.size(), split});
        forEachSubNode(cell, split, [&](int x, int y, int z, bool corner, int fr, int fg, int fb) {
            const std::size_t at = lut.blocks.size();
            lut.blocks.resize(at + stride);
            if (corner)
                interpolateGridCell(lut, cell, float(x) / split, float(y) / split, float(z) / split, lut.blocks.data() + at);
            else
                std::copy_n(m_values.data() + std::size_t(m_pointOf.at(keyOf(fr, fg, fb))) * stride, stride,
                            lut.blocks.data() + at);
        });
    }
}

LutFocus LutFocus::empty(int lutSize) {
    LutFocus f;
    f.size = lutSize;
    if (lutSize >= 2) f.used.assign(static_cast<std::size_t>(lutSize) * lutSize * lutSize, 0);
    return f;
}

void LutFocus::add(const Image& part) {
    if (size < 2) return;
    // The cell each pixel samples, exactly as sampleLut and the 8-bit path find it.
    for (std::size_t i = 0; i < part.pixelCount(); ++i) {
        const float* p = part.rgba.data() + i * 4;
        if (!(p[3] > 0.f))
            continue;
        used[locate(p[0], p[1], p[2], size).cell] = 1;
    }
}

LutFocus LutFocus::ofImage(const Image& design, int lutSize) {
    LutFocus f = empty(lutSize);
    f.add(design);
    return f;
}

std::size_t LutFocus::cellCount() const { return static_cast<std::size_t>(std::count(used.begin(), used.end(), 1)); }

Result<SeparationLut> bakeLut(const PreviewPipeline& pipeline, int size, const std::atomic<bool>* cancel,
                           const LutFocus* focus) {
    if (size < 2 || size > 129)
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("LUT size must be between 2 and 129, is %1", size));
    SeparationLut lut = SeparationLut::allocate(size, pipeline.device().inkCount());
    if (!bakeLutSlices(lut, pipeline, 0, size, cancel))
        return makeError(ErrorCode::Cancelled, SKS_MSG("LUT bake cancelled"));
    LutRefiner::Options options;
    options.focus = focus;
    LutRefiner refiner(lut, options);
    do {
        if (!refiner.evaluate(pipeline, 0, refiner.pointCount(), cancel))
            return makeError(ErrorCode::Cancelled, SKS_MSG("LUT bake cancelled"));
    } while (refiner.nextStage());
    refiner.apply();
    return lut;
}

LutSample sampleLut(const SeparationLut& lut, float r, float g, float b) {
    const CellPos c = locate(r, g, b, lut.size);
    float v[5];
    if (!sampleBlock(lut, c.cell, c.fr, c.fg, c.fb, 0, 5, v))
        interpolateGridCell(lut, c.cell, c.fr, c.fg, c.fb, v, 5);
    return {v[0], v[1], v[2], v[3], v[4]};
}

void sampleLutConcentrations(const SeparationLut& lut, float r, float g, float b, float* out) {
    const int N = lut.size;
    const CellPos c = locate(r, g, b, N);
    if (!sampleBlock(lut, c.cell, c.fr, c.fg, c.fb, 5, lut.inks, out))
        tetraN(lut.concentrations.data() + c.cell * lut.inks, lut.inks, 1, N, N * N, c.fr, c.fg, c.fb, out, lut.inks);
}

namespace {

// The 8-bit paths' tables: the grid and the refined blocks' sub-nodes padded to one vector a
// node (V: four floats for the display colour, eight for the preview's five values), per 8-bit
// value the node offset and fraction along one axis (so the inner loop has no multiplications
// or divisions), and GCC vector arithmetic for the four-node blend. Hand-written rather than
// LittleCMS's 8-bit device link: it carries ΔE00 and the gamut flag along, samples the refined
// cells, and is 5-6x faster (BM_LutApplyRgb8_12MP against BM_LittleCmsDeviceLink33_12MP).
template <typename V>
struct Rgb8Tables {
    // The tetrahedron's two intermediate corners, indexed by (fr > fg) | (fg > fb) << 1 |
    // (fr > fb) << 2 (entries 3 and 4 cannot occur): first along the largest fraction, second
    // along the two largest; for a grid of side `side`.
    struct Corners {
        int first[8], second[8], far;
    };
    static Corners cornersFor(int side) {
        const int dr = 1, dg = side, db = side * side;
        return Corners{{db, db, dg, dr, dr, dr, dg, dr},
                       {db + dg, db + dr, dg + db, dr + dg, dr + dg, dr + db, dg + dr, dr + dg},
                       dr + dg + db};
    }
    struct Axis {
        int offR[256], offG[256], offB[256];
        float frac[256];
        Corners corners;
    };

    const SeparationLut& lut;
    std::vector<V> table, blockTable;
    Axis grid;
    Axis sub[2]; // split 2 and split 4
    const std::int32_t* cellBlock = nullptr;

    // fromGrid(node, out), fromBlock(floats, out): one node's values into its vector (vectors are
    // passed by reference throughout: eight floats by value would change the ABI without AVX).
    // valueOf(v): the float an 8-bit value stands for (v / 255 for a file's bytes; the tiles
    // decode v × (1 / 255), which differs in the last bit for some v).
    template <typename FromGrid, typename FromBlock, typename ValueOf>
    Rgb8Tables(const SeparationLut& l, FromGrid fromGrid, FromBlock fromBlock, ValueOf valueOf) : lut(l) {
        const int N = lut.size;
        table.resize(lut.nodeCount());
        for (std::size_t i = 0; i < table.size(); ++i) fromGrid(i, table[i]);
        for (int v = 0; v < 256; ++v) {
            const Coord c = coord(valueOf(v), N);
            grid.offR[v] = c.i;
            grid.offG[v] = c.i * N;
            grid.offB[v] = c.i * N * N;
            grid.frac[v] = c.f;
        }
        grid.corners = cornersFor(N);
        const int stride = lut.blockStride();
        blockTable.resize(lut.blocks.size() / std::size_t(stride));
        for (std::size_t i = 0; i < blockTable.size(); ++i) fromBlock(lut.blocks.data() + i * stride, blockTable[i]);
        for (int k = 0; k < 2; ++k) {
            const int split = k == 0 ? 2 : 4, side = split + 1;
            for (int v = 0; v < 256; ++v) {
                const Coord c = subCoord(grid.frac[v], split);
                sub[k].offR[v] = c.i;
                sub[k].offG[v] = c.i * side;
                sub[k].offB[v] = c.i * side * side;
                sub[k].frac[v] = c.f;
            }
            sub[k].corners = cornersFor(side);
        }
        cellBlock = lut.cellBlock.empty() ? nullptr : lut.cellBlock.data();
    }

    // c = (1 − f1) c000 + (f1 − f2) c1 + (f2 − f3) c2 + f3 c111 for the fractions sorted
    // f1 ≥ f2 ≥ f3, the tetrahedron chosen branch-free (photos make the branches unpredictable):
    // the ordering of the three fractions indexes the two intermediate corners. The same weights,
    // products and sums in the same order as tetraN's, so the same floats as sampleLut.
    static void blend(const V* base, float fr, float fg, float fb, const Corners& k, V& out) {
        const int order = (fr > fg) | ((fg > fb) << 1) | ((fr > fb) << 2);
        const float f1 = std::max(fr, std::max(fg, fb)), f3 = std::min(fr, std::min(fg, fb));
        const float f2 = std::max(std::min(fr, fg), std::min(std::max(fr, fg), fb)); // the median, exactly
        const V c0 = base[0], c1 = base[k.first[order]], c2 = base[k.second[order]], c3 = base[k.far];
        out = (1 - f1) * c0 + (f1 - f2) * c1 + (f2 - f3) * c2 + f3 * c3;
    }

    // The interpolated node values at an 8-bit colour, from the refined cell where there is one.
    void at(const std::uint8_t* s, V& out) const {
        const std::size_t node = std::size_t(grid.offR[s[0]] + grid.offG[s[1]] + grid.offB[s[2]]);
        if (cellBlock && cellBlock[node] >= 0) {
            // A refined cell (rare, so the branch predicts well): its sub-cell instead.
            const SeparationLut::Block& info = lut.blockInfo[std::size_t(cellBlock[node])];
            const Axis& sc = sub[info.split == 4 ? 1 : 0];
            const V* base = blockTable.data() + info.offset / std::size_t(lut.blockStride()) +
                            (sc.offR[s[0]] + sc.offG[s[1]] + sc.offB[s[2]]);
            blend(base, sc.frac[s[0]], sc.frac[s[1]], sc.frac[s[2]], sc.corners, out);
            return;
        }
        blend(table.data() + node, grid.frac[s[0]], grid.frac[s[1]], grid.frac[s[2]], grid.corners, out);
    }
};

typedef float v4 __attribute__((vector_size(16)));
typedef float v8 __attribute__((vector_size(32)));

// Encoded sRGB 0–1 to 8 bits as the tiles hold it: clamped, rounded.
inline std::uint8_t toByte(float v) { return std::uint8_t(std::clamp(v, 0.f, 1.f) * 255.f + 0.5f); }

} // namespace

void applyLutRgb8(const SeparationLut& lut, const std::uint8_t* src, std::uint8_t* dst, std::size_t pixels,
                  int srcChannels, int dstChannels) {
    const Rgb8Tables<v4> tables(
        lut,
        [&](std::size_t i, v4& o) { o = v4{lut.display[i * 3] * 255.f, lut.display[i * 3 + 1] * 255.f, lut.display[i * 3 + 2] * 255.f, 0.f}; },
        [](const float* v, v4& o) { o = v4{v[0] * 255.f, v[1] * 255.f, v[2] * 255.f, 0.f}; },
        [](int v) { return v / 255.f; });
    for (std::size_t p = 0; p < pixels; ++p) {
        const std::uint8_t* s = src + p * srcChannels;
        std::uint8_t* d = dst + p * dstChannels;
        v4 out;
        tables.at(s, out);
        out += 0.5f;
        d[0] = static_cast<std::uint8_t>(out[0]);
        d[1] = static_cast<std::uint8_t>(out[1]);
        d[2] = static_cast<std::uint8_t>(out[2]);
        if (dstChannels == 4)
            d[3] = srcChannels == 4 ? s[3] : 255;
    }
}

struct PreviewKernel8::Tables : Rgb8Tables<v8> {
    using Rgb8Tables<v8>::Rgb8Tables;
};

PreviewKernel8::PreviewKernel8(const SeparationLut& lut, const Lab& bareSkin) {
    m_tables = std::make_unique<const Tables>(
        lut,
        [&](std::size_t i, v8& o) {
            o = v8{lut.display[i * 3], lut.display[i * 3 + 1], lut.display[i * 3 + 2], lut.deltaE00[i], lut.inGamut[i], 0.f, 0.f, 0.f};
        },
        [](const float* v, v8& o) { o = v8{v[0], v[1], v[2], v[3], v[4], 0.f, 0.f, 0.f}; },
        [](int v) { return v * (1.f / 255.f); });
    for (int v = 0; v < 256; ++v) m_alpha[std::size_t(v)] = v * (1.f / 255.f);
    const Rgb bare = clampUnit(labToSrgb(bareSkin));
    m_bareLinear = srgbDecode(bare);
    m_bareBytes = {toByte(float(bare.r)), toByte(float(bare.g)), toByte(float(bare.b))};
}

PreviewKernel8::~PreviewKernel8() = default;

void PreviewKernel8::apply(const std::uint8_t* rgba, std::size_t pixels, std::uint8_t* predicted, float* deltaE00,
                           std::uint8_t* outOfGamut, PreviewStats& stats, std::size_t& outOfGamutPixels) const {
    // What applyLutRows gives for the tiles' 8-bit pixels (their floats are v × (1 / 255), as
    // TiledImage decodes them), each step in the same order, so the same floats (the blend is
    // sampleLut's, see Rgb8Tables::blend) and the same tests of alpha.
    const Tables& t = *m_tables;
    PreviewStats s;
    std::size_t oog = 0;
    for (std::size_t p = 0; p < pixels; ++p) {
        const std::uint8_t* px = rgba + p * 4;
        const float a = m_alpha[px[3]];
        if (deltaE00) deltaE00[p] = 0.f; // where alpha < 0.5, as applyLutRows leaves them
        if (outOfGamut) outOfGamut[p] = 0;
        if (!(a > 0.f)) {
            if (predicted) {
                std::uint8_t* o = predicted + p * 4;
                o[0] = m_bareBytes[0], o[1] = m_bareBytes[1], o[2] = m_bareBytes[2], o[3] = 255;
            }
            continue;
        }
        v8 v;
        t.at(px, v);
        if (predicted) {
            std::uint8_t* o = predicted + p * 4;
            if (a >= 1.f) {
                o[0] = toByte(v[0]), o[1] = toByte(v[1]), o[2] = toByte(v[2]);
            } else {
                const Rgb c = overSkin(v[0], v[1], v[2], a, m_bareLinear);
                o[0] = toByte(float(c.r)), o[1] = toByte(float(c.g)), o[2] = toByte(float(c.b));
            }
            o[3] = 255;
        }
        if (a >= 0.5f) { // as applyLutRows counts
            const float de = std::max(0.f, v[3]);
            const bool out = v[4] < 0.5f;
            if (deltaE00) deltaE00[p] = de;
            if (outOfGamut) outOfGamut[p] = out ? 1 : 0;
            oog += out;
            s.pixels += 1;
            s.sumDeltaE00 += de;
            s.sumSquaredDeltaE00 += double(de) * de;
            s.maxDeltaE00 = std::max(s.maxDeltaE00, double(de));
        }
    }
    stats.merge(s);
    outOfGamutPixels += oog;
}

PreviewImages PreviewImages::allocate(int width, int height) {
    PreviewImages p;
    p.predicted = Image::filled(width, height, 0, 0, 0, 1);
    p.deltaE00.assign(p.predicted.pixelCount(), 0.f);
    p.outOfGamut.assign(p.predicted.pixelCount(), 0);
    return p;
}

void applyLutRows(const SeparationLut& lut, const Lab& bareSkin, const Image& design, int y0, int y1,
                  PreviewImages& out, PreviewStats& stats, int outRow0) {
    const Rgb bare = clampUnit(labToSrgb(bareSkin));
    const Rgb bareLinear = srgbDecode(bare);
    for (int y = y0; y < y1; ++y)
        for (int x = 0; x < design.width; ++x) {
            const float* p = design.pixel(x, y);
            float* o = out.predicted.pixel(x, y - outRow0);
            const std::size_t i = static_cast<std::size_t>(y - outRow0) * design.width + x;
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
                const Rgb c = overSkin(s.r, s.g, s.b, a, bareLinear);
                o[0] = float(c.r);
                o[1] = float(c.g);
                o[2] = float(c.b);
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

Image heatMapRows(const std::vector<float>& deltaE00, const Image& design, int y0, int rows) {
    Image out = Image::filled(design.width, rows, 0.2f, 0.2f, 0.2f, 1.f);
    const std::size_t first = std::size_t(y0) * std::size_t(design.width);
    for (std::size_t i = 0; i < out.pixelCount(); ++i) {
        if (!(design.rgba[(first + i) * 4 + 3] >= 0.5f))
            continue;
        const Rgb c = heatColour(deltaE00[i]);
        out.rgba[i * 4 + 0] = float(c.r);
        out.rgba[i * 4 + 1] = float(c.g);
        out.rgba[i * 4 + 2] = float(c.b);
    }
    return out;
}

Image heatMapImage(const PreviewImages& images, const Image& design) { return heatMapRows(images.deltaE00, design, 0, design.height); }

Status writeCubeFile(const std::string& path, const SeparationLut& lut, const std::string& title) {
    std::ostringstream os;
    os << "# Skin-Screen Studio soft-proof LUT: encoded sRGB in, predicted healed tattoo out\n";
    std::string t = title;
    std::replace(t.begin(), t.end(), '"', '\'');
    os << "TITLE \"" << t << "\"\nLUT_3D_SIZE " << lut.size << "\nDOMAIN_MIN 0 0 0\nDOMAIN_MAX 1 1 1\n";
    for (std::size_t i = 0; i < lut.nodeCount(); ++i)
        os << formatFixed(lut.display[i * 3], 6) << ' ' << formatFixed(lut.display[i * 3 + 1], 6) << ' '
           << formatFixed(lut.display[i * 3 + 2], 6) << '\n';
    return writeFileAtomically(path, os.str());
}

} // namespace skinscreen
