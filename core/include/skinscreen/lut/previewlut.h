#pragma once
// The preview baked into a 3D lookup table over the encoded-sRGB cube (33³ by default, 65³ for
// more accuracy). Each node holds the predicted display colour, ΔE00 intended vs predicted,
// whether the intended colour is in the skin's gamut, and the ink concentrations and liftoffs.
// Applying it uses tetrahedral interpolation (as OpenColorIO and LittleCMS do). The core starts
// no threads: bakeLutSlices() and applyLutRows() take a range so callers split the work.

#include <skinscreen/io/image.h>
#include <skinscreen/lut/previewpipeline.h>
#include <skinscreen/preview/previewstats.h>

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

namespace skinscreen {

struct PreviewLut {
    int size = 0;
    int inks = 0;
    // Node (r, g, b) is at index (b · size + g) · size + r: red varies fastest, as in .cube.
    std::vector<float> display;        ///< 3 per node, encoded sRGB of the prediction, clipped
    std::vector<float> deltaE00;       ///< 1 per node
    std::vector<float> inGamut;        ///< 1 per node: 1 inside the skin's gamut, 0 outside
    std::vector<float> concentrations; ///< inks per node
    std::vector<float> liftoffsMm;     ///< inks per node, 0 where the ink is off

    static PreviewLut allocate(int size, int inks);
    std::size_t nodeCount() const { return static_cast<std::size_t>(size) * size * size; }
};

/// Bakes the nodes with blue index in [bBegin, bEnd). False if cancelled.
bool bakeLutSlices(PreviewLut& lut, const PreviewPipeline& pipeline, int bBegin, int bEnd,
                   const std::atomic<bool>* cancel = nullptr);
/// The whole table on the calling thread. size in [2, 129].
Result<PreviewLut> bakeLut(const PreviewPipeline& pipeline, int size = 33,
                           const std::atomic<bool>* cancel = nullptr);

struct LutSample {
    float r, g, b;  ///< predicted display colour
    float deltaE00; ///< intended vs predicted
    float inGamut;  ///< < 0.5: the intended colour cannot be tattooed on this skin
};
/// Tetrahedral interpolation at an encoded sRGB colour (components clamped to [0, 1]).
LutSample sampleLut(const PreviewLut& lut, float r, float g, float b);
/// The ink concentrations at a colour (lut.inks values into `out`), tetrahedral like sampleLut.
/// Concentrations, not liftoffs, are interpolated: a liftoff has no meaning where an ink is off.
void sampleLutConcentrations(const PreviewLut& lut, float r, float g, float b, float* out);

/// RGB8 fast path for display: `pixels` pixels of `srcChannels` bytes (3 or 4, RGB first) to
/// `dstChannels` bytes (3 or 4; alpha copied or 255).
void applyLutRgb8(const PreviewLut& lut, const std::uint8_t* src, std::uint8_t* dst, std::size_t pixels,
                  int srcChannels, int dstChannels);

/// Per-pixel outputs of a preview: the healed prediction, ΔE00 and the out-of-gamut mask.
struct PreviewImages {
    Image predicted;
    std::vector<float> deltaE00; ///< per pixel (0 where no ink)
    std::vector<std::uint8_t> outOfGamut; ///< per pixel, 1 where the design colour cannot show
    static PreviewImages allocate(int width, int height);
};
/// Applies the LUT to rows [y0, y1) of a design (8/16-bit or float, as float RGBA). Transparent
/// pixels show the bare skin; partial alpha blends prediction and skin in linear light.
void applyLutRows(const PreviewLut& lut, const Lab& bareSkin, const Image& design, int y0, int y1,
                  PreviewImages& out, PreviewStats& stats);

/// A ΔE00 heat map colour: 0 dark blue, 2 green, 5 yellow, ≥ 10 red (encoded sRGB).
Rgb heatColour(double deltaE00);
/// Renders the heat map of `images` as an opaque image.
Image heatMapImage(const PreviewImages& images, const Image& design);

/// Writes the display part of the LUT as an Adobe/Resolve `.cube` 3D LUT (LUT_3D_SIZE,
/// DOMAIN 0–1, red fastest), atomically. Hand-written because OpenColorIO's Baker bakes an OCIO
/// processor, not a table we already have; the test reads the file back through OCIO.
Status writeCubeFile(const std::string& path, const PreviewLut& lut, const std::string& title);

} // namespace skinscreen
