#include <skinscreen/tryon/tryon.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace skinscreen {
namespace {

constexpr double kPi = std::numbers::pi;

bool finite(const PhotoPoint& p) { return std::isfinite(p.x) && std::isfinite(p.y); }
double cross(const PhotoPoint& o, const PhotoPoint& a, const PhotoPoint& b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}
double distance(const PhotoPoint& a, const PhotoPoint& b) { return std::hypot(b.x - a.x, b.y - a.y); }

// The bend in the layer's pixels: the half-angle θ the design's curved side spans round the limb
// and the radius in layer pixels. The corners are where the design's corners appear, so the
// flat coordinate u' (what the homography places) runs over the same [0, W] as the design's u, and
// u' − W/2 = (W/2) · sin((u − W/2) / R) / sin θ with θ = W / (2R): the design's middle is seen face
// on, its sides foreshortened as the limb turns away.
struct Bend {
    bool on = false;
    bool alongHeight = true;
    double radius = 0, theta = 0, sinTheta = 1;
};

Result<Bend> bendFor(const TryOnPlacement& placement, double width, double height) {
    Bend b;
    if (!(placement.bend.radiusMm > 0)) return b;
    const double widthMm = placement.designWidthMm();
    if (!(widthMm > 0))
        return makeError(ErrorCode::InvalidArgument,
                         SKS_MSG("the bend needs the design's size: draw a ruler on the photo or give the design's width in mm"));
    b.on = true;
    b.alongHeight = placement.bend.axis == TryOnBend::Axis::AlongHeight;
    b.radius = placement.bend.radiusMm * width / widthMm; // layer pixels
    const double curved = b.alongHeight ? width : height;
    b.theta = curved / (2 * b.radius);
    if (!(b.theta < 0.45 * kPi))
        return makeError(ErrorCode::InvalidArgument,
                         SKS_MSG("the design wraps more than half way round the limb at a %1 mm radius; give a larger radius")
                             .with(Message::number(placement.bend.radiusMm, 3)));
    b.sinTheta = std::sin(b.theta);
    return b;
}

// Flat (what the homography places) to design coordinates along the curved side `c` of length L.
inline double unbend(double flat, double L, const Bend& b) {
    const double s = std::clamp((flat - L / 2) / (L / 2), -1.0, 1.0);
    return L / 2 + b.radius * std::asin(s * b.sinTheta);
}
inline double bendForward(double design, double L, const Bend& b) {
    return L / 2 + (L / 2) * std::sin((design - L / 2) / b.radius) / b.sinTheta;
}

// Bilinear sample of plane `c` of `img` at continuous pixel position (x, y) (pixel centres at
// +0.5); outside the image the plane is `outside`.
inline float bilinear(const Image& img, int c, double x, double y, float outside) {
    const double fx = x - 0.5, fy = y - 0.5;
    const int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
    const float tx = float(fx - x0), ty = float(fy - y0);
    auto at = [&](int i, int j) -> float {
        if (i < 0 || j < 0 || i >= img.width || j >= img.height) return outside;
        return img.pixel(i, j)[c];
    };
    const float top = at(x0, y0) * (1 - tx) + at(x0 + 1, y0) * tx;
    const float bottom = at(x0, y0 + 1) * (1 - tx) + at(x0 + 1, y0 + 1) * tx;
    return top * (1 - ty) + bottom * ty;
}

Result<TryOnLayer> layerOf(const Image& design, const Lab& skin, const std::function<Rgb(std::size_t)>& colourAt) {
    if (design.empty()) return makeError(ErrorCode::InvalidArgument, SKS_MSG("there is no design to try on"));
    TryOnLayer layer;
    layer.skin = clampUnit(labToSrgb(skin));
    const Rgb skinLinear = srgbDecode(layer.skin);
    layer.colour = Image::filled(design.width, design.height, 0, 0, 0, 1);
    layer.coverage = Image::filled(design.width, design.height, 0, 0, 0, 1);
    for (std::size_t p = 0; p < design.pixelCount(); ++p) {
        const float a = design.rgba[p * 4 + 3];
        const float alpha = std::isfinite(a) ? std::clamp(a, 0.f, 1.f) : 0.f;
        const Rgb lin = alpha > 0 ? colourAt(p) : skinLinear;
        float* o = layer.colour.rgba.data() + p * 4;
        o[0] = float(lin.r), o[1] = float(lin.g), o[2] = float(lin.b);
        layer.coverage.rgba[p * 4] = alpha;
    }
    return layer;
}

} // namespace

