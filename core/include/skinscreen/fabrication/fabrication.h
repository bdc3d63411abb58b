#pragma once
// From a separated design to what the tattoo machine must do (method §1, §8): the machine
// profile, per-ink liftoff maps on the machine's pixel grid, the substrate's zero surface, and
// the zig-zag toolpath per ink.
//
// Coordinates: millimetres, work coordinates with X along a design row, Y down the design's rows
// (the design's top-left corner toward the bed origin), Z up with 0 at the substrate's zero
// surface. A tattooing needle tip sits at surface + liftoff.

#include <skinscreen/common/result.h>
#include <skinscreen/io/image.h>
#include <skinscreen/km/device.h>

#include <atomic>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace skinscreen {

struct SeparationLut;

struct MachineProfile {
    std::string name = "Skin-Screen gantry";
    double bedWidthMm = 300, bedHeightMm = 180;
    double pixelPitchMm = 0.209;   ///< along a row: the needle's effective diameter
    double lineSpacingMm = 0.189;  ///< between zig-zag rows
    double tattooFeedMmPerMin = 300; ///< 5 mm/s (method §1)
    double maxFeedMmPerMin = 3000;   ///< no G1 may ask for more
    double rapidMmPerMin = 3000;     ///< what G0 reaches, for the time estimate
    /// Z: the gun carriage (a few hundred grams) on a 2 mm-lead screw driven by a NEMA 17 takes
    /// 30 mm/s (900 rpm) and 1500 mm/s² (under 1 N) — GRBL's $112 and $122 must allow them. The
    /// Z moves at every run's ends and height changes are most of the time that is not tattooing.
    double zFeedMmPerMin = 1800;
    double zAccelMmPerS2 = 1500;
    double xyAccelMmPerS2 = 200;
    double junctionDeviationMm = 0.01; ///< GRBL's $11 the estimate assumes (its default)
    LiftoffLimits liftoff{0.5, 2.4};
    double safeHeightMm = 5.0;       ///< travel height above the highest surface point
    /// With the gun running, gaps within an ink's pass are crossed at this height above the
    /// highest surface point (G1 at the hover feed): at least 0.5 mm above the largest liftoff,
    /// below the safe height.
    double hoverHeightMm = 3.0;
    double hoverFeedMmPerMin = 3000;
    /// Gaps longer than this (or than the break-even length, if shorter) are crossed at the safe
    /// height with the gun off: a gun running over the skin for long only spatters ink.
    double hoverMaxGapMm = 25;
    double maxZMm = 30.0;            ///< the top of Z travel
    double zStepMm = 0.01;           ///< one machine step: heights change within it (§1)
    /// Per ink (by id): how much longer that cartridge's needle is than the calibrated one; it
    /// is added to every commanded Z of that ink, so the tip lands where the liftoff says.
    std::vector<std::pair<std::string, double>> cartridgeZOffsetMm;
    int gunSpindleS = 600;           ///< M3 S value that gives the gun voltage (6 V)
    double gunSpinUpS = 0.5;         ///< dwell after switching the gun on

    double cartridgeOffset(std::string_view inkId) const;
    /// The gap length above which retracting to the safe height, travelling at the rapid rate and
    /// spinning the gun up again is quicker than hovering across (from the Z feed and
    /// acceleration, the rapid and hover rates and the spin-up time), capped by hoverMaxGapMm.
    double hoverBreakEvenMm() const;
    /// The longest XY move (mm) that may pass between the liftoff limits and the hover height
    /// with the gun on: onto or off the skin within one machine step, or a height change across
    /// a pixel edge (two steps), with rounding to the µm.
    double skinTransitionMm() const { return 2.5 * zStepMm; }
    /// Checks every field; the message names it.
    Status validate() const;
};

/// Per ink, the liftoff of every machine pixel (NaN: the ink is off there).
struct LiftoffMaps {
    int width = 0, height = 0;
    std::vector<std::string> inkIds, inkNames;
    std::vector<std::vector<float>> liftoffMm;

    int inkCount() const { return static_cast<int>(inkIds.size()); }
    float at(int ink, int x, int y) const {
        return liftoffMm[static_cast<std::size_t>(ink)][static_cast<std::size_t>(y) * width + x];
    }
    std::size_t inkedPixels(int ink) const;
};

