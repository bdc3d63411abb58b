#include <skinscreen/io/files.h>
#include <skinscreen/library/library.h>
#include <skinscreen/project/project.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

using namespace skinscreen;
namespace fs = std::filesystem;

namespace {

struct TempDir {
    fs::path path = fs::temp_directory_path() / ("skinscreen-project-" + std::to_string(std::random_device{}()));
    TempDir() { fs::create_directories(path); }
    ~TempDir() { fs::remove_all(path); }
    std::string file(const char* name) const { return (path / name).string(); }
};

std::string someBytes(std::size_t n, unsigned seed) {
    std::mt19937 rng(seed);
    std::string s(n, '\0');
    for (char& c : s) c = static_cast<char>(rng() & 0xFF);
    return s;
}

Project aProject() {
    Project p = newProject("design.png", "/somewhere/design.png", someBytes(1000, 7));
    p.substrateId = "my-skin";
    Substrate skin = *findSubstrate("monk-05");
    skin.id = "my-skin";
    skin.name = "Client's forearm";
    p.userSubstrates.push_back(skin);
    p.strategy = MappingStrategy::Sgck;
    p.lutSize = 65;
    p.placement = {42.5, 12.25, 30.0};
    p.profile.tattooFeedMmPerMin = 240;
    return p;
}

} // namespace

TEST(Project, Base64RoundTripsEveryLengthAndRefusesGarbage) {
    for (std::size_t n = 0; n < 70; ++n) {
        const std::string b = someBytes(n, unsigned(n));
        const std::string e = base64Encode(b);
        EXPECT_EQ(e.size() % 4, 0u);
        auto d = base64Decode(e);
        ASSERT_TRUE(d.ok()) << n;
        EXPECT_EQ(*d, b) << n;
    }
    EXPECT_EQ(base64Encode("Man"), "TWFu");
    EXPECT_EQ(*base64Decode("TWE="), "Ma");
    EXPECT_FALSE(base64Decode("TWE").ok());     // truncated
    EXPECT_FALSE(base64Decode("TW!u").ok());    // not the alphabet
    EXPECT_FALSE(base64Decode("TW=u").ok());    // data after padding
    EXPECT_EQ(sha1Hex("abc"), "a9993e364706816aba3e25717850c26c9cd0d89d"); // FIPS 180-1 test vector
}

TEST(Project, SaveLoadRoundTripIsIdentical) {
    TempDir dir;
    const Project p = aProject();
    ASSERT_TRUE(saveProjectFile(dir.file("a.skinscreen"), p).ok());
    auto back = loadProjectFile(dir.file("a.skinscreen"));
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(back->design, p.design);
    EXPECT_EQ(back->substrateId, "my-skin");
    ASSERT_NE(back->substrate(), nullptr);
    EXPECT_EQ(back->substrate()->name, "Client's forearm");
    EXPECT_EQ(back->strategy, MappingStrategy::Sgck);
    EXPECT_EQ(back->lutSize, 65);
    EXPECT_DOUBLE_EQ(back->placement.widthMm, 42.5);
    EXPECT_DOUBLE_EQ(back->profile.tattooFeedMmPerMin, 240);
    EXPECT_EQ(projectToJson(*back), projectToJson(p)); // the same bytes again
    EXPECT_FALSE(fs::exists(dir.file("a.skinscreen.part")));
}

TEST(Project, CorruptTruncatedAndFutureProjectsAreRefusedWithAReason) {
    const std::string good = projectToJson(aProject());
    auto refused = [](const std::string& text, const char* needle) {
        auto r = parseProjectJson(text, "p.skinscreen");
        ASSERT_FALSE(r.ok());
        EXPECT_NE(r.error().message.find("p.skinscreen"), std::string::npos) << r.error().message;
        EXPECT_NE(r.error().message.find(needle), std::string::npos) << needle << ": " << r.error().message;
    };
    refused(good.substr(0, good.size() / 2), "malformed or truncated");
    refused("", "malformed or truncated");
    refused("{\"format\":\"skinscreen.job\",\"version\":1}", "not a Skin-Screen project");
    std::string future = good;
    future.replace(future.rfind("\n \"version\": 1"), 14, "\n \"version\": 7"); // the project's, not the device's
    refused(future, "newer Skin-Screen Studio");
    std::string damaged = good;
    const std::size_t at = damaged.find("\"data_base64\": \"") + 20;
    damaged[at] = damaged[at] == 'A' ? 'B' : 'A';
    refused(damaged, "damaged");
    std::string unknownSkin = good;
    unknownSkin.replace(unknownSkin.find("\"substrate\": \"my-skin\""), 22, "\"substrate\": \"nobody\"");
    refused(unknownSkin, "nobody");
    std::string badLut = good;
    badLut.replace(badLut.find("\"lut_size\": 65"), 14, "\"lut_size\": 12");
    refused(badLut, "lut_size");
    std::string badStrategy = good;
    badStrategy.replace(badStrategy.find("\"strategy\": \"sgck\""), 18, "\"strategy\": \"best\"");
    refused(badStrategy, "best");
    std::string missing = good;
    missing.replace(missing.find("\"placement\""), 11, "\"placemint\"");
    refused(missing, "missing");
}

