#include "preflightdialog.h"

#include "fabricationtask.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QScrollArea>
#include <QTextDocumentFragment>
#include <QVBoxLayout>

namespace skinscreen::ui {

namespace {

QLabel* sectionLabel(const QString& html, QWidget* parent) {
    auto* l = new QLabel(html, parent);
    l->setWordWrap(true);
    l->setTextFormat(Qt::RichText);
    l->setTextInteractionFlags(Qt::TextSelectableByMouse);
    return l;
}

QString mm(double v, int decimals = 1) { return QLocale().toString(v, 'f', decimals); }

} // namespace

PreflightDialog::PreflightDialog(const TattooJob& job, const QString& jobName, const Controller& controller, const QString& note,
                                 QWidget* parent)
    : QDialog(parent) {
    setObjectName(QStringLiteral("preflightDialog"));
    setWindowTitle(tr("Before Tattooing: %1").arg(jobName));
    auto* top = new QVBoxLayout(this);
    auto* body = new QWidget;
    auto* v = new QVBoxLayout(body);
    auto add = [&](const QString& title, const QString& html) {
        auto* box = new QGroupBox(title, body);
        auto* l = new QVBoxLayout(box);
        QLabel* label = sectionLabel(html, box);
        l->addWidget(label);
        m_sections << label;
        m_titles << title;
        v->addWidget(box);
    };

    // The controller first: a refusal is the one thing that must not be missed.
    m_refused = !controller.refusals.isEmpty();
    QString c;
    if (m_refused) {
        c += QStringLiteral("<p style='color:#c62828'><b>") + tr("This job will not run:") + QStringLiteral("</b></p><ul>");
        for (const QString& r : controller.refusals) c += QStringLiteral("<li style='color:#c62828'>") + r.toHtmlEscaped() + QStringLiteral("</li>");
        c += QStringLiteral("</ul>");
    }
    if (!controller.checked)
        c += tr("Not connected: its settings are checked when the job starts.");
    else if (controller.warnings.isEmpty())
        c += tr("Its travel, rates and accelerations ($$) fit the job.");
    else {
        c += tr("Notes on the timing:") + QStringLiteral("<ul>");
        for (const QString& w : controller.warnings) c += QStringLiteral("<li>") + w.toHtmlEscaped() + QStringLiteral("</li>");
        c += QStringLiteral("</ul>");
    }
    add(tr("Controller"), c);

    add(tr("On the bed"),
        tr("The design covers X %1–%2 mm and Y %3–%4 mm of the %5 × %6 mm bed (%7 × %8 mm).")
            .arg(mm(job.placement.xMm), mm(job.placement.xMm + job.placement.widthMm), mm(job.placement.yMm),
                 mm(job.placement.yMm + job.heightMm), mm(job.profile.bedWidthMm, 0), mm(job.profile.bedHeightMm, 0),
                 mm(job.placement.widthMm), mm(job.heightMm)));

    QString inks = QStringLiteral("<table cellspacing='0' cellpadding='3'><tr><th align='left'>#</th><th align='left'>") + tr("Ink") +
                   QStringLiteral("</th><th align='right'>") + tr("Time") + QStringLiteral("</th><th align='right'>") + tr("Tattooing") +
                   QStringLiteral("</th><th align='right'>") + tr("Onto and off the skin") + QStringLiteral("</th><th align='right'>") +
                   tr("Hovering") + QStringLiteral("</th></tr>");
    for (std::size_t k = 0; k < job.inks.size(); ++k) {
        const JobInk& i = job.inks[k];
        inks += QStringLiteral("<tr><td>%1</td><td>%2</td><td align='right'>%3</td><td align='right'>%4</td><td align='right'>%5</td><td align='right'>%6</td></tr>")
                    .arg(k + 1)
                    .arg(QString::fromStdString(i.name).toHtmlEscaped(), formatDuration(i.estimatedSeconds), formatDuration(i.time.tattooing),
                         formatDuration(i.time.z), formatDuration(i.time.hovering));
    }
    inks += QStringLiteral("</table>");
    const MachineTime t = job.machineTime();
    inks += QStringLiteral("<p>") +
            tr("<b>About %1 of machine time</b> (travel and spin-up %2), plus applying and cleaning each ink: %3 pauses.")
                .arg(formatDuration(job.estimatedSeconds()), formatDuration(t.travel + t.spinUp + t.dwell))
                .arg(t.pauses) +
            QStringLiteral("</p>");
    if (!controller.estimate.isEmpty())
        inks += QStringLiteral("<p><b>") + tr("On the connected controller: %1.").arg(controller.estimate.toHtmlEscaped()) +
                QStringLiteral("</b></p>");
    add(tr("Inks, in order"), inks);

    QString needle = tr("Surface: %1.").arg(job.heightMap ? tr("height map %1").arg(QString::fromStdString(job.heightMap->source).toHtmlEscaped())
                                                          : tr("flat, no height map: work zero is the skin surface"));
    needle += QStringLiteral("<br>") + tr("Liftoff %1–%2 mm, safe height %3 mm, tattooing at %4 mm/s.")
                                           .arg(mm(job.profile.liftoff.minMm, 2), mm(job.profile.liftoff.maxMm, 2), mm(job.profile.safeHeightMm, 1),
                                                mm(job.profile.tattooFeedMmPerMin / 60.0, 1));
    if (job.trace)
        needle += QStringLiteral("<br>") + tr("Trace: ink %1 at %2 mm, about %3 mm long.")
                                               .arg(QString::fromStdString(job.trace->inkId).toHtmlEscaped(), mm(job.trace->liftoffMm, 2), mm(job.trace->lengthMm, 1));
    add(tr("Needle and surface"), needle);
    if (!note.isEmpty()) add(tr("This job before"), note.toHtmlEscaped());

    // The operator's checklist.
    auto* checks = new QGroupBox(tr("Checklist"), body);
    auto* cl = new QVBoxLayout(checks);
    const QString first = job.inks.empty() ? QString() : QString::fromStdString(job.inks.front().name);
    for (const QString& item : {tr("Work zero is set on the skin surface at the design's origin"), tr("The skin is fixed and cannot move"),
                                tr("The first ink (%1) is in the cartridge").arg(first)}) {
        auto* box = new QCheckBox(item, checks);
        connect(box, &QCheckBox::toggled, this, &PreflightDialog::refresh);
        cl->addWidget(box);
        m_checks << box;
    }
    v->addWidget(checks);
    v->addStretch(1);

    auto* scroll = new QScrollArea(this);
    scroll->setWidget(body);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    top->addWidget(scroll, 1);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Cancel, this);
    m_start = buttons->addButton(tr("&Start Tattooing"), QDialogButtonBox::AcceptRole);
    m_start->setObjectName(QStringLiteral("startTattooing"));
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    top->addWidget(buttons);
    buttons->button(QDialogButtonBox::Cancel)->setDefault(true);
    refresh();
    resize(640, 620);
}

bool PreflightDialog::canStart() const {
    if (m_refused) return false;
    for (const QCheckBox* c : m_checks)
        if (!c->isChecked()) return false;
    return true;
}

void PreflightDialog::refresh() {
    m_start->setEnabled(canStart());
    m_start->setToolTip(m_refused ? tr("The controller refuses this job (see above)")
                                  : canStart() ? QString() : tr("Tick every item of the checklist first"));
}

void PreflightDialog::tickAll() {
    for (QCheckBox* c : m_checks) c->setChecked(true);
}

QString PreflightDialog::text() const {
    QStringList out;
    for (int k = 0; k < m_sections.size(); ++k)
        out << m_titles[k] << QTextDocumentFragment::fromHtml(m_sections[k]->text()).toPlainText();
    for (const QCheckBox* c : m_checks) out << c->text();
    return out.join(QLatin1Char('\n'));
}

} // namespace skinscreen::ui
