// The job's path for the toolpath view and the live tool position (issue 31, items 11-12): the
// moves by what the machine does add up to the job's own lengths, the clock is the planner's, and
// a scrubbed time is a point on the path.
#include <skinscreen/fabrication/timedpath.h>

#include <gtest/gtest.h>

#include "rowjob.h"

#include <cmath>

using namespace skinscreen;

TEST(TimedPath, TheMovesAreTheJobsByWhatTheMachineDoesAndTheClockIsThePlanners) {
    auto job = skinscreen::testing::longRowJob(60, 6, 300, 0.2);
    ASSERT_TRUE(job.ok()) << job.error().message;
    const auto paths = timedPathOf(*job);
    ASSERT_EQ(paths.size(), job->inks.size());
    const TimedInkPath& p = paths[0];
    const JobInk& ink = job->inks[0];
    ASSERT_FALSE(p.moves.empty());
    EXPECT_NEAR(p.seconds, ink.time.total(), 1e-6 * ink.time.total()) << "the planner's clock";
    EXPECT_NEAR(p.length(LineTime::What::Tattooing), ink.time.tattooLengthMm, 1e-6 * ink.time.tattooLengthMm + 1e-9);
    EXPECT_NEAR(p.length(LineTime::What::Travel), ink.time.travelLengthMm, 1e-6 * ink.time.travelLengthMm + 1e-9);
    // Six rows of 60 px at 0.209 mm: about 75 mm of tattooing.
    EXPECT_NEAR(p.length(LineTime::What::Tattooing), 6 * 60 * 0.209, 6 * 0.209 + 1e-9);
    double last = -1;
    for (const TimedMove& m : p.moves) {
        EXPECT_GE(m.start, last - 1e-12) << "in time order";
        EXPECT_GE(m.end, m.start);
        last = m.end;
    }
    // The scrubbed position: the start, along a row at its middle, the end.
    EXPECT_EQ(p.positionAt(0), p.moves.front().from);
    EXPECT_EQ(p.positionAt(p.seconds + 1), p.moves.back().to);
    for (const TimedMove& m : p.moves)
        if (m.what == LineTime::What::Tattooing && m.end - m.start > 1.0) {
            const auto mid = p.positionAt(0.5 * (m.start + m.end));
            EXPECT_NEAR(mid[0], 0.5 * (m.from[0] + m.to[0]), 1e-9);
            EXPECT_NEAR(mid[1], 0.5 * (m.from[1] + m.to[1]), 1e-9);
            break;
        }
}