Result<Homography> Homography::fromRectangle(double width, double height, const std::array<PhotoPoint, 4>& q) {
    if (!(width > 0) || !(height > 0) || !std::isfinite(width) || !std::isfinite(height))
        return makeError(ErrorCode::InvalidArgument, SKS_MSG_IN("skinscreen", "the design has no size to place"));
    for (const PhotoPoint& p : q)
        if (!finite(p)) return makeError(ErrorCode::InvalidArgument, SKS_MSG_IN("skinscreen", "a corner of the placement is not a number"));
    // A convex quad, corners in order: every turn the same way, and enough area to see.
    double turns[4];
    for (int i = 0; i < 4; ++i) turns[i] = cross(q[i], q[(i + 1) % 4], q[(i + 2) % 4]);
    const bool clockwise = turns[0] > 0 && turns[1] > 0 && turns[2] > 0 && turns[3] > 0;
    const bool anticlockwise = turns[0] < 0 && turns[1] < 0 && turns[2] < 0 && turns[3] < 0;
    const double area = 0.5 * std::abs(cross(q[0], q[1], q[2]) + cross(q[0], q[2], q[3]));
    if (!(clockwise || anticlockwise) || area < 1.0)
        return makeError(ErrorCode::InvalidArgument,
                         SKS_MSG_IN("skinscreen", "the design's four corners do not make a quad (they cross, fold or lie on a line); drag them apart"));
    // The direct linear transform of the four correspondences: eight equations in h0 … h7. Eigen's
    // LU of the 8 × 8 system (OpenCV's getPerspectiveTransform solves the same one).
    const double src[4][2] = {{0, 0}, {width, 0}, {width, height}, {0, height}};
    Eigen::Matrix<double, 8, 8> A;
    Eigen::Matrix<double, 8, 1> b;
    for (int i = 0; i < 4; ++i) {
        const double u = src[i][0], v = src[i][1], x = q[i].x, y = q[i].y;
        A.row(2 * i) << u, v, 1, 0, 0, 0, -u * x, -v * x;
        A.row(2 * i + 1) << 0, 0, 0, u, v, 1, -u * y, -v * y;
        b(2 * i) = x;
        b(2 * i + 1) = y;
    }
    const Eigen::Matrix<double, 8, 1> h = A.fullPivLu().solve(b);
    if (!h.allFinite()) return makeError(ErrorCode::InvalidArgument, SKS_MSG_IN("skinscreen", "the design's four corners do not make a quad (they cross, fold or lie on a line); drag them apart"));
    Homography H;
    for (int i = 0; i < 8; ++i) H.m_h[std::size_t(i)] = h(i);
    H.m_h[8] = 1;
    return H;
}

PhotoPoint Homography::map(double u, double v) const {
    const auto& h = m_h;
    const double w = h[6] * u + h[7] * v + h[8];
    return {(h[0] * u + h[1] * v + h[2]) / w, (h[3] * u + h[4] * v + h[5]) / w};
}

Homography Homography::inverse() const {
    Eigen::Matrix3d m;
    m << m_h[0], m_h[1], m_h[2], m_h[3], m_h[4], m_h[5], m_h[6], m_h[7], m_h[8];
    const Eigen::Matrix3d inv = m.inverse();
    Homography H;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) H.m_h[std::size_t(r * 3 + c)] = inv(r, c) / inv(2, 2);
    return H;
}

double PhotoRuler::mmPerPixel() const {
    const double d = distance(a, b);
    return d > 0 && lengthMm > 0 && std::isfinite(lengthMm) ? lengthMm / d : 0;
}

