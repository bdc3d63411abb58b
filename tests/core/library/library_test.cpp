#include <skinscreen/io/materialio.h>
#include <skinscreen/km/mixing.h>
#include <skinscreen/library/library.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace skinscreen;

TEST(Library, HasTheStableIds) {
    std::vector<std::string> ids;
    for (const Substrate& s : substrateLibrary())
        ids.push_back(s.id);
    const std::vector<std::string> expected = {"white-silicone", "cie-tcs13", "cie-tcs15", "monk-01",
                                               "monk-02", "monk-03", "monk-04", "monk-05", "monk-06",
                                               "monk-07", "monk-08", "monk-09", "monk-10"};
    EXPECT_EQ(ids, expected);
    EXPECT_NE(findSubstrate(kDefaultSubstrateId), nullptr);
    EXPECT_EQ(findSubstrate("monk-11"), nullptr);
    auto r = resolveSubstrate("no-such-skin");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("monk-10"), std::string::npos) << "lists the known ids";
    for (const Substrate& s : substrateLibrary())
        EXPECT_FALSE(s.provenance.empty()) << s.id;
}

TEST(Library, EverySubstrateReproducesItsSourceColourWithinOneDeltaE) {
    const Colorimeter cm;
    const Device& d = referenceDevice();
    auto bare = [&](const std::string& id) {
        return Mixer(d, *findSubstrate(id), cm).substrateLab();
    };
    const auto& hex = monkSkinToneHex();
    for (std::size_t i = 0; i < hex.size(); ++i) {
        const unsigned v = static_cast<unsigned>(std::stoul(hex[i].substr(1), nullptr, 16));
        const Lab source = srgbToLab({((v >> 16) & 255) / 255.0, ((v >> 8) & 255) / 255.0, (v & 255) / 255.0});
        char id[16];
        std::snprintf(id, sizeof id, "monk-%02zu", i + 1);
        EXPECT_LE(deltaE2000(bare(id), source), 1.0) << id;
    }
    for (const TestColourSample& t : cieTestColourSamples()) {
        if (t.id != "TCS13" && t.id != "TCS15")
            continue;
        // Source colour: the measured reflectance itself, through the same colorimeter.
        const Lab source = cm.lab(testColourSampleSpectrum(t));
        const std::string id = t.id == "TCS13" ? "cie-tcs13" : "cie-tcs15";
        EXPECT_LE(deltaE2000(bare(id), source), 1.0) << id;
    }
    // The white sheet reads as white silicone, L* ≈ 97.
    const Lab white = bare("white-silicone");
    EXPECT_NEAR(white.L, 97.0, 1.0);
    EXPECT_LT(std::hypot(white.a, white.b), 3.0);
}

TEST(Library, DarkerSkinsAreDarker) {
    const Colorimeter cm;
    double last = 101;
    for (int i = 1; i <= 10; ++i) {
        char id[16];
        std::snprintf(id, sizeof id, "monk-%02d", i);
        const double L = Mixer(referenceDevice(), *findSubstrate(id), cm).substrateLab().L;
        if (i != 3) // Monk 3 is lighter than Monk 2 in the published sRGB values
            EXPECT_LT(L, last + 0.5) << id;
        last = L;
    }
}

TEST(ReferenceDevice, GamutSpansTheLightnessTheMethodReports) {
    const Device& d = referenceDevice();
    const Mixer mixer(d, d.base, Colorimeter());
    double minL = 100, maxL = 0;
    const int L = 6;
    for (int k = 0; k < L; ++k)
        for (int c = 0; c < L; ++c)
            for (int m = 0; m < L; ++m)
                for (int y = 0; y < L; ++y) {
                    Concentrations x(4);
                    x << c * d.maxConcentration(0) / (L - 1), m * d.maxConcentration(1) / (L - 1),
                        y * d.maxConcentration(2) / (L - 1), k * d.maxConcentration(3) / (L - 1);
                    if (x.sum() > 1)
                        x /= x.sum();
                    const double l = mixer.lab(x).L;
                    minL = std::min(minL, l);
                    maxL = std::max(maxL, l);
                }
    EXPECT_NEAR(minL, 30.0, 1.5); // method §5: L* 30 – 97 on the white sheet
    EXPECT_NEAR(maxL, 97.0, 1.0);
}

TEST(ReferenceDevice, ShippedFilesAreExactlyWhatTheGeneratorProduces) {
    const ReferenceLibrary lib = buildReferenceLibrary();
    EXPECT_EQ(deviceToJson(lib.device), deviceToJson(referenceDevice()))
        << "resources/devices/reference-cmyk.json is stale: run `skinscreen make-library resources`";
    ASSERT_EQ(lib.substrates.size(), substrateLibrary().size());
    for (std::size_t i = 0; i < lib.substrates.size(); ++i)
        EXPECT_EQ(substrateToJson(lib.substrates[i]), substrateToJson(substrateLibrary()[i]))
            << lib.substrates[i].id << " is stale: run `skinscreen make-library resources`";
}
