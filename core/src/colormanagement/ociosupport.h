#pragma once
// OpenColorIO pieces the built-in config (ocio.cpp) and the exported one (lut/ocioexport.cpp)
// share: the sRGB curve, matrices, and the sRGB and Linear Rec.709 colour spaces. Private to the
// core: OpenColorIO's types stay out of its public headers.

#include <skinscreen/colormanagement/ocio.h>

#include <OpenColorIO/OpenColorIO.h>

#include <array>
#include <exception>
#include <locale>
#include <string>

namespace skinscreen::ociosupport {

namespace OCIO = OCIO_NAMESPACE;

/// OpenColorIO 2.1 reads and writes its YAML with streams of the C++ global locale: under a
/// German one it writes "luma: [0,2126, …]" and cannot read its own file back (test
/// OcioExport.TheConfigAndItsTableAreTheSameOnGermanAndFrenchDesktops). Qt leaves the C++ global
/// locale classic (it sets only the C one, which OCIO does not use), but a plugin may not; for the
/// length of a scope this makes it classic when it is not. std::locale::global is process-wide:
/// a stream another thread makes meanwhile gets the classic locale too, which is what every
/// writer of the studio wants anyway.
class ClassicGlobalLocale {
public:
    ClassicGlobalLocale() {
        if (std::locale() != std::locale::classic()) {
            m_previous = std::locale::global(std::locale::classic());
            m_changed = true;
        }
    }
    ~ClassicGlobalLocale() {
        if (m_changed) std::locale::global(m_previous);
    }
    ClassicGlobalLocale(const ClassicGlobalLocale&) = delete;
    ClassicGlobalLocale& operator=(const ClassicGlobalLocale&) = delete;

private:
    std::locale m_previous;
    bool m_changed = false;
};

OCIO::MatrixTransformRcPtr matrixTransform(const std::array<double, 9>& m);
/// The sRGB curve as OCIO writes it: encoded → linear in the forward direction.
OCIO::ExponentWithLinearTransformRcPtr srgbCurve();
OCIO::ColorSpaceRcPtr colourSpace(const char* name, const char* family, const char* description);
/// The spaces both the built-in and the exported config have: sRGB and Linear Rec.709 (the reference).
/// `aliases`: give them their aliases and encodings (OCIO 2.1); the exported config leaves them
/// out so that OCIO 2.0 readers (Krita 5.0, Blender 2.93) read it too.
void addSrgbAndLinear(OCIO::Config& config, bool aliases);

} // namespace skinscreen::ociosupport
