#pragma once
// Ou & Luo (2006) two-colour harmony (method §10): CH > 0 is a harmonious pair. Eq. 9 counts
// harmonious pairs between a candidate colour and the design's other key colours and the skin.

#include <skinscreen/colorimetry/color.h>

namespace skinscreen {

/// CH = HC + HL + HH for two CIELAB colours (symmetric). Check values (method §10): black with
/// white 0.546, (50,60,40) with (50,−50,40) −0.936, (60,20,20) with itself 0.023.
double ouLuoHarmony(const Lab& a, const Lab& b);

} // namespace skinscreen