/// Where the design goes: its physical width (the height follows its aspect) and the position
/// of its top-left corner on the bed.
struct Placement {
    double widthMm = 50;
    double xMm = 10, yMm = 10;
};

/// The machine grid for a design of `w` × `h` pixels at `placement`: columns and rows.
struct MachineGrid {
    int columns = 0, rows = 0;
    double heightMm = 0;
};
Result<MachineGrid> machineGrid(int w, int h, const Placement& placement, const MachineProfile& profile);

/// Liftoff maps of a design through a baked preview LUT (its concentrations, tetrahedral) and the
/// device's liftoff models. Pixels with alpha < 0.5 get no ink.
/// `concentrations`, when given, receives per ink the concentration of every pixel (NaN: no ink).
LiftoffMaps liftoffMapsFromDesign(const Image& gridDesign, const SeparationLut& lut, const Device& device,
                                  const std::atomic<bool>* cancel = nullptr,
                                  std::vector<std::vector<float>>* concentrations = nullptr);

/// Functional-ink mode: one ink at one constant liftoff wherever the mask is dark and opaque
/// (luminance < 0.5, alpha ≥ 0.5), e.g. conductive traces.
Result<LiftoffMaps> functionalInkMap(const Image& gridMask, const std::string& inkId, double liftoffMm,
                                     const MachineProfile& profile);

/// The substrate's zero surface on a regular grid, bilinear between nodes, held beyond.
struct HeightMap {
    double x0 = 0, y0 = 0, dx = 1, dy = 1;
    int nx = 0, ny = 0;
    std::vector<double> z; ///< ny rows of nx
    std::string source;

    double at(double x, double y) const;
    double maxZ() const;
    double minZ() const;
    /// CSV `x_mm,y_mm,z_mm` (any row order) on a regular grid, as depth-sensor tools export;
    /// errors name the file and line.
    static Result<HeightMap> fromCsv(std::string_view text, std::string_view source);
    /// From GRBL probe reports ("[PRB:x,y,z:1]") of a probe grid (see probeGridGcode).
    static Result<HeightMap> fromProbeReports(std::string_view log, std::string_view source);
};

/// A G-code program that probes the surface on a grid (opt-in; G38.2 toward the surface).
std::vector<std::string> probeGridGcode(double x0, double y0, double width, double height, int nx, int ny,
                                        const MachineProfile& profile, double probeDepthMm = 5.0);

/// Travel: G0 at the safe height, gun off. Hover: G1 at the hover height, gun on. Plunge and
/// Retract: the Z moves (down to a run's first pixel within its first machine step, up from its
/// last within its last step, or between hover and safe height).
enum class MoveKind { Travel, Plunge, Tattoo, Retract, GunOn, GunOff, Dwell, Pause, Hover };

struct Move {
    MoveKind kind = MoveKind::Travel;
    double x = 0, y = 0, z = 0; ///< end point (work coordinates)
    double feed = 0;            ///< mm/min for G1; 0 for G0
    double seconds = 0;         ///< dwell
    int row = -1;               ///< machine row this move belongs to (tattoo, plunge)
};

struct InkToolpath {
    int ink = 0;
    std::string inkId, inkName;
    std::vector<Move> moves;
    double tattooLengthMm = 0, travelLengthMm = 0;
    double estimatedSeconds = 0;
    std::size_t pixels = 0;
    int rows = 0; ///< rows with work
};

struct ToolpathOptions {
    /// Ink indices in tattooing order; empty: light to dark (by the device's inks' lightness
    /// alone on its base sheet when a device is given, else the maps' order).
    std::vector<int> inkOrder;
    double originXMm = 10, originYMm = 10; ///< the design's top-left on the bed
    const HeightMap* heightMap = nullptr;  ///< nullptr: a flat surface at Z = 0
};

/// Light-to-dark order of a device's inks (by the lightness of each ink alone at its strongest on
/// the base sheet).
std::vector<int> lightToDarkOrder(const Device& device);

/// The zig-zag toolpath of every ink (method §1, §8), checked against the safety invariants.
Result<std::vector<InkToolpath>> planToolpaths(const LiftoffMaps& maps, const MachineProfile& profile,
                                               const ToolpathOptions& options,
                                               const std::atomic<bool>* cancel = nullptr);

} // namespace skinscreen
