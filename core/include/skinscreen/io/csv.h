#pragma once
// A small reader for the comma-separated tables the studio ships and accepts (CIE tables,
// colour-pair lists). Hand-written because the format is trivial (no quoting needed) and the
// core must report errors with file, line and column, which generic readers do not.

#include <skinscreen/common/result.h>

#include <string>
#include <string_view>
#include <vector>

namespace skinscreen {

struct CsvTable {
    std::vector<std::string> header;
    /// Numeric cells; a blank cell is NaN. rows[i] has header.size() entries.
    std::vector<std::vector<double>> rows;
    /// 1-based line number in the source of each row, for error messages.
    std::vector<int> lines;

    /// Index of a header column (case-insensitive), or -1.
    int column(std::string_view name) const;
};

/// Parses numeric CSV text with a header line. Separators: comma, semicolon or tab. Lines that
/// are empty or start with '#' are skipped. `source` names the file in error messages.
Result<CsvTable> parseNumericCsv(std::string_view text, std::string_view source);

/// Reads a whole file into a string; the error says which file and why.
Result<std::string> readTextFile(const std::string& path, std::size_t maxBytes = 256u << 20);

/// Writes `contents` to `path` atomically: to a temporary file beside it, then renamed over it,
/// so a failure never leaves a half-written file.
Status writeFileAtomically(const std::string& path, std::string_view contents);

} // namespace skinscreen
