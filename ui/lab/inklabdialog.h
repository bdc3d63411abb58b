#pragma once
// Tools ▸ Ink Lab…: which new ink would help most on this skin (method §9, Eq. 11). The artist
// picks the target colours (the design's colours this skin misses, the 24 ColorChecker colours,
// or a file of CIELAB values) and whether the new ink's scattering is bounded; the fit runs on
// the studio's pool with progress and Cancel; the result shows the gamut's a*b* outline before
// and after, its volume, L* range and share of sRGB, and the targets' ΔE00; "Use This Device"
// makes the device with the new ink current (undoable), or it is saved as a device file and
// its K and S as CGATS.

#include "taskwatcher.h"

#include <skinscreen/calibration/inklab.h>
#include <skinscreen/preview/tiledimage.h>
#include <skinscreen/io/image.h>

#include <QDialog>

#include <memory>
#include <optional>

class QCheckBox;
class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;

namespace skinscreen::ui {

class InkLabDialog : public QDialog {
    Q_OBJECT
public:
    enum class Targets { Design, ColorChecker, File };

    InkLabDialog(const Device& device, const Substrate& skin, std::shared_ptr<const TiledImage> design, QWidget* parent = nullptr);
    ~InkLabDialog() override;

    void setTargets(Targets t);
    /// A file of CIELAB values (one "L,a,b" per line); selects Targets::File.
    bool loadTargets(const QString& path, QString* error = nullptr);
    void setScatterBound(bool on);
    void run();
    void cancel();
    bool isRunning() const;
    const std::optional<InkLabResult>& result() const { return m_result; }
    /// What the result panel says (figures or the error).
    QString resultText() const;
    /// The figure of the outlines before and after, as shown.
    QImage plot() const { return m_plotImage; }
    /// "Use This Device": emits useDevice with the device with the new ink.
    void useResult();

signals:
    void useDevice(const skinscreen::Device& device);
    /// A run ended (a result, an error or cancelled).
    void runFinished();

private:
    std::vector<Lab> currentTargets(QString* why) const;
    void onFinished();
    void saveDevice();
    void saveSpectra();

    Device m_device;
    Substrate m_skin;
    std::shared_ptr<const TiledImage> m_design;
    std::vector<Lab> m_fileTargets;
    QString m_fileName;
    std::optional<InkLabResult> m_result;
    TaskWatcher<Result<InkLabResult>> m_task{this, [this] { onFinished(); }};
    bool m_running = false;
    QImage m_plotImage;

    QComboBox* m_targets = nullptr;
    QCheckBox* m_bound = nullptr;
    QPushButton* m_run = nullptr;
    ProgressRow* m_progress = nullptr;
    QLabel* m_text = nullptr;
    QLabel* m_plot = nullptr;
    QPushButton* m_use = nullptr;
    QPushButton* m_saveDevice = nullptr;
    QPushButton* m_saveSpectra = nullptr;
};

} // namespace skinscreen::ui
