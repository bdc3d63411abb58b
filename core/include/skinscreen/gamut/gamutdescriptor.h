#pragma once
// The tattoo gamut of a device on a substrate (method §5) and its boundary descriptor.
//
// The reachable colours are sampled over the liftoff range (every ink off or at 0.5–2.4 mm in
// 0.1 mm steps, Σ c ≤ 1) and summarised by *segment extrema* in LCh: for every hue sector and
// lightness slab the smallest and largest chroma reached. That keeps the real, non-convex shape
// (a convex hull overstates a skin gamut), and an interval rather than a maximum also describes
// gamuts that do not contain the neutral axis, as on dark skins, where every colour leans toward
// the skin's own hue. Queries interpolate bilinearly between sector centres.

#include <skinscreen/colorimetry/color.h>
#include <skinscreen/common/executor.h>
#include <skinscreen/km/mixing.h>

#include <atomic>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace skinscreen {

class Separator;

struct GamutSamplingOptions {
    double liftoffStepMm = 0.1; ///< liftoff levels from the minimum to the maximum liftoff
    /// Above this many combinations the step is widened (more than four inks).
    std::size_t maxCombinations = 400000;
    /// Further mixtures at continuous liftoffs between the grid levels.
    std::size_t interiorSamples = 150000;
    /// Polled every few thousand mixtures: once set, the sampling stops (what it has is partial).
    const std::atomic<bool>* cancel = nullptr;
    /// fromDevice's mapping core: each cell's outer bound found to 1/2^n of its interval.
    int coreBisections = 7;
    /// The mapping core's separations stop once a step gains less than this share of the error
    /// left (SeparationOptions::relativeCostTolerance; 0: the preview's own, tight, solve).
    double coreRelativeTolerance = 0.0;
    /// Whether GamutSamples keeps each mixture's concentrations (fromDevice needs only the
    /// colours: a heap vector a mixture, 40 MB for the full sampling, left in the threads'
    /// malloc arenas when sampled on an executor).
    bool keepConcentrations = true;

    /// About a tenth of the mixtures (liftoff levels 0.3 mm apart, 20,000 interior ones) and a
    /// mapping core to 1/32 of each cell, its separations stopped at a gain under 1e-4 of the
    /// error left (most of its targets lie outside the gamut, where the tight solve ran to its
    /// last iteration; the sketch's table did not change to 0.01 ΔE00): the studio's sketch of a
    /// skin it has not seen, its 13³ table in 31–77 ms on two threads while the full gamut is built
    /// (BM_FirstTableOfANewSkin; 46–97 ms for a 17³ one with the tight core).
    /// Measured on Monk 02, 05, 08 and CIE TCS 13 against the full sampling, the 17³ tables
    /// differ by 0.14–1.09 ΔE00 mean (Direct), 0.16–1.08 (SGCK), 0.28–0.57 (HPMINDE), the dark
    /// Monk 08 most, up to 7.9 at the gamut's edge.
    static GamutSamplingOptions sketch();
};

/// Every reachable mixture of the sampling grid and its colour.
struct GamutSamples {
    std::vector<Lab> colours;
    std::vector<Concentrations> concentrations;
};
GamutSamples sampleGamut(const Mixer& mixer, const Device& device, const GamutSamplingOptions& options = {});
/// The same samples in the same order, in pieces on `executor`.
GamutSamples sampleGamut(const Mixer& mixer, const Device& device, const GamutSamplingOptions& options, Executor& executor);

class GamutDescriptor {
public:
    static constexpr int kHueSectors = 72;      // 5° each
    static constexpr double kLightnessStep = 2; // L* per slab
    static constexpr int kLightnessSlabs = 50;

    /// Builds the descriptor from sampled colours; `white` is the bare substrate.
    static GamutDescriptor fromSamples(const std::vector<Lab>& colours, const Lab& white);
    /// Samples the device on the substrate (D65, 2°), builds the descriptor and its mapping core
    /// (buildMappingCore) for the separation the preview pipeline uses.
    /// Cancelled (`cancel` set): a partial descriptor, not to be used.
    static GamutDescriptor fromDevice(const Device& device, const Substrate& substrate, const std::atomic<bool>* cancel = nullptr);
    /// The same from `sampling`'s mixtures, the mapping core's hue sectors on `executor`.
    static GamutDescriptor fromDevice(const Device& device, const Substrate& substrate, const GamutSamplingOptions& sampling,
                                      Executor& executor);

