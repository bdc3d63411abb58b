#pragma once
// One recolouring of a design, as a project keeps it (core/project) and the palette applies it
// (core/recolour): here, below both, so that recolour needs nothing of the project.

#include <string>

namespace skinscreen {

/// A key colour of the design recoloured: the key drawn `from` is painted `to` (both "#rrggbb").
struct ColourEdit {
    std::string from, to;
    bool operator==(const ColourEdit&) const = default;
};

} // namespace skinscreen
