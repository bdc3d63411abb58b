#include "setstrategycommand.h"

#include <QCoreApplication>

namespace skinscreen::ui {

SetStrategyCommand::SetStrategyCommand(StudioDocument* document, MappingStrategy strategy, const QString& strategyName)
    : DocumentValueCommand(document, document->strategy(), strategy,
                           QCoreApplication::translate("Commands", "Use %1 mapping").arg(strategyName)) {}

} // namespace skinscreen::ui
