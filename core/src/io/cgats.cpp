#include <skinscreen/io/cgats.h>

#include <skinscreen/io/files.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <set>
#include <sstream>

namespace skinscreen {
namespace {

// Splits a CGATS line into tokens; "quoted strings" keep their spaces.
std::vector<std::string> tokenize(std::string_view line) {
    std::vector<std::string> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i])))
            ++i;
        if (i >= line.size() || line[i] == '#')
            break;
        if (line[i] == '"') {
            const std::size_t end = line.find('"', i + 1);
            out.emplace_back(line.substr(i + 1, (end == std::string_view::npos ? line.size() : end) - i - 1));
            i = end == std::string_view::npos ? line.size() : end + 1;
        } else {
            std::size_t j = i;
            while (j < line.size() && !std::isspace(static_cast<unsigned char>(line[j])))
                ++j;
            out.emplace_back(line.substr(i, j - i));
            i = j;
        }
    }
    return out;
}

std::string upper(std::string s) {
    for (char& c : s)
        c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return s;
}

bool parseNumber(const std::string& s, double& v) {
    const char* b = s.data();
    const char* e = b + s.size();
    if (b != e && *b == '+')
        ++b;
    auto [p, ec] = std::from_chars(b, e, v);
    return ec == std::errc() && p == e;
}

// The wavelength of a spectral field name, or a negative number if it is not one.
// Accepts SPECTRAL_NM380, SPECTRAL_NM_380, SPECTRAL_380, SPEC_380, NM380, NM_380, R380, …
double spectralWavelength(const std::string& field, bool& argyll) {
    std::string f = upper(field);
    if (f.size() > 2 && f.compare(f.size() - 2, 2, "NM") == 0) // "380nm", "380 NM"
        f = f.substr(0, f.size() - 2);
    while (!f.empty() && f.back() == ' ') f.pop_back();
    if (double wl; parseNumber(f, wl) && wl >= 200 && wl <= 2500) { // a bare "380" (CSV)
        argyll = false;
        return wl;
    }
    static const char* const prefixes[] = {"SPECTRAL_NM_", "SPECTRAL_NM", "SPECTRAL_", "SPEC_",
                                           "NM_", "NM", "R_", "R"};
    for (const char* pre : prefixes) {
        const std::string p(pre);
        if (f.size() > p.size() && f.compare(0, p.size(), p) == 0) {
            double wl;
            if (parseNumber(f.substr(p.size()), wl) && wl >= 200 && wl <= 2500) {
                argyll = p == "SPEC_";
                return wl;
            }
        }
    }
    return -1;
}

} // namespace

Result<CgatsTable> parseCgats(std::string_view text, std::string_view source) {
    CgatsTable t;
    enum class Mode { Header, Format, Data, Done } mode = Mode::Header;
    int lineNo = 0;
    std::size_t pos = 0;
    auto err = [&](const Message& m) {
        return makeError(ErrorCode::ParseError, SKS_MSG("%1:%2: %3", std::string(source), lineNo, m));
    };
    bool first = true;
    while (pos < text.size()) {
        std::size_t end = text.find('\n', pos);
        if (end == std::string_view::npos)
            end = text.size();
        std::string_view line = text.substr(pos, end - pos);
        pos = end + 1;
        ++lineNo;
        if (!line.empty() && line.back() == '\r')
            line.remove_suffix(1);
        auto tok = tokenize(line);
        if (tok.empty())
            continue;
        const std::string key = upper(tok[0]);
        if (mode == Mode::Header) {
            if (key == "BEGIN_DATA_FORMAT") { mode = Mode::Format; continue; }
            if (key == "BEGIN_DATA") {
                if (t.fields.empty())
                    return err(SKS_MSG("BEGIN_DATA before any BEGIN_DATA_FORMAT: the file names no fields"));
                mode = Mode::Data;
                continue;
            }
            if (first && tok.size() == 1) {
                t.fileType = tok[0];
                first = false;
                continue;
            }
            first = false;
            if (key == "KEYWORD")
                continue;
            t.keywords[key] = tok.size() > 1 ? tok[1] : "";
        } else if (mode == Mode::Format) {
            if (key == "END_DATA_FORMAT") { mode = Mode::Header; continue; }
            for (auto& f : tok)
                t.fields.push_back(f);
        } else if (mode == Mode::Data) {
            if (key == "END_DATA") { mode = Mode::Done; continue; }
            if (tok.size() != t.fields.size())
                return err(SKS_MSG("expected %1 values (one per field of BEGIN_DATA_FORMAT), found %2", t.fields.size(), tok.size()));
            t.rows.push_back(std::move(tok));
            t.rowLines.push_back(lineNo);
        } else {
            // Only one data block is read; further keywords after END_DATA are ignored.
            if (key == "BEGIN_DATA")
                return err(SKS_MSG("a second data block is not supported; split the file"));
        }
    }
    if (mode == Mode::Format)
        return err(SKS_MSG("file ends inside BEGIN_DATA_FORMAT (END_DATA_FORMAT missing)"));
    if (mode == Mode::Data)
        return err(SKS_MSG("file ends inside BEGIN_DATA (END_DATA missing): is it truncated?"));
    if (t.fields.empty())
        return makeError(ErrorCode::ParseError, SKS_MSG("%1: not a CGATS file (no BEGIN_DATA_FORMAT block)", std::string(source)));
    if (auto it = t.keywords.find("NUMBER_OF_SETS"); it != t.keywords.end()) {
        double n;
        if (parseNumber(it->second, n) && static_cast<std::size_t>(n) != t.rows.size())
            return makeError(ErrorCode::ParseError, SKS_MSG("%1: NUMBER_OF_SETS says %2 but the data block has %3 rows: is the file truncated?", std::string(source), it->second, t.rows.size()));
    }
    return t;
}

