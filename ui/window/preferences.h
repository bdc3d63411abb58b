#pragma once
// The studio's preferences (QSettings): what a new document starts with (device, machine
// profile, strategy, preview LUT size), the ruler's units, the language and the monitor's
// colour profile. Edit ▸ Preferences…

#include <skinscreen/gamut/gamutmapper.h>

#include <QDialog>
#include <QString>

class QComboBox;
class QLineEdit;

namespace skinscreen::ui {

class StudioDocument;

struct Preferences {
    QString devicePath;  ///< empty: the bundled reference device
    QString profilePath; ///< empty: the default machine profile
    MappingStrategy strategy = MappingStrategy::Direct;
    int lutSize = 33;
    bool inches = false;  ///< the ruler in inches instead of mm
    QString language;     ///< "de", "es", "fr", "pt_BR"…; empty: the system's
    /// The monitor's colour space (ui/preview/displaycolour.h): "system" (what the platform reports, else
    /// sRGB), "srgb", "display-p3", "adobe-rgb", or an ICC file's path. Applies at once.
    QString monitorProfile = QStringLiteral("system");

    static Preferences load();
    void save() const;
    /// Gives a new document these defaults (a device or profile file that no longer loads is
    /// skipped with `warning` saying so). Not an edit: nothing to undo.
    void applyTo(StudioDocument& document, QString* warning = nullptr) const;
};

class PreferencesDialog : public QDialog {
    Q_OBJECT
public:
    explicit PreferencesDialog(const Preferences& current, QWidget* parent = nullptr);
    Preferences preferences() const;

private:
    QLineEdit* m_device = nullptr;
    QLineEdit* m_profile = nullptr;
    QComboBox* m_strategy = nullptr;
    QComboBox* m_lut = nullptr;
    QComboBox* m_units = nullptr;
    QComboBox* m_language = nullptr;
    QComboBox* m_monitor = nullptr;
};

} // namespace skinscreen::ui
