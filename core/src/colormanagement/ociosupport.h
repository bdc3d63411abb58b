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
void addSrgbAndLinear(OCIO::Config& config);

} // namespace skinscreen::ociosupport
