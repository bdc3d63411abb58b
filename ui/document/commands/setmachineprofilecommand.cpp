#include "setmachineprofilecommand.h"

#include <QCoreApplication>

namespace skinscreen::ui {

SetMachineProfileCommand::SetMachineProfileCommand(StudioDocument* document, const MachineProfile& profile)
    : DocumentValueCommand(document, document->machineProfile(), profile,
                           QCoreApplication::translate("Commands", "Use machine profile %1")
                               .arg(QString::fromStdString(profile.name))) {}

} // namespace skinscreen::ui
