#include <skinscreen/lut/ocioexport.h>

#include <skinscreen/io/files.h>
#include <skinscreen/lut/separationlut.h>

#include "../colormanagement/ociosupport.h"

#include <filesystem>
#include <sstream>

namespace OCIO = OCIO_NAMESPACE;

namespace skinscreen {

using namespace ociosupport;

std::string ocioLookName(const std::string& skinId) {
    std::string out;
    for (char ch : skinId)
        out += (ch == ',' || ch == ':' || ch == ' ' || ch == '\t' || ch == '"' || ch == '\'' || ch == '/' || ch == '\\' ||
                static_cast<unsigned char>(ch) < 0x20)
                   ? '_'
                   : ch;
    while (!out.empty() && (out.front() == '+' || out.front() == '-'))
        out.front() = '_';
    return out.empty() ? std::string("skin") : out;
}

Result<OcioExport> writeOcioConfig(const std::string& dir, const SeparationLut& lut, const std::string& skinId,
                                   const std::string& description) {
    namespace fs = std::filesystem;
    if (lut.size < 2 || lut.display.size() != lut.nodeCount() * 3)
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("there is no baked soft-proof table to export yet"));
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir, ec))
        return makeError(ErrorCode::IoError, SKS_MSG("cannot create the folder '%1'", dir));
    OcioExport ex;
    ex.lookName = ocioLookName(skinId);
    ex.viewName = "Tattoo on " + ex.lookName;
    const std::string lutFile = "tattoo-on-" + ex.lookName + ".cube";
    ex.lutPath = (fs::path(dir) / lutFile).string();
    ex.configPath = (fs::path(dir) / "config.ocio").string();
    std::string text;
    const ClassicGlobalLocale classic;
    try {
        auto config = OCIO::Config::Create();
        config->setMajorVersion(2);
        config->setMinorVersion(0);
        config->setDescription(description.c_str());
        config->setSearchPath(".");
        addSrgbAndLinear(*config, false);
        // Blender's non-colour data (normal maps, masks) needs a data space; Krita ignores it.
        // Named as Blender names it, since colour-space aliases need OCIO 2.1.
        auto raw = colourSpace("Non-Color", "Utility", "Data (normal maps, masks): no colour conversion");
        raw->setIsData(true);
        config->addColorSpace(raw);
        config->setRole(OCIO::ROLE_DEFAULT, kOcioSrgb);
        config->setRole(OCIO::ROLE_SCENE_LINEAR, kOcioLinearRec709);
        config->setRole(OCIO::ROLE_REFERENCE, kOcioLinearRec709);
        config->setRole(OCIO::ROLE_DATA, "Non-Color");
        config->setRole(OCIO::ROLE_COLOR_PICKING, kOcioSrgb);
        config->setRole(OCIO::ROLE_TEXTURE_PAINT, kOcioSrgb);
        config->setRole(OCIO::ROLE_MATTE_PAINT, kOcioSrgb);
        config->setRole("default_byte", kOcioSrgb);
        config->setRole("default_float", kOcioLinearRec709);
        config->setRole("default_sequencer", kOcioSrgb);
        auto look = OCIO::Look::Create();
        look->setName(ex.lookName.c_str());
        look->setProcessSpace(kOcioSrgb);
        look->setDescription(("The predicted healed tattoo on " + skinId + " (Skin-Screen Studio soft-proof)").c_str());
        auto file = OCIO::FileTransform::Create();
        file->setSrc(lutFile.c_str());
        file->setInterpolation(OCIO::INTERP_TETRAHEDRAL); // as the studio applies it (sampleLut)
        look->setTransform(file);
        config->addLook(look);
        config->addDisplayView("sRGB", "Design", kOcioSrgb, "");
        config->addDisplayView("sRGB", ex.viewName.c_str(), kOcioSrgb, ex.lookName.c_str());
        config->setActiveDisplays("sRGB");
        config->setActiveViews(("Design, " + ex.viewName).c_str());
        std::ostringstream os;
        config->serialize(os);
        text = os.str();
    } catch (const std::exception& e) {
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("cannot make the OpenColorIO config: %1", std::string(e.what())));
    }
    if (Status s = writeCubeFile(ex.lutPath, lut, description); !s)
        return s.error();
    if (Status s = writeFileAtomically(ex.configPath, text); !s)
        return s.error();
    if (Status s = validateOcioConfig(ex.configPath); !s)
        return s.error();
    return ex;
}

Status validateOcioConfig(const std::string& path) {
    const ClassicGlobalLocale classic;
    try {
        auto config = OCIO::Config::CreateFromFile(path.c_str());
        config->validate();
        // validate() checks the structure; building each view's processor also reads its files.
        for (int d = 0; d < config->getNumDisplays(); ++d) {
            const char* display = config->getDisplay(d);
            for (int v = 0; v < config->getNumViews(display); ++v) {
                auto t = OCIO::DisplayViewTransform::Create();
                t->setSrc(OCIO::ROLE_DEFAULT);
                t->setDisplay(display);
                t->setView(config->getView(display, v));
                config->getProcessor(t)->getDefaultCPUProcessor();
            }
        }
        return {};
    } catch (const std::exception& e) {
        return makeError(ErrorCode::ParseError, SKS_MSG("the OpenColorIO config '%1' does not validate: %2", path, std::string(e.what())));
    }
}

} // namespace skinscreen
