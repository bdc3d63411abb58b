#include "machinepanel.h"
#include "preflightdialog.h"
#include "toolpathview.h"
#include "errortext.h"

#include "fabricationtask.h"

#include <skinscreen/io/files.h>

#include <QLocale>
#include <QComboBox>
#include <QDateTime>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSerialPortInfo>
#include <QSettings>
#include <QShortcut>
#include <QTabWidget>
#include <QVBoxLayout>

namespace skinscreen::ui {

MachinePanel::MachinePanel(QWidget* parent) : QWidget(parent), m_connection(std::make_unique<MachineConnection>()) {
    setObjectName(QStringLiteral("machinePanel"));
    auto* v = new QVBoxLayout(this);
    buildConnectionRows(v);
    buildJogPad(v);
    buildJobRows(v);
    buildRunControls(v);
    buildTabs(v);
    wireWorker();
    // The port and baud rate that connected last time (Candle and UGS remember them too).
    const QSettings settings;
    m_ports->setCurrentText(settings.value(QStringLiteral("machine/port")).toString());
    if (const int i = m_baud->findData(settings.value(QStringLiteral("machine/baud"), 115200).toInt()); i >= 0) m_baud->setCurrentIndex(i);
    refreshPorts();
}

// The port, baud rate and Connect; the state, position and active input pins.
void MachinePanel::buildConnectionRows(QVBoxLayout* v) {
    auto* portRow = new QHBoxLayout;
    m_ports = new QComboBox(this);
    m_ports->setEditable(true);
    m_ports->setMinimumContentsLength(14);
    m_baud = new QComboBox(this);
    for (int b : {115200, 250000, 57600, 38400, 19200, 9600}) m_baud->addItem(QString::number(b), b);
    auto* refresh = new QPushButton(tr("↻"), this);
    refresh->setToolTip(tr("Refresh the port list"));
    m_connect = new QPushButton(tr("Connect"), this);
    portRow->addWidget(m_ports, 1);
    portRow->addWidget(m_baud);
    portRow->addWidget(refresh);
    portRow->addWidget(m_connect);
    v->addLayout(portRow);
    m_state = new QLabel(tr("Disconnected"), this);
    m_position = new QLabel(QStringLiteral("X —  Y —  Z —"), this);
    QFont big = m_state->font();
    big.setBold(true);
    m_state->setFont(big);
    v->addWidget(m_state);
    v->addWidget(m_position);
    m_pins = new QLabel(this);
    m_pins->setStyleSheet(QStringLiteral("color: #c62828; font-weight: bold;"));
    m_pins->setVisible(false);
    v->addWidget(m_pins);

    connect(refresh, &QPushButton::clicked, this, &MachinePanel::refreshPorts);
    connect(m_connect, &QPushButton::clicked, this, [this] {
        if (m_connected) m_connection->call([w = m_connection->worker()] { w->closePort(); });
        else connectTo(m_ports->currentText(), m_baud->currentData().toInt());
    });
}

// The jog pad, Home, Unlock and Set Work Zero.
void MachinePanel::buildJogPad(QVBoxLayout* v) {
    // Jog pad: a jog runs while its button is held and is cancelled on release. Laid out as
    // Candle, UGS and LaserGRBL lay theirs: Y+ (away from the operator) on top, Z+ (up) on top.
    auto* pad = new QGridLayout;
    struct J { const char* label; const char* name; int row, col; double dx, dy, dz; };
    const J jogs[] = {{"Y+", "jogYPlus", 0, 1, 0, 1, 0},   {"X−", "jogXMinus", 1, 0, -1, 0, 0}, {"X+", "jogXPlus", 1, 2, 1, 0, 0},
                      {"Y−", "jogYMinus", 2, 1, 0, -1, 0}, {"Z+", "jogZPlus", 0, 3, 0, 0, 1},   {"Z−", "jogZMinus", 2, 3, 0, 0, -1}};
    for (const J& j : jogs) {
        auto* b = new QPushButton(QString::fromUtf8(j.label), this);
        b->setObjectName(QString::fromLatin1(j.name));
        b->setToolTip(tr("Hold to jog %1; release to stop").arg(QString::fromUtf8(j.label)));
        b->setAutoRepeat(false);
        pad->addWidget(b, j.row, j.col);
        connect(b, &QPushButton::pressed, this, [this, j] { startJog(j.dx, j.dy, j.dz); });
        connect(b, &QPushButton::released, this, [this] { m_connection->call([w = m_connection->worker()] { w->jogCancel(); }); });
        m_manual.push_back(b);
    }
    m_jogFeed = new QDoubleSpinBox(this);
    m_jogFeed->setRange(0.1, 50);
    m_jogFeed->setValue(5);
    m_jogFeed->setSuffix(tr(" mm/s"));
    pad->addWidget(new QLabel(tr("Jog speed:"), this), 3, 0, 1, 2);
    pad->addWidget(m_jogFeed, 3, 2, 1, 2);
    v->addLayout(pad);
    auto* row = new QHBoxLayout;
    auto* home = new QPushButton(tr("Home"), this);
    auto* unlock = new QPushButton(tr("Unlock"), this);
    auto* zero = new QPushButton(tr("Set Work Zero"), this);
    zero->setToolTip(tr("Make the needle's current position X0 Y0 Z0 (touch the skin surface first)"));
    for (QPushButton* b : {home, unlock, zero}) {
        row->addWidget(b);
        m_manual.push_back(b);
    }
    v->addLayout(row);
    connect(home, &QPushButton::clicked, this, [this] { m_connection->call([w = m_connection->worker()] { w->home(); }); });
    connect(unlock, &QPushButton::clicked, this, [this] { m_connection->call([w = m_connection->worker()] { w->unlock(); }); });
    zero->setObjectName(QStringLiteral("setWorkZeroButton"));
    connect(zero, &QPushButton::clicked, this, [this] {
        if (!m_connected) {
            m_log->appendPlainText(tr("Connect to the machine first."));
            return;
        }
        m_connection->call([w = m_connection->worker()] { w->setWorkZero(); });
        // It said nothing before (issue 31, item 12): say what it did, and the position reads 0 next.
        m_log->appendPlainText(tr("Work zero set where the needle is: X, Y and Z read 0 from here (G10 L20 P1); the job's "
                                  "placement on the bed is measured from this point."));
    });

}

// The job line, Load / Tattoo / Resume, the checks before the needle and the bed view.
void MachinePanel::buildJobRows(QVBoxLayout* v) {
    m_jobLabel = new QLabel(tr("No job: prepare one (Tools ▸ Prepare Tattoo Job) or load a job file."), this);
    m_jobLabel->setWordWrap(true);
    v->addWidget(m_jobLabel);
    auto* jobRow = new QHBoxLayout;
    auto* load = new QPushButton(tr("Load Job…"), this);
    m_tattoo = new QPushButton(tr("Tattoo…"), this);
    m_resume = new QPushButton(tr("Resume…"), this);
    m_resume->setObjectName(QStringLiteral("resumeButton"));
    m_resume->setEnabled(false);
    jobRow->addWidget(load);
    jobRow->addWidget(m_tattoo);
    jobRow->addWidget(m_resume);
    v->addLayout(jobRow);
    m_manual.push_back(load);
    // Checks before the needle: the outline on the skin, the route in the air, the controller's
    // own parse of every line (check mode).
    auto* checkRow = new QHBoxLayout;
    auto* frameButton = new QPushButton(tr("Frame"), this);
    frameButton->setToolTip(tr("Trace the outline of where the job tattoos at the safe height, gun off"));
    m_frameShape = new QComboBox(this);
    m_frameShape->addItem(tr("Bounding box"), int(FrameShape::BoundingBox));
    m_frameShape->addItem(tr("Convex hull"), int(FrameShape::ConvexHull));
    auto* air = new QPushButton(tr("Air Run"), this);
    air->setToolTip(tr("Run the whole job at the safe height with the gun off: the route and its time"));
    auto* dry = new QPushButton(tr("Dry Run ($C)"), this);
    dry->setToolTip(tr("Stream the job in GRBL's check mode: the controller parses every line, nothing moves"));
    checkRow->addWidget(frameButton);
    checkRow->addWidget(m_frameShape);
    checkRow->addWidget(air);
    checkRow->addWidget(dry);
    v->addLayout(checkRow);
    for (QPushButton* b : {frameButton, air, dry}) m_manual.push_back(b);
    connect(frameButton, &QPushButton::clicked, this, [this] { frame(FrameShape(m_frameShape->currentData().toInt())); });
    connect(air, &QPushButton::clicked, this, &MachinePanel::airRun);
    connect(dry, &QPushButton::clicked, this, &MachinePanel::dryRun);
    m_toolpath = new ToolpathView(this);
    m_toolpath->setObjectName(QStringLiteral("toolpathView"));
    v->addWidget(m_toolpath, 1);
    connect(load, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Load Tattoo Job"), QString(), tr("Tattoo jobs (*.json)"));
        QString e;
        if (!path.isEmpty() && !loadJob(path, &e)) QMessageBox::warning(this, tr("Cannot load the job"), e);
    });
    connect(m_tattoo, &QPushButton::clicked, this, [this] { tattoo(true); });
    connect(m_resume, &QPushButton::clicked, this, &MachinePanel::resumeFromCheckpoint);
}

