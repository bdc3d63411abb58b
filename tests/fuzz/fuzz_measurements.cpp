// Fuzz target: spectral measurement files (CGATS.17, i1Profiler, ArgyllCMS .ti3, delimited
// CSV/TSV spectra) and the numeric CSV reader, through the encoding normalisation every text file
// goes through.
#include <skinscreen/common/csv.h>
#include <skinscreen/io/cgats.h>
#include <skinscreen/io/files.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    auto text = skinscreen::toUtf8Text(std::string(reinterpret_cast<const char*>(data), size), "fuzz");
    if (!text)
        return 0;
    if (auto m = skinscreen::readSpectralMeasurements(*text, "fuzz"))
        for (const auto& s : m->samples)
            for (double r : s.reflectance.values())
                if (!std::isfinite(r) || r < 0)
                    std::abort(); // the reader promises finite, non-negative reflectances
    (void)skinscreen::parseNumericCsv(*text, "fuzz");
    return 0;
}
