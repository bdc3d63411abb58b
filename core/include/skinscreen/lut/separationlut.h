#pragma once
// The preview baked into a 3D lookup table over the encoded-sRGB cube (33³ by default, 65³ for
// more accuracy). Each node holds the predicted display colour, ΔE00 intended vs predicted,
// whether the intended colour is in the skin's gamut, and the ink concentrations and liftoffs.
// Applying it uses tetrahedral interpolation (as OpenColorIO and LittleCMS do). The core starts
// no threads: bakeLutSlices(), LutRefiner::evaluate() and applyLutRows() take a range so callers
// split the work.
//
// Where the pipeline bends faster than the grid can follow (on dark skins, the narrow top of the
// gamut that light colours are compressed into), the table is refined locally (LutRefiner):
// cells where the grid misses the pipeline are split in 2 or 4 per axis and their sub-nodes
// evaluated exactly, so the table there is as accurate as a 2 or 4 times finer grid at a
// fraction of its cost; where the preview knows its design, only in the cells the design's colours
// fall in (LutFocus). Refined cells hold every channel but the liftoffs (nothing samples
// those; jobs take concentrations). A refined cell's faces are exact, so where it meets an
// unrefined cell the two can differ by what the unrefined cell's interpolation misses on that
// face: small, as that cell's neighbourhood showed no bend worth refining (or the budget ran
// out). A .cube export carries the grid.

#include <skinscreen/io/image.h>
#include <skinscreen/lut/previewpipeline.h>
#include <skinscreen/lut/previewstats.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace skinscreen {

struct SeparationLut {
    int size = 0;
    int inks = 0;
    // Node (r, g, b) is at index (b · size + g) · size + r: red varies fastest, as in .cube.
    std::vector<float> display;        ///< 3 per node, encoded sRGB of the prediction, clipped
    std::vector<float> deltaE00;       ///< 1 per node
    std::vector<float> inGamut;        ///< 1 per node: 1 inside the skin's gamut, 0 outside
    std::vector<float> concentrations; ///< inks per node
    std::vector<float> liftoffsMm;     ///< inks per node, 0 where the ink is off

    // Local refinement (empty when no cell is refined). A cell is named by its lowest node.
    struct Block {
        std::size_t offset; ///< first float in `blocks`
        int split;          ///< sub-cells per axis: 2 or 4
    };
    std::vector<std::int32_t> cellBlock; ///< per node: the block of the cell it is the lowest node of, or −1
    std::vector<Block> blockInfo;
    /// Per block (split + 1)³ sub-nodes, red fastest, blockStride() floats each: display (3),
    /// ΔE00, in-gamut, concentrations (inks).
    std::vector<float> blocks;

    static SeparationLut allocate(int size, int inks);
    std::size_t nodeCount() const { return static_cast<std::size_t>(size) * size * size; }
    int blockStride() const { return 5 + inks; }
    std::size_t refinedCells() const { return blockInfo.size(); }
};

/// The grid cells a design's colours fall in: its footprint in the RGB cube, for a LUT of one
/// size. The refinement then spends its evaluations where the design is (LutRefiner::Options).
/// Transparent pixels show the bare skin and do not count.
struct LutFocus {
    int size = 0;
    std::vector<std::uint8_t> used; ///< per cell, named by its lowest node: 1 where a pixel falls
    static LutFocus ofImage(const Image& design, int lutSize);
    /// An empty footprint for a LUT of `lutSize`, to add() a design to part by part (its tiles).
    static LutFocus empty(int lutSize);
    /// The cells of `part`'s pixels added (ofImage of a whole is its parts' added).
    void add(const Image& part);
    bool covers(std::size_t cell) const { return cell < used.size() && used[cell] != 0; }
    std::size_t cellCount() const;
};

/// Bakes the nodes with blue index in [bBegin, bEnd). False if cancelled.
bool bakeLutSlices(SeparationLut& lut, const PreviewPipeline& pipeline, int bBegin, int bEnd,
                   const std::atomic<bool>* cancel = nullptr);

