#pragma once
// The Ageing panel (View ▸ Ageing, the canvas's "Ageing" view mode): an age slider (0–30
// years) and the sun, the model's settings (σ₁₀, spreading, fading, each ink's half-life) in a
// small dialog, and the details at risk listed with their size. The age and the settings live in
// the document (undoable, saved in the project); the view's copy of the design is separated once
// on the pool, then each step of the slider ages it there (core/ageing), the latest step winning.

#include "taskwatcher.h"

#include <skinscreen/ageing/ageing.h>
#include <skinscreen/project/project.h>

#include <QImage>
#include <QWidget>

#include <memory>

class QComboBox;
class QLabel;
class QListWidget;
class QSlider;

namespace skinscreen::ui {

class StudioDocument;
class PreviewController;
class AgeingView;

class AgeingPanel : public QWidget {
    Q_OBJECT
public:
    AgeingPanel(StudioDocument* document, PreviewController* preview, AgeingView* view, QWidget* parent = nullptr);
    ~AgeingPanel() override;

    /// Whether the canvas shows the ageing view: only then is anything computed.
    void setActive(bool active);
    /// The age and settings in force (the document's, else the defaults).
    ProjectAgeing current() const;
    /// Sets the age (one undo step, merged while the slider is dragged).
    void setYears(double years, bool merge = false);
    /// Opens the settings dialog (σ₁₀, spreading, fading, half-lives).
    void openSettings();
    /// Fits σ₁₀ and the fade scale to a photo of the client's own old tattoo `years` old and its
    /// design (file dialogs and a question when the paths are empty), on the pool; the result is
    /// one undo step and `fitted` says how it went.
    void fitToOldTattoo(const QString& designPath = QString(), const QString& photoPath = QString(), double years = 0);
    bool isWorking() const;
    QListWidget* detailsList() const { return m_details; }

signals:
    /// A step of the slider is on the canvas.
    void aged();
    /// A fit to an old tattoo ended (an empty error when it was used).
    void fitted(const QString& error);

public slots:
    /// The preview's table or the design changed: separate the view's copy again.
    void refresh();

private:
    struct Prepared {
        std::shared_ptr<const AgeingInput> input;
        std::shared_ptr<const ConcentrationColours> colours;
        Device device;
        QImage today;
        QString error;
    };
    struct Aged {
        std::shared_ptr<const ConcentrationColours> agedSkin; // the colours on the skin of that age (cached)
        std::string agedSkinId;
        QImage image;
        std::vector<DetailAtRisk> atRisk;
        double years = 0, sigmaMm = 0;
        QString error;
    };
    void syncFromDocument();
    void age();
    void edit(const ProjectAgeing& a, const QString& text, bool merge);

    StudioDocument* m_doc;
    PreviewController* m_preview;
    AgeingView* m_view;
    QSlider* m_slider;
    QLabel* m_yearsLabel;
    QComboBox* m_sun;
    QComboBox* m_skinThen;
    std::shared_ptr<const ConcentrationColours> m_agedSkin;
    std::string m_agedSkinId;
    QLabel* m_summary;
    QListWidget* m_details;
    bool m_active = false, m_stale = true, m_ageAgain = false, m_prepareAgain = false;
    Prepared m_prepared;
    std::unique_ptr<TaskWatcher<Prepared>> m_prepare;
    std::unique_ptr<TaskWatcher<Aged>> m_ageing;
    std::unique_ptr<TaskWatcher<Result<AgeingFit>>> m_fit;
};

} // namespace skinscreen::ui
