#pragma once
// Spectral measurement files as spectrometer software writes them: CGATS.17 text (i1Profiler,
// with fields SPECTRAL_NM380 / nm380 / SPECTRAL_380) and ArgyllCMS .ti3 (SPEC_380, in percent),
// each patch named by SAMPLE_ID (or SAMPLE_NAME).

#include <skinscreen/common/result.h>
#include <skinscreen/spectral/spectrum.h>

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace skinscreen {

/// The raw table of a CGATS file.
struct CgatsTable {
    std::string fileType;                        ///< first line, e.g. "CGATS.17", "CTI3"
    std::map<std::string, std::string> keywords; ///< header keyword → value (unquoted)
    std::vector<std::string> fields;             ///< BEGIN_DATA_FORMAT … END_DATA_FORMAT
    std::vector<std::vector<std::string>> rows;  ///< BEGIN_DATA … END_DATA, one per set
    std::vector<int> rowLines;                   ///< 1-based source line of each row
};

/// Parses CGATS text; errors name the source, line and what was expected.
Result<CgatsTable> parseCgats(std::string_view text, std::string_view source);

struct SpectralSample {
    std::string id;
    Spectrum reflectance; ///< resampled to 380–730 nm / 10 nm, as a fraction
    int line = 0;
};

struct SpectralMeasurements {
    std::vector<SpectralSample> samples;
    std::vector<double> sourceWavelengthsNm; ///< the file's own grid
    double scale = 1.0;                      ///< 100 when the file holds percent
};

/// Plain CSV/TSV spectra (header: an id column and one column per wavelength such as "380",
/// "380nm" or "nm380"), as a table like CGATS's.
Result<CgatsTable> parseDelimitedSpectra(std::string_view text, std::string_view source);

/// Reads spectral samples from CGATS text, or from CSV when the text has no BEGIN_DATA. Percent is recognised from SPECTRAL_NORM, from
/// ArgyllCMS SPEC_ fields, or from values above 1.5. Rejects missing spectral fields, cells that
/// are not numbers, NaN, negative or implausible reflectances and duplicate SAMPLE_IDs, naming
/// file, line and field. Nothing is returned unless every sample is good.
Result<SpectralMeasurements> readSpectralMeasurements(std::string_view text, std::string_view source);
Result<SpectralMeasurements> loadSpectralMeasurements(const std::string& path);

} // namespace skinscreen
