#pragma once
// The status bar's colour-space indicator, as Krita shows an image's profile: what the design's
// colours are read as — "sRGB (untagged)", its embedded ICC profile's name, "Linear Rec.709"
// for float data, or the OpenColorIO input space chosen. For designs from a colour-managed
// pipeline (EXR, 16-bit TIFF) its menu chooses the input colour space from an OCIO config (the
// built-in one, $OCIO, or one the artist opens); the choice re-reads the design (undoable) and
// is saved with the project.

#include <skinscreen/colormanagement/ocio.h>

#include <QToolButton>

#include <optional>

namespace skinscreen::ui {

class StudioDocument;

class DesignColourButton : public QToolButton {
    Q_OBJECT
public:
    explicit DesignColourButton(StudioDocument* document, QWidget* parent = nullptr);

    /// Reads the design again as `space` of the config at `configPath` (empty: the config the menu
    /// lists now; "builtin": the built-in one); `space` empty: automatic. False, with `error`
    /// saying why, when the config or the space is not usable or the design cannot be re-read.
    bool setInputColourSpace(const QString& space, const QString& configPath = QString(), QString* error = nullptr);
    /// The config the menu lists (the design's own, else $OCIO, else the built-in one).
    const OcioConfig& config() const { return m_config; }

private:
    void refresh();
    void rebuildMenu();
    void openConfig();

    StudioDocument* m_doc;
    OcioConfig m_config = OcioConfig::builtin();
};

} // namespace skinscreen::ui
