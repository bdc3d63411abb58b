#pragma once
// The client proof (File ▸ Export ▸ Client Proof…, `skinscreen tryon --proof`): what an artist
// sends a client before they commit. A PDF of A4 pages, in the studio's language: the try-on
// (the predicted tattoo on their own photo) or the prediction on their skin, the design as drawn
// beside it, the size, the skin, the estimated machine time and the date; then the key colours as
// drawn beside their predictions, with the problem hues named and why. A .png path writes the
// pages one under the other as one image instead.

#include <skinscreen/colorimetry/color.h>
#include <skinscreen/common/result.h>
#include <skinscreen/io/image.h>

#include <QDate>
#include <QLocale>
#include <QString>

#include <memory>
#include <vector>

namespace skinscreen {
struct SeparationLut;
}

namespace skinscreen::ui {

struct ClientProofInput {
    QString designName;
    QString clientName; ///< may be empty
    QString skinName;
    QString strategy;
    Lab skinLab;
    std::shared_ptr<const Image> design;    ///< as drawn (as recoloured in the studio)
    std::shared_ptr<const Image> predicted; ///< the prediction on the skin, the design's size
    std::shared_ptr<const Image> tryOn;     ///< the photo with the tattoo; none: no photo page
    /// The preview's table: each key colour's prediction and problems come from it (reviewKeys).
    const SeparationLut* lut = nullptr;
    /// The key colours as drawn, largest first; empty: fitted here from the design (DesignPalette).
    std::vector<Rgb> keyColours;
    std::vector<double> keyShares;
    double widthMm = 0, heightMm = 0;
    double machineSeconds = -1; ///< < 0: not known
    QDate date = QDate::currentDate();
    /// How numbers and the date are written: the studio's language (the CLI's proof: English).
    QLocale locale;
};

/// Writes the proof (.pdf, or .png) atomically: a failure leaves no half-written file.
Status writeClientProof(const QString& path, const ClientProofInput& input);

/// The proof's pages as images (what the PNG holds; for the studio's preview of the proof).
std::vector<QImage> clientProofPages(const ClientProofInput& input, int dotsPerInch = 100);

} // namespace skinscreen::ui

namespace skinscreen::app {
using ui::ClientProofInput;
using ui::writeClientProof;
} // namespace skinscreen::app
