#include <skinscreen/fabrication/jobbuilder.h>
#include <skinscreen/library/library.h>

#include <OpenImageIO/imageio.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

using namespace skinscreen;
namespace fs = std::filesystem;

namespace {

Image smallDesign() {
    Image img = Image::filled(40, 24, 0, 0, 0, 0);
    for (int y = 4; y < 20; ++y)
        for (int x = 4; x < 36; ++x) {
            float* p = img.pixel(x, y);
            p[0] = x < 20 ? 0.0f : 0.95f;
            p[1] = x < 20 ? 0.66f : 0.85f;
            p[2] = x < 20 ? 0.88f : 0.1f;
            p[3] = 1;
        }
    return img;
}

std::vector<std::uint16_t> readGrey16(const std::string& path, int& w, int& h) {
    auto in = OIIO::ImageInput::open(path);
    EXPECT_TRUE(in) << path;
    if (!in) return {};
    const OIIO::ImageSpec& spec = in->spec();
    w = spec.width;
    h = spec.height;
    EXPECT_EQ(spec.nchannels, 1);
    EXPECT_EQ(spec.format, OIIO::TypeDesc::UINT16);
    std::vector<std::uint16_t> px(std::size_t(w) * h);
    EXPECT_TRUE(in->read_image(0, 0, 0, 1, OIIO::TypeDesc::UINT16, px.data()));
    return px;
}

} // namespace

TEST(JobBuilder, InkMapsHoldTheJobsLiftoffsAndConcentrationsWithTheirUnits) {
    JobRequest r;
    r.device = referenceDevice();
    r.substrate = *findSubstrate("monk-03");
    r.placement = {8.36, 10, 10}; // 40 machine columns
    DesignSeparation s;
    auto job = buildJobFromDesign(smallDesign(), r, nullptr, {}, &s);
    ASSERT_TRUE(job.ok()) << job.error().message;
    ASSERT_EQ(s.liftoffs.inkIds.size(), 4u);
    const fs::path dir = fs::temp_directory_path() / ("skinscreen-maps-" + std::to_string(std::random_device{}()));
    auto files = writeInkMaps(s, dir.string(), "fish", "test design on monk-03");
    ASSERT_TRUE(files.ok()) << files.error().message;
    EXPECT_EQ(files->size(), 9u); // 4 inks × 2 maps + legend
    std::size_t inkedTotal = 0;
    for (std::size_t k = 0; k < 4; ++k) {
        const std::string ink = s.liftoffs.inkIds[k];
        int w = 0, h = 0;
        const auto lift = readGrey16((dir / ("fish-" + ink + "-liftoff.tif")).string(), w, h);
        const auto conc = readGrey16((dir / ("fish-" + ink + "-concentration.tif")).string(), w, h);
        ASSERT_EQ(w, s.grid.width);
        ASSERT_EQ(h, s.grid.height);
        for (std::size_t i = 0; i < lift.size(); ++i) {
            const float l = s.liftoffs.liftoffMm[k][i];
            if (std::isfinite(l)) {
                ++inkedTotal;
                EXPECT_NEAR(lift[i] / 10000.0, l, 0.5e-4) << ink << " " << i;
                EXPECT_GE(lift[i] / 10000.0, 0.5 - 1e-4);
                EXPECT_LE(lift[i] / 10000.0, 2.4 + 1e-4);
                EXPECT_NEAR(conc[i] / 65535.0, s.concentrations[k][i], 1.0 / 65535) << ink << " " << i;
            } else {
                EXPECT_EQ(lift[i], 0) << "no ink is 0";
                EXPECT_EQ(conc[i], 0);
            }
        }
    }
    EXPECT_GT(inkedTotal, 100u);
    std::size_t jobPixels = 0;
    for (const JobInk& i : job->inks) jobPixels += i.pixels;
    EXPECT_EQ(inkedTotal, jobPixels) << "the maps are what the job tattoos";
    std::ifstream legend(dir / "fish-legend.txt");
    const std::string text((std::istreambuf_iterator<char>(legend)), {});
    EXPECT_NE(text.find("value / 10000"), std::string::npos);
    EXPECT_NE(text.find("value / 65535"), std::string::npos);
    fs::remove_all(dir);
}
