#pragma once
// The try-on: the predicted tattoo on a photo of the client's own skin (Tools ▸ Try On…,
// `skinscreen tryon`). The design is placed on the photo by its four corners (a homography), with
// an optional bend for a limb (a cylinder of a given radius along one of the design's axes), and
// its physical size follows from a ruler drawn on the photo or from its width. Each tattooed pixel
// is the prediction on the skin times the photo's own shading there, per channel in linear light:
//
//     out = prediction × photo / skin
//
// where `prediction` is the design's predicted colour over the skin (partial alpha already blended
// over the bare skin by the preview, so its edges fade into the skin) and `skin` the bare skin's
// colour in the same model. Where the design leaves the skin bare the ratio is the photo itself,
// so the photo's lighting, its colour cast and its texture carry through the tattoo; pixels away
// from the design are copied unchanged.

#include <skinscreen/colorimetry/color.h>
#include <skinscreen/common/executor.h>
#include <skinscreen/common/result.h>
#include <skinscreen/io/image.h>

#include <array>
#include <optional>

namespace skinscreen {

struct PhotoPoint {
    double x = 0, y = 0; ///< photo pixels, continuous: pixel (i, j) covers [i, i + 1) × [j, j + 1)
    bool operator==(const PhotoPoint&) const = default;
};

/// A projective map of the plane (3 × 3, row-major, h[8] = 1).
class Homography {
public:
    Homography() = default; ///< the identity
    /// The map taking the rectangle [0, width] × [0, height] to the quad `corners` (top-left,
    /// top-right, bottom-right, bottom-left). Fails for a degenerate quad (three corners on a
    /// line, a self-intersecting or folded one) or a non-finite corner.
    static Result<Homography> fromRectangle(double width, double height, const std::array<PhotoPoint, 4>& corners);
    PhotoPoint map(double u, double v) const;
    /// The inverse map (valid for any homography fromRectangle returned).
    Homography inverse() const;
    const std::array<double, 9>& coefficients() const { return m_h; }

private:
    std::array<double, 9> m_h{1, 0, 0, 0, 1, 0, 0, 0, 1};
};

/// A limb's curve: the design wrapped round a cylinder whose axis runs along the design's height
/// (a forearm, the design upright on it: it curves across its width) or along its width.
struct TryOnBend {
    enum class Axis { AlongHeight, AlongWidth };
    double radiusMm = 0; ///< 0: flat
    Axis axis = Axis::AlongHeight;
    bool operator==(const TryOnBend&) const = default;
};

/// A known length drawn on the photo: two points and the millimetres between them.
struct PhotoRuler {
    PhotoPoint a, b;
    double lengthMm = 0;
    bool operator==(const PhotoRuler&) const = default;
    double mmPerPixel() const;
};

/// Where the design lies on the photo.
struct TryOnPlacement {
    /// The design's top-left, top-right, bottom-right and bottom-left corners as the photo shows
    /// them (for a bent design: where its corners appear).
    std::array<PhotoPoint, 4> corners{};
    TryOnBend bend;
    /// The design's physical width (mm): what the bend's radius is measured against when there
    /// is no ruler, and the size the proof states. With a ruler, designWidthMm() derives it.
    double widthMm = 0;
    std::optional<PhotoRuler> ruler;
    bool operator==(const TryOnPlacement&) const = default;

    /// The design's width on the skin: from the ruler and the corners when there is a ruler (the
    /// arc round the limb when bent), else widthMm.
    double designWidthMm() const;
    /// The corners of a design of `width` × `height` pixels placed upright at `centre`, `scale`
    /// photo pixels to a design pixel, rotated by `degrees` (clockwise on the photo).
    static TryOnPlacement upright(double width, double height, PhotoPoint centre, double scale, double degrees = 0);
    /// The same placement moved by (dx, dy), turned by `degrees` about its centre and scaled by
    /// `factor` about it.
    TryOnPlacement moved(double dx, double dy) const;
    TryOnPlacement rotated(double degrees) const;
    TryOnPlacement scaled(double factor) const;
    PhotoPoint centre() const;
};

struct TryOnResult {
    Image image;                    ///< the photo with the tattoo
    std::size_t tattooedPixels = 0; ///< photo pixels with some of the design's ink
};

/// The layer the try-on puts on the photo: for each design pixel its colour over the bare skin
/// (straight from the preview's prediction, which blends partial alpha over the skin) and how
/// much of it is the design (its alpha). `asDrawn`: the design's own colours over the skin instead
/// of the prediction (the "as drawn" comparison). Both images are the design's size.
struct TryOnLayer {
    Image colour;   ///< linear-light sRGB (so that shrinking it averages light), opaque
    Image coverage; ///< the design's alpha, in r (g, b, a unused)
    Rgb skin;       ///< the bare skin's encoded sRGB colour (the shading's denominator)
    /// A layer of a design's prediction over `skin` (the prediction's size must be the design's).
    static Result<TryOnLayer> fromPrediction(const Image& design, const Image& predicted, const Lab& skin);
    /// The design's own colours blended over `skin` in linear light.
    static Result<TryOnLayer> asDrawn(const Image& design, const Lab& skin);
    /// The same at most `longSide` pixels on its long side (area-averaged): a large design's layer
    /// for a small view of the photo.
    TryOnLayer shrunk(int longSide) const;
};

/// The photo with `layer` placed on it (the header's equation), the layer's pixels as the design's
/// (a shrunk layer is placed by the same corners). The photo's pixels outside the design's quad,
/// and inside it where the design has no ink, are copied bit for bit. Fails for an unusable
/// placement (a degenerate quad, a bend with no size to measure it by, or one that wraps the
/// design more than half way round the limb); cancelled: an error of kind Cancelled.
Result<TryOnResult> renderTryOn(const Image& photo, const TryOnLayer& layer, const TryOnPlacement& placement,
                                Executor& executor = Executor::shared(),
                                const RunControl& run = {});

/// Where a design point (u, v) in design pixels (0 … width, 0 … height) appears on the photo,
/// bend included; std::nullopt when the placement is unusable (see renderTryOn's errors).
std::optional<PhotoPoint> tryOnDesignToPhoto(const TryOnPlacement& placement, double width, double height, double u, double v);

} // namespace skinscreen
