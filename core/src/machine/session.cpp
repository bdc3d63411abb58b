#include <skinscreen/machine/session.h>

#include <skinscreen/io/files.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <regex>
#include <utility>

namespace skinscreen::grbl {

namespace {
// After the port opens: the line must be quiet this long before the soft reset, or the drain
// ends after the maximum (a board printing at a wrong baud).
constexpr double kDrainMaxS = 2.5;
constexpr double kConnectPollS = 0.025; // while connecting: the drain and the banner are watched closely
constexpr int kConnectAttempts = 3;     // soft resets before a connect gives up

// When a checkpoint was used or spent, for the operator and the log (UTC, ISO 8601).
std::string utcNow() {
    const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buf;
}

// A number for the log in the C locale, whatever the process's (std::to_chars).
std::string fixed(double x, int decimals) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::fixed, decimals);
    return std::string(buf, r.ptr);
}

// What a byte sequence looks like in the log: a line's own newline is not shown; every other
// control byte (real-time commands) is, as <0x18>.
std::string shownBytes(std::string_view bytes) {
    if (bytes.size() > 1 && bytes.back() == '\n') bytes.remove_suffix(1);
    std::string shown;
    for (char c : bytes) {
        const auto u = static_cast<unsigned char>(c);
        if (u < 32 || u >= 127) {
            static constexpr char hex[] = "0123456789abcdef";
            shown += "<0x";
            shown += hex[u >> 4];
            shown += hex[u & 15];
            shown += '>';
        } else {
            shown += c;
        }
    }
    const auto b = shown.find_first_not_of(" \t");
    const auto e = shown.find_last_not_of(" \t");
    return b == std::string::npos ? std::string() : shown.substr(b, e - b + 1);
}

std::string absolutePath(const std::string& p) {
    std::error_code ec;
    const auto a = std::filesystem::absolute(p, ec);
    return ec ? p : a.lexically_normal().string();
}
} // namespace

Session::Session(std::function<double()> clock, Options options) : m_clock(std::move(clock)), m_options(options) {
    m_start = now();
}

Session::~Session() = default;

bool Session::runnerActive() const {
    return m_runner && m_runner->phase() != JobRunner::Phase::Finished && m_runner->phase() != JobRunner::Phase::Faulted;
}

bool Session::jobActive() const { return runnerActive() || (m_check && m_check->active()); }

// A log line's time: seconds since the session began, right-aligned in 10 columns, C locale.
std::string Session::stamp() const {
    std::string t = fixed(now() - m_start, 3);
    if (t.size() < 10) t.insert(0, 10 - t.size(), ' ');
    return t;
}

void Session::log(std::string_view dir, const std::string& text) {
    emitEvent(event::Log{stamp() + ' ' + std::string(dir) + ' ' + text});
}

void Session::write(std::string_view bytes, bool logged) {
    if (m_link == Link::Closed) return;
    m_out.append(bytes);
    if (logged) log(">", shownBytes(bytes));
}

double Session::pollIntervalS() const {
    return m_link == Link::Ready ? m_options.statusIntervalS : kConnectPollS;
}

// ---- connecting ----------------------------------------------------------------------------

void Session::opened(std::string name, int baud) {
    if (m_link != Link::Closed) close(SKS_MSG_IN("skinscreen", "Disconnected."));
    m_portName = std::move(name);
    m_splitter.clear();
    m_garbageSeen = m_splitter.garbageBytes();
    m_link = Link::Draining;
    m_connectAttempts = 0;
    m_lastByte = m_drainStart = now();
    log("#", "port " + m_portName + " opened at " + std::to_string(baud) + " baud; waiting for the line to be quiet");
}

void Session::received(std::string_view bytes) {
    if (m_link == Link::Closed) return;
    m_lastByte = now();
    if (m_link == Link::Draining) { // before our reset: nothing here answers us
        log("<", "(" + std::to_string(bytes.size()) + " bytes before the reset, dropped)");
        return;
    }
    for (const std::string& line : m_splitter.feed(bytes)) {
        handleLine(line);
        if (m_link == Link::Closed) return;
    }
    if (m_splitter.garbageBytes() != m_garbageSeen) {
        const std::size_t n = m_splitter.garbageBytes() - m_garbageSeen;
        m_garbageSeen = m_splitter.garbageBytes();
        log("<", "(" + std::to_string(n) + " unreadable bytes)");
        failDryRun(SKS_MSG_IN("skinscreen", "Unreadable bytes from the controller: the serial line is garbled."));
        if (runnerActive() && m_stop == Stop::None)
            faultJob(SKS_MSG_IN("skinscreen", "%1 unreadable bytes from the controller: the serial line is garbled "
                                              "(cable, baud rate, another program on the port?)").with(n), false);
    }
    pumpJob();
}

