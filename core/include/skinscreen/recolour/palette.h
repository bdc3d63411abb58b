#pragma once
// A design reduced to its key colours and colour triads (Color Sails, Shugrina et al.; method
// §9–10), for recolouring.
//
// Key colours are what an artist would name ("black outline, cyan body, yellow belly"): a
// palette fitted in CIELAB on the inked pixels (alpha > 0) by k-means over a colour histogram,
// with the pixels that lie between two keys (anti-aliasing blends) left out of the fit, and the
// number of keys the smallest that explains the design (or given).
//
// The keys are then grouped, up to three to a group, by how much they blend into each other, and
// each group gets a triad: three vertices (its keys), an inflation w and a focal point. The sail
// is the cubic Bézier triangle of the vertices: corners are the vertices, edge control points
// the thirds between two vertices (so the edges are exactly the two-key blends that
// anti-aliasing makes), and the centre control point the focal point's blend of the vertices,
// pushed along the colour triangle's normal by w (its "billow", fixed when fitted, so that
// editing a vertex moves every sail colour by at most what the vertex moved). The sail is
// discretised into (n+1)(n+2)/2 colours.
//
// Each pixel is stored as what its colour is made of, its residual being the pixel minus that:
// a key's own colour, an anti-aliased seam between two keys (a point on the sRGB segment between
// them) or a corner where three meet (a point of their triangle), when one of those explains it
// within a few 8-bit levels, the fewest keys that do; otherwise (shading, texture) the nearest
// colour of its key's sail. Rendering with edited keys adds each stored colour's change to the
// pixels that use it: unedited keys reproduce the design bit for bit, and a pixel is changed
// only when a key it is made of changed (a seam between the fin and the outline never moves when
// the belly is recoloured, even where a sail colour leaning on the belly would be nearer).
//
// The sail works in encoded sRGB (where anti-aliasing blends are linear, as renderers compose);
// distances for fitting and reporting are CIELAB (ΔE76 to fit, ΔE00 to report).

#include <skinscreen/colorimetry/color.h>
#include <skinscreen/common/result.h>
#include <skinscreen/io/image.h>
#include <skinscreen/preview/tiledimage.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace skinscreen {

struct KeyColour {
    Rgb srgb;          ///< encoded sRGB, as drawn
    Lab lab;
    double share = 0;  ///< of the inked pixels whose nearest key this is
    int triad = -1;    ///< the triad it is a vertex of
    int vertex = -1;   ///< which vertex (0–2)
};

struct Triad {
    std::array<int, 3> keys{-1, -1, -1};     ///< the key of each vertex (a group of 1 or 2 repeats its last key)
    std::array<Rgb, 3> vertices;             ///< encoded sRGB
    double inflation = 0;                    ///< w ∈ [−1, 1]
    std::array<double, 3> focal{1.0 / 3, 1.0 / 3, 1.0 / 3}; ///< barycentric
    Rgb billow;                              ///< w × the normal offset of the centre control point, fixed at the fit
};

struct PaletteOptions {
    int keys = 0;          ///< 0: chosen automatically (1..maxKeys)
    int maxKeys = 8;
    int subdivisions = 16; ///< sail colours per triad: (n+1)(n+2)/2
};

class PaletteFit;

class DesignPalette {
public:
    /// Fails (InvalidArgument) for an empty or fully transparent design, or keys out of range.
    static Result<DesignPalette> fit(std::shared_ptr<const Image> design, const PaletteOptions& options = {},
                                     const std::atomic<bool>* cancel = nullptr);
    /// The same for a design kept in tiles (the studio's), read a band of rows at a time: the
    /// same palette as fit(its toImage()).
    static Result<DesignPalette> fit(std::shared_ptr<const TiledImage> design, const PaletteOptions& options = {},
                                     const std::atomic<bool>* cancel = nullptr);

    const std::vector<KeyColour>& keys() const { return m_keys; }
    const std::vector<Triad>& triads() const { return m_triads; }
    /// The design it was fitted to: one of the two is set, as fit was given.
    const Image* image() const { return m_design.get(); }
    const TiledImage* tiles() const { return m_tiles.get(); }
    int width() const { return m_width; }
    int height() const { return m_height; }

