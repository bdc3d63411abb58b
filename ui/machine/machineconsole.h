#pragma once
// The machine's console and settings, beside the machine panel (what Candle, UGS and bCNC give
// an operator): every line sent to and received from the controller, filterable by direction
// and text, with GRBL's error:N and ALARM:N said in words; a command line to send a line by
// hand (with a history, Up/Down) when no job runs; and the controller's $$ settings beside the
// machine profile's values, the ones that disagree marked with what that does.

#include <skinscreen/fabrication/fabrication.h>
#include <skinscreen/machine/grbl.h>

#include <QStringList>
#include <QWidget>

#include <deque>

class QCheckBox;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;
class QTableWidget;

namespace skinscreen::ui {

class MachineConsole : public QWidget {
    Q_OBJECT
public:
    explicit MachineConsole(QWidget* parent = nullptr);

    /// A line of the worker's log: "<seconds> <dir> <text>", dir '>' sent, '<' received, '#' a note.
    void addLogLine(const QString& line);
    /// The text shown for a received line: error:N and ALARM:N get GRBL's meaning.
    static QString explained(const QString& received);
    void setFilter(const QString& text);
    void setShown(bool sent, bool received, bool notes);
    /// The manual command line is usable (connected, no job).
    void setCommandEnabled(bool on);
    bool commandEnabled() const;
    /// What is shown now, one entry per line (for tests).
    QStringList shownLines() const;
    /// Sends the command line's text (as Enter does).
    void submit(const QString& command);

signals:
    void commandEntered(const QString& line);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    struct Entry {
        QChar dir;
        QString text; // as shown (time, direction, line, explanation)
    };
    bool matches(const Entry& e) const;
    void rebuild();

    std::deque<Entry> m_entries; // the last kMaxEntries
    QString m_filter;
    bool m_sent = true, m_received = true, m_notes = true;
    QStringList m_history;
    int m_historyAt = 0;
    QLineEdit* m_filterEdit = nullptr;
    QCheckBox* m_sentBox = nullptr;
    QCheckBox* m_receivedBox = nullptr;
    QCheckBox* m_notesBox = nullptr;
    QPlainTextEdit* m_view = nullptr;
    QLineEdit* m_command = nullptr;
    QPushButton* m_send = nullptr;
};

class ControllerSettingsView : public QWidget {
    Q_OBJECT
public:
    explicit ControllerSettingsView(QWidget* parent = nullptr);
    void setSettings(const grbl::Settings& controller);
    void setMachineProfile(const MachineProfile& profile);
    /// How many compared settings disagree with the profile (or were not reported).
    int disagreements() const { return m_disagreements; }
    QTableWidget* table() const { return m_table; }
    /// The writes that make the controller agree with the profile (core: grbl::settingWritesFor),
    /// one line each for people: "$20 Soft limits enable: 0 → 1".
    QStringList proposedWrites() const;
    /// Writes them (writeRequested) after a confirmation that lists each change (`confirm`);
    /// nothing when there is nothing to write.
    void writeProfileValues(bool confirm = true);

signals:
    /// Ask the controller for its settings again ($$).
    void refreshRequested();
    /// Write these settings ("$20=1", …) into the controller.
    void writeRequested(const QStringList& lines);

private:
    void rebuild();
    grbl::Settings m_settings;
    MachineProfile m_profile;
    int m_disagreements = 0;
    QTableWidget* m_table = nullptr;
    QPushButton* m_refresh = nullptr;
    QPushButton* m_write = nullptr;
};

} // namespace skinscreen::ui
