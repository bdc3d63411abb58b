#include <skinscreen/colorimetry/cie.h>
#include <skinscreen/io/cgats.h>

#include <gtest/gtest.h>

#include <sstream>

using namespace skinscreen;

namespace {

// A file as i1Profiler writes it (fractions, SPECTRAL_NM fields, tab separated).
std::string i1File(const std::string& prefix = "SPECTRAL_NM", double scale = 1.0, const std::string& extra = "") {
    std::ostringstream os;
    os << "CGATS.17\nORIGINATOR\t\"i1Profiler\"\nNUMBER_OF_FIELDS\t38\n" << extra << "BEGIN_DATA_FORMAT\nSAMPLE_ID\tSAMPLE_NAME";
    for (int wl = 380; wl <= 730; wl += 10)
        os << "\t" << prefix << wl;
    os << "\nEND_DATA_FORMAT\nNUMBER_OF_SETS\t2\nBEGIN_DATA\n";
    for (int i = 1; i <= 2; ++i) {
        os << i << "\t\"patch " << i << "\"";
        for (int wl = 380; wl <= 730; wl += 10)
            os << "\t" << scale * (i == 1 ? 0.5 : 0.1 + 0.001 * (wl - 380));
        os << "\n";
    }
    os << "END_DATA\n";
    return os.str();
}

} // namespace

TEST(Cgats, ReadsI1ProfilerSpectralFields) {
    for (const char* prefix : {"SPECTRAL_NM", "nm", "SPECTRAL_", "SPECTRAL_NM_"}) {
        auto m = readSpectralMeasurements(i1File(prefix), "i1.txt");
        ASSERT_TRUE(m.ok()) << prefix << ": " << m.error().message;
        ASSERT_EQ(m->samples.size(), 2u);
        EXPECT_EQ(m->samples[0].id, "1");
        EXPECT_DOUBLE_EQ(m->scale, 1.0);
        EXPECT_NEAR(m->samples[0].reflectance[10], 0.5, 1e-12);
        EXPECT_NEAR(m->samples[1].reflectance[35], 0.1 + 0.35, 1e-12);
    }
}

TEST(Cgats, ReadsArgyllTi3InPercent) {
    std::ostringstream os;
    os << "CTI3\n\nDESCRIPTOR \"Argyll Calibration Target chart information 3\"\nORIGINATOR \"Argyll chartread\"\n"
          "KEYWORD \"SPECTRAL_BANDS\"\nSPECTRAL_BANDS \"36\"\nKEYWORD \"SPECTRAL_START_NM\"\nSPECTRAL_START_NM \"380.000000\"\n"
          "NUMBER_OF_FIELDS 39\nBEGIN_DATA_FORMAT\nSAMPLE_ID XYZ_X XYZ_Y ";
    for (int wl = 380; wl <= 730; wl += 10)
        os << "SPEC_" << wl << " ";
    os << "\nEND_DATA_FORMAT\n\nNUMBER_OF_SETS 1\nBEGIN_DATA\nA1 10 10 ";
    for (int wl = 380; wl <= 730; wl += 10)
        os << 100.0 << " ";
    os << "\nEND_DATA\n";
    auto m = readSpectralMeasurements(os.str(), "chart.ti3");
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_DOUBLE_EQ(m->scale, 100.0);
    const Colorimeter cm;
    EXPECT_NEAR(cm.lab(m->samples[0].reflectance).L, 100.0, 1e-9);
    EXPECT_EQ(m->samples[0].id, "A1");
}

TEST(Cgats, PercentIsDetectedAndOtherGridsResampled) {
    auto m = readSpectralMeasurements(i1File("nm", 100.0), "pct.txt");
    ASSERT_TRUE(m.ok());
    EXPECT_DOUBLE_EQ(m->scale, 100.0);
    EXPECT_NEAR(m->samples[0].reflectance[0], 0.5, 1e-12);
    std::ostringstream os;
    os << "CGATS.17\nBEGIN_DATA_FORMAT\nSAMPLE_ID";
    for (int wl = 400; wl <= 700; wl += 5) os << " nm" << wl;
    os << "\nEND_DATA_FORMAT\nBEGIN_DATA\nx";
    for (int wl = 400; wl <= 700; wl += 5) os << " 0.3";
    os << "\nEND_DATA\n";
    auto g = readSpectralMeasurements(os.str(), "5nm.txt");
    ASSERT_TRUE(g.ok()) << g.error().message;
    EXPECT_EQ(g->sourceWavelengthsNm.size(), 61u);
    EXPECT_NEAR(g->samples[0].reflectance[0], 0.3, 1e-12) << "end values held outside 400–700";
}

TEST(Cgats, BadFilesNameFileLineAndField) {
    std::string f = i1File();
    auto expectError = [](const std::string& text, const std::string& needle) {
        auto m = readSpectralMeasurements(text, "bad.txt");
        ASSERT_FALSE(m.ok()) << "expected an error containing " << needle;
        EXPECT_NE(m.error().message.find(needle), std::string::npos) << m.error().message;
    };
    {
        std::string t = f;
        t.replace(t.find("\t0.5"), 4, "\tNaN");
        expectError(t, "bad.txt:9: field SPECTRAL_NM380: 'NaN' is not a finite number");
    }
    {
        std::string t = f;
        t.replace(t.find("\n2\t"), 3, "\n1\t");
        expectError(t, "SAMPLE_ID '1' appears twice");
    }
    expectError(f.substr(0, f.find("END_DATA\n", f.find("BEGIN_DATA\n")) ), "END_DATA missing");
    {
        std::string t = f;
        t.replace(t.find("NUMBER_OF_SETS\t2"), 16, "NUMBER_OF_SETS\t5");
        expectError(t, "NUMBER_OF_SETS says 5");
    }
    {
        std::string t = f;
        t.replace(t.find("\t0.5"), 4, "\t-3");
        expectError(t, "outside 0–1.5");
    }
    expectError("CGATS.17\nBEGIN_DATA_FORMAT\nSAMPLE_ID LAB_L\nEND_DATA_FORMAT\nBEGIN_DATA\n1 50\nEND_DATA\n",
                "no spectral fields");
    expectError("hello world", "not a CGATS file");
    {
        std::string t = f;
        t.replace(t.find("\t0.5"), 4, "");
        expectError(t, "expected 38 values");
    }
}
