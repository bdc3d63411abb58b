#pragma once
// Data files compiled into the core (CIE tables, the reference device, the substrate library,
// the sample design). See cmake/SkinScreenEmbed.cmake and resources/CMakeLists.txt.

#include <optional>
#include <span>
#include <string_view>

namespace skinscreen {

struct EmbeddedFile {
    std::string_view path; ///< relative to resources/, e.g. "cie/cie1931_2deg.csv"
    std::string_view data;
};

/// The embedded file at `path` (relative to resources/), or nullopt.
std::optional<std::string_view> embeddedResource(std::string_view path);

/// All embedded files, in the order they were listed at build time.
std::span<const EmbeddedFile> embeddedResources();

namespace detail {
std::span<const EmbeddedFile> embeddedFiles(); // generated
}

} // namespace skinscreen
