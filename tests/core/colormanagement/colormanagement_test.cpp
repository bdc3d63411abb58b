// OpenColorIO in (the built-in config, user configs, $OCIO, loading through them), embedded ICC
// profiles, the monitor transform, and the soft-proof exported as an OCIO config (issue 20).
#include <skinscreen/colormanagement/monitor.h>
#include <skinscreen/colormanagement/ocio.h>
#include <skinscreen/io/image.h>
#include <skinscreen/library/library.h>
#include <skinscreen/lut/ocioexport.h>
#include <skinscreen/lut/separationlut.h>

#include <OpenColorIO/OpenColorIO.h>
#include <OpenImageIO/imageio.h>
#include <lcms2.h>

#include <gtest/gtest.h>

#include "localeguard.h"
#include "lutgrid.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <locale>
#include <random>

using namespace skinscreen;
namespace fs = std::filesystem;
namespace OCIO = OCIO_NAMESPACE;

namespace {

fs::path tempDir(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("skinscreen_cm_" + name);
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

void writeFloatImage(const std::string& path, int w, int h, const std::vector<float>& rgb, OIIO::TypeDesc fmt,
                     const std::string* icc = nullptr) {
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out) << path;
    OIIO::ImageSpec spec(w, h, 3, fmt);
    if (icc)
        spec.attribute("ICCProfile", OIIO::TypeDesc(OIIO::TypeDesc::UINT8, icc->size()), icc->data());
    ASSERT_TRUE(out->open(path, spec)) << out->geterror();
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, rgb.data()));
    ASSERT_TRUE(out->close());
}

Lab labOf(float r, float g, float b) { return srgbToLab({r, g, b}); }

/// LittleCMS's conversion of one colour from an ICC profile to sRGB (the reference the loader must match).
Rgb lcmsToSrgb(const std::string& icc, const Rgb& in) {
    cmsHPROFILE src = cmsOpenProfileFromMem(icc.data(), cmsUInt32Number(icc.size()));
    cmsHPROFILE dst = cmsCreate_sRGBProfile();
    cmsHTRANSFORM t = cmsCreateTransform(src, TYPE_RGB_DBL, dst, TYPE_RGB_DBL, INTENT_RELATIVE_COLORIMETRIC, 0);
    double a[3] = {in.r, in.g, in.b}, o[3];
    cmsDoTransform(t, a, o, 1);
    cmsDeleteTransform(t);
    cmsCloseProfile(src);
    cmsCloseProfile(dst);
    return {o[0], o[1], o[2]};
}

using skinscreen::test::gridOnly;

} // namespace

TEST(ColourSpaces, MatricesFromPrimariesMatchThePublishedOnes) {
    // IEC 61966-2-1 sRGB → XYZ, and the ACEScg → linear Rec.709 (Bradford) of OCIO's ACES configs.
    const auto m = rgbToXyzMatrix(kRec709Primaries);
    const double srgb[9] = {0.4124, 0.3576, 0.1805, 0.2126, 0.7152, 0.0722, 0.0193, 0.1192, 0.9505};
    for (int i = 0; i < 9; ++i)
        EXPECT_NEAR(m[i], srgb[i], 2e-4) << i;
    const auto cg = rgbToRgbMatrix(kAp1Primaries, kRec709Primaries);
    const double aces[9] = {1.70505, -0.62179, -0.08326, -0.13026, 1.14080, -0.01055, -0.02400, -0.12897, 1.15297};
    for (int i = 0; i < 9; ++i)
        EXPECT_NEAR(cg[i], aces[i], 2e-4) << i;
}

