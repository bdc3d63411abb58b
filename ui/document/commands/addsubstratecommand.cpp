#include "addsubstratecommand.h"

#include <QCoreApplication>

namespace skinscreen::ui {

AddSubstrateCommand::AddSubstrateCommand(StudioDocument* document, Substrate substrate)
    : m_document(document), m_substrate(std::move(substrate)), m_previousId(document->substrateId()) {
    for (const Substrate& s : document->userSubstrates())
        if (s.id == m_substrate.id) m_replaced = s;
    setText(QCoreApplication::translate("Commands", "Use skin %1").arg(QString::fromStdString(m_substrate.name)));
}

void AddSubstrateCommand::redo() {
    m_document->putUserSubstrate(m_substrate);
    m_document->setSubstrateId(QString::fromStdString(m_substrate.id));
}

void AddSubstrateCommand::undo() {
    if (m_replaced)
        m_document->putUserSubstrate(*m_replaced);
    else
        m_document->removeUserSubstrate(QString::fromStdString(m_substrate.id));
    m_document->setSubstrateId(m_previousId);
}

} // namespace skinscreen::ui