double TryOnPlacement::designWidthMm() const {
    if (!ruler) return widthMm > 0 && std::isfinite(widthMm) ? widthMm : 0;
    const double mmPerPx = ruler->mmPerPixel();
    if (!(mmPerPx > 0)) return 0;
    const double seen = 0.5 * (distance(corners[0], corners[1]) + distance(corners[3], corners[2])) * mmPerPx;
    if (!(bend.radiusMm > 0) || bend.axis == TryOnBend::Axis::AlongWidth) return seen;
    // Bent across its width: what the photo shows is the chord 2R sin θ of the arc 2Rθ.
    const double r = bend.radiusMm;
    if (seen >= 2 * r) return 0; // wider than the limb: no such bend
    return 2 * r * std::asin(seen / (2 * r));
}

PhotoPoint TryOnPlacement::centre() const {
    PhotoPoint c;
    for (const PhotoPoint& p : corners) c.x += p.x / 4, c.y += p.y / 4;
    return c;
}

TryOnPlacement TryOnPlacement::upright(double width, double height, PhotoPoint centre, double scale, double degrees) {
    TryOnPlacement p;
    const double hw = width * scale / 2, hh = height * scale / 2;
    const double offsets[4][2] = {{-hw, -hh}, {hw, -hh}, {hw, hh}, {-hw, hh}};
    for (int i = 0; i < 4; ++i) p.corners[std::size_t(i)] = {centre.x + offsets[i][0], centre.y + offsets[i][1]};
    return p.rotated(degrees);
}

TryOnPlacement TryOnPlacement::moved(double dx, double dy) const {
    TryOnPlacement p = *this;
    for (PhotoPoint& c : p.corners) c.x += dx, c.y += dy;
    return p;
}

TryOnPlacement TryOnPlacement::rotated(double degrees) const {
    TryOnPlacement p = *this;
    const PhotoPoint o = centre();
    const double a = degrees * kPi / 180, c = std::cos(a), s = std::sin(a);
    for (PhotoPoint& q : p.corners) {
        const double x = q.x - o.x, y = q.y - o.y;
        q = {o.x + c * x - s * y, o.y + s * x + c * y}; // y down: clockwise on the photo
    }
    return p;
}

TryOnPlacement TryOnPlacement::scaled(double factor) const {
    TryOnPlacement p = *this;
    const PhotoPoint o = centre();
    for (PhotoPoint& q : p.corners) q = {o.x + (q.x - o.x) * factor, o.y + (q.y - o.y) * factor};
    return p;
}

Result<TryOnLayer> TryOnLayer::fromPrediction(const Image& design, const Image& predicted, const Lab& skin) {
    if (predicted.width != design.width || predicted.height != design.height)
        return makeError(ErrorCode::InvalidArgument, SKS_MSG_IN("skinscreen", "the prediction is not the design's size"));
    return layerOf(design, skin, [&](std::size_t p) {
        const float* c = predicted.rgba.data() + p * 4;
        return srgbDecode(clampUnit(Rgb{c[0], c[1], c[2]}));
    });
}

Result<TryOnLayer> TryOnLayer::asDrawn(const Image& design, const Lab& skin) {
    const Rgb skinLinear = srgbDecode(clampUnit(labToSrgb(skin)));
    return layerOf(design, skin, [&](std::size_t p) {
        const float* c = design.rgba.data() + p * 4;
        const double a = std::clamp(c[3], 0.f, 1.f);
        const Rgb lin = srgbDecode(clampUnit(Rgb{std::isfinite(c[0]) ? c[0] : 0.f, std::isfinite(c[1]) ? c[1] : 0.f,
                                                 std::isfinite(c[2]) ? c[2] : 0.f}));
        return Rgb{a * lin.r + (1 - a) * skinLinear.r, a * lin.g + (1 - a) * skinLinear.g, a * lin.b + (1 - a) * skinLinear.b};
    });
}

TryOnLayer TryOnLayer::shrunk(int longSide) const {
    TryOnLayer s;
    s.skin = skin;
    s.colour = downscaleToFit(colour, longSide);
    s.coverage = downscaleToFit(coverage, longSide);
    return s;
}

std::optional<PhotoPoint> tryOnDesignToPhoto(const TryOnPlacement& placement, double width, double height, double u, double v) {
    auto H = Homography::fromRectangle(width, height, placement.corners);
    auto bend = bendFor(placement, width, height);
    if (!H || !bend) return std::nullopt;
    if (bend->on) {
        if (bend->alongHeight) u = bendForward(u, width, *bend);
        else v = bendForward(v, height, *bend);
    }
    return H->map(u, v);
}