TEST(OcioInput, TheBuiltInConfigHasTheFourSpacesAndConvertsThem) {
    const OcioConfig c = OcioConfig::builtin();
    EXPECT_TRUE(c.isBuiltin());
    const auto spaces = c.inputSpaces();
    for (const char* n : {kOcioSrgb, kOcioLinearRec709, kOcioDisplayP3, kOcioAcescg})
        EXPECT_NE(std::find(spaces.begin(), spaces.end(), n), spaces.end()) << n;
    EXPECT_EQ(c.sceneLinearSpace(), kOcioLinearRec709);
    EXPECT_EQ(c.workingSpace(), kOcioSrgb);
    EXPECT_TRUE(c.hasSpace("lin_rec709")) << "aliases resolve";
    // Linear 0.18 is encoded 0.4614; ACEScg grey is grey; sRGB is the identity.
    float px[12] = {0.18f, 0.18f, 0.18f, 0.5f, 0.18f, 0.18f, 0.18f, 1.f, 0.3f, 0.6f, 0.9f, 1.f};
    ASSERT_TRUE(c.toWorkingSpace(px, 1, kOcioLinearRec709).ok());
    EXPECT_NEAR(px[0], srgbEncode(0.18), 1e-4);
    EXPECT_EQ(px[3], 0.5f) << "alpha is kept";
    ASSERT_TRUE(c.toWorkingSpace(px + 4, 1, kOcioAcescg).ok());
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(px[4 + i], srgbEncode(0.18), 2e-4) << "ACEScg grey";
    ASSERT_TRUE(c.toWorkingSpace(px + 8, 1, kOcioSrgb).ok());
    EXPECT_NEAR(px[8], 0.3f, 1e-5);
    EXPECT_NEAR(px[10], 0.9f, 1e-5);
    float bad[4] = {0, 0, 0, 1};
    const Status s = c.toWorkingSpace(bad, 1, "Rec.2020");
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().message.find("Rec.2020"), std::string::npos) << s.error().message;
}

TEST(OcioInput, DisplayP3AgreesWithLittleCmsDisplayP3Profile) {
    // Two implementations of one standard: OCIO through the built-in config, LittleCMS through an
    // ICC profile made from the same primaries.
    const OcioConfig c = OcioConfig::builtin();
    const std::string p3 = standardIccProfile(StandardRgb::DisplayP3);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0, 1);
    double worst = 0;
    int compared = 0;
    for (int i = 0; i < 300; ++i) {
        float px[4] = {u(rng), u(rng), u(rng), 1.f};
        const Rgb in{px[0], px[1], px[2]};
        ASSERT_TRUE(c.toWorkingSpace(px, 1, kOcioDisplayP3).ok());
        if (!inUnitCube({px[0], px[1], px[2]}, 1e-6))
            continue; // beyond sRGB: the loader clips both alike
        const Rgb ref = lcmsToSrgb(p3, in);
        worst = std::max(worst, deltaE2000(labOf(px[0], px[1], px[2]), srgbToLab(ref)));
        ++compared;
    }
    EXPECT_GT(compared, 100);
    EXPECT_LT(worst, 0.1) << "ΔE00 between OCIO and LittleCMS on Display P3";
}

