#pragma once
// What the studio draws is encoded sRGB; the artist's monitor may not be (a wide-gamut or
// calibrated display). Everything shown — the design, the prediction, heat maps, swatches, gamut
// and calibration plots — passes through the monitor transform (core MonitorTransform,
// LittleCMS) on its way to the screen; files written never do. The transform is process-wide:
// the studio sets it from Preferences at start and when it changes; the CLI never does, so it
// stays the identity there. An sRGB monitor costs nothing (the functions return at once).
//
// Where the monitor's profile comes from (Preferences ▸ Monitor profile):
//   system   what the platform reports: the window's colour space (QSurfaceFormat), else on X11
//            the _ICC_PROFILE property a colour manager (colord, DisplayCAL) sets on the root
//            window (the "ICC Profiles in X" convention GIMP and Krita read); else sRGB
//   srgb, display-p3, adobe-rgb   a standard space (built-in profiles)
//   a path   an ICC file

#include <skinscreen/colorimetry/color.h>
#include <skinscreen/colormanagement/monitor.h>
#include <skinscreen/common/result.h>
#include <skinscreen/io/image.h>

#include <QColor>
#include <QImage>
#include <QObject>
#include <QPixmap>
#include <QString>

#include <memory>

class QWindow;

namespace skinscreen::ui {

class DisplayColour : public QObject {
    Q_OBJECT
public:
    /// The process's one instance (made on first use, in the GUI thread).
    static DisplayColour* instance();
    /// The monitor transform now in force (never null; safe from any thread).
    static std::shared_ptr<const MonitorTransform> monitor();
    /// Puts a transform in force and emits monitorChanged() (GUI thread).
    static void setMonitor(std::shared_ptr<const MonitorTransform> transform);
    /// The transform a Preferences choice stands for (see above). `window`: whose screen "system"
    /// asks about (may be null).
    static Result<std::shared_ptr<const MonitorTransform>> forChoice(const QString& choice, QWindow* window = nullptr);
    /// The profile the platform reports for `window`'s screen; empty when it reports none.
    static QByteArray systemProfile(QWindow* window);

signals:
    void monitorChanged();

private:
    using QObject::QObject;
};

/// The core image (encoded sRGB, straight alpha) as an 8-bit QImage, unchanged: for files and data.
QImage toQImage(const Image& image);
/// A copy of `image` in the monitor's colour space (RGBA8888); the image itself for sRGB.
QImage toDisplay(const QImage& image);
/// The core image (encoded sRGB) for the screen: toQImage + toDisplay, for pool threads too.
QImage toDisplayImage(const Image& image);
QPixmap displayPixmap(const QImage& image);
/// An sRGB colour (0–1, clipped) as the monitor must be sent it.
QColor displayColor(const Rgb& srgb);
QColor displayColor(const QColor& srgb);

} // namespace skinscreen::ui
