#include <skinscreen/colormanagement/ocio.h>

#include "ociosupport.h"


#include <Eigen/Dense>

#include <cstdlib>
#include <filesystem>


namespace OCIO = OCIO_NAMESPACE;

namespace skinscreen {

namespace {

Eigen::Matrix3d toEigen(const std::array<double, 9>& m) {
    Eigen::Matrix3d e;
    e << m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8];
    return e;
}
std::array<double, 9> fromEigen(const Eigen::Matrix3d& e) {
    return {e(0, 0), e(0, 1), e(0, 2), e(1, 0), e(1, 1), e(1, 2), e(2, 0), e(2, 1), e(2, 2)};
}
Eigen::Vector3d whiteXyz(const RgbPrimaries& p) {
    return {p.xy[6] / p.xy[7], 1.0, (1.0 - p.xy[6] - p.xy[7]) / p.xy[7]};
}

} // namespace

std::array<double, 9> rgbToXyzMatrix(const RgbPrimaries& p) {
    // SMPTE RP 177: the primaries' XYZ columns scaled so that RGB (1, 1, 1) is the white.
    Eigen::Matrix3d m;
    for (int c = 0; c < 3; ++c) {
        const double x = p.xy[2 * c], y = p.xy[2 * c + 1];
        m.col(c) = Eigen::Vector3d(x / y, 1.0, (1.0 - x - y) / y);
    }
    const Eigen::Vector3d s = m.partialPivLu().solve(whiteXyz(p));
    return fromEigen(m * s.asDiagonal());
}

std::array<double, 9> rgbToRgbMatrix(const RgbPrimaries& from, const RgbPrimaries& to) {
    // Bradford (method §10), as a matrix between the two whites.
    Eigen::Matrix3d b;
    b << 0.8951, 0.2664, -0.1614, -0.7502, 1.7135, 0.0367, 0.0389, -0.0685, 1.0296;
    const Eigen::Vector3d src = b * whiteXyz(from), dst = b * whiteXyz(to);
    const Eigen::Matrix3d adapt = b.inverse() * dst.cwiseQuotient(src).asDiagonal() * b;
    return fromEigen(toEigen(rgbToXyzMatrix(to)).inverse() * adapt * toEigen(rgbToXyzMatrix(from)));
}

namespace ociosupport {

OCIO::MatrixTransformRcPtr matrixTransform(const std::array<double, 9>& m) {
    const double m44[16] = {m[0], m[1], m[2], 0, m[3], m[4], m[5], 0, m[6], m[7], m[8], 0, 0, 0, 0, 1};
    auto t = OCIO::MatrixTransform::Create();
    t->setMatrix(m44);
    return t;
}

/// The sRGB curve as OCIO writes it: encoded → linear in the forward direction.
OCIO::ExponentWithLinearTransformRcPtr srgbCurve() {
    auto t = OCIO::ExponentWithLinearTransform::Create();
    const double gamma[4] = {2.4, 2.4, 2.4, 1.0}, offset[4] = {0.055, 0.055, 0.055, 0.0};
    t->setGamma(gamma);
    t->setOffset(offset);
    return t;
}

OCIO::ColorSpaceRcPtr colourSpace(const char* name, const char* family, const char* description) {
    auto cs = OCIO::ColorSpace::Create();
    cs->setName(name);
    cs->setFamily(family);
    cs->setDescription(description);
    cs->setBitDepth(OCIO::BIT_DEPTH_F32);
    return cs;
}

/// The spaces both the built-in and the exported config have: sRGB and Linear Rec.709.
void addSrgbAndLinear(OCIO::Config& config, bool aliases) {
    auto lin = colourSpace(kOcioLinearRec709, "Scene-linear", "Linear Rec.709 (sRGB primaries, D65): the reference space");
    auto srgb = colourSpace(kOcioSrgb, "Display-encoded", "sRGB (IEC 61966-2-1): the Skin-Screen Studio working space");
    if (aliases) {
        lin->setEncoding("scene-linear");
        lin->addAlias("lin_rec709");
        lin->addAlias("Linear");
        srgb->setEncoding("sdr-video");
        srgb->addAlias("srgb_tx");
    }
    config.addColorSpace(lin);
    srgb->setTransform(srgbCurve(), OCIO::COLORSPACE_DIR_TO_REFERENCE);
    config.addColorSpace(srgb);
}

} // namespace ociosupport