// While a job runs: progress, time left, GRBL's overrides, feed hold and STOP (Esc).
void MachinePanel::buildRunControls(QVBoxLayout* v) {
    m_progress = new QProgressBar(this);
    m_progress->setRange(0, 1000);
    m_eta = new QLabel(this);
    v->addWidget(m_progress);
    v->addWidget(m_eta);
    m_timeLeft = new QLabel(this);
    m_timeLeft->setWordWrap(true);
    v->addWidget(m_timeLeft);
    // GRBL's real-time overrides: the feed (every G1: tattooing and hovering) and the gun (the
    // spindle output's PWM), as Candle and UGS offer them.
    // Two rows, feed and gun: in one row they made the panel 640 px wide at the least.
    auto* feedRow = new QHBoxLayout;
    auto* gunRow = new QHBoxLayout;
    m_feedOv = new QLabel(this);
    m_gunOv = new QLabel(this);
    feedRow->addWidget(m_feedOv);
    gunRow->addWidget(m_gunOv);
    struct O { const char* label; int step; bool gun; };
    const O ovs[] = {{"−10", -10, false}, {"−1", -1, false}, {"100 %", 0, false}, {"+1", 1, false}, {"+10", 10, false},
                     {"−10", -10, true}, {"100 %", 0, true}, {"+10", 10, true}};
    for (const O& o : ovs) {
        auto* b = new QPushButton(QString::fromUtf8(o.label), this);
        b->setToolTip(o.gun ? tr("Gun speed override (GRBL's spindle override)") : tr("Feed override (GRBL's feed override)"));
        b->setMaximumWidth(56);
        (o.gun ? gunRow : feedRow)->addWidget(b);
        m_overrideButtons.push_back(b);
        connect(b, &QPushButton::clicked, this, [this, o] { o.gun ? overrideGun(o.step) : overrideFeed(o.step); });
    }
    feedRow->addStretch(1);
    gunRow->addStretch(1);
    v->addLayout(feedRow);
    v->addLayout(gunRow);
    updateOverrides();
    auto* holdRow = new QHBoxLayout;
    m_hold = new QPushButton(tr("Feed Hold"), this);
    m_cycle = new QPushButton(tr("Resume Feed"), this);
    holdRow->addWidget(m_hold);
    holdRow->addWidget(m_cycle);
    v->addLayout(holdRow);
    connect(m_hold, &QPushButton::clicked, this, [this] { m_connection->call([w = m_connection->worker()] { w->feedHold(); }); });
    connect(m_cycle, &QPushButton::clicked, this, [this] { m_connection->call([w = m_connection->worker()] { w->cycleStart(); }); });
    m_stop = new QPushButton(tr("STOP"), this);
    m_stop->setObjectName(QStringLiteral("stopButton"));
    m_stop->setMinimumHeight(64);
    m_stop->setStyleSheet(QStringLiteral("QPushButton { background: #c62828; color: white; font-size: 22px; font-weight: bold; }"));
    m_stop->setToolTip(tr("Hold, reset and raise the needle (Esc: emergency stop, reset at once)"));
    m_stop->setVisible(false);
    v->addWidget(m_stop);
    auto* esc = new QShortcut(QKeySequence(Qt::Key_Escape), this, nullptr, nullptr, Qt::ApplicationShortcut);
    connect(esc, &QShortcut::activated, this, [this] {
        if (m_running) m_connection->call([w = m_connection->worker()] { w->emergencyStop(); });
    });
    connect(m_stop, &QPushButton::clicked, this, [this] { m_connection->call([w = m_connection->worker()] { w->stop(); }); });
}

