#pragma once
// Bytes as text: the SHA-1 that names an embedded file, and the base64 a project embeds it in.

#include <skinscreen/common/result.h>

#include <string>
#include <string_view>

namespace skinscreen {

/// SHA-1 of bytes, in hex (OpenImageIO's).
std::string sha1Hex(std::string_view bytes);

/// Base64 (RFC 4648, with padding). Decoding refuses anything but the alphabet, padding and
/// line breaks.
std::string base64Encode(std::string_view bytes);
Result<std::string> base64Decode(std::string_view text);

} // namespace skinscreen
