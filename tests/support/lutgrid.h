#pragma once
// A baked table without its refined cells: what a .cube file carries.

#include <skinscreen/lut/separationlut.h>

namespace skinscreen::test {

inline SeparationLut gridOnly(SeparationLut lut) {
    lut.cellBlock.clear();
    lut.blockInfo.clear();
    lut.blocks.clear();
    return lut;
}

} // namespace skinscreen::test
