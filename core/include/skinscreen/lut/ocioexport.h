#pragma once
// The studio's soft-proof as an OpenColorIO config other tools read (Krita's LUT management,
// Blender): colour spaces sRGB (the studio's working space) and Linear Rec.709 (the reference),
// Non-Color for data, a display sRGB with the views "Design" and "Tattoo on <skin>", the latter through
// a look named after the skin that applies the baked tattoo-on-skin table (the .cube of
// writeCubeFile, encoded sRGB in and out) as a FileTransform, tetrahedral as the studio applies it.
// docs/user-guide.md says how Krita and Blender load it.

#include <skinscreen/common/result.h>

#include <string>

namespace skinscreen {

struct SeparationLut;

/// What writeOcioConfig wrote.
struct OcioExport {
    std::string configPath; ///< DIR/config.ocio
    std::string lutPath;    ///< DIR/<look>.cube
    std::string lookName;   ///< the skin's id, made a valid look name ("monk-05")
    std::string viewName;   ///< "Tattoo on monk-05"
};

/// A look name for a skin id: characters OCIO reads as look syntax (',', ':', spaces, a leading
/// '+' or '-') become '_'.
std::string ocioLookName(const std::string& skinId);

/// Writes DIR/config.ocio and DIR/<look>.cube (created if missing; each file atomically),
/// validates the config through OCIO (Config::validate() on what was written, read back), and
/// says what it wrote. `description` goes into the config's description.
Result<OcioExport> writeOcioConfig(const std::string& dir, const SeparationLut& lut, const std::string& skinId,
                                   const std::string& description);

/// Reads a config file and runs OCIO's Config::validate() on it.
Status validateOcioConfig(const std::string& path);

} // namespace skinscreen
