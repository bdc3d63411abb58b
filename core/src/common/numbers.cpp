#include <skinscreen/common/numbers.h>

#include <charconv>
#include <cmath>
#include <system_error>

namespace skinscreen {
namespace {

std::string finish(char* begin, std::to_chars_result r) {
    if (r.ec != std::errc())
        return "nan"; // only when the buffer is too small, which the sizes below rule out
    return std::string(begin, r.ptr);
}

} // namespace

std::string formatFixed(double v, int decimals) {
    // 309 digits before the point for DBL_MAX, the sign, the point and up to 40 decimals.
    char buf[360];
    return finish(buf, std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed,
                                     decimals < 0 ? 0 : (decimals > 40 ? 40 : decimals)));
}

std::string formatShortest(double v) {
    char buf[64];
    return finish(buf, std::to_chars(buf, buf + sizeof buf, v));
}

std::string formatSignificant(double v, int digits) {
    char buf[64];
    return finish(buf, std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general,
                                     digits < 1 ? 1 : (digits > 17 ? 17 : digits)));
}

std::optional<double> parseNumber(std::string_view s) {
    auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
    while (!s.empty() && blank(s.front()))
        s.remove_prefix(1);
    while (!s.empty() && blank(s.back()))
        s.remove_suffix(1);
    if (!s.empty() && s.front() == '+')
        s.remove_prefix(1);
    if (s.empty())
        return std::nullopt;
    double v = 0;
    const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || p != s.data() + s.size())
        return std::nullopt;
    return v;
}

} // namespace skinscreen
