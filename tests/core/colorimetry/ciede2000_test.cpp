// CIEDE2000 against the 34 Sharma–Wu–Dalal (2005) test pairs, in both argument orders.
#include <skinscreen/colorimetry/color.h>
#include <skinscreen/common/csv.h>
#include <skinscreen/io/files.h>

#include <gtest/gtest.h>

using namespace skinscreen;

TEST(Ciede2000, ReproducesSharmaTestSetToFourDecimalsBothOrders) {
    auto text = readTextFile(SKINSCREEN_TEST_DATA "/ciede2000_sharma.csv");
    ASSERT_TRUE(text.ok());
    auto t = parseNumericCsv(*text, "ciede2000_sharma.csv");
    ASSERT_TRUE(t.ok()) << t.error().message;
    ASSERT_EQ(t->rows.size(), 34u);
    for (const auto& r : t->rows) {
        const Lab a{r[0], r[1], r[2]}, b{r[3], r[4], r[5]};
        EXPECT_NEAR(deltaE2000(a, b), r[6], 1e-4) << "pair " << r[0] << "," << r[1] << "," << r[2];
        EXPECT_NEAR(deltaE2000(b, a), r[6], 1e-4) << "reversed pair " << r[0] << "," << r[1];
    }
}

TEST(Ciede2000, IdenticalColoursHaveZeroDifference) {
    EXPECT_DOUBLE_EQ(deltaE2000({50, 10, -10}, {50, 10, -10}), 0.0);
    EXPECT_DOUBLE_EQ(deltaE2000({0, 0, 0}, {0, 0, 0}), 0.0);
}

TEST(Bradford, MapsSourceWhiteOntoDestinationWhite) {
    const Xyz d65{95.047, 100.0, 108.883}, d50{96.422, 100.0, 82.521};
    const Xyz w = bradfordAdapt(d65, d65, d50);
    EXPECT_NEAR(w.X, d50.X, 1e-9);
    EXPECT_NEAR(w.Y, d50.Y, 1e-9);
    EXPECT_NEAR(w.Z, d50.Z, 1e-9);
    // Published Bradford D65→D50 of a mid grey scales like the whites.
    const Xyz g = bradfordAdapt({47.5235, 50.0, 54.4415}, d65, d50);
    EXPECT_NEAR(g.X, 48.211, 1e-3);
    EXPECT_NEAR(g.Z, 41.2605, 1e-3);
}

TEST(ColourSpaces, SrgbLabAndLchRoundTrip) {
    for (double r : {0.0, 0.1, 0.5, 0.9, 1.0})
        for (double g : {0.0, 0.3, 0.7, 1.0})
            for (double b : {0.0, 0.2, 1.0}) {
                const Rgb c{r, g, b};
                const Lab lab = srgbToLab(c);
                const Rgb back = labToSrgb(lab);
                EXPECT_NEAR(back.r, r, 1e-9);
                EXPECT_NEAR(back.g, g, 1e-9);
                EXPECT_NEAR(back.b, b, 1e-9);
                const Lab l2 = lchToLab(labToLch(lab));
                EXPECT_NEAR(deltaE76(lab, l2), 0.0, 1e-9);
            }
    const Lab white = srgbToLab({1, 1, 1});
    EXPECT_NEAR(white.L, 100.0, 1e-9);
    EXPECT_NEAR(white.a, 0.0, 1e-9);
    EXPECT_NEAR(white.b, 0.0, 1e-9);
    EXPECT_NEAR(srgbEncode(0.5), 0.735356983, 1e-8); // IEC 61966-2-1 curve
}