void Session::tickConnecting(double silent) {
    if (m_link == Link::Draining) {
        // Quiet for a moment (or long enough: a board that keeps talking at a wrong baud): reset.
        if (silent >= m_options.drainQuietS || now() - m_drainStart >= kDrainMaxS) {
            m_splitter.clear();
            m_garbageSeen = m_splitter.garbageBytes();
            m_link = Link::WaitingForBanner;
            m_lastByte = now();
            // A soft reset: a known state and a banner, whether or not the board reset on opening.
            writeRealtime(rt::kSoftReset);
        }
        return;
    }
    if (silent > m_options.connectTimeoutS && ++m_connectAttempts < kConnectAttempts) {
        note(SKS_MSG_IN("skinscreen", "No answer from the controller on %1 (attempt %2 of %3); resetting it again.")
                 .with(m_portName, m_connectAttempts, kConnectAttempts));
        m_link = Link::WaitingForBanner;
        m_lastByte = now();
        writeRealtime(rt::kSoftReset);
        return;
    }
    if (silent > m_options.connectTimeoutS)
        close(SKS_MSG_IN("skinscreen", "No GRBL controller answered on %1 (no start-up banner); check the port and the baud rate.")
                  .with(m_portName));
}

void Session::tick() {
    if (m_link == Link::Closed) return;
    const double silent = now() - m_lastByte;
    if (m_link != Link::Ready) {
        tickConnecting(silent);
        return;
    }
    writeRealtime(rt::kStatus, false);
    if (m_stop != Stop::None) {
        stopSequenceStep(nullptr);
        return;
    }
    if (silent > m_options.replyTimeoutS && m_check && m_check->active())
        failDryRun(SKS_MSG_IN("skinscreen", "The controller sent nothing for %1 s.").with(Message::number(silent, 2)));
    if (silent > m_options.replyTimeoutS && runnerActive())
        faultJob(SKS_MSG_IN("skinscreen", "The controller sent nothing for %1 s.").with(Message::number(silent, 2)), true);
    reportProgress();
    pumpJob();
}

void Session::reportProgress() {
    const double elapsed = now() - m_jobStart;
    if (m_runner && m_runner->phase() == JobRunner::Phase::Streaming) {
        // The ETA from GRBL's planner over what is left (not extrapolated from the lines done:
        // the lines differ in length by a thousand times), with the overrides in force; where
        // the needle is along the path (not only the lines GRBL has acknowledged), so that the
        // bar and the time left move within a long row too.
        const MachineTime l = left();
        emitEvent(event::Progress{m_runner->linesAlongPathOverall(), m_runner->linesOverall(), elapsed, l.total(), m_runner->ink()});
        emitEvent(event::TimeLeft{l});
    } else if (m_check && m_check->active()) {
        emitEvent(event::Progress{double(m_check->linesChecked()), m_check->linesTotal(), elapsed, 0.0, 0});
    }
}

void Session::portFailed(const Message& why, bool gone) {
    if (m_link == Link::Closed) return;
    if (!gone) {
        note(why);
        return;
    }
    // The port is gone (cable pulled, board powered off): no stop sequence is possible.
    if (runnerActive()) m_runner->fault(why, true);
    failDryRun(why);
    dropPort();
    if (m_runner && m_runner->phase() == JobRunner::Phase::Faulted) {
        m_stopReason = why;
        finishStop();
    }
    emitEvent(event::Disconnected{why});
}

void Session::close(const Message& why) {
    m_pendingStart = nullptr; // a run waiting for the first status does not start on another connection
    if (m_link == Link::Closed) return;
    if (runnerActive()) {
        m_runner->fault(SKS_MSG_IN("skinscreen", "the port was closed during the job"), true);
        m_stopReason = SKS_MSG_IN("skinscreen", "The port was closed during the job.");
        finishStop();
    }
    failDryRun(SKS_MSG_IN("skinscreen", "The port was closed during the dry run."));
    dropPort();
    emitEvent(event::Disconnected{why});
}

void Session::dropPort() {
    m_pendingStart = nullptr;
    m_link = Link::Closed;
    m_stop = Stop::None;
    m_state = MachineState::Disconnected;
    emitEvent(event::StateChanged{toString(m_state)});
}

// ---- what the controller says --------------------------------------------------------------

