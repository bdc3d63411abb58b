// Fuzz target: every JSON file the studio reads (device, substrate, machine profile, tattoo job,
// project, checkpoint), through the encoding normalisation. The first byte picks the reader, so
// one corpus of real files exercises all of them; a job that parses is also read back into its
// liftoff maps, and checked against its own profile, as the studio does before a tattoo.
#include <skinscreen/fabrication/job.h>
#include <skinscreen/io/files.h>
#include <skinscreen/io/materialio.h>
#include <skinscreen/machine/jobrunner.h>
#include <skinscreen/project/project.h>

#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1)
        return 0;
    auto text = skinscreen::toUtf8Text(std::string(reinterpret_cast<const char*>(data) + 1, size - 1), "fuzz");
    if (!text)
        return 0;
    using namespace skinscreen;
    using grbl::Checkpoint;
    switch (data[0] % 6) {
    case 0: (void)parseDeviceJson(*text, "fuzz"); break;
    case 1: (void)parseSubstrateJson(*text, "fuzz"); break;
    case 2: (void)parseMachineProfileJson(*text, "fuzz"); break;
    case 3:
        if (auto job = parseJobJson(*text, "fuzz")) {
            (void)checkJobWithin(*job, job->profile);
            (void)liftoffMapsFromJob(*job);
            const Checkpoint cp;
            (void)resumePlan(*job, cp);
        }
        break;
    case 4: (void)parseProjectJson(*text, "fuzz"); break;
    default:
        if (auto cp = Checkpoint::fromJson(*text))
            (void)cp->toJson();
        break;
    }
    return 0;
}
