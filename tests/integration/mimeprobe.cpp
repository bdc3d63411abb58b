// The desktop_integration test's probe: prints the MIME type the desktop's shared-mime-info
// database (XDG_DATA_DIRS) gives each file, or with --png the pixel size of each PNG.
#include <QCoreApplication>
#include <QImageReader>
#include <QMimeDatabase>

#include <cstdio>

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    const QStringList args = app.arguments().mid(1);
    const bool png = !args.isEmpty() && args.front() == QLatin1String("--png");
    for (const QString& path : args.mid(png ? 1 : 0)) {
        if (png) {
            const QSize s = QImageReader(path).size();
            std::printf("%s %dx%d\n", qPrintable(path), s.width(), s.height());
        } else {
            std::printf("%s %s\n", qPrintable(path), qPrintable(QMimeDatabase().mimeTypeForFile(path).name()));
        }
    }
    return 0;
}