    /// The key a pixel belongs to (the vertex its sail colour leans on most); −1 if transparent.
    int keyAt(int x, int y) const;
    /// Whether a pixel's colour depends on a key (the key is one it is made of, or its sail
    /// colour has weight from that key's vertex): exactly the pixels render() changes when only
    /// that key changes.
    bool dependsOn(int x, int y, int key) const;
    /// Color Sails' fit figure: the share of inked pixels farther than 10 ΔE00 from their sail colour.
    double shareOver10() const { return m_shareOver10; }
    /// The mean ΔE00 of inked pixels to their sail colour.
    double meanSailDeltaE() const { return m_meanSailDeltaE; }

    /// The design with the keys' colours replaced (`keyColours`, one encoded sRGB per key): each
    /// pixel moves by its sail colour's change; alpha is kept; pixels whose sail colour does not
    /// change are copied bit for bit.
    Image render(const std::vector<Rgb>& keyColours) const;
    /// render() in tiles at `depth` (the design's own, for a tiled design: its depth() when not
    /// given), made a band at a time: neither the design nor the result is ever held whole as
    /// floats. Cancelled: an empty image.
    TiledImage renderTiled(const std::vector<Rgb>& keyColours, std::optional<SampleDepth> depth = std::nullopt,
                           Executor& executor = Executor::shared(), const RunControl& run = {}) const;
    /// Rows [y0, y1) of render() into `out`: rows of `out` are the design's rows from `outY0`
    /// (0: `out` is allocated to the design's size; y0: a band of rows).
    void renderRows(const std::vector<Rgb>& keyColours, int y0, int y1, Image& out, int outY0 = 0) const;
    /// The same, for a downscaled proxy of the design whose pixels map to the design's pixel
    /// (x·sx, y·sy): `proxy` is that downscaled design (for interactive dragging).
    void renderProxy(const std::vector<Rgb>& keyColours, const Image& proxy, Image& out) const;
    /// The original key colours (render(originalColours()) is the design).
    std::vector<Rgb> originalColours() const;

    /// Sail colours for the given vertex colours (all triads, concatenated).
    std::vector<std::array<float, 3>> sailColours(const std::vector<Rgb>& keyColours) const;

    /// How many pixels are stored as a blend of keys (the rest use their sail's colours).
    std::size_t blendedPixels() const { return m_blendedPixels; }

private:
    friend class PaletteFit; // fit's steps (palette.cpp)
    /// A colour made of one to three keys, with weights summing to 1.
    struct Mix {
        std::array<std::int8_t, 3> keys{-1, -1, -1};
        std::array<float, 3> weights{0, 0, 0};
    };
    std::size_t sailCount() const { return m_triads.size() * m_bary.size(); }
    /// Every stored colour for the given key colours: the sails' colours, then the mixes'.
    std::vector<std::array<float, 3>> pointColours(const std::vector<Rgb>& keyColours) const;
    /// Each stored colour's change (encoded sRGB) from the design's key colours to `keyColours`:
    /// exactly 0 where a colour does not depend on a changed key.
    std::vector<std::array<float, 3>> pointChanges(const std::vector<Rgb>& keyColours) const;
    /// Row y of render() from the design's row `src` and pointChanges' `delta`.
    void renderRow(const std::vector<std::array<float, 3>>& delta, int y, const float* src, float* dst) const;

    std::shared_ptr<const Image> m_design;
    std::shared_ptr<const TiledImage> m_tiles;
    int m_width = 0, m_height = 0;
    int m_n = 16;
    std::vector<KeyColour> m_keys;
    std::vector<Triad> m_triads;
    std::vector<std::array<std::uint8_t, 3>> m_bary; ///< per sail colour within a triad: (i, j, k), i + j + k = n
    std::vector<Mix> m_mixes;                        ///< stored colour sailCount() + i
    std::vector<std::uint16_t> m_point;              ///< per pixel: stored colour index; 0xFFFF transparent
    std::vector<std::int8_t> m_pointKey;             ///< per stored colour: its dominant key
    std::size_t m_blendedPixels = 0;
    double m_shareOver10 = 0, m_meanSailDeltaE = 0;
};

} // namespace skinscreen