void Session::handleLine(const std::string& line) {
    const Reply r = parseReply(line);
    if (r.kind != Reply::Kind::Status) log("<", line);
    if (m_runner) m_runner->setTime(now() - m_start);
    switch (r.kind) {
    case Reply::Kind::Welcome:
        m_version = r.text;
        // A banner while configuring: the board reset (it does when the port opens, and a banner
        // may already have been waiting): what was sent went to a resetting board; ask again.
        if (m_link == Link::WaitingForBanner || m_link == Link::Configuring) {
            if (m_link == Link::Configuring) log("#", "the controller reset while connecting; asking again");
            m_link = Link::Configuring;
            m_configReplies = 0;
            m_settings.clear();
            m_wco.reset();
            m_lastWpos.reset();
            m_tracker.clear();
            m_controllerId.clear();
            writeLine("$$");
            writeLine("$I");
            return;
        }
        break;
    case Reply::Kind::Setting:
        if (m_link == Link::Configuring || m_readingSettings) m_settings[r.settingNumber] = r.settingValue;
        break;
    case Reply::Kind::Version:
        if (m_link == Link::Configuring) m_controllerId = r.text;
        break;
    case Reply::Kind::BuildOption:
        if (r.rxBufferBytes > 16) m_rxBuffer = r.rxBufferBytes - 1;
        if (r.plannerBlocks > 0) m_planner = r.plannerBlocks;
        break;
    case Reply::Kind::Status:
        onStatus(r.status);
        if (m_pendingStart) std::exchange(m_pendingStart, nullptr)();
        break;
    case Reply::Kind::Alarm: note(SKS_MSG_IN("skinscreen", "ALARM:%1 — %2").with(r.code, r.text)); break;
    case Reply::Kind::Message: onMessage(r); break;
    default: break;
    }
    if (handleConfiguring(r)) return;
    if (m_check && m_check->active()) {
        m_check->onReply(r);
        if (m_check->active()) pumpCheck();
        else finishDryRun();
        return;
    }
    if (handleManualReply(r)) return;
    handleRunnerReply(r);
    if (m_stop != Stop::None) stopSequenceStep(&r);
}

void Session::onMessage(const Reply& r) {
    if (r.text.find("to unlock") != std::string::npos)
        note(SKS_MSG_IN("skinscreen", "The controller is locked in an alarm state: home it (Home, $H) or unlock it (Unlock, $X) "
                                      "before a job, after checking that nothing is in the way."));
    // GRBL says only "Enabled" or "Disabled" when its check mode ($C) is switched: the words
    // alone meant nothing in the panel's log.
    else if (r.text == "Enabled")
        note(SKS_MSG_IN("skinscreen", "The controller's check mode is on ($C): it parses lines without moving."));
    else if (r.text == "Disabled")
        note(SKS_MSG_IN("skinscreen", "The controller's check mode is off: it moves again (GRBL resets itself as it leaves it)."));
    else
        note(Message(r.text));
}

// The replies to $$ and $I while connecting; the second ends the connect.
bool Session::handleConfiguring(const Reply& r) {
    if (m_link != Link::Configuring) return false;
    if (r.kind != Reply::Kind::Ok && r.kind != Reply::Kind::Error) return false;
    if (++m_configReplies == 2) {
        m_link = Link::Ready;
        m_intervalSaid = false;
        m_pins.clear();
        emitSettings();
        m_state = MachineState::Unknown;
        writeRealtime(rt::kStatus, false);
        emitEvent(event::Connected{m_version, m_rxBuffer});
    }
    return true;
}

// The reply to a manual command (a console line, a jog, a $$, a setting written, the stop
// sequence's unlock and raise).
bool Session::handleManualReply(const Reply& r) {
    const bool streaming = m_runner && (m_runner->phase() == JobRunner::Phase::Streaming || m_runner->phase() == JobRunner::Phase::Finishing);
    if ((r.kind != Reply::Kind::Ok && r.kind != Reply::Kind::Error) || m_manualInFlight <= 0 || streaming) return false;
    --m_manualInFlight;
    if (m_readingSettings) {
        m_readingSettings = false;
        emitSettings();
    }
    if (!m_settingWriting.empty()) {
        if (r.kind == Reply::Kind::Error)
            note(SKS_MSG_IN("skinscreen", "The controller refused %1: error:%2 — %3").with(m_settingWriting, r.code, r.text));
        else
            note(SKS_MSG_IN("skinscreen", "Written: %1").with(m_settingWriting));
        m_settingWriting.clear();
        if (m_stop == Stop::None) {
            if (!m_settingWrites.empty()) {
                m_settingWriting = m_settingWrites.front();
                m_settingWrites.erase(m_settingWrites.begin());
                ++m_manualInFlight;
                writeLine(m_settingWriting);
            } else {
                readSettings(); // the table shows what the controller holds now
            }
        } else {
            m_settingWrites.clear();
        }
    } else if (r.kind == Reply::Kind::Error) {
        note(SKS_MSG_IN("skinscreen", "error:%1 — %2").with(r.code, r.text));
    }
    if (m_stop != Stop::None) stopSequenceStep(&r);
    return true;
}