TEST(Project, LinkedDesignsAreCheckedByHashAndFoundBesideTheProject) {
    TempDir dir;
    const std::string bytes = someBytes(500, 3);
    ASSERT_TRUE(writeFileAtomically(dir.file("d.png"), bytes).ok());
    Project p = newProject("d.png", dir.file("d.png"), bytes);
    p.design.storage = ProjectDesign::Storage::Linked;
    p.design.bytes.clear();
    auto back = parseProjectJson(projectToJson(p), "p.skinscreen");
    ASSERT_TRUE(back.ok()) << back.error().message;
    bool changed = true;
    auto got = projectDesignBytes(*back, dir.file("p.skinscreen"), &changed);
    ASSERT_TRUE(got.ok());
    EXPECT_EQ(*got, bytes);
    EXPECT_FALSE(changed);
    ASSERT_TRUE(writeFileAtomically(dir.file("d.png"), bytes + "x").ok());
    got = projectDesignBytes(*back, dir.file("p.skinscreen"), &changed);
    ASSERT_TRUE(got.ok());
    EXPECT_TRUE(changed);
    // Moved: the design is looked for beside the project.
    back->design.path = "/nowhere/d.png";
    got = projectDesignBytes(*back, dir.file("p.skinscreen"), &changed);
    EXPECT_TRUE(got.ok());
    fs::remove(dir.file("d.png"));
    got = projectDesignBytes(*back, dir.file("p.skinscreen"), &changed);
    ASSERT_FALSE(got.ok());
    EXPECT_NE(got.error().message.find("missing"), std::string::npos);
    EXPECT_NE(got.error().message.find("/nowhere/d.png"), std::string::npos);
}

// A cover-up travels with the project: the old tattoo's file embedded, its kind, skin and
// alignment; a damaged or out-of-range cover-up is refused with a reason.
TEST(Project, ACoverupRoundTripsAndABadOneIsRefused) {
    Project p = aProject();
    ProjectCoverup c;
    c.oldKind = ProjectCoverup::OldKind::Job;
    c.fileName = "old.job.json";
    c.bytes = someBytes(777, 3);
    c.sha1 = sha1Hex(c.bytes);
    c.oldSubstrateId = "monk-04";
    c.dx = 12.5;
    c.dy = -3;
    c.scale = 1.25;
    c.opacity = 0.7;
    p.coverup = c;
    const std::string text = projectToJson(p);
    auto back = parseProjectJson(text, "p.skinscreen");
    ASSERT_TRUE(back.ok()) << back.error().message;
    ASSERT_TRUE(back->coverup.has_value());
    EXPECT_EQ(*back->coverup, c);
    EXPECT_EQ(projectToJson(*back), text);
    EXPECT_FALSE(parseProjectJson(projectToJson(aProject()), "p").value().coverup.has_value()) << "optional";
    auto refused = [&](std::string t, const char* needle) {
        auto r = parseProjectJson(t, "p.skinscreen");
        ASSERT_FALSE(r.ok());
        EXPECT_NE(r.error().message.find(needle), std::string::npos) << needle << ": " << r.error().message;
    };
    std::string badKind = text;
    badKind.replace(badKind.find("\"old_kind\": \"job\""), 17, "\"old_kind\": \"jab\"");
    refused(badKind, "old_kind");
    std::string badScale = text;
    badScale.replace(badScale.find("\"scale\": 1.25"), 13, "\"scale\": -1.0");
    refused(badScale, "scale");
    std::string badSkin = text;
    badSkin.replace(badSkin.find("\"old_substrate\": \"monk-04\""), 26, "\"old_substrate\": \"monk-99\"");
    refused(badSkin, "monk-99");
    std::string damaged = text;
    const std::size_t at = damaged.find("\"data_base64\": \"", damaged.find("\"coverup\"")) + 20;
    damaged[at] = damaged[at] == 'A' ? 'B' : 'A';
    refused(damaged, "old tattoo is damaged");
}