namespace {

using namespace ociosupport;

OCIO::ConstConfigRcPtr makeBuiltinConfig() {
    auto config = OCIO::Config::Create();
    config->setMajorVersion(2);
    config->setMinorVersion(0);
    config->setDescription("Skin-Screen Studio built-in input config");
    addSrgbAndLinear(*config, true);
    auto p3 = colourSpace(kOcioDisplayP3, "Display-encoded", "Display P3: P3 primaries, D65 white, the sRGB curve");
    p3->setEncoding("sdr-video");
    auto p3ToRef = OCIO::GroupTransform::Create();
    p3ToRef->appendTransform(srgbCurve());
    p3ToRef->appendTransform(matrixTransform(rgbToRgbMatrix(kDisplayP3Primaries, kRec709Primaries)));
    p3->setTransform(p3ToRef, OCIO::COLORSPACE_DIR_TO_REFERENCE);
    config->addColorSpace(p3);
    auto cg = colourSpace(kOcioAcescg, "ACES", "ACEScg: AP1 primaries, linear (Bradford-adapted to D65)");
    cg->setEncoding("scene-linear");
    cg->addAlias("ACES - ACEScg");
    cg->setTransform(matrixTransform(rgbToRgbMatrix(kAp1Primaries, kRec709Primaries)), OCIO::COLORSPACE_DIR_TO_REFERENCE);
    config->addColorSpace(cg);
    auto ap0 = colourSpace(kOcioAces2065, "ACES", "ACES2065-1: AP0 primaries, linear (Bradford-adapted to D65)");
    ap0->setEncoding("scene-linear");
    ap0->setTransform(matrixTransform(rgbToRgbMatrix(kAp0Primaries, kRec709Primaries)), OCIO::COLORSPACE_DIR_TO_REFERENCE);
    config->addColorSpace(ap0);
    config->setRole(OCIO::ROLE_DEFAULT, kOcioSrgb);
    config->setRole(OCIO::ROLE_SCENE_LINEAR, kOcioLinearRec709);
    config->setRole(OCIO::ROLE_REFERENCE, kOcioLinearRec709);
    config->setRole(OCIO::ROLE_COLOR_PICKING, kOcioSrgb);
    config->setRole(OCIO::ROLE_INTERCHANGE_SCENE, kOcioAces2065);
    config->addDisplayView("sRGB", "Standard", kOcioSrgb, "");
    config->validate();
    return config;
}


} // namespace

struct OcioConfig::Impl {
    OCIO::ConstConfigRcPtr config;
    std::string path;
    std::string working; ///< the working space's name in this config; empty: via interchange
};

namespace {

std::string findWorkingSpace(const OCIO::ConstConfigRcPtr& config) {
    // The usual names of encoded sRGB in the configs artists meet: ours, OCIO's ACES studio and
    // CG configs (2.1+), the ACES 1.x configs, Blender's, Krita's default.
    for (const char* n : {"sRGB", "sRGB - Texture", "srgb_tx", "Utility - sRGB - Texture", "sRGB Encoded Rec.709 (sRGB)",
                          "srgb_texture", "sRGB - Display", "srgb"}) {
        if (auto cs = config->getColorSpace(n); cs && !cs->isData())
            return cs->getName();
    }
    return {};
}

OCIO::ConstConfigRcPtr builtinConfig() {
    static const OCIO::ConstConfigRcPtr config = [] {
        const ClassicGlobalLocale classic;
        return makeBuiltinConfig();
    }();
    return config;
}

} // namespace

OcioConfig OcioConfig::builtin() {
    static const auto impl = std::make_shared<const Impl>(Impl{builtinConfig(), {}, kOcioSrgb});
    return OcioConfig(impl);
}

