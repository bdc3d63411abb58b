#include "designloader.h"
#include "errortext.h"

#include <skinscreen/colormanagement/ocio.h>
#include <skinscreen/common/embedded.h>

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QPainter>
#include <QSvgRenderer>
#include <QTemporaryDir>

namespace skinscreen::ui {

Result<Image> rasteriseSvg(const QByteArray& svg, const QString& name, int longSide) {
    QSvgRenderer renderer(svg);
    if (!renderer.isValid())
        return makeError(ErrorCode::ParseError,
                         QCoreApplication::translate("DesignLoader",
                                                     "'%1' is not a valid SVG drawing.")
                             .arg(name)
                             .toStdString());
    QSizeF size = renderer.defaultSize();
    if (size.isEmpty())
        size = renderer.viewBoxF().size();
    if (size.isEmpty())
        size = QSizeF(longSide, longSide);
    const double scale = longSide / std::max(size.width(), size.height());
    const QSize px(std::max(1, qRound(size.width() * scale)), std::max(1, qRound(size.height() * scale)));
    QImage img(px, QImage::Format_RGBA8888);
    img.fill(Qt::transparent);
    {
        QPainter p(&img);
        p.setRenderHint(QPainter::Antialiasing);
        renderer.render(&p);
    }
    // QPainter works premultiplied internally; Format_RGBA8888 reads back straight alpha.
    Image out;
    out.width = px.width();
    out.height = px.height();
    out.rgba.resize(out.pixelCount() * 4);
    for (int y = 0; y < px.height(); ++y) {
        const uchar* line = img.constScanLine(y);
        for (int x = 0; x < px.width() * 4; ++x)
            out.rgba[static_cast<std::size_t>(y) * px.width() * 4 + x] = line[x] / 255.f;
    }
    return out;
}

Result<Image> loadDesign(const QString& path, ImageInfo* info, const ImageLoadOptions& options) {
    if (QFileInfo(path).suffix().compare(QLatin1String("svg"), Qt::CaseInsensitive) == 0 ||
        QFileInfo(path).suffix().compare(QLatin1String("svgz"), Qt::CaseInsensitive) == 0) {
        QFile f(path);
        if (f.size() > (64 << 20))
            return makeError(ErrorCode::TooLarge,
                             QCoreApplication::translate("DesignLoader", "'%1' is larger than 64 MB.")
                                 .arg(path).toStdString());
        if (!f.open(QIODevice::ReadOnly))
            return makeError(ErrorCode::IoError,
                             QCoreApplication::translate("DesignLoader", "Cannot open '%1': %2")
                                 .arg(path, f.errorString()).toStdString());
        return loadDesignData(f.readAll(), path, info);
    }
    return loadImage(path.toStdString(), info, options);
}

namespace {

bool isSvgName(const QString& name) {
    const QString suffix = QFileInfo(name).suffix();
    return suffix.compare(QLatin1String("svg"), Qt::CaseInsensitive) == 0 ||
           suffix.compare(QLatin1String("svgz"), Qt::CaseInsensitive) == 0;
}

} // namespace

Result<Image> loadDesignData(const QByteArray& data, const QString& fileName, ImageInfo* info, const ImageLoadOptions& options) {
    if (isSvgName(fileName)) {
        if (info) {
            *info = ImageInfo{};
            info->format = "svg";
            info->hadAlpha = true;
            info->colourNote = "SVG colours taken as sRGB";
        }
        return rasteriseSvg(data, fileName);
    }
    // OpenImageIO 2.4 reads only some formats from memory (IOProxy support is per format), so a
    // raster design's bytes go through a private temporary file of the same suffix.
    QTemporaryDir dir;
    const QString name = QFileInfo(fileName).fileName().isEmpty() ? QStringLiteral("design.png") : QFileInfo(fileName).fileName();
    QFile f(dir.filePath(name));
    if (!dir.isValid() || !f.open(QIODevice::WriteOnly) || f.write(data) != data.size() || !f.flush())
        return makeError(ErrorCode::IoError, QCoreApplication::translate("DesignLoader", "Cannot unpack the design '%1': %2")
                                                 .arg(fileName, f.errorString()).toStdString());
    f.close();
    auto img = loadImage(f.fileName().toStdString(), info, options);
    if (!img) // name the design, not the temporary file
        return makeError(img.error().code, errorText(img.error())
                                               .replace(f.fileName(), fileName).toStdString());
    return img;
}

Result<Image> loadProjectDesign(const Project& project, const QString& projectPath, ImageInfo* info, QString* warning) {
    if (warning) warning->clear();
    if (project.design.storage == ProjectDesign::Storage::Sample) {
        if (info) *info = ImageInfo{"svg", 4, 8, true, "the bundled sample design"};
        return sampleDesign();
    }
    bool changed = false;
    auto bytes = projectDesignBytes(project, projectPath.toStdString(), &changed);
    if (!bytes) return bytes.error();
    if (changed && warning)
        *warning = QCoreApplication::translate("DesignLoader", "The linked design '%1' has changed since the project was saved; "
                                                               "the project now uses the file as it is.")
                       .arg(QString::fromStdString(project.design.fileName));
    QString optionsWarning;
    const ImageLoadOptions options = designLoadOptions(project.design, &optionsWarning);
    if (!optionsWarning.isEmpty() && warning)
        *warning = warning->isEmpty() ? optionsWarning : *warning + QLatin1Char(' ') + optionsWarning;
    return loadDesignData(QByteArray::fromStdString(*bytes), QString::fromStdString(project.design.fileName), info, options);
}

ImageLoadOptions designLoadOptions(const ProjectDesign& design, QString* warning) {
    ImageLoadOptions options;
    if (design.inputColourSpace.empty())
        return options;
    const QString space = QString::fromStdString(design.inputColourSpace);
    if (!design.ocioConfig.empty()) {
        auto config = OcioConfig::fromFile(design.ocioConfig);
        if (config && config->hasSpace(design.inputColourSpace)) {
            options.ocio = std::make_shared<const OcioConfig>(*config);
            options.inputColourSpace = design.inputColourSpace;
            return options;
        }
        const QString why = config ? QCoreApplication::translate("DesignLoader", "it has no colour space '%1'").arg(space)
                                   : errorText(config.error());
        if (OcioConfig::builtin().hasSpace(design.inputColourSpace)) {
            options.inputColourSpace = design.inputColourSpace;
            if (warning)
                *warning = QCoreApplication::translate("DesignLoader", "The OpenColorIO config '%1' cannot be used (%2); the design is read as '%3' of the built-in config.")
                               .arg(QString::fromStdString(design.ocioConfig), why, space);
        } else if (warning) {
            *warning = QCoreApplication::translate("DesignLoader", "The OpenColorIO config '%1' cannot be used (%2); the design is read as its file says.")
                           .arg(QString::fromStdString(design.ocioConfig), why);
        }
        return options;
    }
    if (OcioConfig::builtin().hasSpace(design.inputColourSpace))
        options.inputColourSpace = design.inputColourSpace;
    else if (warning)
        *warning = QCoreApplication::translate("DesignLoader", "The built-in OpenColorIO config has no colour space '%1'; the design is read as its file says.").arg(space);
    return options;
}

Image sampleDesign() {
    const auto svg = embeddedResource("samples/fish.svg");
    if (!svg)
        return Image::filled(64, 64, 0, 0.66f, 0.88f);
    auto img = rasteriseSvg(QByteArray(svg->data(), static_cast<qsizetype>(svg->size())),
                            QStringLiteral("fish.svg"), 960);
    return img ? std::move(img).value() : Image::filled(64, 64, 0, 0.66f, 0.88f);
}

bool isSupportedDesignFile(const QString& path) {
    static const QStringList ext = {"png", "jpg", "jpeg", "tif", "tiff", "psd", "exr", "svg", "svgz",
                                    "bmp", "tga", "webp"};
    return ext.contains(QFileInfo(path).suffix().toLower());
}

bool isJobFile(const QString& path) {
    if (QFileInfo(path).suffix().compare(QLatin1String("json"), Qt::CaseInsensitive) != 0)
        return false;
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return false;
    const QByteArray head = f.read(4096);
    return head.trimmed().startsWith('{') && head.contains("\"skinscreen.job\"");
}

QString designFileFilter() {
    return QCoreApplication::translate("DesignLoader",
                                       "Designs (*.png *.jpg *.jpeg *.tif *.tiff *.psd *.exr *.svg "
                                       "*.svgz *.bmp *.tga *.webp);;All files (*)");
}

Result<Image> loadTraceMask(const QString& path, int width, int height) {
    if (width <= 0 || height <= 0) return makeError(ErrorCode::InvalidArgument, "there is no design to put the trace on");
    Result<Image> img = path.endsWith(QLatin1String(".svg"), Qt::CaseInsensitive) || path.endsWith(QLatin1String(".svgz"), Qt::CaseInsensitive)
                            ? [&]() -> Result<Image> {
                                  QFile f(path);
                                  if (!f.open(QIODevice::ReadOnly))
                                      return makeError(ErrorCode::IoError, QCoreApplication::translate("DesignLoader", "Cannot read '%1': %2")
                                                                               .arg(path, f.errorString()).toStdString());
                                  return rasteriseSvg(f.readAll(), QFileInfo(path).fileName(), std::max(width, height));
                              }()
                            : loadDesign(path);
    if (!img) return img;
    const double a = double(img->width) / img->height, b = double(width) / height;
    if (std::abs(a / b - 1) > 0.02)
        return makeError(ErrorCode::InvalidArgument,
                         QCoreApplication::translate("DesignLoader", "The trace '%1' is %2 × %3, not the design's shape (%4 × %5): draw it on the design's canvas.")
                             .arg(QFileInfo(path).fileName()).arg(img->width).arg(img->height).arg(width).arg(height).toStdString());
    return img->width == width && img->height == height ? img : Result<Image>(resampleArea(*img, width, height));
}

} // namespace skinscreen::ui
