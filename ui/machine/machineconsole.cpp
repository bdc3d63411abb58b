#include "machineconsole.h"
#include "errortext.h"

#include <skinscreen/common/numbers.h>

#include <QCheckBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QMessageBox>
#include <QRegularExpression>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <set>

namespace skinscreen::ui {
namespace {
constexpr std::size_t kMaxEntries = 20000; // a long job's lines stay in its log file, not here
constexpr int kMaxHistory = 100;
} // namespace

MachineConsole::MachineConsole(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("machineConsole"));
    auto* v = new QVBoxLayout(this);
    v->setContentsMargins(0, 0, 0, 0);
    auto* filters = new QHBoxLayout;
    m_filterEdit = new QLineEdit(this);
    m_filterEdit->setPlaceholderText(tr("Filter (text in the line)"));
    m_filterEdit->setClearButtonEnabled(true);
    m_sentBox = new QCheckBox(tr("Sent"), this);
    m_receivedBox = new QCheckBox(tr("Received"), this);
    m_notesBox = new QCheckBox(tr("Notes"), this);
    for (QCheckBox* b : {m_sentBox, m_receivedBox, m_notesBox}) {
        b->setChecked(true);
        connect(b, &QCheckBox::toggled, this, [this] {
            setShown(m_sentBox->isChecked(), m_receivedBox->isChecked(), m_notesBox->isChecked());
        });
    }
    filters->addWidget(m_filterEdit, 1);
    filters->addWidget(m_sentBox);
    filters->addWidget(m_receivedBox);
    filters->addWidget(m_notesBox);
    v->addLayout(filters);
    m_view = new QPlainTextEdit(this);
    m_view->setReadOnly(true);
    m_view->setLineWrapMode(QPlainTextEdit::NoWrap);
    m_view->setMaximumBlockCount(int(kMaxEntries));
    QFont mono(QStringLiteral("monospace"));
    mono.setStyleHint(QFont::TypeWriter);
    m_view->setFont(mono);
    v->addWidget(m_view, 1);
    auto* cmd = new QHBoxLayout;
    m_command = new QLineEdit(this);
    m_command->setPlaceholderText(tr("A command for the controller, e.g. $$, $#, $G, G0 Z10"));
    m_command->installEventFilter(this);
    m_send = new QPushButton(tr("Send"), this);
    cmd->addWidget(m_command, 1);
    cmd->addWidget(m_send);
    v->addLayout(cmd);
    connect(m_filterEdit, &QLineEdit::textChanged, this, &MachineConsole::setFilter);
    connect(m_command, &QLineEdit::returnPressed, this, [this] { submit(m_command->text()); });
    connect(m_send, &QPushButton::clicked, this, [this] { submit(m_command->text()); });
    setCommandEnabled(false);
}

QString MachineConsole::explained(const QString& received) {
    static const QRegularExpression code(QStringLiteral("^(error|ALARM):(\\d+)"));
    const auto m = code.match(received.trimmed());
    if (!m.hasMatch()) return received;
    const int n = m.captured(2).toInt();
    const std::string what = m.captured(1) == QLatin1String("error") ? grbl::errorText(n) : grbl::alarmText(n);
    return tr("%1  — %2").arg(received, QString::fromStdString(what));
}

void MachineConsole::addLogLine(const QString& line) {
    // "<seconds> <dir> <text>" (GrblWorker::logText)
    const QString t = line.trimmed();
    const int a = t.indexOf(QLatin1Char(' '));
    if (a < 0) return;
    const QString time = t.left(a);
    const QChar dir = t.size() > a + 1 ? t.at(a + 1) : QLatin1Char('#');
    const QString text = t.mid(a + 3);
    Entry e{dir, QStringLiteral("%1 %2 %3").arg(time, QString(dir), dir == QLatin1Char('<') ? explained(text) : text)};
    m_entries.push_back(e);
    if (m_entries.size() > kMaxEntries) m_entries.pop_front();
    if (matches(e)) m_view->appendPlainText(e.text);
}

