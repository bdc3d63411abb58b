#pragma once
// The preview LUT's grid: 33 (default) or 65 (View ▸ High-Accuracy Preview).

#include "documentvaluecommand.h"

namespace skinscreen::ui {

class SetLutSizeCommand : public DocumentValueCommand<int> {
public:
    SetLutSizeCommand(StudioDocument* document, int size);

protected:
    void apply(const int& size) override { document()->setLutSize(size); }
};

} // namespace skinscreen::ui
