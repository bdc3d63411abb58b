#pragma once
// The tattoo's size and place on the bed. Consecutive changes merge into one undo step (a spin
// box held down, a drag on the bed).

#include "documentvaluecommand.h"

namespace skinscreen::ui {

class SetPlacementCommand : public DocumentValueCommand<Placement> {
public:
    SetPlacementCommand(StudioDocument* document, const Placement& placement);

protected:
    void apply(const Placement& p) override { document()->setPlacement(p); }
    bool same(const Placement& a, const Placement& b) const override {
        return a.widthMm == b.widthMm && a.xMm == b.xMm && a.yMm == b.yMm;
    }
};

} // namespace skinscreen::ui