void Session::handleRunnerReply(const Reply& r) {
    if (!m_runner) return;
    const auto before = m_runner->phase();
    m_runner->onReply(r);
    const auto after = m_runner->phase();
    if (after == before) return;
    if (after == JobRunner::Phase::Faulted && m_stop == Stop::None) {
        faultJob(m_runner->faultMessage(), false);
    } else if (after == JobRunner::Phase::WaitingForInk && m_autoInks) {
        m_runner->continueWithInk(); // a frame or an air run: nothing to apply
    } else if (after == JobRunner::Phase::WaitingForInk) {
        const JobInk& ink = m_job->inks[std::size_t(m_runner->ink())];
        emitEvent(event::WaitingForInk{m_runner->ink(), ink.name, Message(ink.operatorMessage)});
    } else if (after == JobRunner::Phase::Finished) {
        const std::size_t total = m_runner->linesOverall();
        emitEvent(event::Progress{double(total), total, now() - m_jobStart, 0.0, m_runner->ink()}); // 100 %: the last line ran
        log("#", "job finished");
        spendCheckpoints();
        emitEvent(event::JobFinished{});
    }
}

// A status report: the state, the work offset and position, GRBL's overrides, the active pins,
// and how often the controller reports (said once when far slower than asked).
void Session::onStatus(const StatusReport& report) {
    if (report.state != m_state) {
        m_state = report.state;
        emitEvent(event::StateChanged{toString(m_state) + (report.subState >= 0 ? ":" + std::to_string(report.subState) : std::string())});
    }
    const StatusReport s = m_tracker.complete(report, now() - m_start);
    if (s.wco && s.wco != m_wco) {
        m_wco = s.wco;
        emitEvent(event::WorkOffset{*s.wco});
    }
    if (s.wpos) {
        m_lastWpos = s.wpos;
        emitEvent(event::Position{*s.wpos});
    }
    if (s.overrides && *s.overrides != m_overrides) {
        m_overrides = *s.overrides;
        emitEvent(event::Overrides{m_overrides[0], m_overrides[1], m_overrides[2]});
    }
    if (s.pins != m_pins) { // GRBL omits Pn: when no pin is active: absent means released
        m_pins = s.pins;
        emitEvent(event::Pins{pinsText(m_pins)});
    }
    if (const auto interval = m_tracker.reportIntervalS();
        interval && !m_intervalSaid && *interval > 2.5 * m_options.statusIntervalS) {
        m_intervalSaid = true;
        note(SKS_MSG_IN("skinscreen", "The controller reports its status every %1 s, not every %2 s as asked; positions and "
                                      "stall detection allow for it.")
                 .with(Message::number(*interval, 2), Message::number(m_options.statusIntervalS, 2)));
    }
}

// ---- runs ----------------------------------------------------------------------------------

bool Session::admitJob(const TattooJob& job) {
    if (Status s = checkJobWithin(job, m_allowed); !s) {
        refuse(SKS_MSG_IN("skinscreen", "The job was not started: %1").with(s.error()));
        return false;
    }
    const ControllerCheck c = checkJobAgainstController(job, m_settings, m_wco);
    if (!c.ok()) {
        // The refusals joined with "; " (each translated on its own).
        Message why = c.refusals.front();
        for (std::size_t i = 1; i < c.refusals.size(); ++i) why = SKS_MSG_IN("skinscreen", "%1; %2").with(why, c.refusals[i]);
        refuse(SKS_MSG_IN("skinscreen", "The job was not started: %1").with(why));
        return false;
    }
    for (const Message& w : c.warnings) note(SKS_MSG_IN("skinscreen", "Note: %1").with(w));
    return true;
}

bool Session::readyToStart(std::function<void()> retry) {
    if (m_link != Link::Ready) {
        refuse(SKS_MSG_IN("skinscreen", "Connect to the machine first."));
        return false;
    }
    if (jobActive()) {
        refuse(SKS_MSG_IN("skinscreen", "A job is already running."));
        return false;
    }
    if (m_state == MachineState::Unknown || m_state == MachineState::Disconnected) {
        // Just connected: start once the first status report says what the machine is doing.
        m_pendingStart = std::move(retry);
        writeRealtime(rt::kStatus, false);
        return false;
    }
    return true;
}

