// Fuzz target: what a GRBL controller (or a noisy cable) sends: the byte stream split into lines,
// each parsed as a reply, status reports completed by the tracker; and, the other way, the
// G-code validator over the same bytes read as a program.
#include <skinscreen/fabrication/fabrication.h>
#include <skinscreen/fabrication/gcode.h>
#include <skinscreen/fabrication/gcodeinterpreter.h>
#include <skinscreen/machine/grbl.h>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace skinscreen;
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    grbl::LineSplitter split;
    grbl::StatusTracker tracker;
    std::vector<std::string> lines;
    // Fed in two pieces, as serial reads split it.
    for (std::string_view part : {bytes.substr(0, size / 2), bytes.substr(size / 2)})
        for (const std::string& line : split.feed(part)) {
            const grbl::Reply r = grbl::parseReply(line);
            if (r.kind == grbl::Reply::Kind::Status)
                (void)tracker.complete(r.status, 1.0);
            lines.push_back(line);
        }
    const MachineProfile profile;
    (void)checkProgram(lines, profile, nullptr, 0.0);
    GcodeInterpreter gi(GcodeInterpreter::grblPowerOn());
    for (const std::string& l : lines)
        (void)gi.execute(l);
    return 0;
}