// Messages, the console and the controller's settings.
void MachinePanel::buildTabs(QVBoxLayout* v) {
    auto* tabs = new QTabWidget(this);
    m_log = new QPlainTextEdit(this);
    m_log->setReadOnly(true);
    m_log->setMaximumBlockCount(500);
    m_console = new MachineConsole(this);
    m_settingsView = new ControllerSettingsView(this);
    tabs->addTab(m_log, tr("Messages"));
    tabs->addTab(m_console, tr("Console"));
    tabs->addTab(m_settingsView, tr("Controller Settings"));
    v->addWidget(tabs, 1);
    connect(m_console, &MachineConsole::commandEntered, this, [this](const QString& line) {
        m_connection->call([w = m_connection->worker(), line] { w->sendLine(line); });
    });
    connect(m_settingsView, &ControllerSettingsView::refreshRequested, this,
            [this] { m_connection->call([w = m_connection->worker()] { w->readSettings(); }); });
    connect(m_settingsView, &ControllerSettingsView::writeRequested, this, [this](const QStringList& lines) {
        m_log->appendPlainText(tr("Writing %1 into the controller.").arg(lines.join(QStringLiteral(", "))));
        m_connection->call([w = m_connection->worker(), lines] { w->writeSettings(lines); });
    });

}

