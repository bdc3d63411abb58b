#include "displaycolour.h"
#include "previewtask.h"
#include "studiopool.h"

#include <QColorSpace>
#include <QFile>
#include <QGuiApplication>
#include <QWindow>

#include <vector>

#include <algorithm>
#include <cmath>
#include <mutex>

#if SKINSCREEN_HAVE_XCB
#include <QScreen>
#include <xcb/xcb.h>
#endif

namespace skinscreen::ui {

namespace {

std::mutex& monitorMutex() {
    static std::mutex m;
    return m;
}
std::shared_ptr<const MonitorTransform>& monitorSlot() {
    static std::shared_ptr<const MonitorTransform> t = std::make_shared<const MonitorTransform>();
    return t;
}

#if SKINSCREEN_HAVE_XCB
// "ICC Profiles in X Specification" 0.4: the first screen's profile in the root window's
// _ICC_PROFILE, screen n's in _ICC_PROFILE_n, 8-bit CARDINAL data.
QByteArray x11Profile(int screenIndex) {
    auto* x11 = qGuiApp ? qGuiApp->nativeInterface<QNativeInterface::QX11Application>() : nullptr;
    if (!x11 || !x11->connection())
        return {};
    xcb_connection_t* c = x11->connection();
    const xcb_screen_t* screen = xcb_setup_roots_iterator(xcb_get_setup(c)).data;
    if (!screen)
        return {};
    const QByteArray name = screenIndex > 0 ? "_ICC_PROFILE_" + QByteArray::number(screenIndex) : QByteArray("_ICC_PROFILE");
    xcb_intern_atom_reply_t* atom =
        xcb_intern_atom_reply(c, xcb_intern_atom(c, 1, static_cast<uint16_t>(name.size()), name.constData()), nullptr);
    if (!atom)
        return {};
    const xcb_atom_t a = atom->atom;
    free(atom);
    if (a == XCB_NONE)
        return {};
    // Profiles are a few KB to a few hundred; 16 MB bounds a damaged property.
    xcb_get_property_reply_t* reply =
        xcb_get_property_reply(c, xcb_get_property(c, 0, screen->root, a, XCB_ATOM_CARDINAL, 0, (16u << 20) / 4), nullptr);
    if (!reply)
        return {};
    QByteArray out;
    if (reply->format == 8)
        out = QByteArray(static_cast<const char*>(xcb_get_property_value(reply)), xcb_get_property_value_length(reply));
    free(reply);
    return out;
}
#endif

} // namespace

DisplayColour* DisplayColour::instance() {
    static DisplayColour* self = new DisplayColour(qApp);
    return self;
}

std::shared_ptr<const MonitorTransform> DisplayColour::monitor() {
    const std::lock_guard lock(monitorMutex());
    return monitorSlot();
}

void DisplayColour::setMonitor(std::shared_ptr<const MonitorTransform> transform) {
    if (!transform)
        transform = std::make_shared<const MonitorTransform>();
    {
        const std::lock_guard lock(monitorMutex());
        monitorSlot() = std::move(transform);
    }
    emit instance()->monitorChanged();
}

QByteArray DisplayColour::systemProfile(QWindow* window) {
    if (window) {
        const QColorSpace cs = window->format().colorSpace();
        if (cs.isValid() && cs != QColorSpace(QColorSpace::SRgb))
            return cs.iccProfile();
    }
#if SKINSCREEN_HAVE_XCB
    int index = 0;
    if (window && window->screen())
        index = std::max(0, int(QGuiApplication::screens().indexOf(window->screen())));
    if (QByteArray p = x11Profile(index); !p.isEmpty())
        return p;
    if (index > 0)
        return x11Profile(0);
#endif
    return {};
}

Result<std::shared_ptr<const MonitorTransform>> DisplayColour::forChoice(const QString& choice, QWindow* window) {
    std::string bytes;
    if (choice.isEmpty() || choice == QLatin1String("system")) {
        const QByteArray p = systemProfile(window);
        if (p.isEmpty())
            return std::make_shared<const MonitorTransform>();
        bytes = p.toStdString();
    } else if (choice == QLatin1String("srgb")) {
        return std::make_shared<const MonitorTransform>();
    } else if (choice == QLatin1String("display-p3")) {
        bytes = standardIccProfile(StandardRgb::DisplayP3);
    } else if (choice == QLatin1String("adobe-rgb")) {
        bytes = standardIccProfile(StandardRgb::AdobeRgb);
    } else {
        QFile f(choice);
        if (f.size() > (64 << 20))
            return makeError(ErrorCode::TooLarge, SKS_MSG_IN("skinscreen", "'%1' is too large for an ICC profile").with(choice.toStdString()));
        if (!f.open(QIODevice::ReadOnly))
            return makeError(ErrorCode::IoError, SKS_MSG_IN("skinscreen", "cannot open the monitor profile '%1': %2")
                                                     .with(choice.toStdString(), f.errorString().toStdString()));
        bytes = f.readAll().toStdString();
    }
    auto t = MonitorTransform::fromIccProfile(bytes);
    if (!t)
        return t.error();
    return std::make_shared<const MonitorTransform>(std::move(t).value());
}

/// Runs f(firstRow, endRow) over `rows` in chunks on the studio's executor, for images worth it;
/// small ones in one go. The calling thread takes every chunk no pool thread is free for, so the
/// GUI thread never waits behind the pool's queue: with QtConcurrent::blockingMap it did, and a
/// decoding design's proxy held the window for 92 ms while a skin's gamut was built
/// (studio_benchmarks with SKINSCREEN_STALL_STACKS: toDisplayImage in QFuture::waitForFinished).
/// Not Qt's global pool either: its raster engine splits the GUI thread's own paints over it and
/// waits for them, so a 48 MP conversion there held the window for 0.37 s (QProgressBar's paint
/// in QSemaphore::acquire under QRasterPaintEngine::drawLines).
template <typename F> void forRowChunks(int rows, std::size_t pixels, F f) {
    if (pixels < (std::size_t(1) << 18) || rows < 8) {
        f(0, rows);
        return;
    }
    Executor& executor = studioExecutor();
    const int chunks = std::max(2, std::min(rows / 4, executor.threadCount() * 4));
    executor.parallelFor(std::size_t(chunks), [&](std::size_t c) {
        f(int(std::size_t(rows) * c / std::size_t(chunks)), int(std::size_t(rows) * (c + 1) / std::size_t(chunks)));
    });
}

/// The core image (straight alpha, 0–1) as 8-bit RGBA, each row through `monitor` when given.
QImage quantised(const Image& image, const MonitorTransform* monitor) {
    QImage out(image.width, image.height, QImage::Format_RGBA8888);
    // One pass per chunk: quantise the rows, then send them through the monitor transform while
    // they are in cache.
    forRowChunks(image.height, image.pixelCount(), [&](int y0, int y1) {
        for (int y = y0; y < y1; ++y) {
            uchar* line = out.scanLine(y);
            const float* src = image.pixel(0, y);
            // v · 255 + 0.5 truncated: std::lround for v in [0, 1], without its call.
            for (int x = 0; x < image.width * 4; ++x)
                line[x] = static_cast<uchar>(std::clamp(src[x], 0.f, 1.f) * 255.f + 0.5f);
            if (monitor)
                monitor->applyRgba8(line, static_cast<std::size_t>(image.width));
        }
    });
    return out;
}

QImage toQImage(const Image& image) { return quantised(image, nullptr); }

QImage toDisplay(const QImage& image) {
    const auto monitor = DisplayColour::monitor();
    if (monitor->isIdentity() || image.isNull())
        return image;
    QImage out = image.convertToFormat(QImage::Format_RGBA8888);
    forRowChunks(out.height(), std::size_t(out.width()) * out.height(), [&](int y0, int y1) {
        for (int y = y0; y < y1; ++y) // lines may be padded
            monitor->applyRgba8(out.scanLine(y), static_cast<std::size_t>(out.width()));
    });
    return out;
}

QImage toDisplayImage(const Image& image) {
    const auto monitor = DisplayColour::monitor();
    return quantised(image, monitor->isIdentity() ? nullptr : monitor.get());
}

QPixmap displayPixmap(const QImage& image) { return QPixmap::fromImage(toDisplay(image)); }

QColor displayColor(const Rgb& srgb) {
    const Rgb d = DisplayColour::monitor()->apply(clampUnit(srgb));
    return QColor::fromRgbF(float(d.r), float(d.g), float(d.b));
}

QColor displayColor(const QColor& srgb) {
    QColor c = displayColor(Rgb{srgb.redF(), srgb.greenF(), srgb.blueF()});
    c.setAlphaF(srgb.alphaF());
    return c;
}

} // namespace skinscreen::ui
