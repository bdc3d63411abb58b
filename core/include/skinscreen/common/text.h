#pragma once
// Small ASCII text helpers shared by the parsers of names and options.

#include <cctype>
#include <string>
#include <string_view>

namespace skinscreen::detail {

inline std::string asciiLower(std::string_view s) {
    std::string r(s);
    for (char& c : r)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return r;
}

} // namespace skinscreen::detail