Result<CgatsTable> parseDelimitedSpectra(std::string_view text, std::string_view source) {
    // Plain CSV / TSV as spreadsheets and spectrometer tools export it: a header line (an id
    // column and one column per wavelength), then one row per patch. Lines starting with '#'
    // and empty lines are skipped; quotes around cells are removed.
    CgatsTable t;
    t.fileType = "CSV";
    const std::string src(source);
    int lineNo = 0;
    std::size_t pos = 0;
    char sep = 0;
    while (pos <= text.size()) {
        std::size_t end = text.find('\n', pos);
        if (end == std::string_view::npos) end = text.size();
        std::string line(text.substr(pos, end - pos));
        pos = end + 1;
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (lineNo == 1 && line.size() >= 3 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);
        std::size_t first = line.find_first_not_of(" \t");
        if (first == std::string::npos || line[first] == '#')
            continue;
        if (!sep)
            sep = line.find('\t') != std::string::npos ? '\t' : (line.find(';') != std::string::npos ? ';' : ',');
        std::vector<std::string> cells;
        std::string cell;
        for (std::size_t i = 0; i <= line.size(); ++i) {
            if (i == line.size() || line[i] == sep) {
                const std::size_t a = cell.find_first_not_of(" \t\""), b = cell.find_last_not_of(" \t\"");
                cells.push_back(a == std::string::npos ? std::string() : cell.substr(a, b - a + 1));
                cell.clear();
            } else {
                cell += line[i];
            }
        }
        if (t.fields.empty()) {
            t.fields = cells;
            continue;
        }
        if (cells.size() != t.fields.size())
            return makeError(ErrorCode::ParseError, SKS_MSG("%1:%2: %3 cells, but the header has %4", src, lineNo, cells.size(), t.fields.size()));
        t.rows.push_back(std::move(cells));
        t.rowLines.push_back(lineNo);
        if (pos > text.size()) break;
    }
    if (t.fields.empty())
        return makeError(ErrorCode::ParseError, SKS_MSG("%1: the file is empty", src));
    // The id column: SAMPLE_ID, id, name, patch or sample; else the first non-spectral column.
    for (std::string& f : t.fields) {
        const std::string u = upper(f);
        if (u == "ID" || u == "PATCH" || u == "SAMPLE" || u == "NAME" || u == "SAMPLEID")
            f = "SAMPLE_ID";
    }
    return t;
}

