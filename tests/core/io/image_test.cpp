#include <skinscreen/io/image.h>

#include <OpenImageIO/imageio.h>
#include <lcms2.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace skinscreen;
namespace fs = std::filesystem;

namespace {

fs::path tempDir() {
    const fs::path d = fs::temp_directory_path() / "skinscreen_image_test";
    fs::create_directories(d);
    return d;
}

// Writes a test image with OpenImageIO directly (independent of saveImage).
void writeWithOiio(const std::string& path, int w, int h, int ch, OIIO::TypeDesc fmt,
                   const std::vector<float>& data, const std::vector<unsigned char>* icc = nullptr) {
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(w, h, ch, fmt);
    if (ch == 4 || ch == 2)
        spec.alpha_channel = ch - 1;
    if (icc)
        spec.attribute("ICCProfile", OIIO::TypeDesc(OIIO::TypeDesc::UINT8, icc->size()), icc->data());
    ASSERT_TRUE(out->open(path, spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, data.data()));
    out->close();
}

} // namespace

TEST(ImageIo, RoundTripsPngAndTiffIn8And16Bits) {
    Image img = Image::filled(5, 3, 0.25f, 0.5f, 0.75f, 1.f);
    img.pixel(1, 1)[3] = 0.f;
    for (const char* name : {"a.png", "b.tif"})
        for (int bits : {8, 16}) {
            const std::string path = (tempDir() / (std::to_string(bits) + name)).string();
            ASSERT_TRUE(saveImage(path, img, bits).ok());
            ImageInfo info;
            auto back = loadImage(path, &info);
            ASSERT_TRUE(back.ok()) << back.error().message;
            EXPECT_EQ(back->width, 5);
            EXPECT_EQ(info.sourceBitsPerChannel, bits);
            EXPECT_TRUE(info.hadAlpha);
            const double tol = bits == 8 ? 0.5 / 255 + 1e-6 : 0.5 / 65535 + 1e-6;
            EXPECT_NEAR(back->pixel(2, 2)[1], 0.5, tol);
            EXPECT_NEAR(back->pixel(1, 1)[3], 0.0, tol) << "alpha kept";
            EXPECT_FALSE(fs::exists(tempDir() / (std::string(std::to_string(bits)) + ".part" + fs::path(name).extension().string())));
        }
}

TEST(ImageIo, ReadsGreyAndLinearFloat) {
    const std::string grey = (tempDir() / "grey.png").string();
    writeWithOiio(grey, 2, 2, 1, OIIO::TypeDesc::UINT16, {0.f, 0.5f, 1.f, 0.25f});
    auto g = loadImage(grey);
    ASSERT_TRUE(g.ok());
    EXPECT_NEAR(g->pixel(1, 0)[0], 0.5, 1e-4);
    EXPECT_NEAR(g->pixel(1, 0)[2], 0.5, 1e-4);
    EXPECT_FLOAT_EQ(g->pixel(1, 0)[3], 1.f);
    const std::string exr = (tempDir() / "lin.exr").string();
    writeWithOiio(exr, 1, 1, 3, OIIO::TypeDesc::HALF, {0.5f, 0.5f, 0.5f});
    ImageInfo info;
    auto e = loadImage(exr, &info);
    ASSERT_TRUE(e.ok()) << e.error().message;
    EXPECT_NEAR(e->pixel(0, 0)[0], 0.7354, 2e-3) << "linear 0.5 is sRGB 0.735";
}

TEST(ImageIo, HonoursAnEmbeddedIccProfile) {
    // A linear-gamma RGB profile with sRGB primaries: 0.5 in it is 0.735 in sRGB.
    cmsCIExyY d65{0.3127, 0.3290, 1.0};
    cmsCIExyYTRIPLE prim{{0.64, 0.33, 1}, {0.30, 0.60, 1}, {0.15, 0.06, 1}};
    cmsToneCurve* lin = cmsBuildGamma(nullptr, 1.0);
    cmsToneCurve* curves[3] = {lin, lin, lin};
    cmsHPROFILE p = cmsCreateRGBProfile(&d65, &prim, curves);
    cmsUInt32Number n = 0;
    cmsSaveProfileToMem(p, nullptr, &n);
    std::vector<unsigned char> icc(n);
    cmsSaveProfileToMem(p, icc.data(), &n);
    cmsCloseProfile(p);
    cmsFreeToneCurve(lin);
    const std::string path = (tempDir() / "linear-icc.png").string();
    writeWithOiio(path, 1, 1, 3, OIIO::TypeDesc::UINT16, {0.5f, 0.5f, 0.5f}, &icc);
    ImageInfo info;
    auto img = loadImage(path, &info);
    ASSERT_TRUE(img.ok());
    EXPECT_TRUE(info.iccProfileApplied()) << info.colourNote;
    EXPECT_NEAR(img->pixel(0, 0)[1], 0.7354, 5e-3);
}

TEST(ImageIo, RefusesCorruptMissingAndOversizedImages) {
    const std::string corrupt = (tempDir() / "corrupt.png").string();
    {
        std::ofstream f(corrupt, std::ios::binary);
        f << "\x89PNG\r\n\x1a\n this is not really a png";
    }
    auto c = loadImage(corrupt);
    ASSERT_FALSE(c.ok());
    EXPECT_NE(c.error().message.find("corrupt.png"), std::string::npos);
    auto m = loadImage((tempDir() / "nope.png").string());
    ASSERT_FALSE(m.ok());
    EXPECT_NE(m.error().message.find("no such file"), std::string::npos);
    // Truncated: a valid PNG cut in half.
    const std::string full = (tempDir() / "full.png").string();
    ASSERT_TRUE(saveImage(full, Image::filled(64, 64, 0.3f, 0.6f, 0.1f), 8).ok());
    std::string bytes;
    {
        std::ifstream f(full, std::ios::binary);
        bytes.assign(std::istreambuf_iterator<char>(f), {});
    }
    const std::string cut = (tempDir() / "cut.png").string();
    {
        std::ofstream f(cut, std::ios::binary);
        f.write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 2));
    }
    EXPECT_FALSE(loadImage(cut).ok());
    ImageLoadOptions small;
    small.maxMegapixels = 0.001;
    auto big = loadImage(full, nullptr, small);
    ASSERT_FALSE(big.ok());
    EXPECT_EQ(big.error().code, ErrorCode::TooLarge);
    EXPECT_NE(big.error().message.find("64 × 64"), std::string::npos) << big.error().message;
    EXPECT_FALSE(saveImage((tempDir() / "x.jpg").string(), Image::filled(2, 2, 0, 0, 0), 8).ok());
}