Result<TryOnResult> renderTryOn(const Image& photo, const TryOnLayer& layer, const TryOnPlacement& placement, Executor& executor,
                                const RunControl& run) {
    if (photo.empty()) return makeError(ErrorCode::InvalidArgument, SKS_MSG("there is no photo to try the design on"));
    const Image& colour = layer.colour;
    const Image& coverage = layer.coverage;
    if (colour.empty() || coverage.width != colour.width || coverage.height != colour.height)
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("there is no design to try on"));
    const double W = colour.width, Hh = colour.height;
    auto H = Homography::fromRectangle(W, Hh, placement.corners);
    if (!H) return H.error();
    auto bend = bendFor(placement, W, Hh);
    if (!bend) return bend.error();
    const Homography inv = H->inverse();
    const Rgb skinLinear = srgbDecode(layer.skin);
    // The shading's denominator, kept off zero for the darkest skins (a photo pixel darker than
    // the skin still shades the tattoo darker, never divides by nothing).
    const double skinFloor = 1e-4;
    const double sk[3] = {std::max(skinLinear.r, skinFloor), std::max(skinLinear.g, skinFloor), std::max(skinLinear.b, skinFloor)};

    TryOnResult result;
    result.image = photo; // every pixel the design does not touch stays bit for bit
    int x0 = photo.width, y0 = photo.height, x1 = 0, y1 = 0;
    for (const PhotoPoint& c : placement.corners) {
        x0 = std::min(x0, int(std::floor(c.x))), y0 = std::min(y0, int(std::floor(c.y)));
        x1 = std::max(x1, int(std::ceil(c.x))), y1 = std::max(y1, int(std::ceil(c.y)));
    }
    x0 = std::clamp(x0, 0, photo.width), x1 = std::clamp(x1, 0, photo.width);
    y0 = std::clamp(y0, 0, photo.height), y1 = std::clamp(y1, 0, photo.height);
    if (x0 >= x1 || y0 >= y1) return result;

    constexpr int kRowsPerItem = 16;
    const int rows = y1 - y0;
    const std::size_t items = std::size_t((rows + kRowsPerItem - 1) / kRowsPerItem);
    std::vector<std::size_t> tattooed(items, 0);
    const auto& h = inv.coefficients();
    const bool ran = executor.parallelFor(items, [&](std::size_t item) {
        const int ya = y0 + int(item) * kRowsPerItem, yb = std::min(y1, ya + kRowsPerItem);
        std::size_t count = 0;
        for (int y = ya; y < yb; ++y) {
            if (run.cancelled()) return;
            const double py = y + 0.5;
            for (int x = x0; x < x1; ++x) {
                const double px = x + 0.5;
                const double w = h[6] * px + h[7] * py + h[8];
                double u = (h[0] * px + h[1] * py + h[2]) / w, v = (h[3] * px + h[4] * py + h[5]) / w;
                if (!(u >= 0 && u <= W && v >= 0 && v <= Hh)) continue;
                if (bend->on) {
                    if (bend->alongHeight) u = unbend(u, W, *bend);
                    else v = unbend(v, Hh, *bend);
                }
                const float a = bilinear(coverage, 0, u, v, 0.f);
                if (!(a > 0)) continue;
                const float* src = photo.pixel(x, y);
                float* dst = result.image.pixel(x, y);
                const float skinOutside[3] = {float(skinLinear.r), float(skinLinear.g), float(skinLinear.b)};
                for (int c = 0; c < 3; ++c) {
                    const double shade = srgbDecode(std::clamp(double(src[c]), 0.0, 1.0)) / sk[c];
                    const double lit = bilinear(colour, c, u, v, skinOutside[c]) * shade;
                    dst[c] = float(srgbEncode(std::clamp(lit, 0.0, 1.0)));
                }
                ++count;
            }
        }
        tattooed[item] = count;
    }, run);
    if (!ran || run.cancelled()) return makeError(ErrorCode::Cancelled, SKS_MSG("the try-on was cancelled"));
    for (std::size_t n : tattooed) result.tattooedPixels += n;
    return result;
}

} // namespace skinscreen