Result<SpectralMeasurements> readSpectralMeasurements(std::string_view text, std::string_view source) {
    // CSV when there is no CGATS data block and the first line has a separator; anything else
    // goes to the CGATS parser, whose messages say what a CGATS file needs.
    const std::string_view head = text.substr(0, text.find('\n'));
    const bool cgats = text.find("BEGIN_DATA") != std::string_view::npos ||
                       head.find_first_of(",;\t") == std::string_view::npos;
    auto tr = cgats ? parseCgats(text, source) : parseDelimitedSpectra(text, source);
    if (!tr)
        return tr.error();
    const CgatsTable& t = *tr;
    const std::string src(source);
    std::vector<std::pair<double, std::size_t>> spectral;
    bool argyll = false;
    int idCol = -1;
    for (std::size_t i = 0; i < t.fields.size(); ++i) {
        const std::string f = upper(t.fields[i]);
        if (f == "SAMPLE_ID" || f == "SAMPLEID")
            idCol = static_cast<int>(i);
        else if ((f == "SAMPLE_NAME" || f == "SAMPLENAME") && idCol < 0)
            idCol = static_cast<int>(i);
        bool a = false;
        const double wl = spectralWavelength(t.fields[i], a);
        if (wl > 0) {
            spectral.emplace_back(wl, i);
            argyll = argyll || a;
        }
    }
    if (spectral.size() < 2)
        return makeError(ErrorCode::ParseError, SKS_MSG("%1: no spectral fields found (expected e.g. SPECTRAL_NM380, nm380 or SPEC_380 in BEGIN_DATA_FORMAT); export spectral data, not Lab only", src));
    std::sort(spectral.begin(), spectral.end());
    for (std::size_t i = 1; i < spectral.size(); ++i)
        if (spectral[i].first == spectral[i - 1].first)
            return makeError(ErrorCode::ParseError, SKS_MSG("%1: wavelength %2 nm appears in two fields", src, spectral[i].first));
    if (t.rows.empty())
        return makeError(ErrorCode::ParseError, SKS_MSG("%1: the data block is empty", src));

    SpectralMeasurements out;
    for (auto& s : spectral)
        out.sourceWavelengthsNm.push_back(s.first);
    // Scale: SPECTRAL_NORM if present, else percent for ArgyllCMS SPEC_ fields, else by value.
    double scale = 0;
    if (auto it = t.keywords.find("SPECTRAL_NORM"); it != t.keywords.end()) {
        double n;
        if (!parseNumber(it->second, n) || !(n > 0))
            return makeError(ErrorCode::ParseError, SKS_MSG("%1: SPECTRAL_NORM '%2' is not a positive number", src, it->second));
        scale = n;
    } else if (argyll) {
        scale = 100;
    }
    std::vector<std::vector<double>> values(t.rows.size());
    double maxValue = 0;
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
        for (auto& [wl, col] : spectral) {
            double v;
            const std::string& cell = t.rows[r][col];
            if (!parseNumber(cell, v) || !std::isfinite(v))
                return makeError(ErrorCode::ParseError, SKS_MSG("%1:%2: field %3: '%4' is not a finite number", src, t.rowLines[r], t.fields[col], cell));
            values[r].push_back(v);
            maxValue = std::max(maxValue, v);
        }
    }
    if (scale == 0)
        scale = maxValue > 1.5 ? 100.0 : 1.0;
    out.scale = scale;
    std::set<std::string> seen;
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
        const std::string where = src + ":" + std::to_string(t.rowLines[r]); // file:line, the same in every language
        SpectralSample s;
        s.id = idCol >= 0 ? t.rows[r][static_cast<std::size_t>(idCol)] : std::to_string(r + 1);
        s.line = t.rowLines[r];
        if (!seen.insert(s.id).second)
            return makeError(ErrorCode::ParseError, SKS_MSG("%1: SAMPLE_ID '%2' appears twice; every patch needs its own id", where, s.id));
        for (std::size_t k = 0; k < values[r].size(); ++k) {
            values[r][k] /= scale;
            if (values[r][k] < -0.02 || values[r][k] > 1.5) {
                const Message what = scale == 1 ? SKS_MSG("%1: field %2: reflectance %3 is outside 0–1.5 (is the file in percent? add SPECTRAL_NORM 100)",
                                                          where, t.fields[spectral[k].second], values[r][k])
                                                  : SKS_MSG("%1: field %2: reflectance %3 is outside 0–1.5", where,
                                                          t.fields[spectral[k].second], values[r][k]);
                return makeError(ErrorCode::ParseError, what);
            }
            values[r][k] = std::max(0.0, values[r][k]); // tiny negative readings are noise
        }
        auto sp = Spectrum::resampled(out.sourceWavelengthsNm, values[r]);
        if (!sp)
            return makeError(ErrorCode::ParseError, SKS_MSG("%1: %2", where, sp.error()));
        s.reflectance = *sp;
        out.samples.push_back(std::move(s));
    }
    return out;
}

Result<SpectralMeasurements> loadSpectralMeasurements(const std::string& path) {
    auto text = readUtf8TextFile(path, 64u << 20);
    if (!text)
        return text.error();
    return readSpectralMeasurements(*text, path);
}

} // namespace skinscreen
