#pragma once
// Chooses how colours the skin cannot show are brought into its gamut.

#include "documentvaluecommand.h"

namespace skinscreen::ui {

class SetStrategyCommand : public DocumentValueCommand<MappingStrategy> {
public:
    SetStrategyCommand(StudioDocument* document, MappingStrategy strategy, const QString& strategyName);

protected:
    void apply(const MappingStrategy& strategy) override { document()->setStrategy(strategy); }
};

} // namespace skinscreen::ui