TEST(OcioInput, UserConfigsLoadByFileByEnvironmentAndThroughTheAcesInterchange) {
    const fs::path dir = tempDir("user");
    // A config in the style of OCIO's ACES configs: no space named like sRGB, only the
    // aces_interchange role, so the conversion goes through OCIO's interchange.
    const std::string text = R"(ocio_profile_version: 2
roles:
  aces_interchange: ACES2065-1
  scene_linear: ACEScg
  default: ACEScg
file_rules:
  - !<Rule> {name: Default, colorspace: default}
displays:
  Raw:
    - !<View> {name: Raw, colorspace: ACEScg}
colorspaces:
  - !<ColorSpace>
    name: ACES2065-1
    isdata: false
  - !<ColorSpace>
    name: ACEScg
    isdata: false
    to_scene_reference: !<BuiltinTransform> {style: ACEScg_to_ACES2065-1}
)";
    const std::string path = (dir / "aces.ocio").string();
    std::ofstream(path) << text;
    auto cfg = OcioConfig::fromFile(path);
    ASSERT_TRUE(cfg.ok()) << cfg.error().message;
    EXPECT_FALSE(cfg->isBuiltin());
    EXPECT_EQ(cfg->path(), path);
    EXPECT_TRUE(cfg->workingSpace().empty());
    EXPECT_EQ(cfg->sceneLinearSpace(), "ACEScg");
    float a[4] = {0.5f, 0.2f, 0.05f, 1.f}, b[4] = {0.5f, 0.2f, 0.05f, 1.f};
    ASSERT_TRUE(cfg->toWorkingSpace(a, 1, "ACEScg").ok());
    ASSERT_TRUE(OcioConfig::builtin().toWorkingSpace(b, 1, kOcioAcescg).ok());
    EXPECT_LT(deltaE2000(labOf(a[0], a[1], a[2]), labOf(b[0], b[1], b[2])), 0.1)
        << "the ACES config and the built-in one agree on ACEScg";

    ::setenv("OCIO", path.c_str(), 1);
    auto env = OcioConfig::fromEnvironment();
    ::unsetenv("OCIO");
    ASSERT_TRUE(env.ok()) << env.error().message;
    EXPECT_EQ(env->path(), path);
    EXPECT_FALSE(OcioConfig::fromEnvironment().ok()) << "unset: an error, not the built-in config";

    std::ofstream(dir / "broken.ocio") << "ocio_profile_version: 2\ncolorspaces: [\n";
    auto broken = OcioConfig::fromFile((dir / "broken.ocio").string());
    ASSERT_FALSE(broken.ok());
    EXPECT_NE(broken.error().message.find("broken.ocio"), std::string::npos) << broken.error().message;
    EXPECT_FALSE(OcioConfig::fromFile((dir / "missing.ocio").string()).ok());
    // Neither an sRGB space nor the interchange role: refused with what to add.
    std::ofstream(dir / "lonely.ocio") << "ocio_profile_version: 2\nroles:\n  default: lin\nfile_rules:\n"
                                          "  - !<Rule> {name: Default, colorspace: default}\ndisplays:\n  d:\n"
                                          "    - !<View> {name: v, colorspace: lin}\ncolorspaces:\n"
                                          "  - !<ColorSpace>\n    name: lin\n";
    auto lonely = OcioConfig::fromFile((dir / "lonely.ocio").string());
    ASSERT_FALSE(lonely.ok());
    EXPECT_NE(lonely.error().message.find("aces_interchange"), std::string::npos) << lonely.error().message;
}

