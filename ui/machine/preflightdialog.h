#pragma once
// Before the needle (issue 31, item 12): the pre-flight as a page to read, not a dense message
// box. What the controller says of the job (refusals in red: no start), where the design sits on
// the bed, each ink with its time by what the machine does, the surface and the needle's limits,
// then the operator's checklist (work zero on the skin, the skin fixed, the first ink in the
// cartridge); Start is enabled only when every item is ticked and nothing refuses the job.

#include <skinscreen/fabrication/job.h>

#include <QDialog>
#include <QStringList>

class QCheckBox;
class QLabel;
class QPushButton;

namespace skinscreen::ui {

class PreflightDialog : public QDialog {
    Q_OBJECT
public:
    struct Controller {
        QStringList refusals, warnings;
        bool checked = false; ///< the controller's settings were known
        QString estimate;     ///< the time on this controller where it differs from the profile's
    };
    /// `note`: what else the operator must know (a resumable or finished checkpoint), may be empty.
    PreflightDialog(const TattooJob& job, const QString& jobName, const Controller& controller, const QString& note,
                    QWidget* parent = nullptr);

    /// Every section as shown, for tests and the log.
    QString text() const;
    /// The checklist's items, in order.
    QList<QCheckBox*> checklist() const { return m_checks; }
    /// Ticks every item (as the operator would, one by one).
    void tickAll();
    bool canStart() const;
    QPushButton* startButton() const { return m_start; }

private:
    void refresh();
    QList<QCheckBox*> m_checks;
    QList<QLabel*> m_sections;
    QStringList m_titles;
    QPushButton* m_start = nullptr;
    bool m_refused = false;
};

} // namespace skinscreen::ui