bool MachineConsole::matches(const Entry& e) const {
    if (e.dir == QLatin1Char('>') && !m_sent) return false;
    if (e.dir == QLatin1Char('<') && !m_received) return false;
    if (e.dir != QLatin1Char('>') && e.dir != QLatin1Char('<') && !m_notes) return false;
    return m_filter.isEmpty() || e.text.contains(m_filter, Qt::CaseInsensitive);
}

void MachineConsole::rebuild() {
    QStringList shown;
    for (const Entry& e : m_entries)
        if (matches(e)) shown << e.text;
    m_view->setPlainText(shown.join(QLatin1Char('\n')));
    m_view->moveCursor(QTextCursor::End);
}

void MachineConsole::setFilter(const QString& text) {
    m_filter = text.trimmed();
    if (m_filterEdit->text() != text) m_filterEdit->setText(text);
    rebuild();
}

void MachineConsole::setShown(bool sent, bool received, bool notes) {
    m_sent = sent, m_received = received, m_notes = notes;
    m_sentBox->setChecked(sent), m_receivedBox->setChecked(received), m_notesBox->setChecked(notes);
    rebuild();
}

void MachineConsole::setCommandEnabled(bool on) {
    m_command->setEnabled(on);
    m_send->setEnabled(on);
    m_command->setToolTip(on ? QString() : tr("Connect, and wait for the job to end, to send a command by hand."));
}

bool MachineConsole::commandEnabled() const { return m_command->isEnabled(); }

QStringList MachineConsole::shownLines() const {
    const QString text = m_view->toPlainText();
    return text.isEmpty() ? QStringList() : text.split(QLatin1Char('\n'));
}

void MachineConsole::submit(const QString& command) {
    const QString c = command.trimmed();
    if (c.isEmpty() || !m_command->isEnabled()) return;
    if (m_history.isEmpty() || m_history.back() != c) m_history << c;
    while (m_history.size() > kMaxHistory) m_history.removeFirst();
    m_historyAt = int(m_history.size());
    m_command->clear();
    emit commandEntered(c);
}

bool MachineConsole::eventFilter(QObject* watched, QEvent* event) {
    if (watched == m_command && event->type() == QEvent::KeyPress && !m_history.isEmpty()) {
        const int key = static_cast<QKeyEvent*>(event)->key();
        if (key == Qt::Key_Up || key == Qt::Key_Down) {
            m_historyAt = std::clamp(m_historyAt + (key == Qt::Key_Up ? -1 : 1), 0, int(m_history.size()));
            m_command->setText(m_historyAt < int(m_history.size()) ? m_history[m_historyAt] : QString());
            return true;
        }
    }
    return QWidget::eventFilter(watched, event);
}

ControllerSettingsView::ControllerSettingsView(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("controllerSettings"));
    auto* v = new QVBoxLayout(this);
    v->setContentsMargins(0, 0, 0, 0);
    m_table = new QTableWidget(0, 5, this);
    m_table->setHorizontalHeaderLabels({tr("Setting"), tr("Meaning"), tr("Controller"), tr("Machine profile"), tr("Note")});
    m_table->verticalHeader()->setVisible(false);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->setWordWrap(true);
    v->addWidget(m_table, 1);
    m_refresh = new QPushButton(tr("Read Settings Again ($$)"), this);
    connect(m_refresh, &QPushButton::clicked, this, &ControllerSettingsView::refreshRequested);
    m_write = new QPushButton(tr("Write the Profile's Values…"), this);
    m_write->setObjectName(QStringLiteral("writeProfileValues"));
    m_write->setToolTip(tr("Sets soft limits, laser mode, the gun's range, junction deviation, rates and accelerations to what the "
                           "machine profile and the time estimates assume. Steps per mm and travel are the machine's own and are never written."));
    connect(m_write, &QPushButton::clicked, this, [this] { writeProfileValues(true); });
    auto* buttons = new QHBoxLayout;
    buttons->addStretch(1);
    buttons->addWidget(m_write);
    buttons->addWidget(m_refresh);
    v->addLayout(buttons);
    rebuild();
}

