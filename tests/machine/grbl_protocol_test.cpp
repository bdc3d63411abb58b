#include <skinscreen/machine/grbl.h>

#include <gtest/gtest.h>

using namespace skinscreen::grbl;

TEST(GrblProtocol, ParsesEveryReplyKind) {
    EXPECT_EQ(parseReply("ok").kind, Reply::Kind::Ok);
    auto e = parseReply("error:22");
    EXPECT_EQ(e.kind, Reply::Kind::Error);
    EXPECT_EQ(e.code, 22);
    EXPECT_EQ(e.text, "Feed rate has not yet been set or is undefined.");
    auto a = parseReply("ALARM:1");
    EXPECT_EQ(a.kind, Reply::Kind::Alarm);
    EXPECT_NE(a.text.find("Hard limit"), std::string::npos);
    EXPECT_NE(alarmText(3).find("Reset while in motion"), std::string::npos);
    EXPECT_NE(errorText(99).find("Unknown"), std::string::npos);
    auto w = parseReply("Grbl 1.1h ['$' for help]");
    EXPECT_EQ(w.kind, Reply::Kind::Welcome);
    EXPECT_EQ(w.text, "1.1h");
    EXPECT_EQ(parseReply("[MSG:'$H'|'$X' to unlock]").text, "'$H'|'$X' to unlock");
    auto p = parseReply("[PRB:1.000,-2.500,-0.750:1]");
    EXPECT_EQ(p.kind, Reply::Kind::Probe);
    EXPECT_TRUE(p.probeOk);
    EXPECT_DOUBLE_EQ(p.probe[2], -0.75);
    EXPECT_EQ(parseReply("[GC:G0 G54 G17 G21 G90 G94 M5 M9 T0 F0 S0]").text, "G0 G54 G17 G21 G90 G94 M5 M9 T0 F0 S0");
    auto s = parseReply("$110=3000.000");
    EXPECT_EQ(s.kind, Reply::Kind::Setting);
    EXPECT_EQ(s.settingNumber, 110);
    EXPECT_DOUBLE_EQ(s.settingValue, 3000);
    auto o = parseReply("[OPT:VL,15,128]");
    EXPECT_EQ(o.kind, Reply::Kind::BuildOption);
    EXPECT_EQ(o.plannerBlocks, 15);
    EXPECT_EQ(o.rxBufferBytes, 128);
    EXPECT_EQ(parseReply("[VER:1.1h.20190825:]").kind, Reply::Kind::Version);
    EXPECT_EQ(parseReply("\x01zz").kind, Reply::Kind::Unknown);
    EXPECT_EQ(parseReply("<Bogus|MPos:0,0,0>").kind, Reply::Kind::Unknown);
}

TEST(GrblProtocol, StatusReportsInEveryFieldCombination) {
    auto r = parseReply("<Idle|MPos:1.000,2.000,3.000|FS:0,0>");
    ASSERT_EQ(r.kind, Reply::Kind::Status);
    EXPECT_EQ(r.status.state, MachineState::Idle);
    EXPECT_DOUBLE_EQ((*r.status.mpos)[1], 2.0);
    EXPECT_FALSE(r.status.wpos);
    r = parseReply("<Hold:0|MPos:11.000,12.000,3.500|Bf:15,128|FS:300,600|WCO:1.000,2.000,0.500|Ov:100,90,110|Pn:XZP|A:SF|Ln:42>");
    EXPECT_EQ(r.status.state, MachineState::Hold);
    EXPECT_EQ(r.status.subState, 0);
    ASSERT_TRUE(r.status.wpos);
    EXPECT_DOUBLE_EQ((*r.status.wpos)[0], 10.0);
    EXPECT_DOUBLE_EQ((*r.status.wpos)[2], 3.0);
    EXPECT_EQ(*r.status.plannerBlocksFree, 15);
    EXPECT_EQ(*r.status.rxBytesFree, 128);
    EXPECT_DOUBLE_EQ(*r.status.feed, 300);
    EXPECT_DOUBLE_EQ(*r.status.spindle, 600);
    EXPECT_EQ((*r.status.overrides)[1], 90);
    EXPECT_EQ(r.status.pins, "XZP");
    EXPECT_EQ(r.status.accessories, "SF");
    EXPECT_EQ(*r.status.lineNumber, 42);
    r = parseReply("<Run|WPos:5.000,6.000,7.000|F:250|WCO:1,1,1>"); // $10=0 and an F-only build
    ASSERT_TRUE(r.status.mpos);
    EXPECT_DOUBLE_EQ((*r.status.mpos)[0], 6.0);
    EXPECT_DOUBLE_EQ(*r.status.feed, 250);
    for (const char* st : {"Jog", "Alarm", "Check", "Home", "Sleep"})
        EXPECT_EQ(parseReply(std::string("<") + st + "|MPos:0,0,0>").kind, Reply::Kind::Status) << st;
    r = parseReply("<Door:2|MPos:0,0,0>");
    EXPECT_EQ(r.status.state, MachineState::Door);
    EXPECT_EQ(r.status.subState, 2);
}

