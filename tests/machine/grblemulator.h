#pragma once
// A GRBL 1.1 controller in software, for tests: the 128-byte serial receive buffer (a sender
// that overflows it is caught), a 15-block planner executing moves in simulated time, ok /
// error / ALARM replies, status reports, feed hold, cycle start, soft reset, $-commands, and
// faults on demand. It logs every piece of motion it executes, so tests can check that a job
// (and a resumed job) tattooed exactly what it should.

#include <skinscreen/fabrication/gcodeinterpreter.h>
#include <skinscreen/machine/grbl.h>

#include <array>
#include <deque>
#include <random>
#include <string>
#include <string_view>
#include <vector>

namespace skinscreen::testing {

class GrblEmulator {
public:
    struct Options {
        int rxBufferBytes = 128;
        int plannerBlocks = 15;
        double rapidMmPerMin = 3000;
        std::array<double, 3> wco{0, 0, 0}; ///< work offset: MPos = WPos + WCO
        std::array<double, 3> maxTravelMm{300, 180, 30}; ///< $130-$132, reported by $$
        bool softLimits = false;                         ///< $20, reported by $$ (not enforced)
        // As strict as a real board (issue: what GRBL 1.1h does that a polite emulator does not):
        bool bannerQueued = false;  ///< a banner is already waiting when the port opens
        double resetOnOpenS = 0;    ///< > 0: the board resets when the port opens (Arduino DTR):
                                    ///< input is discarded for this long, then the banner
        bool alarmLocked = false;   ///< starts (and comes back from a reset) locked in Alarm
        /// $10 as GRBL 1.1 reads it: bit 0 MPos (else WPos), bit 1 the buffer state (Bf:).
        /// The polite default reports everything; GRBL's own default is 1 (MPos, no Bf:).
        int statusMask = 3;
        /// WCO: and Ov: every this many reports (GRBL: 10-30; 1 = every report, the polite default).
        int wcoEvery = 1;
        /// The shortest interval between status reports: a `?` sooner than this is answered
        /// when it has passed (one report for several requests), like a board whose main loop or
        /// USB bridge is slower than the sender polls. 0: at once (the polite default).
        double reportEveryS = 0;
        std::string pins; ///< active input pins, reported as Pn: (GRBL leaves Pn: out when none)
        /// $$ values that differ from the emulator's own (a board set up differently).
        std::vector<std::pair<int, double>> settings;
        /// GRBL's motion planning instead of constant speed: per block a trapezoid with the axes'
        /// accelerations (below), entry speeds limited by the junction deviation and by a stop
        /// at the last block it holds, replanned as blocks arrive. Written from GRBL 1.1's
        /// documented behaviour (planner.c, stepper.c), apart from the studio's estimator.
        struct Kinematics {
            bool on = false;
            double maxRate[3] = {3000, 3000, 1800}; ///< $110-$112, mm/min
            double accel[3] = {200, 200, 1500};     ///< $120-$122, mm/s²
            double junctionDeviation = 0.01;        ///< $11, mm
        } kinematics;

        /// Everything a real GRBL 1.1h board does that the polite emulator does not, at once: a
        /// banner waiting when the port opens and a reset on open (DTR) that discards input,
        /// $10=1 (MPos, no Bf:), WCO:/Ov: every 10th report with a work offset that matters,
        /// reports at most every 50 ms.
        static Options firmwareLike() {
            Options o;
            o.bannerQueued = true;
            o.resetOnOpenS = 1.5;
            o.statusMask = 1;
            o.wcoEvery = 10;
            o.wco = {2.5, -1.25, 0.5};
            o.reportEveryS = 0.05;
            return o;
        }
    };
    struct Fault {
        // FreezeAt: the planner stops moving but the controller still answers, reporting Run (a
        // stepper driver fault, a stalled motor) — frozen until a reset.
        enum class Kind { None, ErrorAt, AlarmAt, ResetAt, GarbageAt, SilenceAt, FreezeAt } kind = Kind::None;
        long line = 0; ///< 1-based count of G-code lines processed
        int code = 0;
    };
    struct Piece {
        std::array<double, 3> a, b; ///< work coordinates
        bool gun = false;
        bool rapid = false;
    };

    GrblEmulator() : GrblEmulator(Options()) {}
    explicit GrblEmulator(Options o);

