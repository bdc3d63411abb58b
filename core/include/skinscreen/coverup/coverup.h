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
#include <skinscreen/fabrication/jobbuilder.h>
#include <skinscreen/fabrication/job.h>
#include <skinscreen/io/image.h>
#include <skinscreen/km/mixing.h>
#include <skinscreen/lut/previewpipeline.h>

#include <atomic>
#include <functional>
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
    /// A pair whose plan is this much farther from its new colour than the same colour planned on
    /// bare skin is held back by the old ink (the second figure: on a dark skin most colours
    /// cannot be reached at all, old ink or not, and that is the skin's gamut, not the cover-up's).
    double worseThanBareDeltaE = 5;
};

/// The old tattoo as ink in the skin, on the new design's pixel grid.
struct OldInk {
    enum class Source { Design, Photo, Job } source = Source::Design;
    struct Entry {
        Concentrations concentrations; ///< in the skin
        Rgb colour;                    ///< as drawn (design), as photographed (photo), as the model shows it (job); 8-bit
    };
    int width = 0, height = 0;
    std::vector<std::int32_t> index; ///< per new pixel: into `entries`, −1 where the skin holds no old ink
    std::vector<Entry> entries;
    /// For a photo: the mean ΔE00 of its border (taken as bare skin) to the chosen skin, and a
    /// warning when that is above 8 (the photo was not taken on this skin, or not colour-true).
    double photoBorderDeltaE = 0;
    std::string warning;
};

/// (a) The old design, tattooed through `oldPipeline` (the device, skin and strategy of its job).
Result<OldInk> oldInkFromDesign(const Image& oldDesign, const PreviewPipeline& oldPipeline, int width, int height,
                                const CoverupRegistration& registration = {}, const std::atomic<bool>* cancel = nullptr);
/// (c) A photo of the healed tattoo on `skin`: its colours separated with the skin as substrate.
Result<OldInk> oldInkFromPhoto(const Image& photo, const Mixer& skin, const Device& device, int width, int height,
                               const CoverupRegistration& registration = {}, const CoverupOptions& options = {},
                               const std::atomic<bool>* cancel = nullptr);
/// (b) A previous job of this studio: its G-code read back into liftoff maps
/// (liftoffMapsFromJob), each liftoff turned into its concentration by the device's liftoff
/// model. The job's frame covers the new design's unless a registration is given, in which the
/// old tattoo's pixels are square, one machine column wide. The job must have been made with
/// `device` (its name and ink ids); `oldSkin` shows how the old ink looks.
Result<OldInk> oldInkFromJob(const TattooJob& job, const Device& device, const Mixer& oldSkin, int width, int height,
                             const CoverupRegistration& registration = {}, const std::atomic<bool>* cancel = nullptr);

struct CoverupPair {
    std::optional<Rgb> oldColour;  ///< the old ink's colour (OldInk::Entry::colour); none where there was no old ink
    Rgb newColour;                 ///< as drawn (8-bit)
    std::size_t pixels = 0;
    Concentrations oldConcentrations; ///< in the skin already
    Concentrations plan;           ///< Eq. 10
    Concentrations naive;          ///< the rule of thumb
    Lab target;                    ///< the new colour's CIELAB as drawn
    Lab predicted, naivePredicted; ///< Eq. 1–3 of plan and naive on the skin
    double deltaE = 0, naiveDeltaE = 0;
    /// The new colour planned on bare skin (no old ink): what the skin alone allows. Equal to
    /// deltaE where there is no old ink.
    double bareDeltaE = 0;
    bool reachable = true;         ///< deltaE ≤ the options' threshold
    bool worseThanBare = false;    ///< deltaE − bareDeltaE > the options' worseThanBareDeltaE: the old ink's doing
    bool noInkNeeded = false;      ///< the old ink alone is the plan
};