TEST(GrblProtocol, SplitsLinesAndCountsGarbage) {
    LineSplitter s;
    auto l = s.feed("ok\r\nerr");
    ASSERT_EQ(l.size(), 1u);
    l = s.feed("or:1\n\x07\xff<Idle|MPos:0,0,0>\n");
    ASSERT_EQ(l.size(), 2u);
    EXPECT_EQ(l[0], "error:1");
    EXPECT_EQ(l[1], "<Idle|MPos:0,0,0>");
    EXPECT_EQ(s.garbageBytes(), 2u);
}

TEST(GrblProtocol, CharacterCountingNeverOverfillsAndEepromWritesGoAlone) {
    Streamer st(127);
    for (int i = 0; i < 50; ++i) st.enqueue("G1 X" + std::to_string(i) + ".123 Y45.678 Z1.2", i);
    st.enqueue("$110=3000", 50);
    st.enqueue("G1 X1", 51);
    int sent = 0;
    std::vector<long> order;
    while (!st.idle()) {
        while (auto n = st.next()) {
            ++sent;
            order.push_back(n->second);
            ASSERT_LE(st.bytesInFlight(), 127);
            if (n->second == 50) {
                EXPECT_EQ(st.linesInFlight(), 1u); // alone
                EXPECT_FALSE(st.next());           // and nothing after it until acknowledged
            }
        }
        ASSERT_TRUE(st.acknowledge());
    }
    EXPECT_EQ(sent, 52);
    for (int i = 0; i < 52; ++i) EXPECT_EQ(order[std::size_t(i)], i); // in order, none lost
    EXPECT_LE(st.peakBytesInFlight(), 127);
    EXPECT_GE(st.peakBytesInFlight(), 100); // the buffer is used, not one line at a time
    EXPECT_FALSE(st.acknowledge());         // an ok with nothing in flight is noticed
    EXPECT_TRUE(writesEeprom("$10=0"));
    EXPECT_TRUE(writesEeprom("G10 L20 P1 X0 Y0 Z0"));
    EXPECT_TRUE(writesEeprom("G10L2P1X0"));
    EXPECT_TRUE(writesEeprom("$RST=$"));
    EXPECT_FALSE(writesEeprom("$$"));
    EXPECT_FALSE(writesEeprom("G1 X10 F300"));
    EXPECT_FALSE(writesEeprom("$J=G91 X1 F100"));
}

// GRBL 1.1h sends WCO:/Ov: every 10-30 reports (kept) and Pn: only while a pin is active (absent
// means released, never "as before"); the tracker also measures the interval the firmware keeps.
TEST(GrblProtocol, TheTrackerKeepsOffsetsNotPinsAndMeasuresTheReportInterval) {
    StatusTracker t;
    auto s = t.complete(parseReply("<Idle|MPos:11.000,12.000,3.500|FS:0,0|WCO:1.000,2.000,0.500|Pn:XD>").status, 0.0);
    EXPECT_EQ(s.pins, "XD");
    EXPECT_EQ(pinsText(s.pins), "X limit, door");
    s = t.complete(parseReply("<Idle|MPos:11.000,12.000,3.500|FS:0,0>").status, 0.5);
    EXPECT_TRUE(s.pins.empty()) << "an absent Pn: is no pin active";
    ASSERT_TRUE(s.wpos) << "the kept offset completes an MPos-only report";
    EXPECT_DOUBLE_EQ((*s.wpos)[1], 10.0);
    EXPECT_FALSE(t.reportIntervalS()) << "two reports are not enough to know the interval";
    for (int i = 2; i < 12; ++i) t.complete(parseReply("<Run|MPos:0,0,0|FS:0,0>").status, 0.5 * i + (i % 2 ? 0.05 : 0.0));
    ASSERT_TRUE(t.reportIntervalS());
    EXPECT_NEAR(*t.reportIntervalS(), 0.5, 0.06) << "the median interval, robust to jitter";
    t.complete(parseReply("<Run|MPos:0,0,0>").status, 1000.0); // one long gap does not move the median
    EXPECT_NEAR(*t.reportIntervalS(), 0.5, 0.06);
    EXPECT_EQ(pinsText("PHRS"), "probe, hold button, reset button, cycle-start button");
    EXPECT_EQ(pinsText(""), "");
}