void Session::openLog(const std::string& jobPath) {
    if (jobPath.empty()) {
        emitEvent(event::OpenLog{});
        return;
    }
    const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm tm{};
    localtime_r(&t, &tm);
    char when[32];
    std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%S", &tm);
    emitEvent(event::OpenLog{jobPath + ".log", stamp() + " # job " + std::filesystem::path(jobPath).filename().string() + " started " + when});
}

void Session::prepareClock() {
    // Issue 32: the time left on this controller's rates ($110-$112, $120-$122, $11, read at
    // connect), each ink from where the one before leaves the needle, the first from where the
    // machine stands now (the travel to the start included).
    m_lineTimes.clear();
    const HeightMap* hm = m_job->heightMap ? &*m_job->heightMap : nullptr;
    const MachineProfile onController = profileOnController(m_job->profile, m_settings);
    std::optional<std::array<double, 3>> at = m_lastWpos;
    for (const JobInk& ink : m_job->inks) {
        std::vector<LineTime> t;
        estimateMachineTime(ink.gcode, onController, hm, inkCartridgeOffset(*m_job, ink), m_planner, &t, at ? &*at : nullptr);
        m_lineTimes.push_back(std::move(t));
        if (auto end = programEndPosition(ink.gcode)) at = end;
    }
}

MachineTime Session::left() const {
    MachineTime t;
    if (!m_runner || m_lineTimes.size() != m_job->inks.size()) return t;
    const int ink = m_runner->ink();
    for (std::size_t k = std::size_t(std::max(0, ink)); k < m_lineTimes.size(); ++k)
        t += remainingTimeAlong(m_lineTimes[k], int(k) == ink ? m_runner->linesAlongPath() : 0.0, m_overrides[0], m_overrides[1]);
    return t;
}

void Session::startJob(std::shared_ptr<const TattooJob> job, std::string jobPath) { startRun(std::move(job), std::move(jobPath), false); }

void Session::frame(std::shared_ptr<const TattooJob> job, FrameShape shape) {
    auto f = frameJob(*job, shape);
    if (!f) {
        refuse(SKS_MSG_IN("skinscreen", "No frame: %1").with(f.error()));
        return;
    }
    startRun(std::make_shared<const TattooJob>(std::move(*f)), {}, true);
}

void Session::airRun(std::shared_ptr<const TattooJob> job) {
    auto a = airRunJob(*job);
    if (!a) {
        refuse(SKS_MSG_IN("skinscreen", "No air run: %1").with(a.error()));
        return;
    }
    startRun(std::make_shared<const TattooJob>(std::move(*a)), {}, true);
}

void Session::startRun(std::shared_ptr<const TattooJob> job, std::string jobPath, bool autoInks) {
    if (!readyToStart([this, job, jobPath, autoInks] { startRun(job, jobPath, autoInks); })) return;
    if (m_state != MachineState::Idle) {
        refuse(SKS_MSG_IN("skinscreen", "The machine is %1; it must be Idle to start (unlock or home it).").with(toString(m_state)));
        return;
    }
    if (!admitJob(*job)) return;
    m_job = std::move(job);
    m_checkpointPaths.clear();
    if (!autoInks && !jobPath.empty()) m_checkpointPaths.push_back(checkpointPathFor(jobPath));
    openLog(jobPath);
    m_runner = std::make_unique<JobRunner>(*m_job, m_rxBuffer, m_planner);
    // A checkpoint left from an earlier stop is spent by a new start: resuming it later would
    // tattoo again what this run tattoos.
    if (Message why; !writeCheckpoints(m_runner->checkpoint().marked(Checkpoint::Status::Running, utcNow()), &why)) {
        m_runner.reset();
        refuse(SKS_MSG_IN("skinscreen", "The job was not started: the checkpoint beside it cannot be written (%1).").with(why));
        return;
    }
    m_autoInks = autoInks;
    m_check.reset();
    prepareClock();
    m_jobStart = now();
    if (autoInks) {
        log("#", m_job->strategy + ": " + std::to_string(m_runner->linesOverall()) + " lines, gun off");
        m_runner->continueWithInk();
        pumpJob();
        return;
    }
    const JobInk& ink = m_job->inks.front();
    emitEvent(event::WaitingForInk{0, ink.name, Message(ink.operatorMessage)});
}

