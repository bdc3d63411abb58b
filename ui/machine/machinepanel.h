#pragma once
// The machine panel: port, connect, state, position, jog pad, home / unlock / zero, and Tattoo,
// which first shows a pre-flight summary and needs confirmation. While a job runs a big Stop
// button is always visible (Esc is the emergency stop). Ink changes and stops are shown with
// what to do next; a stopped job can be resumed from its checkpoint.

#include "grblworker.h"
#include "machineconsole.h"

#include <QWidget>

#include <memory>
#include <optional>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;

class QVBoxLayout;

namespace skinscreen::ui {

class MachinePanel : public QWidget {
    Q_OBJECT
public:
    explicit MachinePanel(QWidget* parent = nullptr);
    ~MachinePanel() override;

    MachineConnection& connection() { return *m_connection; }
    void connectTo(const QString& port, int baud = 115200);
    /// The job Tattoo will run (from Prepare Tattoo, or a job file).
    void setJob(std::shared_ptr<const TattooJob> job, const QString& path);
    /// The machine profile in use: jobs are checked against it before their first line.
    void setMachineProfile(const MachineProfile& profile);
    bool loadJob(const QString& path, QString* error = nullptr);
    /// The pre-flight summary shown before Tattoo, with the controller check.
    QString preflightText() const;
    /// The job line: its name, inks and time.
    QString jobText() const;
    /// "about 41 min on this controller; the profile says 24 min" when the connected
    /// controller's rates make the job take another time than the profile's; else empty.
    QString controllerEstimateText() const;
    /// The connected controller's $$ (empty when none is connected).
    const grbl::Settings& controllerSettings() const { return m_controller; }
    /// The job on the bed with the live tool position.
    class ToolpathView* toolpathView() const { return m_toolpath; }
    /// The panel's log (what was done and said), and the work position line.
    QString logText() const;
    QString positionText() const;
    /// The progress line under the bar ("Ink 1: 120 of 774 lines, …", "Dry run: …").
    QString progressText() const;
    /// The job against the machine profile in use and the connected controller's settings
    /// ($130-$132 and $20 refuse; rates, accelerations, $11 and $100-$102 only warn).
    struct ControllerReview {
        QStringList refusals, warnings;
        bool checked = false; ///< the controller's settings were known
    };
    ControllerReview reviewJob() const;
    /// The active input pins as last reported ("" for none).
    QString pinsText() const { return m_pinsText; }
    /// Tattoo: with `confirm`, the pre-flight summary must be accepted first.
    void tattoo(bool confirm = true);
    /// Resume: only a stopped job's checkpoint, on a connected machine; it names the ink and the
    /// line it continues from and asks to confirm (unless auto-continue), then the ink prompt
    /// asks for the ink again before anything tattoos. A finished job's checkpoint is refused.
    void resumeFromCheckpoint();
    /// Whether Resume is offered now, and why not (the button's tooltip).
    bool canResume(QString* whyNot = nullptr) const;
    /// Before the tattoo: trace the outline at the safe height (gun off), run the whole job in
    /// the air, or stream it through GRBL's check mode. None needs the ink or the skin.
    void frame(FrameShape shape);
    void airRun();
    void dryRun();
    /// The result of the last dry run, as shown.
    QString dryRunText() const { return m_dryRunText; }
    /// GRBL's feed and gun overrides during a job (+10, -10, +1, -1; 0 back to 100 %).
    void overrideFeed(int step);
    void overrideGun(int step);
    int feedOverride() const { return m_overrides[0]; }
    int gunOverride() const { return m_overrides[2]; }
    /// What is left of the running job by what the machine does, as shown.
    QString timeLeftText() const;
    MachineConsole* console() const { return m_console; }
    ControllerSettingsView* settingsView() const { return m_settingsView; }
    /// Ink changes are confirmed in a dialog unless this is set (tests).
    void setAutoContinue(bool on) { m_autoContinue = on; }
    void setJogSpeed(double mmPerS);
    bool isRunning() const { return m_running; }
    bool stopButtonVisible() const;
    QString stateText() const;
    /// The port the panel offers to connect to (the last one that connected, at first).
    QString portText() const;

signals:
    void finished();
    void stopped(const QString& reason);
    /// Tattoo's pre-flight is about to be shown (modal); for tests and the guided tour.
    void preflightShown(class PreflightDialog* dialog);

protected:
    /// Arrow keys jog X/Y, Page Up/Down jog Z while held; releasing the key cancels the jog.
    void keyPressEvent(QKeyEvent* event) override;
    void keyReleaseEvent(QKeyEvent* event) override;

private:
    void buildConnectionRows(QVBoxLayout* v);
    void buildJogPad(QVBoxLayout* v);
    void buildJobRows(QVBoxLayout* v);
    void buildRunControls(QVBoxLayout* v);
    void buildTabs(QVBoxLayout* v);
    void wireWorker();
    /// The job's label; `replan`: the job or the controller's settings changed, so both of its
    /// clocks are computed again (once per job and settings, not per position).
    void refreshJobLabel(bool replan = true);
    QString computeControllerEstimate() const;
    void refreshPorts();
    void startJog(double dx, double dy, double dz);
    void setRunning(bool on);
    void onWaitingForInk(int ink, const QString& name, const QString& message);
    void onStopped(const QString& reason, const QString& checkpoint, double gap);
    bool readyForRun(const QString& title);
    void updateOverrides();
    /// The checkpoint beside the job, read again (the worker rewrites it at each stop and end).
    std::optional<grbl::Checkpoint> readCheckpoint(QString* why) const;
    void refreshResume();
    enum class Run { None, Tattoo, Frame, Air, Dry } m_run = Run::None;

