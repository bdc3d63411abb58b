#pragma once
// Makes a device current (a loaded device file or a fresh calibration).

#include "documentvaluecommand.h"

namespace skinscreen::ui {

class SetDeviceCommand : public DocumentValueCommand<Device> {
public:
    SetDeviceCommand(StudioDocument* document, const Device& device);

protected:
    void apply(const Device& device) override { document()->setDevice(device); }
};

} // namespace skinscreen::ui
