#include <skinscreen/io/materialio.h>
#include <skinscreen/library/library.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>

using namespace skinscreen;
using nlohmann::json;

namespace {
std::string errorOf(const std::string& text, bool device = true) {
    if (device) {
        auto r = parseDeviceJson(text, "dev.json");
        return r.ok() ? std::string() : r.error().message;
    }
    auto r = parseSubstrateJson(text, "sub.json");
    return r.ok() ? std::string() : r.error().message;
}
} // namespace

TEST(MaterialIo, DeviceRoundTripsThroughJson) {
    const Device& d = referenceDevice();
    auto back = parseDeviceJson(deviceToJson(d), "mem");
    ASSERT_TRUE(back.ok()) << back.error().message;
    ASSERT_EQ(back->inkCount(), d.inkCount());
    for (int p = 0; p < d.inkCount(); ++p)
        for (int b = 0; b < Spectrum::kBands; ++b)
            EXPECT_NEAR(back->inks[p].material.K[b], d.inks[p].material.K[b], 1e-8 * (1 + d.inks[p].material.K[b]));
    EXPECT_EQ(back->base.id, "white-silicone");
}

TEST(MaterialIo, SaveIsAtomicAndLoadable) {
    const auto dir = std::filesystem::temp_directory_path() / "skinscreen_materialio_test";
    std::filesystem::create_directories(dir);
    const std::string path = (dir / "monk.json").string();
    ASSERT_TRUE(saveSubstrateFile(path, *findSubstrate("monk-05")).ok());
    EXPECT_FALSE(std::filesystem::exists(path + ".part"));
    auto s = loadSubstrateFile(path);
    ASSERT_TRUE(s.ok());
    EXPECT_EQ(s->id, "monk-05");
    EXPECT_FALSE(loadSubstrateFile((dir / "missing.json").string()).ok());
    EXPECT_FALSE(saveSubstrateFile((dir / "no/such/dir/x.json").string(), *s).ok());
}

TEST(MaterialIo, RejectionsNameTheField) {
    const json good = json::parse(deviceToJson(referenceDevice()));
    {
        json j = good;
        j["wavelengths_nm"]["start"] = 400;
        EXPECT_NE(errorOf(j.dump()).find("wavelengths_nm: grid is start 400"), std::string::npos) << errorOf(j.dump());
    }
    {
        json j = good;
        j["inks"][2]["K"][5] = -0.5;
        EXPECT_NE(errorOf(j.dump()).find("inks[2].K[5]"), std::string::npos) << errorOf(j.dump());
    }
    {
        json j = good;
        j["inks"][1].erase("S");
        EXPECT_NE(errorOf(j.dump()).find("inks[1].S: required field is missing"), std::string::npos);
    }
    {
        json j = good;
        j["inks"][0]["K"].erase(0);
        EXPECT_NE(errorOf(j.dump()).find("expected 36 values"), std::string::npos);
    }
    {
        json j = good;
        j["version"] = 99;
        EXPECT_NE(errorOf(j.dump()).find("Update Skin-Screen Studio"), std::string::npos);
    }
    {
        json j = good;
        j["inks"][3]["liftoff"]["slope_per_mm"] = 0.2;
        EXPECT_NE(errorOf(j.dump()).find("inks[3].liftoff.slope_per_mm"), std::string::npos);
    }
    {
        json j = good;
        j["format"] = "skinscreen.substrate";
        EXPECT_NE(errorOf(j.dump()).find("format"), std::string::npos);
    }
    EXPECT_NE(errorOf("{\"format\": \"skinscreen.device\", \"K\": [NaN]}").find("not valid JSON"), std::string::npos);
    EXPECT_NE(errorOf("").find("not valid JSON"), std::string::npos);
    json s = json::parse(substrateToJson(*findSubstrate("monk-01")));
    s["S"][0] = 0;
    EXPECT_NE(errorOf(s.dump(), false).find("S[0]"), std::string::npos);
    s = json::parse(substrateToJson(*findSubstrate("monk-01")));
    s.erase("provenance");
    EXPECT_NE(errorOf(s.dump(), false).find("provenance: required field is missing"), std::string::npos);
}
