#pragma once
// OpenColorIO pieces the built-in config (ocio.cpp) and the exported one (lut/ocioexport.cpp)
// share: the sRGB curve, matrices, and the sRGB and Linear Rec.709 colour spaces. Private to the
// core: OpenColorIO's types stay out of its public headers.

#include <skinscreen/colormanagement/ocio.h>

#include <OpenColorIO/OpenColorIO.h>

#include <array>
#include <exception>
#include <string>

namespace skinscreen::ociosupport {

namespace OCIO = OCIO_NAMESPACE;

OCIO::MatrixTransformRcPtr matrixTransform(const std::array<double, 9>& m);
/// The sRGB curve as OCIO writes it: encoded → linear in the forward direction.
OCIO::ExponentWithLinearTransformRcPtr srgbCurve();
OCIO::ColorSpaceRcPtr colourSpace(const char* name, const char* family, const char* description);
/// The spaces both the built-in and the exported config have: sRGB and Linear Rec.709 (the reference).
/// `aliases`: give them their aliases and encodings (OCIO 2.1); the exported config leaves them
/// out so that OCIO 2.0 readers (Krita 5.0, Blender 2.93) read it too.
void addSrgbAndLinear(OCIO::Config& config, bool aliases);

} // namespace skinscreen::ociosupport
