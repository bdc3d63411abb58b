#include <skinscreen/common/embedded.h>

namespace skinscreen {

std::optional<std::string_view> embeddedResource(std::string_view path) {
    for (const EmbeddedFile& f : detail::embeddedFiles())
        if (f.path == path)
            return f.data;
    return std::nullopt;
}

std::span<const EmbeddedFile> embeddedResources() { return detail::embeddedFiles(); }

} // namespace skinscreen
