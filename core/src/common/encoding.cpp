#include <skinscreen/common/encoding.h>

#include <OpenImageIO/hash.h>
#include <OpenImageIO/strutil.h>

#include <array>
#include <cctype>

namespace skinscreen {

std::string sha1Hex(std::string_view bytes) {
    std::string hex = OIIO::SHA1::digest(bytes.data(), bytes.size());
    for (char& c : hex) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return hex;
}

std::string base64Encode(std::string_view bytes) { return OIIO::Strutil::base64_encode(bytes); }

// Hand-written: OpenImageIO (already linked) encodes base64 but has no decoder, and a project
// must refuse a damaged member instead of decoding garbage.
Result<std::string> base64Decode(std::string_view text) {
    std::array<int, 256> value;
    value.fill(-1);
    const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    for (int i = 0; i < 64; ++i) value[static_cast<unsigned char>(alphabet[i])] = i;
    std::string out;
    out.reserve(text.size() / 4 * 3);
    unsigned buffer = 0;
    int bits = 0, padding = 0;
    std::size_t symbols = 0;
    for (char ch : text) {
        if (ch == '\n' || ch == '\r') continue;
        if (ch == '=') {
            ++padding;
            ++symbols;
            continue;
        }
        const int v = value[static_cast<unsigned char>(ch)];
        if (v < 0 || padding > 0)
            return makeError(ErrorCode::ParseError, SKS_MSG("base64 data holds a character that is not base64"));
        buffer = (buffer << 6) | unsigned(v);
        bits += 6;
        ++symbols;
        if (bits >= 8) {
            bits -= 8;
            out.push_back(static_cast<char>((buffer >> bits) & 0xFF));
        }
    }
    if (symbols % 4 != 0 || padding > 2)
        return makeError(ErrorCode::ParseError, SKS_MSG("base64 data is truncated"));
    return out;
}

} // namespace skinscreen