    /// The part of this gamut that focal-point mapping (Direct, Adapted, Morph, SGCK) maps onto.
    ///
    /// The descriptor itself errs outward so that it contains every reachable colour (the
    /// out-of-gamut flag, HPMINDE's "in-gamut colours are untouched", volume and coverage need
    /// that): fromSamples() grows every cell by one cell. A mapped colour in that margin cannot
    /// be reproduced; the separation then lands on another colour, and which one changes
    /// abruptly from one input colour to the next, so that neither the preview nor a baked LUT
    /// can follow. The core narrows every cell's outer chroma bound to what the separation
    /// reproduces at the cell's centre (within `tolerance` ΔE*ab), wherever it reproduces the
    /// inner bound. A subset of this gamut; without a core (fromSamples), this gamut itself.
    const GamutDescriptor& mappingCore() const { return m_core ? *m_core : *this; }
    bool hasMappingCore() const { return m_core != nullptr; }
    /// Builds the mapping core from `separator` (a Separator for this device and substrate, with
    /// SeparationOptions::preview()) and keeps it. `tolerance` in ΔE*ab.
    /// The core's hue sectors an item on `executor` when given (the same cells: each sector is its
    /// own), else on the calling thread; each cell's outer bound to 1/2^bisections of its interval.
    void buildMappingCore(const Separator& separator, double tolerance = kCoreToleranceDeltaE,
                          const std::atomic<bool>* cancel = nullptr, Executor* executor = nullptr, int bisections = 7);
    static constexpr double kCoreToleranceDeltaE = 0.3; ///< ΔE*ab between a cell's point and its separation

    /// Whether a colour is inside, with `chromaTolerance` of slack (ΔE*ab) on the chroma bounds.
    bool contains(const Lab& lab, double chromaTolerance = 1e-6) const;
    /// The chroma interval [Cmin, Cmax] at lightness L and hue (degrees); nullopt where empty.
    std::optional<std::pair<double, double>> chromaRange(double L, double hueDeg) const;
    /// The lightness interval the gamut covers at a hue.
    std::pair<double, double> lightnessRange(double hueDeg) const;
    /// The point of largest chroma at a hue (L*, C*).
    std::pair<double, double> cusp(double hueDeg) const;

    /// The last in-gamut point on the segment from `inside` toward `toward` (which is returned
    /// itself when inside). nullopt if `inside` is not in the gamut.
    std::optional<Lab> boundaryAlong(const Lab& inside, const Lab& toward) const;
    /// The nearest in-gamut point in the same hue plane (Euclidean in L–C): HPMINDE's target.
    Lab nearestInHuePlane(const Lab& lab) const;
    /// The in-gamut colour nearest (ΔE*ab) to the neutral (L, 0, 0): that neutral itself where
    /// the gamut holds it. Where a hue has no meaning, this is HPMINDE's target (GamutMapper).
    Lab nearestToNeutral(double L) const;

    /// A focal point for mapping at lightness L: the neutral (L, 0, 0) where the gamut holds it,
    /// else the centroid of the gamut's colours near that lightness (dark skins). Depends on L
    /// only, so lines toward it vary smoothly with hue.
    Lab focalPoint(double L) const;

    double lightnessMin() const { return m_lMin; }
    double lightnessMax() const { return m_lMax; }
    const Lab& white() const { return m_white; }
    /// Volume in ΔE*ab³ (cubic CIELAB units).
    double volume() const;
    /// Share of the sRGB cube's colours inside the gamut (a 17³ grid).
    double srgbCoverage() const;
    /// The white's distance from the centre of the a*b* footprint over the footprint's mean
    /// radius: 0 when the white sits in the middle, toward 1 as it reaches the edge.
    double whiteOffset() const { return m_whiteOffset; }
    /// The a*b* footprint outline as seen from the white (one point per 5° direction): the
    /// farthest sampled colour in each direction.
    const std::vector<std::pair<double, double>>& footprint() const { return m_footprint; }

private:
    // fromSamples' steps after binning the samples.
    void closeSamplingGaps(const std::vector<double>& reachOut);
    void smoothAcrossHueAndChroma();
    void footprintFromWhite(const std::vector<Lab>& colours, const Lab& white);
    struct Cell {
        float cMin = 0, cMax = -1; // cMax < 0: empty
        bool empty() const { return cMax < 0; }
    };
    const Cell& cell(int h, int l) const { return m_cells[static_cast<std::size_t>(h * kLightnessSlabs + l)]; }
    Cell& cell(int h, int l) { return m_cells[static_cast<std::size_t>(h * kLightnessSlabs + l)]; }

    std::vector<Cell> m_cells;
    std::shared_ptr<const GamutDescriptor> m_core;
    std::vector<std::pair<float, float>> m_hueLightness; // per sector: L min, L max
    std::vector<std::pair<float, float>> m_cusps;        // per sector: L, C
    std::vector<std::pair<double, double>> m_slabCentres; // per slab: mean a*, b* (NaN: empty)
    std::vector<bool> m_axisReached;                       // per 0.5 L*: neutral usable as focal
    bool axisReachedAt(double L) const;
    /// chromaRange() with the hue's lightness range [lo, hi] already known.
    std::optional<std::pair<double, double>> chromaRangeWithin(double L, double hueDeg, double lo, double hi) const;
    /// The squared L–C distance to, and the point of, the nearest in-gamut point of one hue
    /// plane to (L, C) in it (distance 1e300 where the plane is empty).
    std::pair<double, LCh> nearestInPlane(double L, double C, double hueDeg) const;
    Lab insideOrOnBoundary(const LCh& q) const;
    double m_lMin = 0, m_lMax = 0;
    double m_chromaMax = 0; // the largest chroma bound of any cell (the core's is no larger)
    Lab m_white;
    double m_whiteOffset = 0;
    std::vector<std::pair<double, double>> m_footprint;
};

} // namespace skinscreen
