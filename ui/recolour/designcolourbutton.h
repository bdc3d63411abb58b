#pragma once
// The status bar's colour-space indicator, as Krita shows an image's profile: what the design's
// colours are read as — "sRGB (untagged)", its embedded ICC profile's name, "Linear Rec.709"
// for float data, or the OpenColorIO input space chosen. For designs from a colour-managed
// pipeline (EXR, 16-bit TIFF) its menu chooses the input colour space from an OCIO config (the
// built-in one, $OCIO, or one the artist opens); the choice re-reads the design (undoable) and
// is saved with the project.

#include <skinscreen/colormanagement/ocio.h>
#include <skinscreen/io/image.h>
#include <skinscreen/preview/tiledimage.h>
#include <skinscreen/project/project.h>

#include <QToolButton>

#include <memory>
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
    /// The same on the studio's pool, as the menu does it (a 100-megapixel EXR takes seconds):
    /// the button says so meanwhile; inputColourSpaceRead() reports the outcome. A design
    /// changed meanwhile wins: the result is then dropped.
    void chooseInputColourSpace(const QString& space);
    bool isReading() const { return m_reading; }
    /// The config the menu lists (the design's own, else $OCIO, else the built-in one).
    const OcioConfig& config() const { return m_config; }

signals:
    /// After chooseInputColourSpace(): whether the design is now read as `space`, else why not.
    void inputColourSpaceRead(bool ok, const QString& error);

private:
    /// What re-reading the design takes: its source with the new space, its bytes, the options.
    struct Reread {
        ProjectDesign source;
        std::string bytes;
        ImageLoadOptions options;
        QString space;
    };
    struct Loaded {
        std::shared_ptr<const TiledImage> image; ///< tiled where it was read (the pool)
        ImageInfo info;
        QString error; ///< empty on success
    };
    /// Checks the choice and gathers the bytes; nullopt (with `error`) when it cannot be done,
    /// a Reread with empty bytes when nothing changes.
    std::optional<Reread> prepare(const QString& space, const QString& configPath, QString* error);
    static Loaded load(const Reread& r); // any thread
    void apply(const Reread& r, const Loaded& loaded);
    void refresh();
    void rebuildMenu();
    void openConfig();

    StudioDocument* m_doc;
    OcioConfig m_config = OcioConfig::builtin();
    bool m_reading = false;
    bool m_choosable = false; ///< float or 16-bit raster design: the menu lists input spaces
};

} // namespace skinscreen::ui
