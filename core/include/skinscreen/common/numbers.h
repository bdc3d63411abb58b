#pragma once
// Numbers in files, G-code and serial lines, written and read with '.' as the decimal mark
// whatever the desktop's locale says.
//
// QCoreApplication calls setlocale(LC_ALL, "") at start-up, so on a German or French desktop
// printf("%.3f"), strtod, std::stod and sscanf("%lf") read and write "0,500". std::to_chars and
// std::from_chars never consult the locale; every machine- or file-facing number goes through
// the functions below (text for people may follow the locale, through Qt).

#include <optional>
#include <string>
#include <string_view>

namespace skinscreen {

/// `v` with exactly `decimals` digits after the point, as printf("%.*f") in the C locale.
/// NaN and infinities are written as "nan", "inf" and "-inf".
std::string formatFixed(double v, int decimals);

/// The shortest text that reads back as exactly `v` (C locale).
std::string formatShortest(double v);

/// `v` rounded to `digits` significant digits, as printf("%.*g") in the C locale.
std::string formatSignificant(double v, int digits);

/// Parses the whole of `s` (surrounding blanks allowed, a leading '+' too) as a number in the C
/// locale; nullopt when anything else is left over, when it is empty or out of range.
std::optional<double> parseNumber(std::string_view s);

} // namespace skinscreen