/// Refines a baked grid in two stages of exact evaluations, which callers may spread over
/// threads (evaluate() is safe on disjoint ranges):
///   1. candidates: cells with a corner that its two neighbours along an axis or the grey
///      diagonal predict worse than `candidateDeltaE` (ΔE00, from the grid alone), most bent
///      first; their halved sub-nodes are evaluated;
///   2. the candidates whose halved sub-nodes the grid misses by more than `refineDeltaE` keep
///      the halving, those missed by more than `deepRefineDeltaE` are split in 4 (worst first).
/// The stages stop at `pointBudget` evaluations, which bounds the bake time.
/// Use: LutRefiner r(lut); do r.evaluate(pipeline, 0, r.pointCount()); while (r.nextStage());
///      r.apply();
class LutRefiner {
public:
    struct Options {
        double candidateDeltaE = 2.0;
        double refineDeltaE = 0.4;
        double deepRefineDeltaE = 2.0;
        /// At most this many evaluations, as a share of the grid's nodes (stage 1 takes up to
        /// 60 % of it): 0.3 keeps a 33³ bake within half a second on two cores
        /// (BM_LutBake_TwoThreads; a refined point costs about twice a grid node, being where
        /// the mapping and the separation work hardest).
        double pointBudget = 0.3;
        /// With a design's footprint (LutFocus), only the cells its colours fall in are
        /// candidates, from a bend of focusCandidateDeltaE, and they are split in 4 beyond
        /// focusDeepRefineDeltaE (both ΔE00, like the three above): the budget the whole cube would share goes to the few hundred
        /// cells a design uses (measured on Monk 08 and 10: every SGCK and HPMINDE case within
        /// p99 1.0 ΔE00, against 6 of 12 refining the whole cube). Read by the constructor only;
        /// a footprint of another LUT size is ignored (the whole cube is refined).
        const LutFocus* focus = nullptr;
        double focusCandidateDeltaE = 0.5;
        double focusDeepRefineDeltaE = 1.0;
    };
    static constexpr int kMaxSplit = 4;

    /// `lut`, with its grid baked, must outlive the refiner; apply() writes into it.
    explicit LutRefiner(SeparationLut& lut) : LutRefiner(lut, Options{}) {}
    LutRefiner(SeparationLut& lut, Options options);

    /// Points to evaluate in the current stage.
    std::size_t pointCount() const { return m_points.size() - m_stageBegin; }
    /// Evaluates the current stage's points [begin, end). False if cancelled.
    bool evaluate(const PreviewPipeline& pipeline, std::size_t begin, std::size_t end,
                  const std::atomic<bool>* cancel = nullptr);
    /// After stage 1 is evaluated: chooses which candidates keep their halving and which are
    /// split in 4, and starts stage 2. False when there is nothing more to evaluate.
    bool nextStage();
    /// Writes the refined blocks into the LUT.
    void apply();

    std::size_t candidateCount() const { return m_candidates.size(); }
    std::size_t evaluatedCount() const { return m_points.size(); }

private:
    // Sub-node coordinates are in units of 1 / (kMaxSplit (size − 1)) of the RGB cube.
    std::uint32_t pointAt(int fr, int fg, int fb);
    std::uint64_t keyOf(int fr, int fg, int fb) const;
    void addSubNodes(std::uint32_t cell, int split);
    /// f(x, y, z, corner, fr, fg, fb) for each sub-node of `cell` split `split` times.
    template <typename F>
    void forEachSubNode(std::uint32_t cell, int split, F&& f) const;

    SeparationLut& m_lut;
    Options m_options;
    int m_stage = 1;
    std::vector<std::uint32_t> m_candidates;
    std::vector<std::pair<std::uint32_t, int>> m_refined; ///< cell, split
    std::vector<std::array<std::uint16_t, 3>> m_points;
    std::vector<float> m_values; ///< blockStride() floats per point
    std::size_t m_stageBegin = 0;
    std::size_t m_budget = 0;
    double m_deepRefineDeltaE = 0;
    std::unordered_map<std::uint64_t, std::uint32_t> m_pointOf;
};

/// The whole table, refinement included, on the calling thread. size in [2, 129]. With a
/// `focus` (of the same size), the refinement goes where that design's colours are.
Result<SeparationLut> bakeLut(const PreviewPipeline& pipeline, int size = 33,
                           const std::atomic<bool>* cancel = nullptr, const LutFocus* focus = nullptr);

struct LutSample {
    float r, g, b;  ///< predicted display colour
    float deltaE00; ///< intended vs predicted
    float inGamut;  ///< < 0.5: the intended colour cannot be tattooed on this skin
};
/// Tetrahedral interpolation at an encoded sRGB colour (components clamped to [0, 1]).
LutSample sampleLut(const SeparationLut& lut, float r, float g, float b);
/// The ink concentrations at a colour (lut.inks values into `out`), tetrahedral like sampleLut.
/// Concentrations, not liftoffs, are interpolated: a liftoff has no meaning where an ink is off.
void sampleLutConcentrations(const SeparationLut& lut, float r, float g, float b, float* out);

