#include "progressrow.h"

#include <QHBoxLayout>
#include <QProgressBar>
#include <QPushButton>

namespace skinscreen::ui {

ProgressRow::ProgressRow(QWidget* parent, const QString& cancelText)
    : QWidget(parent), m_row(new QHBoxLayout(this)), m_cancel(new QPushButton(cancelText.isEmpty() ? tr("Cancel") : cancelText, this)),
      m_bar(new QProgressBar(this)) {
    m_row->setContentsMargins(0, 0, 0, 0);
    m_cancel->setEnabled(false);
    m_bar->setRange(0, 1000);
    m_bar->setTextVisible(true);
    m_bar->setFormat(QString());
    m_row->addWidget(m_cancel);
    m_row->addWidget(m_bar, 1);
}

void ProgressRow::begin() {
    m_cancel->setEnabled(true);
    m_bar->setValue(0);
    m_bar->setFormat(QStringLiteral("%p %"));
}

void ProgressRow::setProgress(int permille) { m_bar->setValue(permille); }

void ProgressRow::setStep(const QString& text) { m_bar->setFormat(text.isEmpty() ? QStringLiteral("%p %") : text); }

void ProgressRow::end(bool succeeded) {
    m_cancel->setEnabled(false);
    m_bar->setValue(succeeded ? 1000 : 0);
    m_bar->setFormat(succeeded ? QStringLiteral("%p %") : QString());
}

} // namespace skinscreen::ui