void Session::resumeJob(std::shared_ptr<const TattooJob> job, std::string jobPath, const Checkpoint& cp, std::string checkpointPath) {
    if (m_link != Link::Ready || jobActive()) {
        refuse(SKS_MSG_IN("skinscreen", "Connect to an idle machine to resume."));
        return;
    }
    const std::string besideJob = jobPath.empty() ? std::string() : checkpointPathFor(jobPath);
    if (const auto why = resumeRefusal(*job, cp, m_controllerId)) {
        refuse(SKS_MSG_IN("skinscreen", "Not resumed: %1. Nothing was sent.").with(*why));
        return;
    }
    // The files say more than the copy given: a finished or used one spends it.
    if (const auto why = spentCheckpointRefusal(*job, {besideJob, checkpointPath})) {
        refuse(SKS_MSG_IN("skinscreen", "Not resumed: %1. Nothing was sent.").with(*why));
        return;
    }
    if (!admitJob(*job)) return;
    m_job = std::move(job);
    m_checkpointPaths.clear();
    for (const std::string& p : {besideJob, checkpointPath})
        if (!p.empty() && std::none_of(m_checkpointPaths.begin(), m_checkpointPaths.end(),
                                       [&](const std::string& q) { return absolutePath(q) == absolutePath(p); }))
            m_checkpointPaths.push_back(p);
    // Used from now on: if this run dies without a clean stop, no later resume starts from here.
    if (Message why; !writeCheckpoints(cp.marked(Checkpoint::Status::Running, utcNow()), &why)) {
        refuse(SKS_MSG_IN("skinscreen", "Not resumed: the checkpoint cannot be marked as used (%1). Nothing was sent.").with(why));
        return;
    }
    openLog(jobPath);
    const ResumePlan plan = resumePlan(*m_job, cp);
    log("#", "resuming ink " + std::to_string(plan.ink) + " at line " + std::to_string(plan.fromLine) + " (possible gap " +
                 fixed(plan.possibleGapMm, 3) + " mm)");
    m_runner = std::make_unique<JobRunner>(*m_job, plan, m_rxBuffer, m_planner);
    m_autoInks = false;
    m_check.reset();
    prepareClock();
    m_jobStart = now();
    // Nothing moves before the operator has re-applied the ink and confirmed (continueWithInk).
    const JobInk& ink = m_job->inks[std::size_t(plan.ink)];
    emitEvent(event::WaitingForInk{plan.ink, ink.name,
                                   SKS_MSG_IN("skinscreen", "Resuming %1 at line %2 of %3. Re-apply the ink if the gun was "
                                                            "cleaned or changed. %4")
                                       .with(ink.name, plan.fromLine + 1, ink.gcode.size(), ink.operatorMessage)});
}

void Session::continueWithInk() {
    if (!m_runner || m_runner->phase() != JobRunner::Phase::WaitingForInk) return;
    m_runner->continueWithInk();
    pumpJob();
}

void Session::pumpJob() {
    if (m_check && m_check->active()) {
        pumpCheck();
        return;
    }
    if (!m_runner || m_link != Link::Ready || m_stop != Stop::None) return;
    for (const std::string& l : m_runner->pump()) writeLine(l);
}

void Session::pumpCheck() {
    if (!m_check || m_link != Link::Ready) return;
    for (const std::string& l : m_check->pump()) writeLine(l);
}

void Session::dryRun(std::shared_ptr<const TattooJob> job) {
    if (!readyToStart([this, job] { dryRun(job); })) return;
    if (m_state != MachineState::Idle) {
        refuse(SKS_MSG_IN("skinscreen", "The machine is %1; it must be Idle for a dry run (unlock or home it).").with(toString(m_state)));
        return;
    }
    // The job is checked here as for a real run: a dry run of a job that may not run is pointless.
    if (!admitJob(*job)) return;
    m_checkJob = std::move(job);
    m_check = std::make_unique<CheckRunner>(*m_checkJob, m_rxBuffer);
    m_jobStart = now();
    log("#", "dry run in check mode ($C): " + std::to_string(m_check->linesTotal()) + " lines");
    pumpCheck();
}

void Session::failDryRun(const Message& why) {
    if (!m_check || !m_check->active()) return;
    m_check->fault(why);
    finishDryRun();
}

void Session::finishDryRun() {
    event::DryRunFinished d;
    for (const CheckRunner::Refusal& f : m_check->refusals())
        d.refusals.push_back(SKS_MSG_IN("skinscreen", "ink %1, line %2 '%3': error:%4 — %5")
                                 .with(f.ink + 1, f.line + 1, f.text, f.code, errorText(f.code)));
    d.ok = m_check->phase() == CheckRunner::Phase::Finished;
    d.checked = m_check->linesChecked();
    d.reason = m_check->faultMessage();
    log("#", std::string("dry run ") + (d.ok ? "finished" : "failed") + ": " + std::to_string(d.checked) + " of " +
                 std::to_string(m_check->linesTotal()) + " lines checked, " + std::to_string(d.refusals.size()) + " refused " +
                 d.reason.english());
    emitEvent(std::move(d));
}