/// RGB8 fast path for display: `pixels` pixels of `srcChannels` bytes (3 or 4, RGB first) to
/// `dstChannels` bytes (3 or 4; alpha copied or 255).
void applyLutRgb8(const SeparationLut& lut, const std::uint8_t* src, std::uint8_t* dst, std::size_t pixels,
                  int srcChannels, int dstChannels);

/// The preview of 8-bit RGBA pixels as the tiles keep it: the floats applyLutRows gives for
/// them, the prediction quantized to 8-bit sRGB, at about the speed of the 8-bit display path. Built once per table (its own copy of the grid, 32 bytes a node); thread-safe.
class PreviewKernel8 {
public:
    PreviewKernel8(const SeparationLut& lut, const Lab& bareSkin);
    ~PreviewKernel8();
    PreviewKernel8(const PreviewKernel8&) = delete;
    PreviewKernel8& operator=(const PreviewKernel8&) = delete;

    /// `pixels` RGBA8 pixels (encoded sRGB, straight alpha; v stands for v × (1 / 255), as
    /// TiledImage decodes it) into the planes that are not null:
    /// the prediction (RGBA8, opaque: the skin where no ink), ΔE00 and the out-of-gamut flag (0
    /// where alpha < 0.5); the statistics of the pixels with alpha ≥ 0.5 are added to `stats`,
    /// and those that cannot show to `outOfGamutPixels`.
    void apply(const std::uint8_t* rgba, std::size_t pixels, std::uint8_t* predicted, float* deltaE00,
               std::uint8_t* outOfGamut, PreviewStats& stats, std::size_t& outOfGamutPixels) const;

private:
    struct Tables;
    std::unique_ptr<const Tables> m_tables;
    Rgb m_bareLinear;
    std::array<std::uint8_t, 3> m_bareBytes{};
    std::array<float, 256> m_alpha{};
};

/// Per-pixel outputs of a preview: the healed prediction, ΔE00 and the out-of-gamut mask.
struct PreviewImages {
    Image predicted;
    std::vector<float> deltaE00; ///< per pixel (0 where no ink)
    std::vector<std::uint8_t> outOfGamut; ///< per pixel, 1 where the design colour cannot show
    static PreviewImages allocate(int width, int height);
};
/// A prediction (encoded sRGB) at partial alpha `a` over the bare skin (linear light), encoded:
/// the design's anti-aliased edges, as applyLutRows, PreviewKernel8 and the ageing's today blend them.
inline Rgb overSkin(float r, float g, float b, float a, const Rgb& bareLinear) {
    const Rgb lin = srgbDecode(Rgb{r, g, b});
    return {srgbEncode(a * lin.r + (1 - a) * bareLinear.r), srgbEncode(a * lin.g + (1 - a) * bareLinear.g),
            srgbEncode(a * lin.b + (1 - a) * bareLinear.b)};
}

/// Applies the LUT to rows [y0, y1) of a design (8/16-bit or float, as float RGBA). Transparent
/// pixels show the bare skin; partial alpha blends prediction and skin in linear light.
/// `outRow0`: the design row that `out`'s first row holds (a band of a larger design).
void applyLutRows(const SeparationLut& lut, const Lab& bareSkin, const Image& design, int y0, int y1,
                  PreviewImages& out, PreviewStats& stats, int outRow0 = 0);

/// A ΔE00 heat map colour: 0 dark blue, 2 green, 5 yellow, ≥ 10 red (encoded sRGB).
Rgb heatColour(double deltaE00);
/// Renders the heat map of `images` as an opaque image.
Image heatMapImage(const PreviewImages& images, const Image& design);
/// The heat map of design rows [y0, y0 + rows) from their ΔE00 plane (`deltaE00`: those rows,
/// row-major): what heatMapImage gives for them, for a prediction computed a band at a time.
Image heatMapRows(const std::vector<float>& deltaE00, const Image& design, int y0, int rows);

/// Writes the display part of the LUT as an Adobe/Resolve `.cube` 3D LUT (LUT_3D_SIZE,
/// DOMAIN 0–1, red fastest), atomically. Hand-written because OpenColorIO's Baker bakes an OCIO
/// processor, not a table we already have; the test reads the file back through OCIO.
Status writeCubeFile(const std::string& path, const SeparationLut& lut, const std::string& title);

} // namespace skinscreen
