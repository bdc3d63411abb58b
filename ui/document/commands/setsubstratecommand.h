#pragma once
// Chooses the client's skin: a library skin or one of the user's.

#include "documentvaluecommand.h"

namespace skinscreen::ui {

class SetSubstrateCommand : public DocumentValueCommand<QString> {
public:
    SetSubstrateCommand(StudioDocument* document, const QString& id);

protected:
    void apply(const QString& id) override;
};

} // namespace skinscreen::ui
