#pragma once
// A design becomes a tattoo job: bake the preview LUT for the (device, skin, strategy), resample
// the design to the machine grid, turn its colours into per-ink concentrations and liftoffs, plan
// the toolpaths and write the G-code. Shared by the studio's Prepare Tattoo dialog (on a worker
// thread) and `skinscreen gcode`; also writes the per-ink maps for File ▸ Export ▸ Ink Maps and
// `gcode --maps`.

#include <skinscreen/fabrication/job.h>
#include <skinscreen/common/runcontrol.h>
#include <skinscreen/fabrication/liftoffmerge.h>
#include <skinscreen/gamut/gamutmapper.h>
#include <skinscreen/km/device.h>

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace skinscreen {

struct SeparationLut;

/// A functional trace beside the colour inks (method §9): a conductive ink along a path at one
/// constant liftoff, in its own pass with its own pause. The mask (dark, opaque pixels; an SVG
/// path rasterised by the caller at its stroke width) covers the design's area at any resolution.
struct TraceRequest {
    Image mask;
    std::string inkId = "E", inkName = "Conductive ink";
    double liftoffMm = 1.0;
    double lineWidthMm = 0.5;             ///< the trace's width (the SVG stroke, or as drawn)
    double sheetResistanceOhmPerSquare = 0; ///< Ω/□ of the cured ink; 0: unknown, no estimate
    double clearanceMm = 0;               ///< no colour ink within this distance of the trace
};

/// What a trace is before it is tattooed: its inked area and, with its width, its length and
/// number of squares (length / width), and the resistance sheet resistance × squares. Here the
/// length is area / width; addTrace measures it along the trace's skeleton instead.
struct TraceFigures {
    std::size_t pixels = 0;
    double areaMm2 = 0, lengthMm = 0, widthMm = 0, squares = 0, resistanceOhm = 0;
    std::size_t colourPixelsCleared = 0; ///< colour-ink pixels removed for the clearance
};
TraceFigures traceFigures(std::size_t pixels, double pitchMm, double lineSpacingMm, double widthMm, double sheetResistance);
/// The length (mm) of a binary grid's skeleton (Zhang–Suen thinning), links counted on the grid.
double skeletonLengthMm(std::vector<std::uint8_t> on, int width, int height, double pitchMm, double lineSpacingMm);

/// Adds a trace (its mask on the machine grid already) to colour liftoff maps of the same grid:
/// its ink at the constant liftoff on every trace pixel, the colour inks cleared on the trace
/// and within the clearance (an ellipse of clearance/pitch by clearance/line spacing pixels).
Result<TraceFigures> addTrace(LiftoffMaps& maps, const Image& gridMask, const TraceRequest& trace, const MachineProfile& profile);

struct JobRequest {
    Device device;
    Substrate substrate;
    MappingStrategy strategy = MappingStrategy::Direct;
    MachineProfile profile;
    Placement placement;
    std::vector<std::string> inkOrder; ///< ink ids; empty: light to dark
    std::optional<HeightMap> heightMap;
    /// Functional-ink mode: the design is a mask tattooed with this ink at this liftoff.
    std::optional<std::pair<std::string, double>> functionalInk;
    std::string designSource;
    int lutSize = 33;
    std::optional<TraceRequest> trace;
    /// What the machine need not do (issue 32): moves the skin would not show (within this
    /// ΔE00 of the separation's colour per pixel) are left out; tolerance 0 keeps every move.
    LiftoffMergeOptions merge;
};


/// "Y,M,C,K" ids against a device's inks, as indices (empty: light to dark).
Result<std::vector<int>> parseInkOrder(const std::vector<std::string>& order, const Device& device);

/// The design on the machine grid, separated: per ink, the concentration (0–1, NaN where the
/// pixel gets no ink) and the liftoff (mm; NaN: off).
struct DesignSeparation {
    Image grid;
    LiftoffMaps liftoffs;
    std::vector<std::vector<float>> concentrations;
    LiftoffMergeStats merge; ///< what mergeLiftoffsForMachine left out (buildJobFromDesign)
};

/// Resamples and separates (bakes the LUT on the calling thread, refined for this design).
/// `run` cancels it and hears each stage (resampling, baking, liftoffs) with its share.
Result<DesignSeparation> separateDesign(const Image& design, const JobRequest& request, const RunControl& run = {});
/// The same through an already baked LUT of the request's settings (the studio's preview table).
DesignSeparation separateDesign(const Image& gridDesign, const SeparationLut& lut, const Device& device,
                                const std::atomic<bool>* cancel = nullptr);

/// The whole job (blocks). `run` cancels it and hears its stages (resampling, baking, liftoffs,
/// planning) with their shares. `separation`, when given, receives the per-ink maps the job was
/// planned from (not in functional-ink mode).
Result<TattooJob> buildJobFromDesign(const Image& design, const JobRequest& request, const RunControl& run = {},
                                     DesignSeparation* separation = nullptr);

/// Per ink, `DIR/BASE-INK-concentration.tif` and `DIR/BASE-INK-liftoff.tif` (16-bit grey TIFF on
/// the machine grid: concentration = value / 65535, liftoff mm = value / 10000 with 0 = no ink),
/// and `DIR/BASE-legend.txt` saying so. Each file is written atomically. Returns the files written.
Result<std::vector<std::string>> writeInkMaps(const DesignSeparation& separation, const std::string& dir,
                                              const std::string& base, const std::string& about);

} // namespace skinscreen
