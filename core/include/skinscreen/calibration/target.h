#pragma once
// The calibration targets of the method (§3, §4, §6): which patches to tattoo, where on the bed,
// at which liftoffs, and the measurement template the spectrometer software fills in.
//
//   primaries  every ink at four liftoff levels that read as 25/50/75/100 % coverage (0 % is
//              "ink off"), in all combinations whose total coverage is at most 100 %: 70
//              patches for four inks, among them the bare substrate and every ink alone at its
//              strongest level (Eq. 4);
//   ramps      every ink alone from the minimum to the maximum liftoff in 0.1 mm steps (Eq. 5);
//   skin       every ink at its strongest level on a new skin sheet, plus the bare sheet (Eq. 6).
//
// The levels' liftoffs come from a prior device (the reference device until the user has
// calibrated one): the liftoff at which the prior deposits that share of its maximum.

#include <skinscreen/common/result.h>
#include <skinscreen/km/device.h>

#include <optional>
#include <string>
#include <vector>

namespace skinscreen {

enum class TargetKind { Primaries, Ramps, Skin };
std::string toString(TargetKind kind);
std::optional<TargetKind> parseTargetKind(std::string_view name);

struct TargetPatch {
    std::string id;    ///< SAMPLE_ID in the measurement file, e.g. "P07"
    std::string label; ///< what the patch holds, e.g. "C25 M50", "bare", "Y 1.30"
    /// Per ink: the coverage level (0 = off, 1..4 = 25..100 %); ramps use 0/4 and `liftoffsMm`.
    std::vector<int> levels;
    /// Per ink: the nominal liftoff, nullopt where the ink is off.
    std::vector<std::optional<double>> liftoffsMm;
    double xMm = 0, yMm = 0; ///< top-left corner on the bed
};

struct TargetLayoutOptions {
    double patchMm = 6.0;  ///< patch edge
    double gapMm = 2.0;    ///< between patches (labels sit in the gap below)
    double originXMm = 10; ///< top-left of the first patch
    double originYMm = 10;
    int columns = 10;      ///< patches per row (ramps: one row per ink)
    double bedWidthMm = 300, bedHeightMm = 180;
};

struct CalibrationTarget {
    TargetKind kind = TargetKind::Primaries;
    std::vector<std::string> inkIds;
    /// Coverage of levels 1..4, and per ink the liftoff (mm) of each of those levels.
    std::vector<double> coverage{0.25, 0.5, 0.75, 1.0};
    std::vector<std::vector<double>> levelLiftoffsMm;
    TargetLayoutOptions layout;
    std::vector<TargetPatch> patches;

    int inkCount() const { return static_cast<int>(inkIds.size()); }
    const TargetPatch* find(std::string_view id) const;
    /// The bounding box of all patches on the bed (mm).
    double widthMm() const;
    double heightMm() const;
};

/// The liftoff at which `prior` deposits `share` of ink p's maximum concentration.
double levelLiftoff(const Device& prior, int ink, double share);

Result<CalibrationTarget> primariesTarget(const Device& prior, const TargetLayoutOptions& layout = {});
Result<CalibrationTarget> rampsTarget(const Device& prior, double stepMm = 0.1,
                                      const TargetLayoutOptions& layout = {});
Result<CalibrationTarget> skinTarget(const Device& prior, const TargetLayoutOptions& layout = {});
Result<CalibrationTarget> makeTarget(TargetKind kind, const Device& prior, const TargetLayoutOptions& layout = {});

/// A CGATS.17 measurement template: one row per patch with SAMPLE_ID, SAMPLE_NAME, its place on
/// the bed and per-ink liftoffs, to be measured into (spectral fields are added by the
/// spectrometer software, which keeps SAMPLE_ID).
std::string measurementTemplate(const CalibrationTarget& target);

} // namespace skinscreen