Result<OcioConfig> OcioConfig::fromFile(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        return makeError(ErrorCode::IoError, SKS_MSG_IN("skinscreen", "cannot open the OpenColorIO config '%1': no such file").with(path));
    const ClassicGlobalLocale classic;
    // Exceptions from OpenColorIO end here, at the adapter (style.md).
    try {
        auto config = OCIO::Config::CreateFromFile(path.c_str());
        config->validate();
        std::string working = findWorkingSpace(config);
        if (working.empty() && !config->hasRole(OCIO::ROLE_INTERCHANGE_SCENE))
            return makeError(ErrorCode::Unsupported,
                             SKS_MSG_IN("skinscreen", "the OpenColorIO config '%1' has neither an sRGB colour space (named sRGB, sRGB - Texture "
                                     "or srgb_tx) nor the aces_interchange role, so designs cannot be brought to the studio's "
                                     "sRGB through it; add one of them to the config").with(path));
        return OcioConfig(std::make_shared<const Impl>(Impl{config, path, std::move(working)}));
    } catch (const std::exception& e) {
        return makeError(ErrorCode::ParseError, SKS_MSG_IN("skinscreen", "the OpenColorIO config '%1' cannot be used: %2").with(path, std::string(e.what())));
    }
}

std::string OcioConfig::environmentPath() {
    const char* env = std::getenv("OCIO");
    return env ? env : "";
}

Result<OcioConfig> OcioConfig::fromEnvironment() {
    const std::string env = environmentPath();
    if (env.empty())
        return makeError(ErrorCode::InvalidArgument, SKS_MSG_IN("skinscreen", "the OCIO environment variable is not set"));
    return fromFile(env);
}

bool OcioConfig::isBuiltin() const { return m_impl->path.empty(); }
const std::string& OcioConfig::path() const { return m_impl->path; }

std::vector<std::string> OcioConfig::inputSpaces() const {
    std::vector<std::string> out;
    const auto& c = m_impl->config;
    for (int i = 0; i < c->getNumColorSpaces(); ++i) {
        const char* name = c->getColorSpaceNameByIndex(i);
        if (auto cs = c->getColorSpace(name); cs && !cs->isData())
            out.emplace_back(name);
    }
    return out;
}

bool OcioConfig::hasSpace(const std::string& name) const {
    if (name.empty())
        return false;
    auto cs = m_impl->config->getColorSpace(name.c_str());
    return cs && !cs->isData();
}

std::string OcioConfig::sceneLinearSpace() const {
    const auto& c = m_impl->config;
    if (c->hasRole(OCIO::ROLE_SCENE_LINEAR))
        if (auto cs = c->getColorSpace(OCIO::ROLE_SCENE_LINEAR))
            return cs->getName();
    return hasSpace(kOcioLinearRec709) ? kOcioLinearRec709 : std::string();
}

std::string OcioConfig::workingSpace() const { return m_impl->working; }

Status OcioConfig::toWorkingSpace(float* rgba, std::size_t pixels, const std::string& space) const {
    if (!hasSpace(space))
        return makeError(ErrorCode::InvalidArgument,
                         isBuiltin() ? SKS_MSG_IN("skinscreen", "the built-in OpenColorIO config has no colour space '%1' (it has sRGB, Linear Rec.709, Display P3, ACEScg and ACES2065-1)").with(space)
                                     : SKS_MSG_IN("skinscreen", "the OpenColorIO config '%1' has no colour space '%2'").with(path(), space));
    const ClassicGlobalLocale classic; // a FileTransform of a user config reads its LUT here
    try {
        OCIO::ConstProcessorRcPtr proc =
            m_impl->working.empty()
                ? OCIO::Config::GetProcessorFromConfigs(m_impl->config, space.c_str(), builtinConfig(), kOcioSrgb)
                : m_impl->config->getProcessor(space.c_str(), m_impl->working.c_str());
        auto cpu = proc->getDefaultCPUProcessor();
        // One row of at most 1 M pixels at a time: OCIO's image descriptions take a long width.
        constexpr std::size_t kChunk = std::size_t(1) << 20;
        for (std::size_t at = 0; at < pixels; at += kChunk) {
            const std::size_t n = std::min(kChunk, pixels - at);
            OCIO::PackedImageDesc desc(rgba + at * 4, static_cast<long>(n), 1, 4);
            cpu->apply(desc);
        }
        return {};
    } catch (const std::exception& e) {
        return makeError(ErrorCode::Unsupported, SKS_MSG_IN("skinscreen", "OpenColorIO cannot convert '%1' to sRGB: %2").with(space, std::string(e.what())));
    }
}

} // namespace skinscreen
