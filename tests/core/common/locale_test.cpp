// Every writer of numbers for files, G-code and serial lines gives the same bytes under a German
// and a French locale as under C, and the readers read them back (issue: "G4 P0,50").
#include <localeguard.h>

#include <skinscreen/calibration/target.h>
#include <skinscreen/calibration/virtuallab.h>
#include <skinscreen/common/numbers.h>
#include <skinscreen/fabrication/fabrication.h>
#include <skinscreen/fabrication/job.h>
#include <skinscreen/io/files.h>
#include <skinscreen/io/materialio.h>
#include <skinscreen/library/library.h>
#include <skinscreen/lut/separationlut.h>
#include <skinscreen/machine/grbl.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <unistd.h>
#include <filesystem>
#include <functional>
#include <limits>

using namespace skinscreen;
using skinscreen::test::kCommaLocales;
using skinscreen::test::LocaleGuard;

namespace {

constexpr float N = std::numeric_limits<float>::quiet_NaN();

LiftoffMaps maps() {
    LiftoffMaps m;
    m.width = 5;
    m.height = 3;
    m.inkIds = {"Y", "K"};
    m.inkNames = {"Yellow", "Black"};
    m.liftoffMm = {{1.25f, 1.0f, 1.2f, N, 0.8f, N, N, N, N, N, 2.0f, 2.0f, 2.05f, 2.0f, 2.0f},
                   {N, N, N, N, N, 0.55f, N, N, N, N, N, N, N, N, N}};
    return m;
}

// What each writer gives, as one string.
std::string gcodeOfAJob() {
    MachineProfile p;
    p.gunSpinUpS = 0.5; // the "G4 P0,50"
    auto job = buildJob(maps(), p, {1.045, 10.5, 10.25}, {});
    if (!job) return "error: " + job.error().message;
    return plainGcode(*job);
}

std::string jobRoundTrip() {
    auto job = buildJob(maps(), MachineProfile{}, {1.045, 10.5, 10.25}, {});
    if (!job) return "error: " + job.error().message;
    const std::string text = jobToJson(*job);
    auto back = parseJobJson(text, "job.json");
    if (!back) return "error: " + back.error().message;
    return text + "\n---\n" + jobToJson(*back);
}

std::string workerLines() {
    return grbl::raiseLine(5.25) + "\n" + grbl::jogLine(-1.5, 0.25, 0.125, 600) + "\n";
}

std::string cubeFile(const std::filesystem::path& dir) {
    SeparationLut lut = SeparationLut::allocate(3, 4);
    for (std::size_t i = 0; i < lut.display.size(); ++i)
        lut.display[i] = 0.286592f + 0.01f * float(i % 7);
    const auto path = (dir / "t.cube").string();
    if (Status s = writeCubeFile(path, lut, "Monk 08"); !s) return "error: " + s.error().message;
    auto text = readTextFile(path);
    return text ? *text : "error";
}

std::string deviceAndSubstrate() {
    const std::string dev = deviceToJson(referenceDevice());
    auto back = parseDeviceJson(dev, "device.json");
    if (!back) return "error: " + back.error().message;
    return dev + substrateToJson(substrateLibrary().front()) + deviceToJson(*back);
}

std::string cgatsAndProbe() {
    auto t = primariesTarget(referenceDevice(), {});
    if (!t) return "error: " + t.error().message;
    const SpectralMeasurements m = simulateMeasurements(*t, referenceDevice(), substrateLibrary().front(), {});
    std::string out = measurementsToCgats(*t, m, "locale test") + measurementTemplate(*t);
    for (const std::string& l : probeGridGcode(1.5, 2.5, 10.25, 5.5, 2, 2, MachineProfile{}))
        out += l + "\n";
    auto hm = HeightMap::fromProbeReports("[PRB:1.500,2.500,-0.250:1]\n[PRB:11.750,2.500,-0.125:1]\n"
                            "[PRB:1.500,8.000,0.375:1]\n[PRB:11.750,8.000,0.500:1]\n",
                            "probe.log");
    if (!hm) return "error: " + hm.error().message;
    out += formatFixed(hm->at(1.5, 8.0), 3) + " " + formatFixed(hm->maxZ(), 3) + "\n";
    return out;
}

void expectSameUnderCommaLocales(const std::function<std::string()>& writer) {
    const std::string reference = writer();
    ASSERT_EQ(reference.find("error"), std::string::npos) << reference.substr(0, 300);
    for (const char* name : kCommaLocales) {
        LocaleGuard guard(name);
        ASSERT_TRUE(guard.ok()) << name << " is not installed; run packaging/install-deps.sh";
        char buf[16];
        std::snprintf(buf, sizeof buf, "%.1f", 0.5);
        ASSERT_STREQ(buf, "0,5") << "the locale did not take effect";
        EXPECT_EQ(writer(), reference) << "under " << name;
    }
}

} // namespace