struct CoverupPlan {
    int width = 0, height = 0;
    std::vector<std::int32_t> pairOf; ///< per new pixel: index into pairs, −1 where the new design has no ink
    std::vector<CoverupPair> pairs;
    // Over the inked pixels of the new design.
    double meanDeltaE = 0, maxDeltaE = 0, naiveMeanDeltaE = 0, naiveMaxDeltaE = 0;
    std::size_t unreachablePixels = 0, inkedPixels = 0;
    /// Pixels over old ink that come out worse than bare skin would by more than
    /// worseThanBareDeltaE (the old ink's effect), and the unreachable pixels that bare skin
    /// could not reach either (the skin's own gamut).
    std::size_t worseThanBarePixels = 0, unreachableOnBareSkinPixels = 0;
    double addedInk = 0, naiveAddedInk = 0; ///< Σ over pixels of Σ_p (c_p − old_p)
    double photoBorderDeltaE = 0; ///< from the OldInk
    std::string warning;
    /// The ink to add at a new pixel (plan − old), or nullopt where it gets none.
    std::optional<Concentrations> addedAt(int x, int y) const;
};

/// Plans a cover-up of the old ink by `newDesign` on the `skin` mixer's substrate (Eq. 10 per
/// distinct (old, new) pair). The old ink must be on the new design's grid.
/// `run` cancels it and hears the fraction of the pairs solved (from the caller's thread).
Result<CoverupPlan> planCoverup(const OldInk& old, const Image& newDesign, const Mixer& skin, const Device& device,
                                const CoverupOptions& options = {}, const RunControl& run = {});

/// Plans a cover-up of `oldDesign` (tattooed on the same skin and device; its concentrations
/// come from `oldPipeline`, the separation a job of it used) by `newDesign` on the `skin`
/// pipeline's substrate. Sizes must match unless a registration is given.
Result<CoverupPlan> planCoverup(const Image& oldDesign, const PreviewPipeline& oldPipeline, const Image& newDesign,
                                const Mixer& skin, const Device& device, const CoverupRegistration& registration = {},
                                const CoverupOptions& options = {}, const RunControl& run = {});

/// The rule of thumb for one pixel: old + max(0, sep(new) − sep(old)), the addition scaled down
/// as a whole if the sum would exceed 1 (the old ink stays), each ink clamped to its maximum.
Concentrations ruleOfThumb(const Concentrations& old, const Concentrations& separatedOld, const Concentrations& separatedNew,
                           const Concentrations& maxima);

/// The predicted result of a plan (`naive`: of the rule) on the skin, the new design's size;
/// pixels without new ink show the old tattoo (or the bare skin).
Image coverupResultImage(const CoverupPlan& plan, const Mixer& skin, const OldInk& old, bool naive = false);
/// The old tattoo as it shows on the skin today (bare skin where there is no old ink).
Image oldInkImage(const OldInk& old, const Mixer& skin);
/// Per new pixel, the plan's ΔE00 to the new colour as drawn (heatColour: blue 0, green 2,
/// yellow 5, red ≥ 10); pixels without new ink are the bare skin's colour, dimmed.
Image coverupHeatMap(const CoverupPlan& plan, const Mixer& skin);

/// The added ink of a plan on the machine grid of the new design at `placement`: per machine
/// pixel the mean over the design pixels it covers of plan − old (the nearest design pixel when
/// it covers none), its liftoff from the device's liftoff model; pixels needing no ink (or less
/// than the machine deposits) are off. `concentrations`, when given, receives the added ink per
/// ink and machine pixel (NaN: off).
Result<LiftoffMaps> coverupLiftoffMaps(const CoverupPlan& plan, const Device& device, const MachineProfile& profile,
                                       const Placement& placement, std::vector<std::vector<float>>* concentrations = nullptr);
/// The job for the added ink only (buildJob: toolpaths, G-code, safety check); an error when the
/// plan adds no ink anywhere.
Result<TattooJob> buildCoverupJob(const CoverupPlan& plan, const Device& device, const MachineProfile& profile,
                                  const Placement& placement, const JobOptions& options, const std::atomic<bool>* cancel = nullptr);
/// The cover-up job as Prepare Tattoo and `skinscreen coverup --job` both build it, from the one
/// request a job of a whole design takes (buildJobFromDesign): its device, skin, profile and
/// placement, its ink order (empty: light to dark), height map and design source; `newDesign`
/// names the job (its hash). Functional ink and traces are not for cover-ups: refused.
Result<TattooJob> buildCoverupJob(const CoverupPlan& plan, const Image& newDesign, const JobRequest& request,
                                  const RunControl& run = {});

} // namespace skinscreen
