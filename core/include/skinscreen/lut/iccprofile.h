#pragma once
// The tattoo on one skin as an ICC output profile (ICC.1:2022, version 4.3), written with
// LittleCMS, so that Krita, Photoshop, GIMP and Affinity soft-proof a design with their own
// Proof Setup, as the studio's preview does. Version 2.4 on request (IccProfileOptions::version)
// for the tools that read no version 4 (ArgyllCMS's icclib: "ICC V4 not supported"): the same
// tables as lut16Type (A2B0/1/2, B2A0/1/2, gamt) in the version 2 PCS Lab encoding
// (L* = 100 at 0xFF00), text tags as textDescriptionType and textType, and no colorant table
// or profile ID (both version 4).
//
// Device space: one channel per ink (CMYK for a C, M, Y, K device; n-colour otherwise). A device
// value v ∈ [0, 1] of ink p means the concentration v · u_p, u_p the ink's maximum (Eq. 8);
// Σ c ≤ 1 is the profile's total ink limit (Eq. 1–2; the separation never asks for more). Device
// values beyond it cannot be deposited: the A2B tables continue the model there to first order
// (its Jacobian at the limit), so that the cells the limit cuts interpolate the model as closely
// as any other; read their colours as out of range.
//
// Tables (the PCS is CIELAB D50):
//   A2B0/1/2  the model (Eq. 1–3) under D65, adapted to D50 with Bradford (the `chad` tag) and
//             made media-relative against the media white, so that absolute colorimetric gives
//             the model's colours. The media white is the bare skin; where the inks reach
//             colours lighter than the skin (yellow on Monk 8–10), the skin's colour made as light
//             as the lightest of them (same chromaticity), since the PCS cannot hold colours
//             lighter than the media white (L* > 100). whiteIsBareSkin says which.
//   B2A0/B2A2 perceptual and saturation: the studio's mapping and separation (PreviewPipeline)
//             with its strategy. The PCS colour is taken as the design's colour (D50 adapted back
//             to D65; the design's white is L* = 100), which is what the strategies take.
//   B2A1      colorimetric: the separation of the media-relative colour itself (Eq. 8), closest
//             in ΔE00 on the gamut's boundary when outside it.
//   gamt      0 where the colorimetric separation reaches the colour within 1 ΔE00, rising to 1
//             at 10 ΔE00 outside.
// plus desc, cprt, dmnd, dmdd (device, skin, strategy), wtpt, chad, and a colorant table.
//
// The inverse tables are evaluated per grid node (an exact pipeline evaluation each), which
// callers spread over threads: IccProfileBuilder::evaluate() is safe on disjoint ranges.

#include <skinscreen/common/result.h>
#include <skinscreen/lut/previewpipeline.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace skinscreen {

struct IccProfileOptions {
    /// Nodes per PCS axis of the B2A tables (L*, a*, b*), 9–65.
    int inverseGridPoints = 33;
    /// Nodes per ink axis of the A2B tables; 0 chooses by ink count (3 inks: 33, 4: 25, 5: 11,
    /// 6: 9, 7: 7, 8: 5), which keeps the table within a few MB. 2–255. At 17 for four inks the
    /// table missed the model by 1.3 ΔE00 next to the ink limit on Monk 9; at 25, 0.44.
    int forwardGridPoints = 0;
    std::string description; ///< empty: "Skin-Screen: <device> on <skin>, <strategy>"
    /// The ICC version written: 4 (4.3, lutAtoBType/lutBtoAType tables) or 2 (2.4, lut16Type).
    int version = 4;
    std::string copyright = "No copyright, use freely. Made by Skin-Screen Studio.";
};

/// Media-relative PCS Lab (D50) of a model colour (D65, as Mixer gives it) against a media white
/// in absolute D50 XYZ (Y = 100 for the perfect reflector), and back.
Xyz modelLabToAbsoluteD50(const Lab& modelLab);
Lab absoluteD50ToModelLab(const Xyz& xyzD50);
Lab relativePcsLab(const Xyz& xyzD50, const Xyz& mediaWhiteD50);
Xyz absoluteFromRelativePcs(const Lab& relative, const Xyz& mediaWhiteD50);

/// The concentrations a device value stands for: v · u_p, scaled down to Σ = 1 beyond the ink
/// limit (what the job builder would deposit).
Concentrations concentrationsOfDeviceValues(const Device& device, const double* values);

/// A monotone piecewise-linear map of one normalised PCS axis onto the inverse tables' grid axis
/// (their input curves), spending all but two nodes at each end on [lo, hi].
struct PcsShaper {
    double lo = 0, hi = 1, f0 = 0, f1 = 0;
    double forward(double x) const;
    double inverse(double t) const;
    static PcsShaper spanning(double lo, double hi, int points);
};

class IccProfileBuilder {
public:
    /// The forward (A2B) table is sampled here (fast: one Mixer evaluation per node).
    IccProfileBuilder(const PreviewPipeline& pipeline, IccProfileOptions options = {});
    ~IccProfileBuilder();
    IccProfileBuilder(const IccProfileBuilder&) = delete;
    IccProfileBuilder& operator=(const IccProfileBuilder&) = delete;

    Status validateOptions() const;
    /// Inverse-table nodes (inverseGridPoints³).
    std::size_t nodeCount() const;
    /// Evaluates inverse nodes [begin, end): perceptual, colorimetric and gamut. False if cancelled.
    bool evaluate(std::size_t begin, std::size_t end, const std::atomic<bool>* cancel = nullptr);
    /// Every node evaluated: the profile's bytes (profile ID set). Errors if nodes are missing.
    Result<std::string> build() const;

    const Xyz& mediaWhiteD50() const { return m_mediaWhite; }
    bool whiteIsBareSkin() const { return m_whiteIsBareSkin; }
    std::string description() const;

private:
    const PreviewPipeline& m_pipeline;
    IccProfileOptions m_options;
    int m_inks = 0;
    int m_forwardPoints = 0;
    std::vector<std::uint16_t> m_forward;    ///< 3 per forward node, PCS Lab v4 16-bit encoding
    std::vector<std::uint16_t> m_perceptual; ///< inks per inverse node
    std::vector<std::uint16_t> m_colorimetric;
    std::vector<std::uint16_t> m_gamut;      ///< 1 per inverse node
    std::vector<std::uint8_t> m_done;
    Xyz m_mediaWhite;
    bool m_whiteIsBareSkin = true;
    std::unique_ptr<Separator> m_separator; ///< colorimetric, on the skin itself
    std::array<PcsShaper, 3> m_shapers;     ///< the colorimetric and gamut tables' input curves
};

/// The whole profile on the calling thread (tests and small grids).
Result<std::string> buildIccProfile(const PreviewPipeline& pipeline, const IccProfileOptions& options = {},
                                    const std::atomic<bool>* cancel = nullptr);

} // namespace skinscreen
