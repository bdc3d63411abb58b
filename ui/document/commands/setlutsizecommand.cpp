#include "setlutsizecommand.h"

#include <QCoreApplication>

namespace skinscreen::ui {

SetLutSizeCommand::SetLutSizeCommand(StudioDocument* document, int size)
    : DocumentValueCommand(document, document->lutSize(), size,
                           size == 65 ? QCoreApplication::translate("Commands", "High-accuracy preview")
                                      : QCoreApplication::translate("Commands", "Standard preview")) {}

} // namespace skinscreen::ui