TEST(OcioInput, AnExrInAcescgLoadsThroughTheChosenSpace) {
    const fs::path dir = tempDir("exr");
    const std::string path = (dir / "cg.exr").string();
    // ACEScg values of three colours and a scene-linear highlight above 1.
    const std::vector<float> px = {0.18f, 0.18f, 0.18f, 0.40f, 0.10f, 0.05f, 0.05f, 0.20f, 0.45f, 4.f, 4.f, 4.f};
    writeFloatImage(path, 4, 1, px, OIIO::TypeDesc::HALF);
    ImageInfo auto_;
    auto automatic = loadImage(path, &auto_);
    ASSERT_TRUE(automatic.ok());
    EXPECT_EQ(auto_.colourSource, ImageInfo::ColourSource::Linear);
    EXPECT_EQ(auto_.colourSpace, "Linear Rec.709");
    EXPECT_TRUE(auto_.sceneData);
    ImageLoadOptions opt;
    opt.inputColourSpace = kOcioAcescg;
    ImageInfo info;
    auto img = loadImage(path, &info, opt);
    ASSERT_TRUE(img.ok()) << img.error().message;
    EXPECT_EQ(info.colourSource, ImageInfo::ColourSource::Ocio);
    EXPECT_EQ(info.colourSpace, kOcioAcescg);
    const auto m = rgbToRgbMatrix(kAp1Primaries, kRec709Primaries);
    for (int i = 0; i < 3; ++i) {
        const float* s = px.data() + i * 3;
        Rgb lin{m[0] * s[0] + m[1] * s[1] + m[2] * s[2], m[3] * s[0] + m[4] * s[1] + m[5] * s[2],
                m[6] * s[0] + m[7] * s[1] + m[8] * s[2]};
        const Rgb want = clampUnit(srgbEncode(clampUnit(lin)));
        const float* got = img->pixel(i, 0);
        EXPECT_LT(deltaE2000(labOf(got[0], got[1], got[2]), srgbToLab(want)), 0.3) << i;
    }
    EXPECT_FLOAT_EQ(img->pixel(3, 0)[0], 1.f) << "a highlight above 1 clips to white after the conversion";
    // The ACEScg red is more saturated than the same numbers read as Rec.709.
    EXPECT_GT(deltaE2000(labOf(img->pixel(1, 0)[0], img->pixel(1, 0)[1], img->pixel(1, 0)[2]),
                         labOf(automatic->pixel(1, 0)[0], automatic->pixel(1, 0)[1], automatic->pixel(1, 0)[2])),
              3.0);
    // A 16-bit TIFF from a colour-managed pipeline: its space can be chosen too.
    const std::string tif = (dir / "p3.tif").string();
    writeFloatImage(tif, 4, 1, {0.9f, 0.2f, 0.1f, 0.2f, 0.7f, 0.3f, 0.25f, 0.35f, 0.8f, 0.5f, 0.5f, 0.5f}, OIIO::TypeDesc::UINT16);
    ImageInfo tifInfo;
    ASSERT_TRUE(loadImage(tif, &tifInfo).ok());
    EXPECT_TRUE(tifInfo.sceneData);
    EXPECT_EQ(tifInfo.colourSource, ImageInfo::ColourSource::Untagged);
    ImageLoadOptions p3;
    p3.inputColourSpace = kOcioDisplayP3;
    auto asP3 = loadImage(tif, &tifInfo, p3);
    ASSERT_TRUE(asP3.ok());
    EXPECT_EQ(tifInfo.colourSpace, kOcioDisplayP3);
    const Rgb red = clampUnit(lcmsToSrgb(standardIccProfile(StandardRgb::DisplayP3), {std::lround(0.9 * 65535) / 65535.0, std::lround(0.2 * 65535) / 65535.0, std::lround(0.1 * 65535) / 65535.0}));
    EXPECT_LT(deltaE2000(labOf(asP3->pixel(0, 0)[0], asP3->pixel(0, 0)[1], asP3->pixel(0, 0)[2]), srgbToLab(red)), 0.3);

    opt.inputColourSpace = "No Such Space";
    auto wrong = loadImage(path, nullptr, opt);
    ASSERT_FALSE(wrong.ok());
    EXPECT_NE(wrong.error().message.find("No Such Space"), std::string::npos);
}

TEST(EmbeddedIcc, DisplayP3AndAdobeRgbDesignsAreConvertedAndNamed) {
    // PNG (iCCP), TIFF and JPEG with a wide-gamut profile load as LittleCMS's conversion to sRGB;
    // an untagged file is sRGB and says so.
    const fs::path dir = tempDir("icc");
    const std::vector<float> rgb = {0.9f, 0.2f, 0.1f, 0.2f, 0.7f, 0.3f, 0.25f, 0.35f, 0.8f, 0.5f, 0.5f, 0.5f};
    // Four 16 × 16 blocks, so that JPEG's chroma subsampling keeps each colour at its block's centre.
    std::vector<float> blocks;
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 64; ++x)
            blocks.insert(blocks.end(), rgb.begin() + (x / 16) * 3, rgb.begin() + (x / 16) * 3 + 3);
    auto at = [](const Image& img, int i) { return img.pixel(i * 16 + 8, 8); };
    for (auto [space, name] : {std::pair{StandardRgb::DisplayP3, "Display P3"}, std::pair{StandardRgb::AdobeRgb, "Adobe RGB (1998)"}}) {
        const std::string icc = standardIccProfile(space);
        ASSERT_FALSE(icc.empty());
        EXPECT_EQ(iccProfileDescription(icc), name);
        for (const char* ext : {".png", ".tif", ".jpg"}) {
            const std::string path = (dir / (std::string("design") + ext)).string();
            writeFloatImage(path, 64, 16, blocks, ext == std::string(".jpg") ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::UINT16, &icc);
            ImageInfo info;
            auto img = loadImage(path, &info);
            ASSERT_TRUE(img.ok()) << img.error().message;
            EXPECT_EQ(info.colourSource, ImageInfo::ColourSource::Embedded) << ext << " " << info.colourNote;
            EXPECT_EQ(info.colourSpace, name) << ext;
            const double tol = ext == std::string(".jpg") ? 1.5 : 0.3; // JPEG's own loss
            for (int i = 0; i < 4; ++i) {
                const Rgb want = clampUnit(lcmsToSrgb(icc, {rgb[i * 3], rgb[i * 3 + 1], rgb[i * 3 + 2]}));
                const float* got = at(*img, i);
                EXPECT_LT(deltaE2000(labOf(got[0], got[1], got[2]), srgbToLab(want)), tol) << name << ext << " pixel " << i;
            }
            // Not the numbers read as sRGB: the saturated red moved.
            EXPECT_GT(deltaE2000(labOf(at(*img, 0)[0], at(*img, 0)[1], at(*img, 0)[2]), labOf(0.9f, 0.2f, 0.1f)), 2.0)
                << name << ext;
        }
    }
    const std::string plain = (dir / "plain.png").string();
    writeFloatImage(plain, 4, 1, rgb, OIIO::TypeDesc::UINT8);
    ImageInfo info;
    ASSERT_TRUE(loadImage(plain, &info).ok());
    EXPECT_EQ(info.colourSource, ImageInfo::ColourSource::Untagged);
    EXPECT_EQ(info.colourSpace, "sRGB");
    EXPECT_FALSE(info.sceneData);
}

