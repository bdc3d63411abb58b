#include <skinscreen/common/csv.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <system_error>

namespace skinscreen {
namespace {

std::string_view trim(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front())))
        s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())))
        s.remove_suffix(1);
    return s;
}

std::vector<std::string_view> split(std::string_view line, char sep) {
    std::vector<std::string_view> out;
    std::size_t pos = 0;
    while (true) {
        const std::size_t next = line.find(sep, pos);
        out.push_back(trim(line.substr(pos, next == std::string_view::npos ? next : next - pos)));
        if (next == std::string_view::npos)
            break;
        pos = next + 1;
    }
    return out;
}

bool iequals(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower(static_cast<unsigned char>(x)) ==
                      std::tolower(static_cast<unsigned char>(y));
           });
}

} // namespace

int CsvTable::column(std::string_view name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
        if (iequals(header[i], name))
            return static_cast<int>(i);
    return -1;
}

Result<CsvTable> parseNumericCsv(std::string_view text, std::string_view source) {
    CsvTable table;
    char sep = 0;
    int lineNo = 0;
    std::size_t pos = 0;
    while (pos <= text.size()) {
        std::size_t end = text.find('\n', pos);
        if (end == std::string_view::npos)
            end = text.size();
        std::string_view line = text.substr(pos, end - pos);
        pos = end + 1;
        ++lineNo;
        if (!line.empty() && line.back() == '\r')
            line.remove_suffix(1);
        if (lineNo == 1 && line.size() >= 3 && line.substr(0, 3) == "\xEF\xBB\xBF")
            line.remove_prefix(3); // UTF-8 byte-order mark from spreadsheet exports
        if (trim(line).empty() || trim(line).front() == '#') {
            if (end == text.size())
                break;
            continue;
        }
        if (sep == 0) {
            sep = line.find(',') != std::string_view::npos   ? ','
                  : line.find(';') != std::string_view::npos ? ';'
                                                             : '\t';
            for (std::string_view h : split(line, sep))
                table.header.emplace_back(h);
            continue;
        }
        const auto cells = split(line, sep);
        if (cells.size() != table.header.size()) {
            return makeError(ErrorCode::ParseError, SKS_MSG("%1:%2: expected %3 columns, found %4", std::string(source), lineNo,
                                                            table.header.size(), cells.size()));
        }
        std::vector<double> row(cells.size());
        for (std::size_t c = 0; c < cells.size(); ++c) {
            if (cells[c].empty()) {
                row[c] = std::numeric_limits<double>::quiet_NaN();
                continue;
            }
            const char* b = cells[c].data();
            const char* e = b + cells[c].size();
            if (*b == '+')
                ++b;
            auto [ptr, ec] = std::from_chars(b, e, row[c]);
            if (ec != std::errc() || ptr != e || !std::isfinite(row[c])) {
                return makeError(ErrorCode::ParseError, SKS_MSG("%1:%2: column '%3': '%4' is not a finite number", std::string(source),
                                                                lineNo, table.header[c], std::string(cells[c])));
            }
        }
        table.rows.push_back(std::move(row));
        table.lines.push_back(lineNo);
        if (end == text.size())
            break;
    }
    if (table.header.empty())
        return makeError(ErrorCode::ParseError, SKS_MSG("%1: the file is empty", std::string(source)));
    return table;
}

} // namespace skinscreen