TEST(Locale, NumberHelpersIgnoreTheLocale) {
    for (const char* name : kCommaLocales) {
        LocaleGuard guard(name);
        ASSERT_TRUE(guard.ok()) << name;
        EXPECT_EQ(formatFixed(0.5, 2), "0.50");
        EXPECT_EQ(formatFixed(-2.0004, 3), "-2.000");
        EXPECT_EQ(formatFixed(1234.5, 0), "1234"); // round half to even, as printf
        EXPECT_EQ(formatSignificant(0.123456789012, 9), "0.123456789");
        EXPECT_EQ(formatShortest(0.1), "0.1");
        EXPECT_EQ(parseNumber(" 0.25 "), 0.25);
        EXPECT_EQ(parseNumber("+3"), 3.0);
        EXPECT_FALSE(parseNumber("0,25"));
        EXPECT_FALSE(parseNumber(""));
        EXPECT_FALSE(parseNumber("1.5x"));
    }
}

TEST(Locale, GcodeWriterGivesTheSameBytes) {
    const std::string g = gcodeOfAJob();
    EXPECT_NE(g.find("G4 P0.50"), std::string::npos) << g.substr(0, 400);
    expectSameUnderCommaLocales(gcodeOfAJob);
}

TEST(Locale, JobFilesRoundTripTheSame) { expectSameUnderCommaLocales(jobRoundTrip); }

TEST(Locale, WorkerRaiseAndJogLines) {
    EXPECT_EQ(workerLines(), "G0 Z5.250\n$J=G21 G91 X-1.500 Y0.250 Z0.125 F600\n");
    expectSameUnderCommaLocales(workerLines);
}

TEST(Locale, ControllerSettingWrites) {
    // The profile's values written into GRBL ($11=0.02, $122=1500): its own number format.
    const auto lines = [] {
        MachineProfile p;
        p.junctionDeviationMm = 0.025;
        std::string out;
        for (const grbl::SettingWrite& w : grbl::settingWritesFor({{11, 0.01}, {20, 0}, {122, 50}}, p)) out += w.line + "\n";
        return out;
    };
    EXPECT_EQ(lines(), "$11=0.025\n$20=1\n$122=1500\n");
    expectSameUnderCommaLocales(lines);
}

TEST(Locale, CubeWriterGivesTheSameBytes) {
    const auto dir = std::filesystem::temp_directory_path() / ("skinscreen-locale-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string cube = cubeFile(dir);
    EXPECT_NE(cube.find("\n0.286592 0.296592 0.306592\n"), std::string::npos) << cube.substr(0, 300);
    expectSameUnderCommaLocales([&] { return cubeFile(dir); });
    std::filesystem::remove_all(dir);
}

TEST(Locale, DeviceAndSubstrateFilesGiveTheSameBytes) {
    // Before the fix, std::stod read "0.123" as 0 under de_DE and the saved spectra were zeros.
    expectSameUnderCommaLocales(deviceAndSubstrate);
}

TEST(Locale, CgatsProbeProgramsAndProbeLogs) { expectSameUnderCommaLocales(cgatsAndProbe); }