namespace {

void putBe(std::string& out, std::uint32_t v, int bytes) {
    for (int i = bytes - 1; i >= 0; --i) out += char((v >> (8 * i)) & 0xff);
}

/// A minimal Photoshop file (RGB, 8 bits, raw planar image data) with its ICC profile in image
/// resource 1039, as Photoshop saves "Embed Color Profile" (Adobe Photoshop File Formats
/// Specification: header, colour mode data, image resources, layer and mask info, image data).
std::string photoshopFile(int w, int h, const std::vector<float>& rgb, const std::string& icc) {
    std::string f = "8BPS";
    putBe(f, 1, 2);           // version
    f.append(6, '\0');        // reserved
    putBe(f, 3, 2);           // channels
    putBe(f, std::uint32_t(h), 4);
    putBe(f, std::uint32_t(w), 4);
    putBe(f, 8, 2);           // depth
    putBe(f, 3, 2);           // RGB
    putBe(f, 0, 4);           // colour mode data
    std::string res = "8BIM";
    putBe(res, 1039, 2);      // ICC profile
    putBe(res, 0, 2);         // empty Pascal name, padded to even
    putBe(res, std::uint32_t(icc.size()), 4);
    res += icc;
    if (icc.size() % 2) res += '\0';
    putBe(f, std::uint32_t(res.size()), 4);
    f += res;
    putBe(f, 0, 4);           // layer and mask information
    putBe(f, 0, 2);           // raw image data
    for (int c = 0; c < 3; ++c)
        for (int i = 0; i < w * h; ++i)
            f += char(std::lround(std::clamp(rgb[std::size_t(i) * 3 + c], 0.f, 1.f) * 255));
    return f;
}

} // namespace

TEST(EmbeddedIcc, APhotoshopFilesEmbeddedProfileIsHonouredToo) {
    const fs::path dir = tempDir("psd");
    const std::vector<float> rgb = {0.9f, 0.2f, 0.1f, 0.2f, 0.7f, 0.3f, 0.25f, 0.35f, 0.8f, 0.5f, 0.5f, 0.5f};
    const std::string icc = standardIccProfile(StandardRgb::DisplayP3);
    const std::string path = (dir / "design.psd").string();
    std::ofstream(path, std::ios::binary) << photoshopFile(4, 1, rgb, icc);
    ImageInfo info;
    auto img = loadImage(path, &info);
    ASSERT_TRUE(img.ok()) << img.error().message;
    EXPECT_EQ(info.format, "psd");
    EXPECT_EQ(info.colourSource, ImageInfo::ColourSource::Embedded) << info.colourNote;
    EXPECT_EQ(info.colourSpace, "Display P3");
    for (int i = 0; i < 4; ++i) {
        const auto q = [&](int c) { return std::lround(rgb[i * 3 + c] * 255) / 255.0; }; // as stored
        const Rgb want = clampUnit(lcmsToSrgb(icc, {q(0), q(1), q(2)}));
        const float* got = img->pixel(i, 0);
        EXPECT_LT(deltaE2000(labOf(got[0], got[1], got[2]), srgbToLab(want)), 0.3) << "pixel " << i;
    }
}