// What the worker says, shown.
void MachinePanel::wireWorker() {
    GrblWorker* w = m_connection->worker();
    connect(w, &GrblWorker::connected, this, [this](const QString& version, int rx) {
        m_connected = true;
        QSettings settings;
        settings.setValue(QStringLiteral("machine/port"), m_ports->currentText());
        settings.setValue(QStringLiteral("machine/baud"), m_connectedBaud);
        m_connect->setText(tr("Disconnect"));
        m_log->appendPlainText(tr("Connected: GRBL %1, %2-byte receive buffer.").arg(version).arg(rx));
        m_console->setCommandEnabled(!m_running);
        updateOverrides();
        refreshResume();
    });
    connect(w, &GrblWorker::controllerSettings, this, [this](const QMap<int, double>& s) {
        m_controller.clear();
        for (auto it = s.begin(); it != s.end(); ++it) m_controller[it.key()] = it.value();
        m_settingsView->setSettings(m_controller);
        refreshJobLabel();
    });
    connect(w, &GrblWorker::workOffset, this, [this](double x, double y, double z) { m_wco = std::array<double, 3>{x, y, z}; });
    connect(w, &GrblWorker::pinsChanged, this, [this](const QString& pins) {
        m_pinsText = pins;
        m_pins->setText(tr("Active inputs: %1").arg(pins));
        m_pins->setVisible(!pins.isEmpty());
        if (!pins.isEmpty()) m_log->appendPlainText(tr("Active inputs: %1").arg(pins));
    });
    connect(w, &GrblWorker::disconnected, this, [this](const QString& why) {
        m_connected = false;
        m_controller.clear();
        m_wco.reset();
        m_lastPosition.reset();
        m_pinsText.clear();
        m_pins->setVisible(false);
        m_connect->setText(tr("Connect"));
        m_state->setText(tr("Disconnected"));
        m_log->appendPlainText(why);
        m_settingsView->setSettings({});
        refreshJobLabel();
        m_console->setCommandEnabled(false);
        m_overrides = {100, 100, 100};
        updateOverrides();
        refreshResume();
    });
    connect(w, &GrblWorker::stateChanged, this, [this](const QString& s) { m_state->setText(s); });
    connect(w, &GrblWorker::position, this, [this](double x, double y, double z) {
        m_toolpath->setToolPosition(QPointF(x, y)); // work coordinates, as the job's
        m_position->setText(QStringLiteral("X %1  Y %2  Z %3").arg(QLocale().toString(x, 'f', 3)).arg(QLocale().toString(y, 'f', 3)).arg(QLocale().toString(z, 'f', 3)));
        // The estimate's travel to the start follows the needle while nothing runs (jogged or
        // homed), once it has moved a millimetre.
        m_lastPosition = std::array<double, 3>{x, y, z};
        const auto& e = m_estimatePosition;
        if (m_run == Run::None && m_job && !m_controller.empty() &&
            (!e || std::hypot(std::hypot((*e)[0] - x, (*e)[1] - y), (*e)[2] - z) > 1.0))
            refreshJobLabel(false);
    });
    connect(w, &GrblWorker::progress, this, [this](double done, qint64 total, double elapsed, double eta, int ink) {
        m_progress->setValue(total ? int(1000 * done / double(total)) : 0);
        if (m_run == Run::Tattoo || m_run == Run::Air) m_toolpath->setInk(ink);
        // Each kind of run says what it is (a dry run showed the frame's "9 of 9 lines" before).
        const qint64 lines = qint64(done);
        switch (m_run) {
        case Run::Dry:
            m_eta->setText(tr("Dry run: %1 of %2 lines checked, %3 elapsed").arg(lines).arg(total).arg(formatDuration(elapsed)));
            break;
        case Run::Frame:
            m_eta->setText(tr("Frame: %1 of %2 lines, %3 elapsed").arg(lines).arg(total).arg(formatDuration(elapsed)));
            break;
        case Run::Air:
            m_eta->setText(tr("Air run: %1 of %2 lines, %3 elapsed, about %4 left")
                               .arg(lines).arg(total).arg(formatDuration(elapsed), formatDuration(eta)));
            break;
        default:
            m_eta->setText(tr("Ink %1: %2 of %3 lines, %4 elapsed, about %5 left")
                               .arg(ink + 1).arg(lines).arg(total).arg(formatDuration(elapsed), formatDuration(eta)));
        }
    });
    connect(w, &GrblWorker::timeLeft, this, [this](const MachineTime& t) {
        m_timeLeft->setText(tr("Left: tattooing %1, onto and off the skin %2, hovering %3, travel and spin-up %4")
                                .arg(formatDuration(t.tattooing), formatDuration(t.z), formatDuration(t.hovering),
                                     formatDuration(t.travel + t.spinUp + t.dwell)));
    });
    connect(w, &GrblWorker::overridesChanged, this, [this](int feed, int rapid, int gun) {
        m_overrides = {feed, rapid, gun};
        updateOverrides();
        m_log->appendPlainText(tr("Overrides: feed %1 %, gun %2 %.").arg(feed).arg(gun));
    });
    connect(w, &GrblWorker::logLine, m_console, &MachineConsole::addLogLine);
    connect(w, &GrblWorker::dryRunFinished, this, [this](bool ok, qint64 checked, const QStringList& refusals, const QString& reason) {
        setRunning(false);
        if (!ok)
            m_dryRunText = tr("The dry run stopped after %1 lines: %2").arg(checked).arg(reason);
        else if (refusals.isEmpty())
            m_dryRunText = tr("Dry run: the controller accepted all %1 lines in check mode.").arg(checked);
        else
            m_dryRunText = tr("Dry run: the controller refused %1 of %2 lines:\n%3")
                               .arg(refusals.size()).arg(checked).arg(refusals.join(QLatin1Char('\n')));
        m_log->appendPlainText(m_dryRunText);
        if (ok && refusals.isEmpty()) emit finished();
        else emit stopped(m_dryRunText);
        if (!m_autoContinue) {
            if (ok && refusals.isEmpty()) QMessageBox::information(this, tr("Dry Run"), m_dryRunText);
            else QMessageBox::warning(this, tr("Dry Run"), m_dryRunText);
        }
    });
    connect(w, &GrblWorker::waitingForInk, this, &MachinePanel::onWaitingForInk);
    connect(w, &GrblWorker::jobFinished, this, [this] {
        const Run run = m_run;
        setRunning(false);
        m_progress->setValue(1000);
        m_log->appendPlainText(run == Run::Frame ? tr("Frame traced.") : run == Run::Air ? tr("Air run finished.") : tr("Job finished."));
        refreshResume(); // the worker has spent the checkpoint
        emit finished();
    });
    connect(w, &GrblWorker::jobStopped, this, &MachinePanel::onStopped);
    connect(w, &GrblWorker::jobRefused, this, [this](const QString& reason) {
        setRunning(false);
        m_log->appendPlainText(reason);
        emit stopped(reason);
        if (!m_autoContinue) QMessageBox::warning(this, tr("Job not started"), reason);
    });
    connect(w, &GrblWorker::message, this, [this](const QString& m) { m_log->appendPlainText(m); });
}

