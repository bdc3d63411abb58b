#pragma once
// The studio's one progress row for background work: a Cancel button and a bar that shows the
// step's words ("fitting the primaries (K and S of every ink)", 42 %). A dialog may put its own
// buttons at the front of the row (row()); TaskWatcher drives it.

#include <QWidget>

class QHBoxLayout;
class QProgressBar;
class QPushButton;

namespace skinscreen::ui {

class ProgressRow : public QWidget {
    Q_OBJECT
public:
    explicit ProgressRow(QWidget* parent = nullptr, const QString& cancelText = QString());
    QHBoxLayout* row() const { return m_row; }
    QProgressBar* bar() const { return m_bar; }
    QPushButton* cancelButton() const { return m_cancel; }

    /// Work started: Cancel enabled, the bar empty.
    void begin();
    /// Progress in thousandths, with what the work is doing (empty: the percentage).
    void setProgress(int permille);
    void setStep(const QString& text);
    /// Work ended: Cancel disabled; the bar full when it succeeded, else empty and without words.
    void end(bool succeeded);

private:
    QHBoxLayout* m_row;
    QPushButton* m_cancel;
    QProgressBar* m_bar;
};

} // namespace skinscreen::ui
