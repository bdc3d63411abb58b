#include "setsubstratecommand.h"

#include <QCoreApplication>

namespace skinscreen::ui {

namespace {
QString nameOf(StudioDocument* d, const QString& id) {
    const int row = d->substrateModel()->rowOf(id);
    return row >= 0 ? QString::fromStdString(d->substrateModel()->substrate(row).name) : id;
}
} // namespace

SetSubstrateCommand::SetSubstrateCommand(StudioDocument* document, const QString& id)
    : DocumentValueCommand(document, document->substrateId(), id,
                           QCoreApplication::translate("Commands", "Change skin to %1").arg(nameOf(document, id))) {}

void SetSubstrateCommand::apply(const QString& id) { document()->setSubstrateId(id); }

} // namespace skinscreen::ui