MachinePanel::~MachinePanel() = default;

void MachinePanel::setJogSpeed(double mmPerS) { m_jogFeed->setValue(mmPerS); }

void MachinePanel::startJog(double dx, double dy, double dz) {
    if (m_running) return;
    const double f = m_jogFeed->value() * 60.0;
    // Far enough to keep moving while held; the release cancels it, GRBL's soft limits bound it.
    m_connection->call([w = m_connection->worker(), dx, dy, dz, f] { w->jog(dx * 50, dy * 50, dz * 5, dz != 0 ? std::min(f, 120.0) : f); });
}

void MachinePanel::keyPressEvent(QKeyEvent* e) {
    if (e->isAutoRepeat()) return;
    switch (e->key()) {
    case Qt::Key_Left: startJog(-1, 0, 0); return;
    case Qt::Key_Right: startJog(1, 0, 0); return;
    case Qt::Key_Up: startJog(0, 1, 0); return; // as the pad: Y+ up
    case Qt::Key_Down: startJog(0, -1, 0); return;
    case Qt::Key_PageUp: startJog(0, 0, 1); return;
    case Qt::Key_PageDown: startJog(0, 0, -1); return;
    default: QWidget::keyPressEvent(e);
    }
}

void MachinePanel::keyReleaseEvent(QKeyEvent* e) {
    if (e->isAutoRepeat()) return;
    switch (e->key()) {
    case Qt::Key_Left: case Qt::Key_Right: case Qt::Key_Up: case Qt::Key_Down: case Qt::Key_PageUp: case Qt::Key_PageDown:
        m_connection->call([w = m_connection->worker()] { w->jogCancel(); });
        return;
    default: QWidget::keyReleaseEvent(e);
    }
}

void MachinePanel::refreshPorts() {
    const QString current = m_ports->currentText();
    m_ports->clear();
    for (const QSerialPortInfo& p : QSerialPortInfo::availablePorts())
        m_ports->addItem(p.systemLocation(), p.description());
    if (!current.isEmpty()) m_ports->setCurrentText(current);
}

void MachinePanel::connectTo(const QString& port, int baud) {
    m_ports->setCurrentText(port);
    m_connectedBaud = baud;
    m_log->appendPlainText(tr("Connecting to %1…").arg(port));
    m_connection->call([w = m_connection->worker(), port, baud] { w->openPort(port, baud); });
}

QString MachinePanel::jobText() const { return m_jobLabel->text(); }

QString MachinePanel::progressText() const { return m_eta->text(); }

QString MachinePanel::logText() const { return m_log->toPlainText(); }

QString MachinePanel::positionText() const { return m_position->text(); }

void MachinePanel::setJob(std::shared_ptr<const TattooJob> job, const QString& path) {
    m_job = std::move(job);
    m_toolpath->setJob(m_job);
    m_jobPath = path;
    m_checkpointPath.clear();
    refreshResume();
    refreshJobLabel();
}

QString MachinePanel::controllerEstimateText() const { return m_controllerEstimate; }

QString MachinePanel::computeControllerEstimate() const {
    if (!m_job || m_controller.empty()) return QString();
    // Issue 32: the time on the controller in use ($110-$112, $120-$122, $11) from where the
    // machine stands, beside the profile's computed the same way, where they differ (GRBL's
    // stock Z rates double a small job's time).
    grbl::ControllerEstimate e;
    e.controllerSeconds = m_jobSecondsHere;
    e.profileSeconds = m_jobSecondsProfile;
    if (m_estimatePosition) {
        e.travelToStartSeconds = travelToStart(*m_job, m_onController, *m_estimatePosition).total();
        e.controllerSeconds += e.travelToStartSeconds;
        e.profileSeconds += travelToStart(*m_job, m_job->profile, *m_estimatePosition).total();
    }
    if (!e.differs()) return QString();
    return tr("about %1 on this controller; the profile says %2").arg(formatDuration(e.controllerSeconds), formatDuration(e.profileSeconds));
}

void MachinePanel::refreshJobLabel(bool replan) {
    // Replanned here only (a new job, the controller's settings read or gone), not per use.
    if (replan && m_job && !m_controller.empty()) {
        m_onController = grbl::profileOnController(m_job->profile, m_controller);
        m_jobSecondsHere = estimateJobTime(*m_job, m_onController).total();
        m_jobSecondsProfile = estimateJobTime(*m_job, m_job->profile).total();
    }
    m_estimatePosition = m_lastPosition;
    m_controllerEstimate = computeControllerEstimate();
    if (!m_job) {
        m_jobLabel->setText(tr("No job."));
        return;
    }
    const QString& here = m_controllerEstimate;
    m_jobLabel->setText(here.isEmpty() ? tr("Job: %1 (%2 inks, about %3)").arg(QFileInfo(m_jobPath).fileName()).arg(m_job->inks.size())
                                             .arg(formatDuration(m_job->estimatedSeconds()))
                                       : tr("Job: %1 (%2 inks, %3)").arg(QFileInfo(m_jobPath).fileName()).arg(m_job->inks.size()).arg(here));
}