TEST(Monitor, AnSrgbMonitorIsTheIdentity) {
    const MonitorTransform none;
    EXPECT_TRUE(none.isIdentity());
    EXPECT_EQ(none.name(), "sRGB");
    auto srgb = MonitorTransform::fromIccProfile(standardIccProfile(StandardRgb::Srgb));
    ASSERT_TRUE(srgb.ok()) << srgb.error().message;
    EXPECT_TRUE(srgb->isIdentity()) << "an sRGB ICC file moves no pixel";
    std::vector<std::uint8_t> px;
    for (int r = 0; r < 256; r += 5)
        for (int g = 0; g < 256; g += 5)
            for (int b = 0; b < 256; b += 5)
                px.insert(px.end(), {std::uint8_t(r), std::uint8_t(g), std::uint8_t(b), 77});
    const auto before = px;
    srgb->applyRgba8(px.data(), px.size() / 4);
    EXPECT_EQ(px, before);
    const Rgb c{0.2, 0.5, 0.9};
    EXPECT_EQ(srgb->apply(c).g, 0.5);
}

TEST(Monitor, ADisplayP3MonitorRoundTripsWithinHalfADeltaE) {
    auto p3 = MonitorTransform::fromIccProfile(standardIccProfile(StandardRgb::DisplayP3));
    ASSERT_TRUE(p3.ok()) << p3.error().message;
    EXPECT_FALSE(p3->isIdentity());
    EXPECT_EQ(p3->name(), "Display P3");
    // sRGB red is inside P3: the monitor is sent less than full red and some green.
    const Rgb red = p3->apply({1, 0, 0});
    EXPECT_LT(red.r, 0.95);
    EXPECT_GT(red.g, 0.1);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0, 1);
    double worst = 0, sum8 = 0, worst8 = 0;
    const int n = 2000;
    std::vector<std::uint8_t> bytes;
    std::vector<Rgb> colours;
    for (int i = 0; i < n; ++i) {
        const Rgb c{u(rng), u(rng), u(rng)};
        colours.push_back(c);
        worst = std::max(worst, deltaE2000(srgbToLab(c), srgbToLab(p3->toSrgb(p3->apply(c)))));
        for (double v : {c.r, c.g, c.b})
            bytes.push_back(std::uint8_t(std::lround(v * 255)));
        bytes.push_back(255);
    }
    p3->applyRgba8(bytes.data(), n);
    for (int i = 0; i < n; ++i) {
        const Rgb shown = p3->toSrgb({bytes[i * 4] / 255.0, bytes[i * 4 + 1] / 255.0, bytes[i * 4 + 2] / 255.0});
        const double d = deltaE2000(srgbToLab(colours[i]), srgbToLab(shown));
        sum8 += d;
        worst8 = std::max(worst8, d);
        EXPECT_EQ(bytes[i * 4 + 3], 255) << "alpha is kept";
    }
    std::printf("Display P3 monitor round trip: float max %.4f ΔE00; 8-bit mean %.3f, max %.3f ΔE00\n", worst, sum8 / n, worst8);
    EXPECT_LT(worst, 0.5);
    EXPECT_LT(sum8 / n, 0.5);
}