// ---- overrides and manual commands ---------------------------------------------------------

void Session::overrideFeed(int step) {
    writeRealtime(step == 0 ? rt::kFeedOverrideReset : step >= 10 ? rt::kFeedOverridePlus10
                : step <= -10 ? rt::kFeedOverrideMinus10 : step > 0 ? rt::kFeedOverridePlus1 : rt::kFeedOverrideMinus1);
}

void Session::overrideGun(int step) {
    writeRealtime(step == 0 ? rt::kSpindleOverrideReset : step >= 10 ? rt::kSpindleOverridePlus10
                : step <= -10 ? rt::kSpindleOverrideMinus10 : step > 0 ? rt::kSpindleOverridePlus1 : rt::kSpindleOverrideMinus1);
}

void Session::overrideRapid(int percent) {
    writeRealtime(percent <= 25 ? rt::kRapidOverrideLow : percent <= 50 ? rt::kRapidOverrideMedium : rt::kRapidOverrideReset);
}

void Session::feedHold() { writeRealtime(rt::kFeedHold); }
void Session::cycleStart() { writeRealtime(rt::kCycleStart); }
void Session::jogCancel() { writeRealtime(rt::kJogCancel); }

void Session::jog(double dx, double dy, double dz, double feed) {
    if (jobActive() || m_link != Link::Ready) return;
    ++m_manualInFlight;
    writeLine(jogLine(dx, dy, dz, feed));
}

void Session::sendLine(const std::string& line) {
    if (jobActive() || m_link != Link::Ready) {
        note(SKS_MSG_IN("skinscreen", "Not now: a job is running or the machine is not connected."));
        return;
    }
    const auto b = line.find_first_not_of(" \t\r\n"), e = line.find_last_not_of(" \t\r\n");
    if (b != std::string::npos && line.substr(b, e - b + 1) == "$$") {
        readSettings(); // the settings view follows what the operator read
        return;
    }
    ++m_manualInFlight;
    writeLine(line);
}

void Session::readSettings() {
    if (jobActive() || m_link != Link::Ready) {
        note(SKS_MSG_IN("skinscreen", "Not now: a job is running or the machine is not connected."));
        return;
    }
    m_settings.clear();
    m_readingSettings = true;
    ++m_manualInFlight;
    writeLine("$$");
}

void Session::writeSettings(const std::vector<std::string>& lines) {
    if (jobActive() || m_link != Link::Ready || !m_settingWriting.empty()) {
        note(SKS_MSG_IN("skinscreen", "Not now: a job is running, settings are being written, or the machine is not connected."));
        return;
    }
    static const std::regex setting(R"(^\$\d{1,3}=-?\d+(\.\d+)?$)");
    for (const std::string& l : lines)
        if (!std::regex_match(l, setting)) {
            note(SKS_MSG_IN("skinscreen", "Not a setting: '%1' (expected $N=value)").with(l));
            return;
        }
    if (lines.empty()) return;
    m_settingWrites.assign(lines.begin() + 1, lines.end());
    m_settingWriting = lines.front();
    ++m_manualInFlight;
    writeLine(m_settingWriting);
}

// ---- stopping ------------------------------------------------------------------------------

void Session::stop() {
    if (m_check && m_check->active()) {
        // A dry run moves nothing: a soft reset ends check mode at once.
        m_check->fault(SKS_MSG_IN("skinscreen", "stopped by the operator"));
        writeRealtime(rt::kSoftReset);
        finishDryRun();
        return;
    }
    if (jobActive()) {
        m_runner->fault(SKS_MSG_IN("skinscreen", "stopped by the operator")); // the checkpoint's words
        faultJob(SKS_MSG_IN("skinscreen", "Stopped by the operator."), false);
    } else if (m_link != Link::Closed) {
        m_stopReason = Message();
        beginStopSequence();
    }
}

void Session::emergencyStop() {
    // Reset at once: GRBL stops the motors and the spindle output immediately.
    writeRealtime(rt::kSoftReset);
    const Message why = SKS_MSG_IN("skinscreen", "Emergency stop.");
    failDryRun(why);
    if (runnerActive()) m_runner->fault(SKS_MSG_IN("skinscreen", "emergency stop"));
    m_stopReason = why;
    m_stop = Stop::Resetting;
    m_stopStart = now();
}

void Session::faultJob(const Message& reason, bool mayHaveContinued) {
    if (m_runner) m_runner->fault(reason, mayHaveContinued);
    m_stopReason = reason;
    log("#", "fault: " + reason.english());
    if (m_link == Link::Ready) beginStopSequence();
    else finishStop();
}