bool MachinePanel::loadJob(const QString& path, QString* error) {
    auto job = loadJobFile(path.toStdString());
    if (!job) {
        if (error) *error = errorText(job.error());
        return false;
    }
    setJob(std::make_shared<const TattooJob>(std::move(*job)), path);
    const QString cp = QString::fromStdString(grbl::checkpointPathFor(path.toStdString()));
    if (QFileInfo::exists(cp)) m_checkpointPath = cp;
    refreshResume();
    return true;
}

MachinePanel::ControllerReview MachinePanel::reviewJob() const {
    ControllerReview r;
    if (!m_job) return r;
    if (Status s = checkJobWithin(*m_job, m_profile); !s) r.refusals << errorText(s.error());
    if (!m_connected || m_controller.empty()) return r;
    r.checked = true;
    const grbl::ControllerCheck c = grbl::checkJobAgainstController(*m_job, m_controller, m_wco);
    for (const Message& s : c.refusals) r.refusals << translated(s);
    for (const Message& s : c.warnings) r.warnings << translated(s);
    return r;
}

QString MachinePanel::preflightText() const {
    if (!m_job) return QString();
    const TattooJob& j = *m_job;
    QStringList inks;
    for (const JobInk& i : j.inks)
        inks << tr("%1 (%2: tattooing %3, onto and off the skin %4, hovering %5)")
                    .arg(QString::fromStdString(i.name), formatDuration(i.estimatedSeconds), formatDuration(i.time.tattooing),
                         formatDuration(i.time.z), formatDuration(i.time.hovering));
    const ControllerReview review = reviewJob();
    QString controller;
    if (!review.refusals.isEmpty())
        controller = tr("<b style='color:#c62828'>This job will not run:</b> %1<br>").arg(review.refusals.join(QStringLiteral("; ")).toHtmlEscaped());
    if (!review.checked)
        controller += tr("Controller: not connected; its settings are checked when the job starts.<br>");
    else if (review.warnings.isEmpty())
        controller += tr("Controller: its travel, rates and accelerations ($$) fit the job.<br>");
    else
        controller += tr("Controller notes (timing): %1<br>").arg(review.warnings.join(QStringLiteral("; ")).toHtmlEscaped());
    const MachineTime t = j.machineTime();
    const QString split = tr("Machine time by what it does: tattooing %1, onto and off the skin %2, hovering %3, travel and spin-up %4; "
                             "%5 operator pauses (not in the time)<br>")
                              .arg(formatDuration(t.tattooing), formatDuration(t.z), formatDuration(t.hovering),
                                   formatDuration(t.travel + t.spinUp + t.dwell))
                              .arg(t.pauses);
    QString trace;
    if (j.trace)
        trace = tr("Trace: ink %1 at %2 mm, about %3 mm long and %4 mm wide (%5 squares)%6<br>")
                    .arg(QString::fromStdString(j.trace->inkId)).arg(QLocale().toString(j.trace->liftoffMm, 'f', 2)).arg(QLocale().toString(j.trace->lengthMm, 'f', 1))
                    .arg(QLocale().toString(j.trace->widthMm, 'f', 2)).arg(QLocale().toString(j.trace->squares, 'f', 1))
                    .arg(j.trace->resistanceOhm > 0 ? tr(", about %1 Ω when cured").arg(QLocale().toString(j.trace->resistanceOhm, 'f', 0)) : QString());
    return controller + tr("<b>Pre-flight</b><br>") + split + trace + tr("Design on the bed: X %1–%2 mm, Y %3–%4 mm (bed %5 × %6 mm)<br>"
              "Ink order: %7<br>Estimated machine time: %8 (plus applying and cleaning each ink)<br>"
              "Surface: %9<br>Liftoff %10–%11 mm, safe height %12 mm, speed %13 mm/s<br><br>"
              "Is work zero set on the skin surface, the skin fixed, and the first ink applied?")
        .arg(QLocale().toString(j.placement.xMm, 'f', 1)).arg(QLocale().toString(j.placement.xMm + j.placement.widthMm, 'f', 1))
        .arg(QLocale().toString(j.placement.yMm, 'f', 1)).arg(QLocale().toString(j.placement.yMm + j.heightMm, 'f', 1))
        .arg(j.profile.bedWidthMm).arg(j.profile.bedHeightMm)
        .arg(inks.join(QStringLiteral(" → ")))
        .arg(formatDuration(j.estimatedSeconds()))
        .arg(j.heightMap ? tr("height map %1").arg(QString::fromStdString(j.heightMap->source)) : tr("flat, no height map"))
        .arg(j.profile.liftoff.minMm).arg(j.profile.liftoff.maxMm).arg(j.profile.safeHeightMm)
        .arg(QLocale().toString(j.profile.tattooFeedMmPerMin / 60.0, 'f', 1));
}

