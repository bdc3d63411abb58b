#pragma once
// Waiting for the studio's preview in widget tests.

#include <mainwindow.h>

#include <QSignalSpy>

namespace skinscreen::test {

/// Waits (up to 60 s) until the window's preview has finished; whether it has an image.
inline bool waitForPreview(ui::MainWindow& w) {
    QSignalSpy spy(&w, &ui::MainWindow::previewFinished);
    for (int i = 0; i < 600 && w.isPreviewRunning(); ++i)
        spy.wait(100);
    return !w.isPreviewRunning() && w.hasPrediction();
}

} // namespace skinscreen::test
