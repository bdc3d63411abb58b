#include "setdesigncommand.h"

#include <QCoreApplication>

namespace skinscreen::ui {

SetDesignCommand::SetDesignCommand(StudioDocument* document, std::shared_ptr<const TiledImage> design, ProjectDesign source,
                                   ImageInfo info, const QString& text)
    : m_document(document), m_new(std::move(design)), m_old(document->design()), m_newSource(std::move(source)),
      m_oldSource(document->designSource()), m_newInfo(std::move(info)), m_oldInfo(document->designInfo()),
      m_oldEdits(document->colourEdits()) {
    setText(text.isEmpty() ? QCoreApplication::translate("Commands", "Open %1").arg(QString::fromStdString(m_newSource.fileName)) : text);
}

void SetDesignCommand::redo() {
    m_document->setColourEdits({});
    m_document->setDesign(m_new, m_newSource, m_newInfo);
}
void SetDesignCommand::undo() {
    m_document->setDesign(m_old, m_oldSource, m_oldInfo);
    m_document->setColourEdits(m_oldEdits);
}

} // namespace skinscreen::ui