void MachinePanel::tattoo(bool confirm) {
    if (!m_job) {
        QMessageBox::information(this, tr("Tattoo"), tr("Prepare a job first (Tools ▸ Prepare Tattoo Job) or load one."));
        return;
    }
    if (!m_connected) {
        QMessageBox::information(this, tr("Tattoo"), tr("Connect to the machine first."));
        return;
    }
    if (const ControllerReview review = reviewJob(); !review.refusals.isEmpty()) {
        const QString reason = tr("The job was not started: %1").arg(review.refusals.join(QStringLiteral("; ")));
        m_log->appendPlainText(reason);
        emit stopped(reason);
        if (confirm) QMessageBox::warning(this, tr("Job not started"), reason);
        return;
    }
    QString note;
    if (canResume())
        note = tr("This job stopped part-way and can be resumed (Resume). Tattoo starts it again from its first line, "
                  "and its checkpoint is then spent.");
    else if (QString unused; m_job && !m_checkpointPath.isEmpty())
        if (const auto cp = readCheckpoint(&unused); cp && cp->designSha1 == m_job->designSha1 && cp->status != grbl::Checkpoint::Status::Stopped)
            note = tr("This job was tattooed before (%1). Tattoo starts it again from its first line, over what it tattooed.")
                       .arg(translated(*grbl::resumeRefusal(*m_job, *cp)));
    if (confirm) {
        const ControllerReview review = reviewJob();
        PreflightDialog d(*m_job, m_jobPath.isEmpty() ? tr("this job") : QFileInfo(m_jobPath).fileName(),
                          {review.refusals, review.warnings, review.checked, controllerEstimateText()}, note, this);
        emit preflightShown(&d);
        if (d.exec() != QDialog::Accepted) return;
    }
    m_run = Run::Tattoo;
    setRunning(true);
    m_connection->call([w = m_connection->worker(), job = m_job, path = m_jobPath] { w->startJob(job, path); });
}

std::optional<grbl::Checkpoint> MachinePanel::readCheckpoint(QString* why) const {
    auto text = readTextFile(m_checkpointPath.toStdString(), 1u << 20);
    if (!text) {
        if (why) *why = errorText(text.error());
        return std::nullopt;
    }
    auto cp = grbl::Checkpoint::fromJson(*text);
    if (!cp && why) *why = tr("The checkpoint %1 cannot be read.").arg(m_checkpointPath);
    return cp;
}

bool MachinePanel::canResume(QString* whyNot) const {
    QString why;
    bool ok = false;
    if (!m_job || m_checkpointPath.isEmpty()) why = tr("There is no stopped job to resume.");
    else if (m_running) why = tr("A run is in progress.");
    else if (const auto cp = readCheckpoint(&why); !cp) {
    } else if (cp->status == grbl::Checkpoint::Status::Finished && cp->designSha1 == m_job->designSha1) {
        const QDateTime at = QDateTime::fromString(QString::fromStdString(cp->statusTime), Qt::ISODate);
        why = tr("The job finished (%1): its checkpoint is spent, and resuming would tattoo it again.")
                  .arg(at.isValid() ? QLocale().toString(at.toLocalTime(), QLocale::ShortFormat) : tr("time unknown"));
    } else if (const auto refusal = grbl::resumeRefusal(*m_job, *cp)) {
        why = tr("Cannot resume: %1.").arg(translated(*refusal));
    } else if (!m_connected) {
        why = tr("Connect to the machine the job stopped on to resume it.");
    } else {
        ok = true;
    }
    if (whyNot) *whyNot = why;
    return ok;
}

void MachinePanel::refreshResume() {
    QString why;
    const bool ok = canResume(&why);
    m_resume->setEnabled(ok);
    m_resume->setToolTip(ok ? tr("Continue the stopped job where it stopped") : why);
}

void MachinePanel::resumeFromCheckpoint() {
    QString why;
    if (!canResume(&why)) {
        // A finished job, a used checkpoint, no machine: say so and send nothing.
        refreshResume();
        m_log->appendPlainText(why);
        emit stopped(why);
        if (!m_autoContinue) QMessageBox::information(this, tr("Resume"), why);
        return;
    }
    const auto cp = readCheckpoint(&why);
    const grbl::ResumePlan plan = grbl::resumePlan(*m_job, *cp);
    const JobInk& ink = m_job->inks[std::size_t(plan.ink)];
    const QString question =
        tr("Resume ink %1 of %2 (%3) at line %4 of %5?\n\nIt stopped because: %6\n\nThe needle travels at the safe height "
           "to where it stopped; you will be asked to re-apply %3 before it tattoos again.")
            .arg(plan.ink + 1).arg(m_job->inks.size()).arg(QString::fromStdString(ink.name))
            .arg(QLocale().toString(qulonglong(plan.fromLine + 1))).arg(QLocale().toString(qulonglong(ink.gcode.size())))
            .arg(cp->reason.empty() ? tr("unknown") : QString::fromStdString(cp->reason));
    QString text = question;
    if (plan.possibleGapMm > 0)
        text += tr("\nUp to %1 mm of the path may be left untattooed near the stop (touch it up).").arg(QLocale().toString(plan.possibleGapMm, 'f', 2));
    if (!m_autoContinue && QMessageBox::question(this, tr("Resume"), text, QMessageBox::Yes | QMessageBox::Cancel,
                                                 QMessageBox::Cancel) != QMessageBox::Yes)
        return;
    m_run = Run::Tattoo;
    setRunning(true);
    m_connection->call([w = m_connection->worker(), job = m_job, path = m_jobPath, c = *cp, cpPath = m_checkpointPath] {
        w->resumeJob(job, path, c, cpPath);
    });
}