TEST(Project, ATryOnRoundTripsAndABadOneIsRefused) {
    Project p = aProject();
    ProjectTryOn t;
    t.fileName = "forearm.jpg";
    t.bytes = someBytes(1234, 7);
    t.sha1 = sha1Hex(t.bytes);
    t.placement.corners = {{{10.25, 20.5}, {300.75, 25}, {290, 210.125}, {15, 200}}};
    t.placement.widthMm = 80;
    t.placement.bend = {35.5, TryOnBend::Axis::AlongWidth};
    t.placement.ruler = PhotoRuler{{1, 2}, {101, 2}, 25};
    t.asDrawn = true;
    p.tryOn = t;
    const std::string text = projectToJson(p);
    auto back = parseProjectJson(text, "p.skinscreen");
    ASSERT_TRUE(back.ok()) << back.error().message;
    ASSERT_TRUE(back->tryOn.has_value());
    EXPECT_EQ(*back->tryOn, t);
    EXPECT_EQ(projectToJson(*back), text);
    EXPECT_FALSE(parseProjectJson(projectToJson(aProject()), "p").value().tryOn.has_value()) << "optional";
    auto refused = [&](std::string s, const char* needle) {
        auto r = parseProjectJson(s, "p.skinscreen");
        ASSERT_FALSE(r.ok());
        EXPECT_NE(r.error().message.find(needle), std::string::npos) << needle << ": " << r.error().message;
    };
    std::string badAxis = text;
    badAxis.replace(badAxis.find("\"bend_axis\": \"width\""), 20, "\"bend_axis\": \"diag\"");
    refused(badAxis, "bend_axis");
    std::string badRuler = text;
    badRuler.replace(badRuler.find("\"length_mm\": 25"), 15, "\"length_mm\": -2");
    refused(badRuler, "ruler");
    std::string nanCorner = text;
    nanCorner.replace(nanCorner.find("10.25"), 5, "null");
    refused(nanCorner, "wrong type");
    std::string damaged = text;
    const std::size_t at = damaged.find("\"data_base64\": \"", damaged.find("\"try_on\"")) + 20;
    damaged[at] = damaged[at] == 'A' ? 'B' : 'A';
    refused(damaged, "try-on photo is damaged");
}

TEST(Project, AgeingSettingsRoundTripAndBadOnesAreRefused) {
    Project p = aProject();
    ProjectAgeing a;
    a.years = 12.5;
    a.settings.sigma10Mm = 0.35;
    a.settings.sun = SunExposure::High;
    a.settings.fade = false;
    a.settings.halfLifeYears = {{"K", 90.0}, {"Y", 8.0}};
    a.settings.fadeScale = 1.75;
    a.settings.agedSkinId = "monk-06";
    p.ageing = a;
    const std::string text = projectToJson(p);
    auto back = parseProjectJson(text, "p.skinscreen");
    ASSERT_TRUE(back.ok()) << back.error().message;
    ASSERT_TRUE(back->ageing.has_value());
    EXPECT_EQ(*back->ageing, a);
    EXPECT_EQ(projectToJson(*back), text);
    auto refused = [&](std::string s, const char* from, const char* to, const char* needle) {
        s.replace(s.find(from), std::string(from).size(), to);
        auto r = parseProjectJson(s, "p.skinscreen");
        ASSERT_FALSE(r.ok()) << needle;
        EXPECT_NE(r.error().message.find(needle), std::string::npos) << r.error().message;
    };
    refused(text, "\"sun\": \"high\"", "\"sun\": \"noon\"", "ageing.sun");
    refused(text, "\"years\": 12.5", "\"years\": 130", "ageing.years");
    refused(text, "\"Y\": 8.0", "\"Y\": -8.0", "half_life_years");
    refused(text, "\"aged_substrate\": \"monk-06\"", "\"aged_substrate\": \"monk-99\"", "monk-99");
}
