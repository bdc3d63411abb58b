#pragma once
// Ageing (method §11): how the tattoo will look in years, on the ink concentrations where ageing
// acts, then through the same Kubelka–Munk model on the skin.
//
// - Spreading: diffusion of each ink's concentration map at the tattoo's physical size, a
//   Gaussian of σ(t) = σ₁₀ · √(t / 10 years) (σ₁₀ = 0.4 mm by default: I. Eames, Mathematics
//   Today 2011; an adjustable assumption). It conserves each ink's total.
// - Fading: first-order loss c_i(t) = c_i(0) · 2^(−t / T_i), a half-life T_i per ink (the device
//   file's, else an assumption from the ink's colour: yellows and reds fade first, black last),
//   shortened by the sun (none ×1, low ×1.5, high ×3 the rate).
// - The skin is unchanged unless asked: then the aged ink is coloured on the skin of that age.
// The aged colour of a pixel is the model's colour of its aged ink, moved by how far today's
// preview is from the model there: Lab_aged = L(c_aged) + (Lab_today − L(c_today)), that
// difference capped at 3 CIELAB units (at a soft edge the preview blends light, not ink), with L
// the model's colour of a concentration vector on this skin (a table, so that a slider step is
// quick). Where nothing changed the pixel is today's, so year 0 is today's preview exactly.
//
// Details at risk: each region of one dominant ink (a line, a dot) and each region of bare skin
// between inks (a gap) whose contrast with the ring of skin or ink round it (within 2σ), in ink
// concentration (a line's own ink; a gap's total), falls below half of today's at its best-kept
// pixel. A bar's middle keeps erf(w / (2√2 σ)) of its ink, so lines thinner and gaps narrower
// than about 1.35 σ(t) go first; the ring's own gain of ink makes it somewhat stricter.

