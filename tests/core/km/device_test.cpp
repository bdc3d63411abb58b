#include <skinscreen/km/device.h>
#include <skinscreen/library/library.h>

#include <gtest/gtest.h>

using namespace skinscreen;

TEST(LiftoffModel, LinearClampedAndItsInverse) {
    const LiftoffModel m{0.958, -0.39, 0.45};
    const LiftoffLimits lim;
    EXPECT_NEAR(m.concentration(2.0), 0.958 - 0.78, 1e-12);
    EXPECT_DOUBLE_EQ(m.concentration(0.5), 0.45); // saturated plateau
    EXPECT_DOUBLE_EQ(m.concentration(10.0), 0.0);
    for (double l : {1.4, 1.8, 2.2}) {
        auto back = m.liftoffFor(m.concentration(l), lim);
        ASSERT_TRUE(back.has_value());
        EXPECT_NEAR(*back, l, 1e-12);
    }
    // On the plateau the shallowest liftoff that still saturates is chosen (gentler needle).
    auto sat = m.liftoffFor(0.45, lim);
    ASSERT_TRUE(sat.has_value());
    EXPECT_NEAR(*sat, (0.45 - 0.958) / -0.39, 1e-12);
    EXPECT_FALSE(m.liftoffFor(0.0, lim).has_value());
    EXPECT_FALSE(m.liftoffFor(-1.0, lim).has_value());
    // Never outside the machine's safe range, whatever is asked.
    EXPECT_GE(*m.liftoffFor(0.9, lim), lim.minMm);
    EXPECT_LE(*m.liftoffFor(m.concentration(2.4) * 0.6, lim), lim.maxMm);
}

TEST(Device, ReferenceDeviceLimitsFollowTheMethod) {
    const Device& d = referenceDevice();
    ASSERT_EQ(d.inkCount(), 4);
    EXPECT_TRUE(d.validate().ok());
    EXPECT_DOUBLE_EQ(d.limits.minMm, 0.5);
    EXPECT_DOUBLE_EQ(d.limits.maxMm, 2.4);
    double maxC = 0;
    for (int p = 0; p < 4; ++p) {
        maxC = std::max(maxC, d.maxConcentration(p));
        EXPECT_LE(d.inks[p].material.S.values()[0], 0.1) << "inkjet inks scatter little";
    }
    EXPECT_NEAR(maxC, 0.52, 0.01);
    // Yellow saturates below about 1.3 mm: the same concentration at 0.9 and 1.3 mm.
    const Ink& y = d.inks[2];
    EXPECT_EQ(y.id, "Y");
    EXPECT_DOUBLE_EQ(y.liftoff.concentration(0.9), y.liftoff.concentration(1.3));
    EXPECT_GT(y.liftoff.concentration(1.3), y.liftoff.concentration(1.5));
    const std::vector<double> c{0.3, 0.0, 0.2, 0.1};
    auto l = d.liftoffsFor(c);
    ASSERT_EQ(l.size(), 4u);
    EXPECT_TRUE(l[0].has_value());
    EXPECT_FALSE(l[1].has_value());
}

TEST(Device, ValidateRejectsBrokenDevices) {
    Device d = referenceDevice();
    d.inks.clear();
    EXPECT_FALSE(d.validate().ok());
    d = referenceDevice();
    d.inks[1].material.K[3] = -1;
    Status s = d.validate();
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().message.find("ink 'M' K"), std::string::npos) << s.error().message;
    d = referenceDevice();
    d.inks[0].liftoff.slopePerMm = 0.1;
    EXPECT_FALSE(d.validate().ok());
}