    std::unique_ptr<MachineConnection> m_connection;
    MachineProfile m_profile;                     // the machine profile in use
    grbl::Settings m_controller;                  // $$ of the connected controller
    QString m_controllerEstimate;                 // computeControllerEstimate() for m_job and m_controller
    // The job's time chained over its inks on the controller's rates and on the profile's
    // (estimateJobTime), and the controller's profile; the travel from the position is added per
    // position (travelToStart), from m_estimatePosition.
    double m_jobSecondsHere = 0, m_jobSecondsProfile = 0;
    MachineProfile m_onController;
    std::optional<std::array<double, 3>> m_lastPosition, m_estimatePosition;
    std::optional<std::array<double, 3>> m_wco;   // its work offset
    QString m_pinsText;
    QLabel* m_pins = nullptr;
    std::shared_ptr<const TattooJob> m_job;
    QString m_jobPath, m_checkpointPath;
    bool m_running = false, m_connected = false, m_autoContinue = false;
    int m_connectedBaud = 115200; // the baud rate of the last connect (remembered once connected)

    QComboBox* m_ports = nullptr;
    QComboBox* m_baud = nullptr;
    QPushButton* m_connect = nullptr;
    QLabel* m_state = nullptr;
    QLabel* m_position = nullptr;
    QDoubleSpinBox* m_jogFeed = nullptr;
    QLabel* m_jobLabel = nullptr;
    class ToolpathView* m_toolpath = nullptr;
    QPushButton* m_tattoo = nullptr;
    QPushButton* m_resume = nullptr;
    QPushButton* m_stop = nullptr;
    QPushButton* m_hold = nullptr;
    QPushButton* m_cycle = nullptr;
    QProgressBar* m_progress = nullptr;
    QLabel* m_eta = nullptr;
    QPlainTextEdit* m_log = nullptr;
    MachineConsole* m_console = nullptr;
    ControllerSettingsView* m_settingsView = nullptr;
    QLabel* m_timeLeft = nullptr;
    QLabel* m_feedOv = nullptr;
    QLabel* m_gunOv = nullptr;
    QComboBox* m_frameShape = nullptr;
    std::vector<QPushButton*> m_overrideButtons; // enabled while connected
    std::array<int, 3> m_overrides{100, 100, 100};
    QString m_dryRunText;
    std::vector<QPushButton*> m_manual; // disabled while running
};

} // namespace skinscreen::ui
