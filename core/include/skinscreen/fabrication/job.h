#pragma once
// A tattoo job: everything needed to run, resume and audit it (the machine profile, the design's
// hash and placement, the surface assumption, and per ink its G-code, estimated time, path length
// and resume points). Saved as versioned JSON (docs/file-formats.md); plain G-code for other
// senders (Universal Gcode Sender, cncjs, Candle) is exported from it.

#include <skinscreen/fabrication/gcode.h>
#include <skinscreen/fabrication/timeestimate.h>

#include <string>
#include <vector>

namespace skinscreen {

inline constexpr int kJobFormatVersion = 1;

struct JobInk {
    std::string id, name;
    std::string operatorMessage;
    std::vector<std::string> gcode;
    std::vector<std::size_t> resumePoints;
    double estimatedSeconds = 0, tattooLengthMm = 0, travelLengthMm = 0;
    /// estimatedSeconds by what the machine does (GRBL's planner, estimateMachineTime).
    MachineTime time;
    std::size_t pixels = 0;
    int rows = 0;
};

/// A functional trace in the job (its ink is one of the job's inks): what was asked and what it
/// is expected to measure, for the operator before tattooing.
struct JobTrace {
    std::string inkId;
    double liftoffMm = 0, widthMm = 0, lengthMm = 0, squares = 0;
    double sheetResistanceOhmPerSquare = 0, resistanceOhm = 0, clearanceMm = 0;
};

struct TattooJob {
    MachineProfile profile;
    std::string deviceName, substrateId, strategy;
    std::string designSource, designSha1;
    int columns = 0, rows = 0;
    Placement placement;
    double heightMm = 0;
    std::string surface;                ///< "flat" or "height-map"
    std::string surfaceNote;            ///< e.g. "assumes a flat surface at Z = 0"
    std::optional<HeightMap> heightMap;
    std::vector<JobInk> inks;
    std::optional<JobTrace> trace;

    double estimatedSeconds() const;
    MachineTime machineTime() const;
    std::size_t gcodeBytes() const;
    std::size_t inkedPixels() const;
};

/// The cartridge offset an ink of a job runs with: none for a frame (its outline is traced at
/// the safe height). Every reader of a job's clock (estimate, worker, toolpath) takes it here.
inline double inkCartridgeOffset(const TattooJob& job, const JobInk& ink) {
    return job.strategy == "frame" ? 0.0 : job.profile.cartridgeOffset(ink.id);
}

/// Where a program leaves the needle (work coordinates), if its moves say.
std::optional<std::array<double, 3>> programEndPosition(const std::vector<std::string>& gcode);

/// The job's machine time on `profile` (GRBL's planner; the controller's rates through
/// grbl::profileOnController): each ink from where the ink before it left the needle (the
/// travel between inks included), the first from its own first known position. The operator's
/// pauses are not in it.
MachineTime estimateJobTime(const TattooJob& job, const MachineProfile& profile);
/// The moves from `position` (work coordinates: where the machine stands) to where the first ink
/// starts: to the safe height, then across to the first row, each from rest to rest as GRBL
/// runs them (an operator pause and the gun's spin-up stand on either side).
/// estimateJobTime(job, p) + travelToStart(job, p, position) is the job's time from `position`.
MachineTime travelToStart(const TattooJob& job, const MachineProfile& profile, const std::array<double, 3>& position);

struct JobOptions {
    std::vector<int> inkOrder;          ///< empty: as in the maps
    const HeightMap* heightMap = nullptr;
    std::string designSource, designSha1, deviceName, substrateId, strategy;
};

/// Plans, writes and checks (checkProgram, every ink) the job for liftoff maps at a placement.
Result<TattooJob> buildJob(const LiftoffMaps& maps, const MachineProfile& profile, const Placement& placement,
                           const JobOptions& options, const std::atomic<bool>* cancel = nullptr);

/// SHA-1 of a design's pixels (OpenImageIO's pixel hash), to tie a job to its design.
std::string designHash(const Image& design);

/// A machine profile on its own (`{"format": "skinscreen.machine", "version": 1, …}`), the same
/// fields as a job's "profile".
std::string machineProfileToJson(const MachineProfile& profile);
Result<MachineProfile> parseMachineProfileJson(std::string_view text, std::string_view source);
/// A machine profile file (at most 1 MB), the error naming the file.
Result<MachineProfile> loadMachineProfileFile(const std::string& path);

std::string jobToJson(const TattooJob& job);
Result<TattooJob> parseJobJson(std::string_view text, std::string_view source);
Status saveJobFile(const std::string& path, const TattooJob& job);
Result<TattooJob> loadJobFile(const std::string& path);

/// A job file carries its own machine profile, and a file can be edited: this checks the job
/// against the machine profile in use, so that the job's profile can never widen what `allowed`
/// permits. Its bed, liftoff limits, Z travel, feeds and safe height must lie within `allowed`'s,
/// and every ink's G-code passes checkProgram with `allowed`'s limits.
Status checkJobWithin(const TattooJob& job, const MachineProfile& allowed);

/// Where a job's G-code goes, in work coordinates (mm): the box of every position it commands.
struct JobExtent {
    double min[3] = {0, 0, 0}, max[3] = {0, 0, 0};
    bool empty = true;
};
JobExtent jobExtent(const TattooJob& job);

/// What a job tattoos, read back from its G-code (through the one G-code interpreter): per ink,
/// the liftoff at the centre of every machine pixel the needle tattoos with the gun on and the
/// tip within the liftoff limits above the surface (less the cartridge offset), NaN elsewhere.
/// For a job of this studio this is its liftoff maps quantised as written (to the µm, rounded up);
/// a tattooing move that does not follow a machine row is an error (the job was not planned
/// here, or was edited).
Result<LiftoffMaps> liftoffMapsFromJob(const TattooJob& job, const std::atomic<bool>* cancel = nullptr);

/// All inks as one program with the operator pauses between them, for other senders.
std::string plainGcode(const TattooJob& job);

} // namespace skinscreen