#include <skinscreen/common/executor.h>
#include <skinscreen/common/result.h>
#include <skinscreen/io/image.h>
#include <skinscreen/km/mixing.h>
#include <skinscreen/lut/separationlut.h>

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace skinscreen {

enum class SunExposure { None, Low, High };
std::string toString(SunExposure sun);
std::optional<SunExposure> parseSunExposure(std::string_view text);
/// How much faster the inks fade in this sun (1, 1.5, 3: assumptions, docs/user-guide.md).
double sunRateFactor(SunExposure sun);

struct AgeingSettings {
    double sigma10Mm = 0.4; ///< the spread's σ after 10 years
    SunExposure sun = SunExposure::Low;
    bool spread = true;
    bool fade = true;
    /// Per ink id, its half-life in years (in sun "none"); an ink without one takes the device's
    /// or the default for its colour (defaultHalfLifeYears).
    std::vector<std::pair<std::string, double>> halfLifeYears;
    /// Every ink's fading rate times this (1: the half-lives as they are): what a fit to the
    /// client's own old tattoo finds (fitAgeing).
    double fadeScale = 1.0;
    /// The skin at that age when it is asked to change (a tan, a lighter skin): a substrate id;
    /// empty: the skin is left as it is.
    std::string agedSkinId;
    bool operator==(const AgeingSettings&) const = default;

    /// σ(t) in mm (0 when spreading is off).
    double sigmaMm(double years) const;
    /// The half-life of ink `i` of `device` in years, before the sun (the override, else the
    /// device's, else the default for its colour).
    double halfLife(const Device& device, int ink) const;
    /// What is left of ink `i` after `years` (1 when fading is off).
    double remaining(const Device& device, int ink, double years) const;
};

/// The assumed half-life of an ink from its colour on white: black and dark inks 80 years,
/// blues and greens 40, reds and magentas 20, yellows and oranges 12, white 25 (fitted values
/// belong in the device file).
double defaultHalfLifeYears(const Device& device, int ink);

/// The model's colour of any concentration vector on one skin, as a table: `levels` per ink
/// (17 for up to 4 inks, fewer above), multilinear between nodes; a node outside Σc ≤ 1 takes the
/// colour of its vector scaled onto Σc = 1 (aged vectors never leave the simplex: fading and
/// spreading only mix and shrink them).
class ConcentrationColours {
public:
    ConcentrationColours(const Mixer& mixer, Executor& executor = Executor::shared());
    int inks() const { return m_inks; }
    Lab lab(const float* c) const;

private:
    int m_inks = 0, m_levels = 0;
    std::vector<float> m_lab; // nodes × 3
    std::vector<std::size_t> m_stride;
};

/// One design's inks at a working resolution, ready to age at any year.
struct AgeingInput {
    int width = 0, height = 0;
    double pixelMm = 0;                    ///< one pixel's side on the skin
    std::vector<std::vector<float>> inks;  ///< per ink, the concentration (× alpha) per pixel
    std::vector<float> today;              ///< today's preview in CIELAB, 3 a pixel (over the skin where transparent)
    std::vector<std::string> inkIds;
    Lab skin;
};
/// From a design (encoded sRGB, straight alpha) and the preview's table on the skin: the
/// concentrations and today's colours of every pixel. `widthMm`: the design's width on the skin.
Result<AgeingInput> ageingInput(const Image& design, const SeparationLut& lut, const Device& device, const Lab& skin,
                                double widthMm, Executor& executor = Executor::shared());

struct DetailAtRisk {
    enum class Kind { Line, Gap };
    Kind kind = Kind::Line;
    int x = 0, y = 0, width = 0, height = 0; ///< its box, in the input's pixels
    double widthMm = 0;                      ///< how thick it is (2 · area / perimeter)
    double contrastToday = 0, contrastAged = 0; ///< with its ring, in ink concentration, at its best-kept pixel
    std::string ink;                         ///< the line's ink (empty for a gap)
};

struct AgedDesign {
    double years = 0;
    double sigmaMm = 0;
    Image image;                        ///< encoded sRGB, opaque, the input's size
    std::vector<float> deltaE00;        ///< per pixel, aged vs today (empty unless asked for)
    std::vector<double> totalBefore, totalAfter; ///< per ink, Σ c over the pixels
    double meanDeltaE00 = 0;            ///< over the pixels with ink today or aged
    std::vector<DetailAtRisk> atRisk;
};

/// What ageDesign computes besides the aged image (the studio's slider leaves the ΔE00 plane out).
struct AgeingOutputs {
    bool deltaE00 = true; ///< the per-pixel ΔE00 to today and its mean
    bool details = true;  ///< the details at risk
};

/// The design at `years` (0–100). `agedSkin`: the model's colours on the skin at that age when
/// it changes (AgeingSettings::agedSkinId), else `colours` (today's skin). Cancelled: an error of
/// kind Cancelled.
Result<AgedDesign> ageDesign(const AgeingInput& input, const Device& device, const ConcentrationColours& colours,
                             double years, const AgeingSettings& settings, const AgeingOutputs& outputs = {},
                             Executor& executor = Executor::shared(), const RunControl& run = {},
                             const ConcentrationColours* agedSkin = nullptr);

/// σ₁₀ and the fade scale that make the design, aged `years`, look most like a photo of it healed
/// that long (the client's own old tattoo and its design: the cover-up's old-tattoo inputs).
struct AgeingFit {
    double sigma10Mm = 0.4;
    double fadeScale = 1.0;
    double meanDeltaE00 = 0;    ///< over the tattooed pixels, at the fit
    double meanDeltaE00Defaults = 0; ///< the same with the defaults (σ₁₀ 0.4 mm, scale 1)
    int evaluations = 0;
};
/// `photo` shows the tattoo on the input's pixel grid (the caller resamples and registers it).
/// The photo's light is taken off first (its mean Lab difference to each trial where the design
/// has no ink), so the lighting's level and cast do not count as ageing. A grid over σ₁₀ 0–1.5 mm
/// and the scale 0.25–4, then a finer one about the best: two bounded parameters whose ΔE00 is
/// not smooth enough to trust a gradient (hand-written: Ceres would add nothing but tuning).
Result<AgeingFit> fitAgeing(const AgeingInput& input, const Device& device, const ConcentrationColours& colours, const Image& photo,
                            double years, const AgeingSettings& base, Executor& executor = Executor::shared(), const RunControl& run = {});

/// A Gaussian blur of one plane (σ in pixels, zero outside): the spread. Exposed for its tests.
std::vector<float> gaussianSpread(const std::vector<float>& plane, int width, int height, double sigmaPx,
                                  Executor& executor = Executor::shared());

} // namespace skinscreen
