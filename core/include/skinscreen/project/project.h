#pragma once
// A studio project (`*.skinscreen`): everything an artist edits, in one versioned JSON file
// (docs/file-formats.md). The design is embedded (its file's bytes, base64) or linked (its path
// and the SHA-1 of its bytes, checked on open); skin, device, strategy, LUT size, placement on
// the bed and machine profile are stored in full, so that a project opened elsewhere gives the
// same preview and the same job.
//
//   {"format": "skinscreen.project", "version": 1, "generator": "...",
//    "design": {"storage": "embedded"|"linked"|"sample", "file_name", "path", "sha1",
//               "data_base64", "input_colour_space", "ocio_config"},   (the last two optional)
//    "substrate": "monk-05", "user_substrates": [{substrate}], "device": {device},
//    "strategy": "direct", "lut_size": 33,
//    "placement": {"width_mm", "x_mm", "y_mm"}, "profile": {machine profile},
//    "colour_edits": [{"from": "#ffd500", "to": "#30bff7"}],   (optional: the recoloured keys)
//    "coverup": {"old_kind": "image"|"job"|"photo", "file_name", "sha1", "data_base64",
//                "old_substrate", "offset_px": [dx, dy], "scale", "opacity"}}   (optional)

#include <skinscreen/common/encoding.h>
#include <skinscreen/recolour/colouredit.h>
#include <skinscreen/common/result.h>
#include <skinscreen/fabrication/fabrication.h>
#include <skinscreen/gamut/gamutmapper.h>
#include <skinscreen/km/device.h>
#include <skinscreen/tryon/tryon.h>
#include <skinscreen/ageing/ageing.h>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace skinscreen {

inline constexpr int kProjectFormatVersion = 1;
inline constexpr const char* kProjectSuffix = ".skinscreen";
/// Projects larger than this are refused before parsing (a design embeds at most 64 MB).
inline constexpr std::size_t kMaxProjectBytes = std::size_t(160) << 20;

struct ProjectDesign {
    enum class Storage {
        Sample,   ///< the bundled sample design; nothing stored
        Embedded, ///< the file's bytes are in the project
        Linked,   ///< only the path and the hash; the file is read on open
    };
    Storage storage = Storage::Sample;
    std::string fileName; ///< the original file's name, e.g. "fish.svg": its suffix picks the loader
    std::string path;     ///< where it was loaded from (absolute); for Linked the file to read
    std::string sha1;     ///< SHA-1 of the file's bytes (hex), empty for the sample
    std::string bytes;    ///< the file's bytes (Embedded only)
    /// The colour space its pixels are read as, through OpenColorIO (ImageLoadOptions); empty:
    /// automatic (the embedded profile, else sRGB; float data as linear Rec.709).
    std::string inputColourSpace;
    /// The OCIO config that space is in (a path); empty: the built-in config.
    std::string ocioConfig;

    bool operator==(const ProjectDesign&) const = default;
};

/// A cover-up (core/coverup): the old tattoo the design goes over, its file embedded, and how it
/// lies on the design (new pixel (x, y) sees old ((x − dx) / scale, (y − dy) / scale)).
struct ProjectCoverup {
    enum class OldKind { Image, Job, Photo };
    OldKind oldKind = OldKind::Image;
    std::string fileName;       ///< the old file's name, e.g. "old.png" or "old.job.json"
    std::string sha1;           ///< of its bytes
    std::string bytes;          ///< the old file (embedded, so the project travels whole)
    std::string oldSubstrateId; ///< the skin the old tattoo was planned on; empty: the project's
    double dx = 0, dy = 0, scale = 1;
    double opacity = 0.5;       ///< of the old tattoo over the design in the Cover-up panel
    bool operator==(const ProjectCoverup&) const = default;
};
std::string toString(ProjectCoverup::OldKind kind);
std::optional<ProjectCoverup::OldKind> parseCoverupKind(std::string_view text);

/// The try-on (core/tryon): the client's photo, embedded so that the project travels whole, and
/// where the design lies on it.
struct ProjectTryOn {
    std::string fileName; ///< the photo's name, e.g. "forearm.jpg": its suffix picks the loader
    std::string sha1;     ///< of its bytes
    std::string bytes;    ///< the photo file
    TryOnPlacement placement;
    bool asDrawn = false; ///< the design's own colours instead of the prediction
    bool operator==(const ProjectTryOn&) const = default;
};

/// The ageing view (core/ageing): the age shown and the model's settings.
struct ProjectAgeing {
    double years = 10;
    AgeingSettings settings;
    bool operator==(const ProjectAgeing&) const = default;
};

struct Project {
    ProjectDesign design;
    std::string substrateId;                 ///< a library id or one of userSubstrates
    std::vector<Substrate> userSubstrates;   ///< measured, fitted or photo-picked skins
    Device device;
    MappingStrategy strategy = MappingStrategy::Direct;
    int lutSize = 33;                        ///< 33 or 65
    Placement placement;
    MachineProfile profile;
    std::vector<ColourEdit> colourEdits;     ///< in the order they were made
    std::optional<ProjectCoverup> coverup;   ///< the old tattoo this design covers
    std::optional<ProjectTryOn> tryOn;       ///< the client's photo and the design on it
    std::optional<ProjectAgeing> ageing;     ///< the ageing view's age and settings

    /// The chosen substrate: from userSubstrates, else the library; nullptr when neither has it.
    const Substrate* substrate() const;
};

/// A new project for a design file's bytes (embedded), with the defaults of a new studio window.
Project newProject(std::string fileName, std::string path, std::string bytes);

std::string projectToJson(const Project& project);
/// Refuses other formats, newer versions, unknown ids and malformed members with a message
/// that names the file and the member.
Result<Project> parseProjectJson(std::string_view text, std::string_view source);
/// Written atomically (temporary file, then rename): never half a project.
Status saveProjectFile(const std::string& path, const Project& project);
Result<Project> loadProjectFile(const std::string& path);

/// The design file's bytes: embedded ones as stored; linked ones read from `design.path` (or,
/// when that is gone, from beside the project), with `changed` set when their hash is not the
/// one recorded. A missing linked file is an error that says where it was expected.
Result<std::string> projectDesignBytes(const Project& project, const std::string& projectPath,
                                       bool* changed = nullptr);

std::string toString(ProjectDesign::Storage storage);

} // namespace skinscreen
