#pragma once
// Loads a design for the studio and the CLI: SVG through QtSvg, everything else through the
// core's OpenImageIO loader.

#include <skinscreen/io/image.h>
#include <skinscreen/project/project.h>

#include <QByteArray>
#include <QString>

namespace skinscreen::ui {

/// Longest side, in pixels, an SVG is rasterised at when it does not say (and the cap).
inline constexpr int kDefaultSvgLongSide = 1280;

/// Loads PNG, JPEG, TIFF, PSD, EXR … via the core, SVG via QSvgRenderer. `options` may name an
/// input colour space (OpenColorIO); SVG ignores it (its colours are sRGB).
Result<Image> loadDesign(const QString& path, ImageInfo* info = nullptr, const ImageLoadOptions& options = {});
/// Loads a design from its file's bytes; `fileName`'s suffix says what it is.
Result<Image> loadDesignData(const QByteArray& data, const QString& fileName, ImageInfo* info = nullptr,
                             const ImageLoadOptions& options = {});
/// The load options a design's recorded input colour space stands for. A config file that no
/// longer opens, or lacks the space, falls back to the built-in config (when it has the space)
/// or to automatic, with `warning` saying so: the design still opens.
ImageLoadOptions designLoadOptions(const ProjectDesign& design, QString* warning = nullptr);
/// A project's design (embedded, linked or the sample). A linked file whose hash changed loads
/// with `warning` saying so; a missing one is an error that says where it was.
Result<Image> loadProjectDesign(const Project& project, const QString& projectPath, ImageInfo* info = nullptr,
                                QString* warning = nullptr);
/// Rasterises SVG data so that its longest side is `longSide` pixels (transparent background).
Result<Image> rasteriseSvg(const QByteArray& svg, const QString& name, int longSide = kDefaultSvgLongSide);
/// A functional trace's mask over a design of `width` × `height` pixels: an SVG path (its stroke,
/// rasterised at the design's size) or a mask image (dark, opaque pixels are the trace), with the
/// design's aspect ratio (within 2 %).
Result<Image> loadTraceMask(const QString& path, int width, int height);
/// The bundled sample design (a fish: black outline, cyan body, yellow belly).
Image sampleDesign();

/// Whether a file name is a project (*.skinscreen).
inline bool isProjectFile(const QString& path) { return path.endsWith(QLatin1String(kProjectSuffix), Qt::CaseInsensitive); }
/// Whether a file is a tattoo job: JSON whose "format" is skinscreen.job within its first 4 KB
/// (the job writer puts it after the design block), as the desktop's MIME type says too.
bool isJobFile(const QString& path);
/// Whether a file name looks like something loadDesign() opens (for drag and drop and dialogs).
bool isSupportedDesignFile(const QString& path);
/// File-dialog filter string for designs, translated.
QString designFileFilter();

} // namespace skinscreen::ui