void Session::beginStopSequence() {
    writeRealtime(rt::kFeedHold);
    writeRealtime(rt::kStatus, false);
    m_stop = Stop::Holding;
    m_stopStart = now();
}

void Session::stopSequenceStep(const Reply* r) {
    const double waited = now() - m_stopStart;
    switch (m_stop) {
    case Stop::None: return;
    case Stop::Holding: {
        const bool stopped = r && r->kind == Reply::Kind::Status &&
                             ((r->status.state == MachineState::Hold && r->status.subState == 0) ||
                              r->status.state == MachineState::Idle || r->status.state == MachineState::Alarm);
        if (stopped || waited > 2.0) {
            writeRealtime(rt::kSoftReset); // the planner is dropped; the needle stays where it is
            m_stop = Stop::Resetting;
            m_stopStart = now();
        }
        return;
    }
    case Stop::Resetting:
        if ((r && r->kind == Reply::Kind::Welcome) || waited > 2.5) {
            // Ask where the needle is before anything moves again (the checkpoint takes it).
            writeRealtime(rt::kStatus, false);
            m_stop = Stop::Locating;
            m_stopStart = now();
        }
        return;
    case Stop::Locating:
        if ((r && r->kind == Reply::Kind::Status) || waited > 1.0) {
            const double safeZ = m_job ? (m_job->heightMap ? m_job->heightMap->maxZ() : 0.0) + m_job->profile.safeHeightMm
                                       : MachineProfile{}.safeHeightMm;
            m_manualInFlight += 3;
            for (const std::string& l : {std::string("$X"), std::string("G21 G90"), raiseLine(safeZ)}) writeLine(l);
            m_stop = Stop::Raising;
            m_stopStart = now();
        }
        return;
    case Stop::Raising:
        if (m_manualInFlight <= 0 || waited > 3.0) {
            m_manualInFlight = 0;
            finishStop();
        }
        return;
    }
}

void Session::finishStop() {
    m_stop = Stop::None;
    // A stop after the job ended (Esc, Stop, a lost port) stopped no job: its checkpoint, spent
    // or written already, must not be rewritten as one to resume.
    if (!m_runner || !m_job || m_runner->phase() == JobRunner::Phase::Finished || m_checkpointPaths.empty()) {
        emitEvent(event::JobStopped{m_stopReason, {}, 0});
        return;
    }
    const Checkpoint cp = m_runner->checkpoint();
    std::string path;
    if (Message why; writeCheckpoints(cp, &why)) path = m_checkpointPaths.front();
    else note(SKS_MSG_IN("skinscreen", "Cannot save the checkpoint: %1").with(why));
    m_checkpointPaths.clear(); // written once: a second stop stops no job
    const double gap = resumePlan(*m_job, cp).possibleGapMm;
    log("#", "stopped at ink " + std::to_string(cp.ink) + ", line " + std::to_string(cp.executed) + " executed, " +
                 std::to_string(cp.acknowledged) + " acknowledged; checkpoint " + path);
    emitEvent(event::SyncLog{}); // the log is on the disk with its checkpoint
    emitEvent(event::JobStopped{m_stopReason, path, gap});
}

bool Session::writeCheckpoints(Checkpoint cp, Message* error) {
    if (cp.controller.empty()) cp.controller = m_controllerId;
    const std::string text = cp.toJson();
    bool ok = true;
    for (const std::string& path : m_checkpointPaths)
        if (Status s = writeFileAtomically(path, text); !s) {
            if (error) *error = Message(s.error());
            ok = false;
        }
    return ok;
}

void Session::spendCheckpoints() {
    if (m_checkpointPaths.empty() || !m_runner) return;
    if (Message why; !writeCheckpoints(m_runner->checkpoint().marked(Checkpoint::Status::Finished, utcNow()), &why)) {
        // It must not stay resumable: remove what cannot be rewritten.
        for (const std::string& path : m_checkpointPaths) {
            std::error_code ec;
            if (std::filesystem::exists(path, ec) && !std::filesystem::remove(path, ec))
                note(SKS_MSG_IN("skinscreen", "The job finished, but its checkpoint %1 cannot be marked as spent (%2): delete "
                                              "it, so that nobody resumes the finished job.").with(path, why));
        }
    }
    std::string joined;
    for (const std::string& p : m_checkpointPaths) joined += (joined.empty() ? "" : ", ") + p;
    log("#", "checkpoint spent: " + joined);
    m_checkpointPaths.clear();
}

} // namespace skinscreen::grbl
