#pragma once
// Device and substrate files: a documented, versioned JSON format (docs/file-formats.md).
//
//   substrate: {"format": "skinscreen.substrate", "version": 1, "id", "name", "provenance",
//               "wavelengths_nm": {"start": 380, "step": 10, "count": 36}, "K": [36], "S": [36]}
//   device:    {"format": "skinscreen.device", "version": 1, "name", "provenance",
//               "wavelengths_nm": {...}, "liftoff_limits_mm": {"min": 0.5, "max": 2.4},
//               "base": {substrate fields}, "inks": [{"id", "name", "K", "S",
//               "liftoff": {"model": "linear-clamped", "intercept", "slope_per_mm",
//                           "max_concentration"}}]}
//
// Loading rejects other grids, negative or non-finite spectra, missing or mistyped fields and
// newer versions, with a message that names the file and the field (e.g. "inks[2].K[5]").

#include <skinscreen/common/result.h>
#include <skinscreen/km/device.h>

#include <string>
#include <string_view>

namespace skinscreen {

inline constexpr int kMaterialFormatVersion = 1;

Result<Substrate> parseSubstrateJson(std::string_view text, std::string_view source);
Result<Device> parseDeviceJson(std::string_view text, std::string_view source);
std::string substrateToJson(const Substrate& substrate);
std::string deviceToJson(const Device& device);

Result<Substrate> loadSubstrateFile(const std::string& path);
Result<Device> loadDeviceFile(const std::string& path);
/// Written atomically (never half a file).
Status saveSubstrateFile(const std::string& path, const Substrate& substrate);
Status saveDeviceFile(const std::string& path, const Device& device);

} // namespace skinscreen
