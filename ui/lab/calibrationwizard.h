#pragma once
// The calibration wizard (method §3, §4, §6): generate target → (tattoo it) → import
// measurements → fit (off the GUI thread, with progress and cancel) → review → save into the
// library. Calibrates either the machine (primaries and ramps: a new device) or a new skin
// (the skin set, with the current device's inks held fixed).

#include "taskwatcher.h"

#include <skinscreen/calibration/fit.h>

#include <QWizard>

#include <atomic>
#include <memory>
#include <optional>

class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QRadioButton;
class QTabWidget;
class QTableWidget;
class QCheckBox;

namespace skinscreen::ui {

class CalibrationWizard : public QWizard {
    Q_OBJECT
public:
    enum class Mode { Device, Skin };
    enum class Input { Primaries, Ramps, Skin };
    enum PageId { TargetPageId, ImportPageId, FitPageId, ReviewPageId, SavePageId };

    explicit CalibrationWizard(const Device& current, QWidget* parent = nullptr);
    ~CalibrationWizard() override;

    Mode mode() const { return m_mode; }
    void setMode(Mode mode);
    /// Reads a measurement file for one input; on failure the message says what is wrong and
    /// the input stays as it was.
    bool loadMeasurements(Input input, const QString& path, QString* error = nullptr);
    /// Fills the inputs of the current mode with a virtual-lab measurement (realistic noise).
    void useVirtualLab();
    bool hasInput(Input input) const;

    void startFit();
    void cancelFit();
    bool isFitting() const;
    /// After a successful fit: the new device (Device mode) or skin (Skin mode).
    std::optional<Device> calibratedDevice() const;
    std::optional<Substrate> calibratedSkin() const;
    /// Whether the user asked to use the result in the studio right away.
    bool useInStudio() const;
    QString lastError() const { return m_error; }
    /// The review statistics shown (held-out patches for a device, the five for a skin).
    ErrorStats reviewStats() const;

    /// Writes the target's template(s) and layout picture(s) into a folder.
    bool saveTargetFiles(const QString& dir, QString* error = nullptr);

signals:
    void fitFinished(bool ok);

protected:
    void done(int result) override;

private:
    struct FitResult;
    void buildPages();
    void refreshTargetPage();
    void refreshImportPage();
    void onFitDone();
    void fillReview();
    const CalibrationTarget& targetFor(Input input) const;

    Device m_current;
    Mode m_mode = Mode::Device;
    CalibrationTarget m_primaries, m_ramps, m_skin;
    std::optional<SpectralMeasurements> m_inputs[3];
    QString m_inputPaths[3];
    std::shared_ptr<FitResult> m_result;
    TaskWatcher<std::shared_ptr<FitResult>> m_task{this, [this] { onFitDone(); }};
    QString m_error;

    QRadioButton* m_deviceMode = nullptr;
    QRadioButton* m_skinMode = nullptr;
    QLabel* m_targetPicture = nullptr;
    QLabel* m_targetNote = nullptr;
    QLabel* m_inputLabels[3] = {};
    QPushButton* m_inputButtons[3] = {};
    QLabel* m_importStatus = nullptr;
    ProgressRow* m_progress = nullptr;
    QLabel* m_fitStatus = nullptr;
    QLabel* m_reviewSummary = nullptr;
    QTabWidget* m_reviewTabs = nullptr;
    QLabel* m_spectra = nullptr;
    QLabel* m_swatches = nullptr;
    QLabel* m_histogram = nullptr;
    QTableWidget* m_table = nullptr;
    QLineEdit* m_name = nullptr;
    QLineEdit* m_skinId = nullptr;
    QCheckBox* m_useNow = nullptr;
    class ImportPage* m_importPage = nullptr;
    class FitPage* m_fitPage = nullptr;
};

} // namespace skinscreen::ui