void ControllerSettingsView::setSettings(const grbl::Settings& controller) {
    m_settings = controller;
    rebuild();
}

void ControllerSettingsView::setMachineProfile(const MachineProfile& profile) {
    m_profile = profile;
    rebuild();
}

void ControllerSettingsView::rebuild() {
    m_table->setRowCount(0);
    m_disagreements = 0;
    auto number = [](double v) { return QString::fromStdString(formatShortest(v)); };
    auto addRow = [&](int n, const QString& controller, const QString& profile, const QString& note, bool bad) {
        const int r = m_table->rowCount();
        m_table->insertRow(r);
        const QStringList cells = {QStringLiteral("$%1").arg(n), QString::fromStdString(grbl::settingName(n)), controller, profile, note};
        for (int c = 0; c < cells.size(); ++c) {
            auto* item = new QTableWidgetItem(cells[c]);
            if (bad) item->setForeground(QColor(0xc6, 0x28, 0x28));
            if (!note.isEmpty()) item->setToolTip(note);
            m_table->setItem(r, c, item);
        }
    };
    std::set<int> compared;
    const bool connected = !m_settings.empty();
    for (const grbl::SettingComparison& sc : grbl::compareSettings(m_settings, m_profile)) {
        compared.insert(sc.number);
        const QString unit = sc.unit.empty() ? QString() : QLatin1Char(' ') + QString::fromStdString(sc.unit);
        const QString needed = QString::fromStdString(formatSignificant(sc.profile, 4)); // 47.85 steps/mm, not 47.846889…
        const QString need = sc.need == grbl::SettingComparison::Need::AtLeast ? tr("at least %1").arg(needed + unit) : needed + unit;
        const QString got = sc.controller ? number(*sc.controller) + unit : connected ? tr("not reported") : tr("—");
        const bool bad = connected && !sc.ok;
        if (bad) ++m_disagreements;
        addRow(sc.number, got, need, bad ? translated(sc.note) : connected ? tr("agrees") : QString(), bad);
    }
    for (auto [n, v] : m_settings)
        if (!compared.count(n)) addRow(n, number(v), QString(), QString(), false);
    m_table->resizeColumnsToContents();
    m_table->setColumnWidth(4, std::max(m_table->columnWidth(4), 240));
    m_table->resizeRowsToContents();
    m_refresh->setEnabled(connected);
    m_write->setEnabled(!grbl::settingWritesFor(m_settings, m_profile).empty());
}

QStringList ControllerSettingsView::proposedWrites() const {
    QStringList out;
    for (const grbl::SettingWrite& w : grbl::settingWritesFor(m_settings, m_profile))
        out << tr("$%1 %2: %3 → %4")
                   .arg(w.number)
                   .arg(QString::fromStdString(grbl::settingName(w.number)),
                        w.from ? QString::fromStdString(formatShortest(*w.from)) : tr("not reported"),
                        QString::fromStdString(formatShortest(w.to)));
    return out;
}

void ControllerSettingsView::writeProfileValues(bool confirm) {
    const auto writes = grbl::settingWritesFor(m_settings, m_profile);
    if (writes.empty()) return;
    if (confirm) {
        QString text = tr("Write these settings into the controller (its EEPROM)?") + QStringLiteral("<ul>");
        for (const QString& l : proposedWrites()) text += QStringLiteral("<li>") + l.toHtmlEscaped() + QStringLiteral("</li>");
        text += QStringLiteral("</ul>") +
                tr("Soft limits need homing ($22=1) on the controller; without it GRBL refuses $20=1 and says so.");
        if (QMessageBox::question(this, tr("Write Controller Settings"), text, QMessageBox::Yes | QMessageBox::Cancel, QMessageBox::Cancel) !=
            QMessageBox::Yes)
            return;
    }
    QStringList lines;
    for (const grbl::SettingWrite& w : writes) lines << QString::fromStdString(w.line);
    emit writeRequested(lines);
}

} // namespace skinscreen::ui
