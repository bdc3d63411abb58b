#include <skinscreen/machine/jobrunner.h>

namespace skinscreen::grbl {

CheckRunner::CheckRunner(const TattooJob& job, int rxBufferBytes) : m_job(job), m_streamer(rxBufferBytes) {
    for (const JobInk& ink : job.inks) m_total += ink.gcode.size();
}

std::vector<std::string> CheckRunner::pump() {
    std::vector<std::string> out;
    switch (m_phase) {
    case Phase::Entering:
    case Phase::Leaving:
        // $C alone: it is a system command, sent once the controller has answered everything.
        if (!m_commandSent && m_streamer.idle()) {
            m_commandSent = true;
            out.push_back("$C");
        }
        break;
    case Phase::Streaming:
        while (auto l = m_streamer.next()) out.push_back(std::move(l->first));
        break;
    default: break;
    }
    return out;
}

void CheckRunner::fault(const Message& reason) {
    if (!active()) return;
    m_phase = Phase::Faulted;
    m_reason = reason.english();
    m_reasonMessage = reason;
}

void CheckRunner::onReply(const Reply& r) {
    if (!active()) return;
    switch (r.kind) {
    case Reply::Kind::Alarm: fault(SKS_MSG_IN("skinscreen", "ALARM:%1 during the dry run: %2").with(r.code, alarmText(r.code))); return;
    case Reply::Kind::Welcome:
        if (m_phase == Phase::Leaving && m_leaveAcked) m_phase = Phase::Finished; // GRBL resets on leaving check mode
        else fault(SKS_MSG_IN("skinscreen", "the controller reset during the dry run"));
        return;
    case Reply::Kind::Ok:
    case Reply::Kind::Error: break;
    default: return; // [MSG:Enabled], [MSG:Disabled], status reports
    }
    if (m_phase == Phase::Entering) {
        if (r.kind == Reply::Kind::Error) {
            fault(SKS_MSG_IN("skinscreen", "the controller did not enter check mode ($C): error:%1 %2 (it must be Idle)").with(r.code, errorText(r.code)));
            return;
        }
        m_phase = Phase::Streaming;
        m_commandSent = false;
        for (std::size_t k = 0; k < m_job.inks.size(); ++k)
            for (std::size_t n = 0; n < m_job.inks[k].gcode.size(); ++n)
                m_streamer.enqueue(m_job.inks[k].gcode[n], long(k) << 32 | long(n));
        if (m_streamer.idle()) m_phase = Phase::Leaving;
        return;
    }
    if (m_phase == Phase::Leaving) {
        m_leaveAcked = true;
        return;
    }
    const auto id = m_streamer.acknowledge();
    if (!id) {
        fault(SKS_MSG_IN("skinscreen", "an unexpected reply during the dry run"));
        return;
    }
    ++m_checked;
    if (r.kind == Reply::Kind::Error) {
        const int ink = int(*id >> 32);
        const std::size_t line = std::size_t(*id & 0xffffffffL);
        m_refusals.push_back({ink, line, r.code, m_job.inks[std::size_t(ink)].gcode[line]});
    }
    if (m_streamer.idle()) m_phase = Phase::Leaving;
}

} // namespace skinscreen::grbl