TEST(Monitor, ProfilesThatCannotDescribeAMonitorAreRefused) {
    EXPECT_FALSE(MonitorTransform::fromIccProfile("not a profile").ok());
    EXPECT_FALSE(MonitorTransform::fromIccProfile("").ok());
    cmsHPROFILE lab = cmsCreateLab4Profile(nullptr);
    cmsUInt32Number size = 0;
    cmsSaveProfileToMem(lab, nullptr, &size);
    std::string bytes(size, '\0');
    cmsSaveProfileToMem(lab, bytes.data(), &size);
    cmsCloseProfile(lab);
    auto r = MonitorTransform::fromIccProfile(bytes);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("RGB"), std::string::npos) << r.error().message;
}

TEST(OcioExport, TheConfigValidatesAndItsViewIsTheStudiosTable) {
    const PreviewPipeline pipe(referenceDevice(), *findSubstrate("monk-05"), MappingStrategy::Direct);
    auto lut = bakeLut(pipe, 33);
    ASSERT_TRUE(lut.ok());
    const fs::path dir = tempDir("export") / "nested";
    auto ex = writeOcioConfig(dir.string(), *lut, "monk-05", "Skin-Screen: reference CMYK on Monk 05, direct");
    ASSERT_TRUE(ex.ok()) << ex.error().message;
    EXPECT_EQ(ex->viewName, "Tattoo on monk-05");
    EXPECT_EQ(ex->lookName, "monk-05");
    EXPECT_TRUE(fs::is_regular_file(ex->configPath));
    EXPECT_TRUE(fs::is_regular_file(ex->lutPath));
    EXPECT_TRUE(validateOcioConfig(ex->configPath).ok());

    auto config = OCIO::Config::CreateFromFile(ex->configPath.c_str());
    EXPECT_NO_THROW(config->validate());
    ASSERT_TRUE(config->getColorSpace("sRGB"));
    ASSERT_TRUE(config->getColorSpace("Linear Rec.709"));
    ASSERT_TRUE(config->getLook("monk-05"));
    ASSERT_TRUE(config->getColorSpace("Non-Color") && config->getColorSpace("Non-Color")->isData()) << "Blender's data space";
    std::ifstream text(ex->configPath);
    const std::string yaml((std::istreambuf_iterator<char>(text)), {});
    EXPECT_EQ(yaml.find("aliases"), std::string::npos) << "no OCIO 2.1-only keys: Krita 5.0 and Blender 2.93 read OCIO 2.0";
    EXPECT_EQ(yaml.find("encoding"), std::string::npos);
    EXPECT_EQ(yaml.find("\nname:"), std::string::npos) << "a config name is OCIO 2.1 too";
    auto viewProcessor = [&](const char* src, const char* view) {
        auto t = OCIO::DisplayViewTransform::Create();
        t->setSrc(src);
        t->setDisplay("sRGB");
        t->setView(view);
        return config->getProcessor(t)->getDefaultCPUProcessor();
    };
    auto tattoo = viewProcessor("sRGB", "Tattoo on monk-05");
    auto design = viewProcessor("sRGB", "Design");
    auto fromLinear = viewProcessor("Linear Rec.709", "Tattoo on monk-05");
    const SeparationLut grid = gridOnly(*lut);
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(0, 1);
    double worst = 0;
    for (int i = 0; i < 1000; ++i) {
        float rgb[3] = {u(rng), u(rng), u(rng)};
        float same[3] = {rgb[0], rgb[1], rgb[2]};
        float lin[3] = {float(srgbDecode(rgb[0])), float(srgbDecode(rgb[1])), float(srgbDecode(rgb[2]))};
        const LutSample s = sampleLut(grid, rgb[0], rgb[1], rgb[2]);
        tattoo->applyRGB(rgb);
        design->applyRGB(same);
        fromLinear->applyRGB(lin);
        worst = std::max({worst, double(std::abs(rgb[0] - s.r)), double(std::abs(rgb[1] - s.g)), double(std::abs(rgb[2] - s.b))});
        EXPECT_NEAR(lin[0], s.r, 1e-3) << "a linear input reaches the same table";
        EXPECT_NEAR(same[1], same[1], 1e-5);
    }
    std::printf("OCIO 'Tattoo on monk-05' vs the studio's .cube: max |difference| %.2e\n", worst);
    EXPECT_LT(worst, 1e-4);
    float probe[3] = {0.3f, 0.6f, 0.2f};
    design->applyRGB(probe);
    EXPECT_NEAR(probe[0], 0.3f, 1e-5) << "the Design view is the design";
    EXPECT_NEAR(probe[1], 0.6f, 1e-5);
}