bool MachinePanel::readyForRun(const QString& title) {
    if (!m_job) {
        QMessageBox::information(this, title, tr("Prepare a job first (Tools ▸ Prepare Tattoo Job) or load one."));
        return false;
    }
    if (!m_connected) {
        QMessageBox::information(this, title, tr("Connect to the machine first."));
        return false;
    }
    return !m_running;
}

void MachinePanel::frame(FrameShape shape) {
    if (!readyForRun(tr("Frame"))) return;
    m_run = Run::Frame;
    setRunning(true);
    m_log->appendPlainText(shape == FrameShape::ConvexHull ? tr("Framing the job (convex hull) at the safe height, gun off…")
                                                           : tr("Framing the job (bounding box) at the safe height, gun off…"));
    m_connection->call([w = m_connection->worker(), job = m_job, shape] { w->frame(job, shape); });
}

void MachinePanel::airRun() {
    if (!readyForRun(tr("Air Run"))) return;
    m_run = Run::Air;
    setRunning(true);
    m_log->appendPlainText(tr("Air run: the whole job at the safe height, gun off…"));
    m_connection->call([w = m_connection->worker(), job = m_job] { w->airRun(job); });
}

void MachinePanel::dryRun() {
    if (!readyForRun(tr("Dry Run"))) return;
    m_run = Run::Dry;
    m_dryRunText.clear();
    setRunning(true);
    m_log->appendPlainText(tr("Dry run in check mode ($C): nothing moves…"));
    m_connection->call([w = m_connection->worker(), job = m_job] { w->dryRun(job); });
}

void MachinePanel::overrideFeed(int step) {
    m_connection->call([w = m_connection->worker(), step] { w->overrideFeed(step); });
}

void MachinePanel::overrideGun(int step) {
    m_connection->call([w = m_connection->worker(), step] { w->overrideGun(step); });
}

void MachinePanel::updateOverrides() {
    m_feedOv->setText(tr("Feed %1 %").arg(m_overrides[0]));
    m_gunOv->setText(tr("Gun %1 %").arg(m_overrides[2]));
    for (QPushButton* b : m_overrideButtons) b->setEnabled(m_connected);
}

QString MachinePanel::timeLeftText() const { return m_timeLeft->text(); }

void MachinePanel::setRunning(bool on) {
    if (!on) m_run = Run::None;
    if (on && !m_running) { // a new run: nothing of the last one's progress stays
        m_progress->setValue(0);
        m_eta->setText(tr("Starting…"));
    }
    m_running = on;
    m_console->setCommandEnabled(!on && m_connected);
    m_stop->setVisible(on);
    m_tattoo->setEnabled(!on);
    refreshResume();
    for (QPushButton* b : m_manual) b->setEnabled(!on);
}

bool MachinePanel::stopButtonVisible() const { return !m_stop->isHidden(); }

QString MachinePanel::stateText() const { return m_state->text(); }

QString MachinePanel::portText() const { return m_ports->currentText(); }

void MachinePanel::onWaitingForInk(int ink, const QString& name, const QString& message) {
    m_log->appendPlainText(tr("Ink %1 (%2): %3").arg(ink + 1).arg(name, message));
    if (!m_autoContinue &&
        QMessageBox::question(this, tr("Ink %1 of %2: %3").arg(ink + 1).arg(m_job ? m_job->inks.size() : 0).arg(name), message,
                              QMessageBox::Ok | QMessageBox::Abort, QMessageBox::Ok) != QMessageBox::Ok) {
        m_connection->call([w = m_connection->worker()] { w->stop(); });
        return;
    }
    m_connection->call([w = m_connection->worker()] { w->continueWithInk(); });
}

void MachinePanel::setMachineProfile(const MachineProfile& profile) {
    m_profile = profile;
    m_settingsView->setMachineProfile(profile);
    m_connection->call([w = m_connection->worker(), profile] { w->setMachineProfile(profile); });
}

void MachinePanel::onStopped(const QString& reason, const QString& checkpoint, double gap) {
    if (m_run == Run::Frame || m_run == Run::Air) { // nothing was tattooed: the job's own checkpoint stays
        const QString text = tr("The %1 stopped: %2\nThe gun is off and the needle raised.")
                                 .arg(m_run == Run::Frame ? tr("frame") : tr("air run"), reason);
        setRunning(false);
        m_log->appendPlainText(text);
        emit stopped(reason);
        if (!m_autoContinue) QMessageBox::warning(this, tr("Stopped"), text);
        return;
    }
    m_checkpointPath = checkpoint;
    setRunning(false);
    QString text = tr("The job stopped: %1\nThe gun is off and the needle raised.").arg(reason);
    if (!checkpoint.isEmpty()) {
        text += tr("\nA checkpoint was saved; fix the cause, then press Resume to continue where it stopped.");
        if (gap > 0) text += tr("\nUp to %1 mm of the path may be left untattooed near the stop (touch it up).").arg(QLocale().toString(gap, 'f', 2));
    }
    m_log->appendPlainText(text);
    emit stopped(reason);
    if (!m_autoContinue) QMessageBox::warning(this, tr("Job stopped"), text);
}

} // namespace skinscreen::ui
