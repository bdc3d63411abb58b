#pragma once
// The built-in library: the reference device and the substrates (white silicone, CIE skins,
// Monk Skin Tone scale), compiled in from resources/ (see resources/devices/PROVENANCE.md).

#include <skinscreen/common/result.h>
#include <skinscreen/km/device.h>

#include <string>
#include <vector>

namespace skinscreen {

/// The reference CMYK device shipped until a user calibrates their own machine. It is a
/// physically plausible stand-in, not a measurement (no measured data of the paper is public).
const Device& referenceDevice();

/// Substrates in library order: white-silicone, cie-tcs13, cie-tcs15, monk-01 … monk-10.
const std::vector<Substrate>& substrateLibrary();
/// The library substrate with this id, or nullptr.
const Substrate* findSubstrate(const std::string& id);
/// The studio's default skin for a new design.
inline constexpr const char* kDefaultSubstrateId = "monk-03";

/// A library id, or else a path to a substrate JSON file. The error lists the known ids.
Result<Substrate> resolveSubstrate(const std::string& idOrPath);
/// A device JSON file, or the reference device for an empty path.
Result<Device> resolveDevice(const std::string& pathOrEmpty);

/// Builds the reference device and substrate library from first principles (parametric ink
/// spectra tuned to the paper's figures, CIE skin reflectances, Monk shades upsampled with
/// Jakob–Hanika). Deterministic; `skinscreen make-library DIR` writes its output, which is what
/// resources/ ships.
struct ReferenceLibrary {
    Device device;
    std::vector<Substrate> substrates;
};
ReferenceLibrary buildReferenceLibrary();

/// The Monk Skin Tone scale in sRGB (method §10), monk-01 (lightest) … monk-10.
const std::vector<std::string>& monkSkinToneHex();

} // namespace skinscreen
