#include <skinscreen/lut/iccprofile.h>

#include <iconv.h>
#include "../colormanagement/lcmssupport.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <type_traits>

namespace skinscreen {
namespace {

// The ICC PCS white (D50) as LittleCMS and ICC.1 give it, Y = 100.
constexpr Xyz kD50Pcs{96.42, 100.0, 82.49};

int defaultForwardPoints(int inks) {
    switch (inks) {
    case 1: return 64;
    case 2: return 65;
    case 3: return 33;
    case 4: return 25;
    case 5: return 11;
    case 6: return 9;
    case 7: return 7;
    default: return 5;
    }
}

std::uint16_t unit16(double v) {
    if (!std::isfinite(v))
        return 0;
    return static_cast<std::uint16_t>(std::lround(std::clamp(v, 0.0, 1.0) * 65535.0));
}

// UTF-8 → wchar_t for LittleCMS's localised text (cmsMLUsetUTF8 arrived in LittleCMS 2.16;
// Debian 12 has 2.14), through glibc's iconv as io/files.cpp converts text files (the
// standard's converters are deprecated or follow the process locale). Output never has more
// characters than the input has bytes.
std::wstring wideOf(const std::string& s) {
    std::wstring w(s.size() + 1, L'\0');
    if (iconv_t cd = iconv_open("WCHAR_T", "UTF-8"); cd != reinterpret_cast<iconv_t>(-1)) {
        char* src = const_cast<char*>(s.data());
        std::size_t srcLeft = s.size();
        char* dst = reinterpret_cast<char*>(w.data());
        std::size_t dstLeft = w.size() * sizeof(wchar_t);
        const std::size_t r = iconv(cd, &src, &srcLeft, &dst, &dstLeft);
        iconv_close(cd);
        if (r != static_cast<std::size_t>(-1) && srcLeft == 0) {
            w.resize(w.size() - dstLeft / sizeof(wchar_t));
            return w;
        }
    }
    w.clear(); // not UTF-8 (names come from JSON, which is): its ASCII
    for (const char c : s) w.push_back(static_cast<unsigned char>(c) < 0x80 ? static_cast<wchar_t>(c) : L'?');
    return w;
}

struct MluDeleter {
    void operator()(cmsMLU* m) const { cmsMLUfree(m); }
};
struct PipelineDeleter {
    void operator()(cmsPipeline* p) const { cmsPipelineFree(p); }
};
struct ContextDeleter {
    void operator()(cmsContext c) const { cmsDeleteContext(c); }
};

struct LcmsErrors {
    std::string first;
};
void collectError(cmsContext ctx, cmsUInt32Number, const char* text) {
    auto* errors = static_cast<LcmsErrors*>(cmsGetContextUserData(ctx));
    if (errors && errors->first.empty() && text)
        errors->first = text;
}

bool writeText(cmsHPROFILE h, cmsTagSignature tag, const std::string& text) {
    std::unique_ptr<cmsMLU, MluDeleter> mlu(cmsMLUalloc(cmsGetProfileContextID(h), 1));
    const std::wstring w = wideOf(text);
    return mlu && cmsMLUsetWide(mlu.get(), "en", "US", w.c_str()) && cmsWriteTag(h, tag, mlu.get());
}

} // namespace

// A monotone, piecewise-linear map of one PCS axis (normalised 0–1) onto the inverse table's grid
// axis, which gives the part of the axis the gamut spans all but two nodes at each end: a skin's
// gamut fills a few percent of the PCS (Monk 9: L* 40–100, a* and b* within ±40 of the media
// white), and an even 33-node grid left it 1.1 ΔE00 (p95) off the model after a round trip.
namespace {
// Piecewise-linear through (from[i], to[i]), from ascending; zero-width pieces are skipped.
double throughKnots(const std::array<double, 4>& from, const std::array<double, 4>& to, double x) {
    x = std::clamp(x, 0.0, 1.0);
    for (std::size_t i = 0; i + 1 < from.size(); ++i)
        if (x <= from[i + 1] && from[i + 1] > from[i])
            return to[i] + (x - from[i]) / (from[i + 1] - from[i]) * (to[i + 1] - to[i]);
    return to.back();
}
} // namespace
double PcsShaper::forward(double x) const { return throughKnots({0, lo, hi, 1}, {0, f0, 1 - f1, 1}, x); }
double PcsShaper::inverse(double t) const { return throughKnots({0, f0, 1 - f1, 1}, {0, lo, hi, 1}, t); }
PcsShaper PcsShaper::spanning(double lo, double hi, int points) {
    PcsShaper s;
    s.lo = std::clamp(lo, 0.0, 1.0);
    s.hi = std::clamp(hi, s.lo, 1.0);
    const double outer = 2.0 / (points - 1);
    s.f0 = s.lo > 0 ? outer : 0;
    s.f1 = s.hi < 1 ? outer : 0;
    return s;
}

namespace {

// A curve set of `channels` identities (the mAB/mBA structure LittleCMS writes needs curves
// around the CLUT).
cmsStage* identityCurves(cmsContext ctx, int channels) { return cmsStageAllocToneCurves(ctx, channels, nullptr); }

// The version 2 PCS Lab encoding is the version 4 one scaled by 0xFF00 / 0xFFFF on every axis
// (L* = 100 at 0xFF00, a* = b* = 127 at 0xFF00): ICC.1:2001-04 Annex A.
constexpr double kV2OfV4 = 65280.0 / 65535.0;

// Three 4096-entry curves, f applied to each axis's normalised value.
template <typename F>
cmsStage* tabulatedCurves(cmsContext ctx, F f) {
    std::vector<cmsUInt16Number> values(4096);
    cmsToneCurve* curves[3] = {};
    for (int axis = 0; axis < 3; ++axis) {
        for (std::size_t i = 0; i < values.size(); ++i)
            values[i] = unit16(f(axis, double(i) / double(values.size() - 1)));
        curves[axis] = cmsBuildTabulatedToneCurve16(ctx, static_cast<cmsUInt32Number>(values.size()), values.data());
    }
    cmsStage* stage = curves[0] && curves[1] && curves[2] ? cmsStageAllocToneCurves(ctx, 3, curves) : nullptr;
    for (cmsToneCurve* c : curves)
        if (c)
            cmsFreeToneCurve(c);
    return stage;
}

// What a table is: from the inks to the PCS (A2B) or from the PCS to the inks or the gamut flag
// (B2A, gamt). `version2` writes the PCS side in the version 2 encoding (the tables hold v4).
enum class Direction { ToPcs, FromPcs };

std::unique_ptr<cmsPipeline, PipelineDeleter> clutPipeline(cmsContext ctx, int in, int out, int points,
                                                           const std::vector<std::uint16_t>& table, Direction direction,
                                                           bool version2,
                                                           const std::array<PcsShaper, 3>* shapers = nullptr) {
    std::unique_ptr<cmsPipeline, PipelineDeleter> p(cmsPipelineAlloc(ctx, in, out));
    if (!p)
        return nullptr;
    cmsStage* a = nullptr;
    if (direction == Direction::FromPcs && (shapers || version2)) {
        // The input curves: each axis's shaper (4096-entry tables), after the v2 code is read
        // as the v4 code the grid was computed in.
        a = tabulatedCurves(ctx, [&](int axis, double x) {
            const double v4 = version2 ? std::min(1.0, x / kV2OfV4) : x;
            return shapers ? (*shapers)[static_cast<std::size_t>(axis)].forward(v4) : v4;
        });
    } else {
        a = identityCurves(ctx, in);
    }
    cmsStage* clut = cmsStageAllocCLut16bit(ctx, points, in, out, table.data());
    cmsStage* b = direction == Direction::ToPcs && version2
                      ? tabulatedCurves(ctx, [](int, double x) { return x * kV2OfV4; })
                      : identityCurves(ctx, out);
    if (!a || !clut || !b || !cmsPipelineInsertStage(p.get(), cmsAT_END, a) ||
        !cmsPipelineInsertStage(p.get(), cmsAT_END, clut) || !cmsPipelineInsertStage(p.get(), cmsAT_END, b))
        return nullptr;
    return p;
}

cmsColorSpaceSignature colourSpaceFor(const Device& device) {
    const int n = device.inkCount();
    if (n == 4 && device.inks[0].id == "C" && device.inks[1].id == "M" && device.inks[2].id == "Y" &&
        device.inks[3].id == "K")
        return cmsSigCmykData;
    if (n == 1)
        return cmsSigGrayData;
    static const cmsColorSpaceSignature nColour[] = {cmsSig2colorData, cmsSig3colorData, cmsSig4colorData,
                                                     cmsSig5colorData, cmsSig6colorData, cmsSig7colorData,
                                                     cmsSig8colorData};
    return nColour[n - 2];
}

Lab inverseNodeLab(std::size_t node, int points, const std::array<PcsShaper, 3>* shapers = nullptr) {
    // LittleCMS's CLUT order: the first input (L*) varies slowest. Grid coordinate t of an axis
    // is, through the axis's shaper, the normalised PCS code x (x · 65535 is the 16-bit code):
    // L* = 100 x and a*, b* = 255 x − 128 (the version 4 Lab encoding).
    const std::size_t g = static_cast<std::size_t>(points);
    const double step = 1.0 / (points - 1);
    double t[3] = {double(node / (g * g)) * step, double((node / g) % g) * step, double(node % g) * step};
    if (shapers)
        for (int axis = 0; axis < 3; ++axis)
            t[axis] = (*shapers)[static_cast<std::size_t>(axis)].inverse(t[axis]);
    return Lab{t[0] * 100.0, t[1] * 255.0 - 128.0, t[2] * 255.0 - 128.0};
}

} // namespace

Xyz modelLabToAbsoluteD50(const Lab& modelLab) {
    return bradfordAdapt(labToXyz(modelLab, kD65WhiteSrgb), kD65WhiteSrgb, kD50Pcs);
}
Lab absoluteD50ToModelLab(const Xyz& xyzD50) {
    return xyzToLab(bradfordAdapt(xyzD50, kD50Pcs, kD65WhiteSrgb), kD65WhiteSrgb);
}
Lab relativePcsLab(const Xyz& xyzD50, const Xyz& mediaWhiteD50) { return xyzToLab(xyzD50, mediaWhiteD50); }
Xyz absoluteFromRelativePcs(const Lab& relative, const Xyz& mediaWhiteD50) { return labToXyz(relative, mediaWhiteD50); }

Concentrations concentrationsOfDeviceValues(const Device& device, const double* values) {
    const int n = device.inkCount();
    Concentrations c(n);
    double sum = 0;
    for (int p = 0; p < n; ++p) {
        const double v = std::isfinite(values[p]) ? std::clamp(values[p], 0.0, 1.0) : 0.0;
        c[p] = v * device.maxConcentration(p);
        sum += c[p];
    }
    if (sum > 1.0)
        c /= sum;
    return c;
}

IccProfileBuilder::IccProfileBuilder(const PreviewPipeline& pipeline, IccProfileOptions options)
    : m_pipeline(pipeline), m_options(std::move(options)), m_inks(pipeline.device().inkCount()) {
    m_forwardPoints = m_options.forwardGridPoints > 0 ? m_options.forwardGridPoints : defaultForwardPoints(m_inks);
    if (!validateOptions())
        return;
    m_separator = std::make_unique<Separator>(pipeline.mixer(), pipeline.device(), SeparationOptions::preview());

    // The forward table: the model at every node, absolute D50 first, to find the media white.
    std::size_t nodes = 1;
    for (int p = 0; p < m_inks; ++p)
        nodes *= static_cast<std::size_t>(m_forwardPoints);
    std::vector<Xyz> absolute(nodes);
    std::vector<std::uint8_t> depositable(nodes);
    const Xyz skin = modelLabToAbsoluteD50(pipeline.substrateLab());
    m_mediaWhite = skin;
    std::vector<double> v(static_cast<std::size_t>(m_inks));
    double lightestY = skin.Y;
    for (std::size_t i = 0; i < nodes; ++i) {
        std::size_t rest = i;
        for (int p = m_inks - 1; p >= 0; --p) { // the last ink varies fastest
            v[static_cast<std::size_t>(p)] = double(rest % m_forwardPoints) / (m_forwardPoints - 1);
            rest /= static_cast<std::size_t>(m_forwardPoints);
        }
        // Above the ink limit the machine deposits nothing (Eq. 1–2 need Σ c ≤ 1). Holding the
        // colour at the limit there would put a kink through every cell the limit cuts, and the
        // tables would miss the model by up to 3 ΔE00 next to it (measured on Monk 9); the model
        // is continued to first order instead (its Jacobian at the limit), so cells that straddle
        // the limit interpolate as smoothly as the others.
        Concentrations c(m_inks);
        double sum = 0;
        for (int p = 0; p < m_inks; ++p) {
            c[p] = v[static_cast<std::size_t>(p)] * pipeline.device().maxConcentration(p);
            sum += c[p];
        }
        Lab lab;
        if (sum > 1.0) {
            const Concentrations atLimit = c / sum;
            LabJacobian jacobian(3, m_inks);
            lab = pipeline.mixer().labWithJacobian(atLimit, jacobian);
            const Eigen::Vector3d beyond = jacobian * (c - atLimit);
            lab = Lab{lab.L + beyond[0], lab.a + beyond[1], lab.b + beyond[2]};
        } else {
            lab = pipeline.mixer().lab(c);
        }
        absolute[i] = modelLabToAbsoluteD50(lab);
        depositable[i] = sum <= 1.0;
        if (sum <= 1.0)
            lightestY = std::max(lightestY, absolute[i].Y);
    }
    // Inks lighter than the skin (yellow on Monk 8–10) would need L* > 100 in the media-relative
    // PCS: the media white is then the skin's colour made as light as the lightest ink colour.
    // Keeping the skin's chromaticity keeps a* and b* of every colour within the PCS's range (a
    // yellow media white put blues below b* = −128, 3 ΔE00 off), and absolute colorimetric still
    // gives the model's colours.
    if (lightestY > skin.Y * (1 + 1e-9)) {
        const double k = lightestY / skin.Y;
        m_mediaWhite = Xyz{skin.X * k, skin.Y * k, skin.Z * k};
        m_whiteIsBareSkin = false;
    }
    m_forward.resize(nodes * 3);
    double lo[3] = {1, 1, 1}, hi[3] = {0, 0, 0};
    for (std::size_t i = 0; i < nodes; ++i) {
        const Lab rel = relativePcsLab(absolute[i], m_mediaWhite);
        cmsCIELab lab{rel.L, rel.a, rel.b};
        cmsFloat2LabEncoded(&m_forward[i * 3], &lab);
        if (depositable[i])
            for (int axis = 0; axis < 3; ++axis) {
                lo[axis] = std::min(lo[axis], m_forward[i * 3 + axis] / 65535.0);
                hi[axis] = std::max(hi[axis], m_forward[i * 3 + axis] / 65535.0);
            }
    }
    // The colorimetric and gamut tables' grid spans the gamut (and 3 % of the axis around it).
    for (int axis = 0; axis < 3; ++axis)
        m_shapers[static_cast<std::size_t>(axis)] =
            PcsShaper::spanning(lo[axis] - 0.03, hi[axis] + 0.03, m_options.inverseGridPoints);
    const std::size_t inverse = nodeCount();
    m_perceptual.assign(inverse * static_cast<std::size_t>(m_inks), 0);
    m_colorimetric.assign(inverse * static_cast<std::size_t>(m_inks), 0);
    m_gamut.assign(inverse, 0);
    m_done.assign(inverse, 0);
}

IccProfileBuilder::~IccProfileBuilder() = default;

Status IccProfileBuilder::validateOptions() const {
    if (m_options.inverseGridPoints < 9 || m_options.inverseGridPoints > 65)
        return makeError(ErrorCode::InvalidArgument, SKS_MSG_IN("skinscreen", "the ICC profile's inverse grid must have 9 to 65 points per axis, not %1").with(m_options.inverseGridPoints));
    if (m_options.version != 2 && m_options.version != 4)
        return makeError(ErrorCode::InvalidArgument, SKS_MSG_IN("skinscreen", "the ICC profile's version must be 2 or 4, not %1").with(m_options.version));
    if (m_forwardPoints < 2 || m_forwardPoints > 255)
        return makeError(ErrorCode::InvalidArgument, SKS_MSG_IN("skinscreen", "the ICC profile's forward grid must have 2 to 255 points per ink, not %1").with(m_forwardPoints));
    double nodes = 1;
    for (int p = 0; p < m_inks; ++p)
        nodes *= m_forwardPoints;
    if (nodes > 4e6)
        return makeError(ErrorCode::TooLarge, SKS_MSG_IN("skinscreen", "an ICC forward table of %1 points for %2 inks is too large (at most 4 million nodes)").with(m_forwardPoints, m_inks));
    return {};
}

std::size_t IccProfileBuilder::nodeCount() const {
    const auto g = static_cast<std::size_t>(std::clamp(m_options.inverseGridPoints, 9, 65));
    return g * g * g;
}

bool IccProfileBuilder::evaluate(std::size_t begin, std::size_t end, const std::atomic<bool>* cancel) {
    if (!m_separator)
        return false;
    const Device& device = m_pipeline.device();
    const std::size_t n = static_cast<std::size_t>(m_inks);
    end = std::min(end, nodeCount());
    for (std::size_t i = begin; i < end; ++i) {
        if (cancel && (i & 63) == 0 && cancel->load(std::memory_order_relaxed))
            return false;
        // Perceptual: the PCS colour as the design's colour (white = the design's white).
        const Lab pcs = inverseNodeLab(i, m_options.inverseGridPoints);
        const PipelineColour perceptual = m_pipeline.evaluate(absoluteD50ToModelLab(labToXyz(pcs, kD50Pcs)));
        // Colorimetric: the media-relative colour, absolute, separated as it is (on the grid
        // the shapers spread over the gamut).
        const Lab relative = inverseNodeLab(i, m_options.inverseGridPoints, &m_shapers);
        const Separation colorimetric =
            m_separator->separate(absoluteD50ToModelLab(absoluteFromRelativePcs(relative, m_mediaWhite)));
        for (std::size_t p = 0; p < n; ++p) {
            const double u = device.maxConcentration(static_cast<int>(p));
            m_perceptual[i * n + p] = unit16(perceptual.concentrations[static_cast<Eigen::Index>(p)] / u);
            m_colorimetric[i * n + p] = unit16(colorimetric.concentrations[static_cast<Eigen::Index>(p)] / u);
        }
        m_gamut[i] = colorimetric.deltaE00 <= 1.0 ? 0 : unit16((colorimetric.deltaE00 - 1.0) / 9.0 + 1.0 / 65535);
        m_done[i] = 1;
    }
    return true;
}

std::string IccProfileBuilder::description() const {
    if (!m_options.description.empty())
        return m_options.description;
    return "Skin-Screen: " + m_pipeline.device().name + " on " + m_pipeline.substrate().name + ", " +
           toString(m_pipeline.strategy());
}

Result<std::string> IccProfileBuilder::build() const {
    if (Status s = validateOptions(); !s)
        return s.error();
    if (std::find(m_done.begin(), m_done.end(), std::uint8_t{0}) != m_done.end())
        return makeError(ErrorCode::InvalidArgument, SKS_MSG_IN("skinscreen", "the ICC profile's inverse tables are not all evaluated"));

    LcmsErrors errors;
    std::unique_ptr<std::remove_pointer_t<cmsContext>, ContextDeleter> ctx(cmsCreateContext(nullptr, &errors));
    if (!ctx)
        return makeError(ErrorCode::IoError, SKS_MSG_IN("skinscreen", "LittleCMS could not start"));
    cmsSetLogErrorHandlerTHR(ctx.get(), collectError);
    lcmssupport::ProfilePtr h(cmsCreateProfilePlaceholder(ctx.get()));
    auto failed = [&](const Message& what) {
        return makeError(ErrorCode::IoError, SKS_MSG_IN("skinscreen", "cannot build the ICC profile (%1)%2").with(what, (errors.first.empty() ? std::string() : ": " + errors.first)));
    };
    if (!h)
        return failed(SKS_MSG_IN("skinscreen", "no profile"));
    const Device& device = m_pipeline.device();
    const bool v2 = m_options.version == 2;
    cmsSetProfileVersion(h.get(), v2 ? 2.4 : 4.3);
    cmsSetDeviceClass(h.get(), cmsSigOutputClass);
    cmsSetColorSpace(h.get(), colourSpaceFor(device));
    cmsSetPCS(h.get(), cmsSigLabData);
    cmsSetHeaderRenderingIntent(h.get(), INTENT_PERCEPTUAL);

    const std::string skin = m_pipeline.substrate().name.empty() ? m_pipeline.substrate().id : m_pipeline.substrate().name;
    if (!writeText(h.get(), cmsSigProfileDescriptionTag, description()) ||
        !writeText(h.get(), cmsSigCopyrightTag, m_options.copyright) ||
        !writeText(h.get(), cmsSigDeviceMfgDescTag, "Skin-Screen Studio") ||
        !writeText(h.get(), cmsSigDeviceModelDescTag,
                   device.name + " on " + skin + " (" + m_pipeline.substrate().id + "), perceptual: " +
                       toString(m_pipeline.strategy()) +
                       (m_whiteIsBareSkin ? ", media white: the bare skin"
                                          : ", media white: the bare skin made as light as the lightest ink colour")))
        return failed(SKS_MSG_IN("skinscreen", "text tags"));

    const cmsCIEXYZ white{m_mediaWhite.X / 100.0, m_mediaWhite.Y / 100.0, m_mediaWhite.Z / 100.0};
    if (!cmsWriteTag(h.get(), cmsSigMediaWhitePointTag, &white))
        return failed(SKS_MSG_IN("skinscreen", "media white"));
    // chad: the Bradford matrix from the model's D65 to the PCS's D50 (columns: the adapted axes).
    double chad[9];
    for (int col = 0; col < 3; ++col) {
        const Xyz e{col == 0 ? 1.0 : 0.0, col == 1 ? 1.0 : 0.0, col == 2 ? 1.0 : 0.0};
        const Xyz m = bradfordAdapt(e, kD65WhiteSrgb, kD50Pcs);
        chad[0 * 3 + col] = m.X;
        chad[1 * 3 + col] = m.Y;
        chad[2 * 3 + col] = m.Z;
    }
    if (!cmsWriteTag(h.get(), cmsSigChromaticAdaptationTag, chad))
        return failed(SKS_MSG_IN("skinscreen", "chromatic adaptation"));

    const int g = m_options.inverseGridPoints;
    // LittleCMS writes these as lutAtoBType/lutBtoAType in a version 4 profile, lut16Type in a
    // version 2 one (the curve–CLUT–curve structure both can hold).
    auto forward = clutPipeline(ctx.get(), m_inks, 3, m_forwardPoints, m_forward, Direction::ToPcs, v2);
    auto perceptual = clutPipeline(ctx.get(), 3, m_inks, g, m_perceptual, Direction::FromPcs, v2);
    auto colorimetric = clutPipeline(ctx.get(), 3, m_inks, g, m_colorimetric, Direction::FromPcs, v2, &m_shapers);
    auto gamut = clutPipeline(ctx.get(), 3, 1, g, m_gamut, Direction::FromPcs, v2, &m_shapers);
    if (!forward || !perceptual || !colorimetric || !gamut)
        return failed(SKS_MSG_IN("skinscreen", "tables"));
    // One forward table serves the three intents and the perceptual table the saturation intent
    // too: linked tags (ICC.1 §7.3.2), stored once.
    if (!cmsWriteTag(h.get(), cmsSigAToB0Tag, forward.get()) || !cmsLinkTag(h.get(), cmsSigAToB1Tag, cmsSigAToB0Tag) ||
        !cmsLinkTag(h.get(), cmsSigAToB2Tag, cmsSigAToB0Tag) || !cmsWriteTag(h.get(), cmsSigBToA0Tag, perceptual.get()) ||
        !cmsWriteTag(h.get(), cmsSigBToA1Tag, colorimetric.get()) || !cmsLinkTag(h.get(), cmsSigBToA2Tag, cmsSigBToA0Tag) ||
        !cmsWriteTag(h.get(), cmsSigGamutTag, gamut.get()))
        return failed(SKS_MSG_IN("skinscreen", "writing the tables"));

    // Colorant table: each ink's name and its colour at full strength on the skin (media-relative).
    // Version 2 has neither it nor a profile ID.
    auto writeColorants = [&] {
        cmsNAMEDCOLORLIST* colorants = cmsAllocNamedColorList(ctx.get(), static_cast<cmsUInt32Number>(m_inks), 0, "", "");
        if (!colorants)
            return false;
        for (int p = 0; p < m_inks; ++p) {
            std::vector<double> v(static_cast<std::size_t>(m_inks), 0.0);
            v[static_cast<std::size_t>(p)] = 1.0;
            const Lab rel = relativePcsLab(
                modelLabToAbsoluteD50(m_pipeline.mixer().lab(concentrationsOfDeviceValues(device, v.data()))), m_mediaWhite);
            const cmsCIELab lab{rel.L, rel.a, rel.b};
            cmsUInt16Number pcs[3];
            cmsFloat2LabEncoded(pcs, &lab);
            const Ink& ink = device.inks[static_cast<std::size_t>(p)];
            const std::string name = (ink.name.empty() ? ink.id : ink.name).substr(0, 31);
            cmsAppendNamedColor(colorants, name.c_str(), pcs, nullptr);
        }
        const bool ok = cmsWriteTag(h.get(), cmsSigColorantTableTag, colorants);
        cmsFreeNamedColorList(colorants);
        return ok;
    };
    if (!v2) {
        if (!writeColorants())
            return failed(SKS_MSG_IN("skinscreen", "colorant table"));
        if (!cmsMD5computeID(h.get()))
            return failed(SKS_MSG_IN("skinscreen", "profile ID"));
    }
    cmsUInt32Number size = 0;
    if (!cmsSaveProfileToMem(h.get(), nullptr, &size) || size == 0)
        return failed(SKS_MSG_IN("skinscreen", "size"));
    std::string bytes(size, '\0');
    if (!cmsSaveProfileToMem(h.get(), bytes.data(), &size))
        return failed(SKS_MSG_IN("skinscreen", "saving"));
    bytes.resize(size);
    return bytes;
}

Result<std::string> buildIccProfile(const PreviewPipeline& pipeline, const IccProfileOptions& options,
                                    const std::atomic<bool>* cancel) {
    IccProfileBuilder builder(pipeline, options);
    if (Status s = builder.validateOptions(); !s)
        return s.error();
    if (!builder.evaluate(0, builder.nodeCount(), cancel))
        return makeError(ErrorCode::Cancelled, SKS_MSG("the ICC profile was cancelled"));
    return builder.build();
}

} // namespace skinscreen