    void receive(std::string_view bytes);
    std::string takeOutput();
    void tick(double seconds);
    void inject(Fault f) { m_fault = f; }
    /// Power-on: the banner, as after plugging in.
    void boot();
    void setPins(std::string pins) { m_o.pins = std::move(pins); }
    /// A $N=value as if written by hand (reported by the next $$). The rates, accelerations and
    /// junction deviation ($110-$112, $120-$122, $11) are also what the kinematics move by, as on
    /// a real board.
    void setSetting(int n, double v) {
        if (n == 20) m_o.softLimits = v != 0;
        m_o.settings.emplace_back(n, v);
        applyKinematicSetting(n, v);
    }
    /// Every byte the sender wrote, in order (real-time bytes included).
    const std::string& received() const { return m_received; }

    bool overflowed() const { return m_overflow; }
    int peakRxBytes() const { return m_peakRx; }
    const std::vector<Piece>& executed() const { return m_pieces; }
    grbl::MachineState state() const { return m_state; }
    int plannerDepth() const { return int(m_planner.size()); }
    /// GRBL's overrides in percent (real-time 0x90-0x9D): feed, rapid, spindle.
    std::array<int, 3> overrides() const { return {m_feedOv, m_rapidOv, m_spindleOv}; }
    bool busy() const { return !m_planner.empty() || m_dwell > 0; }
    long linesProcessed() const { return m_lines; }
    bool silent() const { return m_silent; }
    bool frozen() const { return m_frozenRun; }
    std::array<double, 3> workPosition() const;
    bool gunOn() const { return m_gun; }
    /// A complete line waits in the receive buffer (the sender is ahead of the planner).
    bool rxHasLine() const { return m_rx.find('\n') != std::string::npos; }
    /// Simulated seconds spent moving or dwelling (the machine's own time for what it ran).
    double busySeconds() const { return m_busySeconds; }

private:
    struct Block {
        std::array<double, 3> a, b; // machine coordinates
        double feed;
        bool rapid, gun;
        // With kinematics: length (mm), nominal speed (mm/s), acceleration (mm/s²) and the
        // largest entry speed² its junction with the block before allows.
        double length = 0, nominal = 0, accel = 0, maxEntrySqr = 0;
        double rate = 0, junctionSqr = 0; // the axes' limit along it (mm/s); the junction's own bound
    };
    void setOverrides(int feed, int rapid, int spindle);
    void applyKinematicSetting(int n, double v);
    std::string m_received;
    double nominalOf(const Block& b) const;
    int m_feedOv = 100, m_rapidOv = 100, m_spindleOv = 100;
    mutable bool m_overridesChanged = false;
    void addBlock(Block b);
    double frontExitSqr() const;
    std::array<double, 3> m_lastUnit{0, 0, 0};
    double m_lastNominal = 0;
    double m_speed = 0; // mm/s along the front block (kinematics)
    double m_busySeconds = 0;
    void realtime(char c);
    void processLines();
    bool processLine(const std::string& line); // false: cannot process yet (planner full, sync)
    void say(const std::string& s) { if (!m_silent) m_out += s + "\r\n"; }
    void resetController(bool spontaneous);
    void recordPartial();
    std::string statusReport() const;

    Options m_o;
    std::string m_rx, m_out;
    bool m_overflow = false;
    int m_peakRx = 0;
    std::deque<Block> m_planner;
    double m_progress = 0; // mm along the front block
    std::array<double, 3> m_pos{0, 0, 0}; // machine position
    std::array<double, 3> m_target{0, 0, 0}; // where parsed motion ends (the parser's position)
    grbl::MachineState m_state = grbl::MachineState::Idle;
    int m_holdSub = -1;
    double m_holdTimer = 0;
    bool m_gun = false;
    GcodeInterpreter m_gi{GcodeInterpreter::grblPowerOn()}; // the parser's modal state
    double m_dwell = 0;
    bool m_opened = false;      // the first byte came (resetOnOpenS)
    double m_rebooting = 0;     // seconds left of a reset on open, input discarded
    mutable int m_reportCount = 0;
    double m_sinceReport = 1e9;  // simulated seconds since the last status report
    bool m_reportPending = false;
    bool m_frozenRun = false;   // FreezeAt: reports Run, moves nothing
    bool m_dwellOkPending = false;
    long m_lines = 0;
    Fault m_fault;
    bool m_silent = false;
    std::vector<Piece> m_pieces;
    std::mt19937 m_rng{42};
};

} // namespace skinscreen::testing
