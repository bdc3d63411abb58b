#pragma once
// Cover-ups (method §9, Eq. 10): a new tattoo over an old one. The old tattoo's inks stay in the
// skin, so for each new colour the plan is the concentrations c ≥ old (each within its ink's
// maximum, Σ c ≤ 1) closest to the new colour as drawn; the ink to add is c − old. Beside it the
// artists' rule of thumb, as the paper compares: separate the old and the new colour on bare
// skin and add the positive part of the difference to the old ink.
//
// The plan is solved once per distinct (old, new) colour pair of the design, so a flat-coloured
// design of many megapixels plans in about the time it takes to read its pixels.

#include <skinscreen/common/result.h>
#include <skinscreen/io/image.h>
#include <skinscreen/km/mixing.h>
#include <skinscreen/lut/previewpipeline.h>

#include <atomic>
#include <string>
#include <optional>
#include <vector>

namespace skinscreen {

/// Where the old design lies on the new one: new pixel (x, y) sees old pixel
/// ((x − dx) / scale, (y − dy) / scale).
struct CoverupRegistration {
    double dx = 0, dy = 0, scale = 1;
    bool identity() const { return dx == 0 && dy == 0 && scale == 1; }
};

struct CoverupOptions {
    /// What the old image is: the old tattoo's design (its ink is what a job of it separated), or
    /// a photo of the healed tattoo on this skin (its colours are separated with the skin as the
    /// substrate; pixels within `photoSkinDeltaE` of the bare skin hold no old ink).
    enum class OldKind { Design, Photo } oldKind = OldKind::Design;
    double photoSkinDeltaE = 3;
    double unreachableDeltaE = 5; ///< a pair planned farther than this from its new colour cannot be reached
    int starts = 4;               ///< warm starts of the Eq. 10 solve besides the old ink and the rule
    /// The old ink alone within this of the new colour: nothing is added (a difference nobody sees
    /// is not worth a needle pass).
    double noInkDeltaE = 0.5;
};

struct CoverupPair {
    std::optional<Rgb> oldColour;  ///< as drawn (8-bit); none where there was no old ink
    Rgb newColour;                 ///< as drawn (8-bit)
    std::size_t pixels = 0;
    Concentrations oldConcentrations; ///< in the skin already
    Concentrations plan;           ///< Eq. 10
    Concentrations naive;          ///< the rule of thumb
    Lab target;                    ///< the new colour's CIELAB as drawn
    Lab predicted, naivePredicted; ///< Eq. 1–3 of plan and naive on the skin
    double deltaE = 0, naiveDeltaE = 0;
    bool reachable = true;         ///< deltaE ≤ the options' threshold
    bool noInkNeeded = false;      ///< the old ink alone is the plan
};

struct CoverupPlan {
    int width = 0, height = 0;
    std::vector<std::int32_t> pairOf; ///< per new pixel: index into pairs, −1 where the new design has no ink
    std::vector<CoverupPair> pairs;
    // Over the inked pixels of the new design.
    double meanDeltaE = 0, maxDeltaE = 0, naiveMeanDeltaE = 0, naiveMaxDeltaE = 0;
    std::size_t unreachablePixels = 0, inkedPixels = 0;
    double addedInk = 0, naiveAddedInk = 0; ///< Σ over pixels of Σ_p (c_p − old_p)
    /// For a photo: the mean ΔE00 of its border (taken as bare skin) to the chosen skin, and a
    /// warning when that is above 8 (the photo was not taken on this skin, or not colour-true).
    double photoBorderDeltaE = 0;
    std::string warning;
};

/// Plans a cover-up of `oldDesign` (tattooed on the same skin and device; its concentrations
/// come from `oldPipeline`, the separation a job of it used) by `newDesign` on the `skin`
/// pipeline's substrate. Sizes must match unless a registration is given.
Result<CoverupPlan> planCoverup(const Image& oldDesign, const PreviewPipeline& oldPipeline, const Image& newDesign,
                                const Mixer& skin, const Device& device, const CoverupRegistration& registration = {},
                                const CoverupOptions& options = {}, const std::atomic<bool>* cancel = nullptr);

/// The rule of thumb for one pixel: old + max(0, sep(new) − sep(old)), the addition scaled down
/// as a whole if the sum would exceed 1 (the old ink stays), each ink clamped to its maximum.
Concentrations ruleOfThumb(const Concentrations& old, const Concentrations& separatedOld, const Concentrations& separatedNew,
                           const Concentrations& maxima);

/// The predicted result of a plan (`naive`: of the rule) on the skin, the new design's size;
/// pixels without new ink show the old tattoo (or the bare skin).
Image coverupResultImage(const CoverupPlan& plan, const Mixer& skin, const Image& oldDesign, const PreviewPipeline& oldPipeline,
                         const CoverupRegistration& registration = {}, bool naive = false);

} // namespace skinscreen
