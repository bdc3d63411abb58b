#pragma once
// The machine profile jobs are planned for (a loaded profile file or the Preferences default).

#include "documentvaluecommand.h"

namespace skinscreen::ui {

class SetMachineProfileCommand : public DocumentValueCommand<MachineProfile> {
public:
    SetMachineProfileCommand(StudioDocument* document, const MachineProfile& profile);

protected:
    void apply(const MachineProfile& p) override { document()->setMachineProfile(p); }
};

} // namespace skinscreen::ui