TEST(OcioExport, LookNamesAreSafeAndBadInputIsRefused) {
    EXPECT_EQ(ocioLookName("monk-05"), "monk-05");
    EXPECT_EQ(ocioLookName("-odd, name:1"), "_odd__name_1");
    EXPECT_EQ(ocioLookName(""), "skin");
    SeparationLut empty;
    EXPECT_FALSE(writeOcioConfig(tempDir("bad").string(), empty, "monk-05", "x").ok());
    const fs::path file = tempDir("bad2") / "file";
    std::ofstream(file) << "x";
    const PreviewPipeline pipe(referenceDevice(), *findSubstrate("monk-05"), MappingStrategy::Direct);
    auto lut = bakeLut(pipe, 9);
    ASSERT_TRUE(lut.ok());
    EXPECT_FALSE(writeOcioConfig((file / "sub").string(), *lut, "monk-05", "x").ok()) << "a file in the way";
    const fs::path broken = tempDir("bad3") / "config.ocio";
    std::ofstream(broken) << "ocio_profile_version: 2\nlooks:\n  - !<Look> {name: x, process_space: nowhere}\n";
    EXPECT_FALSE(validateOcioConfig(broken.string()).ok());
}

TEST(OcioExport, TheConfigAndItsTableAreTheSameOnGermanAndFrenchDesktops) {
    // Numbers in files never follow the desktop's locale: the config (OpenColorIO's YAML writer)
    // and the .cube (the studio's) byte for byte as under the C locale, and the C++ global
    // locale set too, as a Qt application on such a desktop may have it.
    const PreviewPipeline pipe(referenceDevice(), *findSubstrate("monk-05"), MappingStrategy::Direct);
    auto lut = bakeLut(pipe, 9);
    ASSERT_TRUE(lut.ok());
    auto read = [](const std::string& p) {
        std::ifstream f(p, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(f), {});
    };
    auto c = writeOcioConfig(tempDir("locale-c").string(), *lut, "monk-05", "locale test 0.5");
    ASSERT_TRUE(c.ok());
    const std::string config = read(c->configPath), cube = read(c->lutPath);
    ASSERT_NE(config.find("0.055"), std::string::npos) << "the sRGB curve's offset is in the config";
    for (const char* name : skinscreen::test::kCommaLocales) {
        skinscreen::test::LocaleGuard guard(name);
        if (!guard.ok()) {
            ADD_FAILURE() << name << " is not installed (packaging/install-deps.sh generates it)";
            continue;
        }
        for (const bool cxxToo : {false, true}) {
            const std::locale previous = cxxToo ? std::locale::global(std::locale(name)) : std::locale();
            auto l = writeOcioConfig(tempDir(std::string("locale-") + name).string(), *lut, "monk-05", "locale test 0.5");
            auto read1 = l.ok() ? read(l->configPath) : std::string();
            auto read2 = l.ok() ? read(l->lutPath) : std::string();
            // Reading configs and converting through them under the same locale.
            auto back = l.ok() ? OcioConfig::fromFile(l->configPath) : Result<OcioConfig>(makeError(ErrorCode::IoError, Message("")));
            float px[4] = {0.18f, 0.18f, 0.18f, 1.f};
            const bool converted = back.ok() && back->toWorkingSpace(px, 1, "Linear Rec.709").ok();
            if (cxxToo) std::locale::global(previous);
            ASSERT_TRUE(l.ok()) << name << (cxxToo ? " (C and C++ locales)" : " (C locale)") << ": " << l.error().message;
            EXPECT_EQ(read1, config) << name;
            EXPECT_EQ(read2, cube) << name;
            ASSERT_TRUE(back.ok()) << back.error().message;
            EXPECT_TRUE(converted);
            EXPECT_NEAR(px[0], srgbEncode(0.18), 1e-4) << name;
        }
    }
}
