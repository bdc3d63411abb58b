#include "setdevicecommand.h"

#include <QCoreApplication>

namespace skinscreen::ui {

SetDeviceCommand::SetDeviceCommand(StudioDocument* document, const Device& device)
    : DocumentValueCommand(document, document->device(), device,
                           QCoreApplication::translate("Commands", "Use device %1").arg(QString::fromStdString(device.name))) {}

} // namespace skinscreen::ui
