#include "setplacementcommand.h"

#include <QLocale>
#include <QCoreApplication>

namespace skinscreen::ui {

SetPlacementCommand::SetPlacementCommand(StudioDocument* document, const Placement& placement)
    : DocumentValueCommand(document, document->placement(), placement,
                           QCoreApplication::translate("Commands", "Place the tattoo (%1 mm wide)")
                               .arg(QLocale().toString(placement.widthMm, 'f', 1)),
                           PlacementCommandId) {}

} // namespace skinscreen::ui
