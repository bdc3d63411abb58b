#pragma once
// Tools ▸ Replicate Skin…: reproduce a photographed skin region (a birthmark, a scar's
// surroundings, areola or vitiligo camouflage) on the current skin or a skin-toned sheet
// (method §9). Load the photo, click a white or grey card in it (white balance, optional); the
// replication runs on the pool with progress and Cancel and shows the photo, the prediction and
// the ΔE00 heat map with the statistics, overall and outside the shadows below the gamut's L*min.
// "Use as Design" makes the white-balanced photo the design (undoable), separated
// colorimetrically (HPMINDE), so Prepare Tattoo writes the job that tattoos it.

#include "taskwatcher.h"

#include <skinscreen/skin/replicate.h>

#include <QDialog>
#include <QPoint>

#include <optional>

class QLabel;
class QProgressBar;
class QPushButton;

namespace skinscreen::ui {

class ReplicateDialog : public QDialog {
    Q_OBJECT
public:
    ReplicateDialog(const Device& device, const Substrate& skin, QWidget* parent = nullptr);
    ~ReplicateDialog() override;

    bool loadPhoto(const QString& path, QString* error = nullptr);
    void setPhoto(const Image& photo, const QString& name);
    /// The white card at a photo pixel (a 5 × 5 box is averaged); false outside the photo.
    bool setWhiteReference(const QPoint& pixel);
    void clearWhiteReference();
    void run();
    void cancel();
    bool isRunning() const { return m_running; }
    const std::optional<Replication>& result() const { return m_result; }
    QString statsText() const;
    /// "Use as Design": emits useDesign with the white-balanced photo as a PNG.
    void useResult();

signals:
    void useDesign(const QByteArray& png, const QString& fileName);
    void runFinished();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void showImages();
    void onFinished();

    Device m_device;
    Substrate m_skin;
    Image m_photo;
    QString m_name;
    std::optional<QPoint> m_white;
    std::optional<Replication> m_result;
    TaskWatcher<Result<Replication>> m_task{this, [this] { onFinished(); }};
    bool m_running = false;

    QLabel* m_photoView = nullptr;
    QLabel* m_predicted = nullptr;
    QLabel* m_heat = nullptr;
    QLabel* m_stats = nullptr;
    QLabel* m_hint = nullptr;
    ProgressRow* m_progress = nullptr;
    QPushButton* m_run = nullptr;
    QPushButton* m_use = nullptr;
};

} // namespace skinscreen::ui
