#pragma once
// A tattoo job: everything needed to run, resume and audit it (the machine profile, the design's
// hash and placement, the surface assumption, and per ink its G-code, estimated time, path length
// and resume points). Saved as versioned JSON (docs/file-formats.md); plain G-code for other
// senders (Universal Gcode Sender, cncjs, Candle) is exported from it.

#include <skinscreen/fabrication/gcode.h>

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
    std::size_t pixels = 0;
    int rows = 0;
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

    double estimatedSeconds() const;
    std::size_t gcodeBytes() const;
    std::size_t inkedPixels() const;
};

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

std::string jobToJson(const TattooJob& job);
Result<TattooJob> parseJobJson(std::string_view text, std::string_view source);
Status saveJobFile(const std::string& path, const TattooJob& job);
Result<TattooJob> loadJobFile(const std::string& path);

/// All inks as one program with the operator pauses between them, for other senders.
std::string plainGcode(const TattooJob& job);

} // namespace skinscreen
