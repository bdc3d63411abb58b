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

} // namespace skinscreen
