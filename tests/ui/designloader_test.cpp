#include <designloader.h>

#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace skinscreen;
using namespace skinscreen::ui;

TEST(DesignLoader, RasterisesTheSampleFishWithItsColours) {
    const Image fish = sampleDesign();
    ASSERT_FALSE(fish.empty());
    EXPECT_EQ(std::max(fish.width, fish.height), 960);
    bool cyan = false, yellow = false, black = false, transparent = false;
    for (int y = 0; y < fish.height; y += 3)
        for (int x = 0; x < fish.width; x += 3) {
            const float* p = fish.pixel(x, y);
            if (p[3] < 0.01f) transparent = true;
            if (p[3] > 0.99f && p[0] < 0.05f && p[1] > 0.6f && p[2] > 0.8f) cyan = true;
            if (p[3] > 0.99f && p[0] > 0.95f && p[1] > 0.8f && p[2] < 0.05f) yellow = true;
            if (p[3] > 0.99f && p[0] < 0.1f && p[1] < 0.1f && p[2] < 0.1f) black = true;
        }
    EXPECT_TRUE(cyan && yellow && black && transparent);
}

TEST(DesignLoader, LoadsSvgFilesAndReportsBadOnes) {
    QTemporaryDir dir;
    const QString good = dir.filePath(QStringLiteral("d.svg"));
    QFile f(good);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("<svg xmlns='http://www.w3.org/2000/svg' width='20' height='10'><rect width='20' height='10' fill='#ff0000'/></svg>");
    f.close();
    auto img = loadDesign(good);
    ASSERT_TRUE(img.ok());
    EXPECT_EQ(img->width, kDefaultSvgLongSide);
    EXPECT_EQ(img->height, kDefaultSvgLongSide / 2);
    EXPECT_NEAR(img->pixel(5, 5)[0], 1.0, 1e-6);
    const QString bad = dir.filePath(QStringLiteral("bad.svg"));
    QFile b(bad);
    ASSERT_TRUE(b.open(QIODevice::WriteOnly));
    b.write("<svg");
    b.close();
    auto e = loadDesign(bad);
    ASSERT_FALSE(e.ok());
    EXPECT_NE(e.error().message.find("not a valid SVG"), std::string::npos);
    EXPECT_TRUE(isSupportedDesignFile(QStringLiteral("x.PSD")));
    EXPECT_FALSE(isSupportedDesignFile(QStringLiteral("x.docx")));
}
