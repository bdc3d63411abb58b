#include "clientproof.h"

#include "errortext.h"

#include <skinscreen/fabrication/timeestimate.h>
#include <skinscreen/io/files.h>
#include <skinscreen/lut/separationlut.h>
#include <skinscreen/recolour/palette.h>
#include <skinscreen/recolour/recolour.h>

#include <QCoreApplication>
#include <QFileInfo>
#include <QLocale>
#include <QPageLayout>
#include <QPainter>
#include <QPdfWriter>
#include <QSaveFile>

#include <cmath>

namespace skinscreen::ui {
namespace {

class ClientProof {
    Q_DECLARE_TR_FUNCTIONS(ClientProof)
};

QImage qimageOf(const Image& img) {
    QImage q(img.width, img.height, QImage::Format_RGBA8888);
    for (int y = 0; y < img.height; ++y) {
        uchar* row = q.scanLine(y);
        for (int x = 0; x < img.width; ++x) {
            const float* p = img.pixel(x, y);
            for (int c = 0; c < 4; ++c) {
                const float v = std::isfinite(p[c]) ? std::clamp(p[c], 0.f, 1.f) : 0.f;
                row[x * 4 + c] = uchar(std::lround(v * 255));
            }
        }
    }
    return q;
}
// A large design for a page: at most `longSide` pixels (a 48 MP design need not go into the PDF
// whole; 2,400 px is 8 in at 300 dpi).
QImage pageImage(const Image& img, int longSide = 2400) { return qimageOf(downscaleToFit(img, longSide)); }

QColor colourOf(const Rgb& c) {
    const Rgb k = clampUnit(c);
    return QColor::fromRgbF(float(k.r), float(k.g), float(k.b));
}

// Draws `img` fitted into `box` (kept in proportion, centred), over a checkerboard where it is
// transparent; returns where it went.
QRectF drawFitted(QPainter& p, const QImage& img, const QRectF& box) {
    if (img.isNull() || img.width() <= 0 || img.height() <= 0) return {};
    const double s = std::min(box.width() / img.width(), box.height() / img.height());
    const QSizeF size(img.width() * s, img.height() * s);
    const QRectF r(box.center() - QPointF(size.width() / 2, size.height() / 2), size);
    p.drawImage(r, img);
    p.setPen(QPen(QColor(0x9a, 0x9a, 0x9a), 0));
    p.drawRect(r);
    return r;
}

struct KeyLine {
    Rgb drawn;
    Lab predicted;
    double share = 0;
    QString name;
    QStringList problems;
};

std::vector<KeyLine> keyLines(const ClientProofInput& in) {
    std::vector<Rgb> keys = in.keyColours;
    std::vector<double> shares = in.keyShares;
    if (keys.empty() && in.design) {
        // A fit on a view-sized copy: the proof's few key colours, not the recolour's pixels.
        auto small = std::make_shared<const Image>(downscaleToFit(*in.design, 512));
        if (auto pal = DesignPalette::fit(small))
            for (const KeyColour& k : pal->keys()) keys.push_back(k.srgb), shares.push_back(k.share);
    }
    std::vector<KeyLine> lines;
    if (!in.lut || keys.empty()) return lines;
    const ProblemThresholds thresholds;
    const std::vector<KeyReport> reports = reviewKeys(keys, *in.lut, in.skinLab, thresholds);
    for (std::size_t i = 0; i < keys.size() && i < reports.size(); ++i) {
        KeyLine l;
        l.drawn = keys[i];
        l.predicted = reports[i].predicted;
        l.share = i < shares.size() ? shares[i] : 0;
        l.name = translated(colourName(srgbToLab(keys[i])));
        for (const Message& m : reports[i].reasonMessages(thresholds)) l.problems << translated(m);
        lines.push_back(std::move(l));
    }
    return lines;
}

// Paints the pages on a device of `width` × `height` device pixels at `dpi`; `newPage` starts the
// next page (false: no more may be made).
template <typename NewPage>
void paintProof(QPainter& p, const ClientProofInput& in, double width, double height, double dpi, NewPage newPage) {
    const QLocale& locale = in.locale;
    const double mm = dpi / 25.4;
    const double margin = 15 * mm;
    const QRectF page(margin, margin, width - 2 * margin, height - 2 * margin);
    auto font = [&](double pt, bool bold = false) {
        QFont f = p.font();
        f.setPointSizeF(pt); // the device's own resolution (the PDF's 300 dpi, the image's) scales it
        f.setBold(bold);
        p.setFont(f);
        return QFontMetricsF(f, p.device()).height();
    };
    auto text = [&](double& y, const QString& s, double pt, bool bold = false) {
        const double h = font(pt, bold);
        const QRectF r(page.left(), y, page.width(), page.bottom() - y);
        QRectF used;
        p.setPen(Qt::black);
        p.drawText(r, Qt::TextWordWrap | Qt::AlignLeft | Qt::AlignTop, s, &used);
        y += std::max(h, used.height()) + 1.5 * mm;
    };
    const QString dateText = locale.toString(in.date, QLocale::LongFormat);
    auto footer = [&] {
        font(8);
        p.setPen(QColor(0x55, 0x55, 0x55));
        p.drawText(QRectF(page.left(), page.bottom() - 8 * mm, page.width(), 8 * mm), Qt::AlignLeft | Qt::AlignBottom | Qt::TextWordWrap,
                   ClientProof::tr("A prediction by Skin-Screen Studio of the healed tattoo on this skin. Healed colours also depend on "
                      "aftercare, sun and time; the photo's lighting is kept. %1").arg(dateText));
    };

    // Page 1: the look, the facts.
    double y = page.top();
    text(y, ClientProof::tr("Tattoo proof: %1").arg(in.designName), 20, true);
    if (!in.clientName.isEmpty()) text(y, ClientProof::tr("For %1").arg(in.clientName), 12);
    text(y, dateText, 10);
    const double factsHeight = 48 * mm;
    const QRectF looks(page.left(), y, page.width(), page.bottom() - y - factsHeight - 10 * mm);
    QImage drawn = in.design ? pageImage(*in.design) : QImage();
    QImage predicted = in.predicted ? pageImage(*in.predicted) : QImage();
    auto caption = [&](const QRectF& r, const QString& s) {
        font(9);
        p.setPen(Qt::black);
        p.drawText(QRectF(r.left(), r.bottom() + 1 * mm, r.width(), 6 * mm), Qt::AlignHCenter | Qt::AlignTop, s);
    };
    if (in.tryOn) {
        const QRectF big(looks.left(), looks.top(), looks.width(), looks.height() * 0.62);
        caption(drawFitted(p, pageImage(*in.tryOn, 3000), big.adjusted(0, 0, 0, -7 * mm)), ClientProof::tr("On your skin, as it will heal (predicted)"));
        const QRectF row(looks.left(), big.bottom() + 2 * mm, looks.width(), looks.bottom() - big.bottom() - 2 * mm);
        const QRectF left(row.left(), row.top(), row.width() / 2 - 3 * mm, row.height() - 7 * mm);
        const QRectF right(row.center().x() + 3 * mm, row.top(), row.width() / 2 - 3 * mm, row.height() - 7 * mm);
        caption(drawFitted(p, drawn, left), ClientProof::tr("As drawn"));
        caption(drawFitted(p, predicted, right), ClientProof::tr("Predicted on %1").arg(in.skinName));
    } else {
        const QRectF left(looks.left(), looks.top(), looks.width() / 2 - 3 * mm, looks.height() - 7 * mm);
        const QRectF right(looks.center().x() + 3 * mm, looks.top(), looks.width() / 2 - 3 * mm, looks.height() - 7 * mm);
        caption(drawFitted(p, drawn, left), ClientProof::tr("As drawn"));
        caption(drawFitted(p, predicted, right), ClientProof::tr("Predicted on %1").arg(in.skinName));
    }
    y = page.bottom() - factsHeight - 8 * mm;
    text(y, ClientProof::tr("Size: %1 × %2 mm").arg(locale.toString(in.widthMm, 'f', 0), locale.toString(in.heightMm, 'f', 0)), 11);
    text(y, ClientProof::tr("Skin: %1 (L* %2, a* %3, b* %4)")
                .arg(in.skinName, locale.toString(in.skinLab.L, 'f', 1), locale.toString(in.skinLab.a, 'f', 1),
                     locale.toString(in.skinLab.b, 'f', 1)), 11);
    if (!in.strategy.isEmpty()) text(y, ClientProof::tr("Colour mapping: %1").arg(in.strategy), 11);
    text(y, in.machineSeconds >= 0 ? ClientProof::tr("Estimated machine time: %1").arg(translated(durationText(in.machineSeconds)))
                                   : ClientProof::tr("Estimated machine time: not known"), 11);
    footer();

    // Page 2: the colours.
    const std::vector<KeyLine> lines = keyLines(in);
    if (lines.empty() || !newPage()) return;
    y = page.top();
    text(y, ClientProof::tr("The colours: as drawn and as they will heal on %1").arg(in.skinName), 16, true);
    int problems = 0;
    for (const KeyLine& l : lines) problems += !l.problems.isEmpty();
    text(y, problems == 0 ? ClientProof::tr("Every colour of the design shows on this skin.")
                          : ClientProof::tr("Colours that will not heal as drawn on this skin: %1 of %2. The artist can propose others that show.")
                                .arg(problems).arg(lines.size()),
         11);
    y += 3 * mm;
    const double swatch = 16 * mm;
    for (const KeyLine& l : lines) {
        if (y + swatch > page.bottom() - 12 * mm) break;
        p.setPen(QPen(QColor(0x70, 0x70, 0x70), 0));
        p.setBrush(colourOf(l.drawn));
        p.drawRect(QRectF(page.left(), y, swatch, swatch));
        p.setBrush(colourOf(labToSrgb(l.predicted)));
        p.drawRect(QRectF(page.left() + swatch + 2 * mm, y, swatch, swatch));
        p.setBrush(Qt::NoBrush);
        double ty = y;
        const QRectF saved = page;
        const double x = page.left() + 2 * swatch + 7 * mm;
        font(11, !l.problems.isEmpty());
        p.setPen(Qt::black);
        const QString head = l.problems.isEmpty()
                                 ? ClientProof::tr("%1 (%2 % of the design): shows").arg(l.name, locale.toString(100 * l.share, 'f', 0))
                                 : ClientProof::tr("%1 (%2 % of the design): a problem hue").arg(l.name, locale.toString(100 * l.share, 'f', 0));
        QRectF used;
        p.drawText(QRectF(x, ty, saved.right() - x, swatch), Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap, head, &used);
        ty += used.height();
        if (!l.problems.isEmpty()) {
            font(9);
            p.drawText(QRectF(x, ty, saved.right() - x, swatch * 2), Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap,
                       l.problems.join(QStringLiteral("; ")), &used);
            ty += used.height();
        }
        y = std::max(y + swatch, ty) + 4 * mm;
    }
    font(9);
    p.setPen(QColor(0x55, 0x55, 0x55));
    p.drawText(QRectF(page.left(), y, page.width(), 10 * mm), Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap,
               ClientProof::tr("Left: the colour as drawn. Right: as it is predicted to heal on this skin."));
    footer();
}

} // namespace

std::vector<QImage> clientProofPages(const ClientProofInput& in, int dpi) {
    const QSize size(int(std::lround(210 / 25.4 * dpi)), int(std::lround(297 / 25.4 * dpi))); // A4
    std::vector<QImage> pages;
    QPainter p;
    auto next = [&] {
        if (p.isActive()) p.end();
        QImage img(size, QImage::Format_RGB32);
        img.fill(Qt::white);
        img.setDotsPerMeterX(int(std::lround(dpi / 0.0254))); // so that point sizes are the page's
        img.setDotsPerMeterY(int(std::lround(dpi / 0.0254)));
        pages.push_back(std::move(img));
        p.begin(&pages.back());
        p.setRenderHint(QPainter::Antialiasing);
        p.setRenderHint(QPainter::SmoothPixmapTransform);
        return true;
    };
    next();
    paintProof(p, in, size.width(), size.height(), dpi, next);
    p.end();
    return pages;
}

Status writeClientProof(const QString& path, const ClientProofInput& in) {
    if (!in.design || !in.predicted) return makeError(ErrorCode::InvalidArgument, SKS_MSG_IN("skinscreen", "the proof needs the design and its prediction"));
    const QString suffix = QFileInfo(path).suffix().toLower();
    QSaveFile file(path);
    if (suffix == QLatin1String("png")) {
        const std::vector<QImage> pages = clientProofPages(in, 150);
        int h = 0;
        for (const QImage& pg : pages) h += pg.height();
        QImage all(pages.front().width(), h, QImage::Format_RGB32);
        QPainter p(&all);
        int y = 0;
        for (const QImage& pg : pages) p.drawImage(0, y, pg), y += pg.height();
        p.end();
        if (!file.open(QIODevice::WriteOnly) || !all.save(&file, "PNG") || !file.commit())
            return makeError(ErrorCode::IoError, Message("could not write " + path.toStdString() + ": " + file.errorString().toStdString()));
        return {};
    }
    if (suffix != QLatin1String("pdf"))
        return makeError(ErrorCode::Unsupported, Message("the proof is written as .pdf or .png, not '." + suffix.toStdString() + "'"));
    if (!file.open(QIODevice::WriteOnly))
        return makeError(ErrorCode::IoError, Message("could not write " + path.toStdString() + ": " + file.errorString().toStdString()));
    {
        QPdfWriter pdf(&file);
        pdf.setResolution(300);
        pdf.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait, QMarginsF(0, 0, 0, 0)));
        pdf.setTitle(ClientProof::tr("Tattoo proof: %1").arg(in.designName));
        pdf.setCreator(QStringLiteral("Skin-Screen Studio"));
        QPainter p(&pdf);
        if (!p.isActive())
            return makeError(ErrorCode::IoError, Message("could not start the PDF " + path.toStdString()));
        p.setRenderHint(QPainter::Antialiasing);
        p.setRenderHint(QPainter::SmoothPixmapTransform);
        paintProof(p, in, pdf.width(), pdf.height(), pdf.resolution(), [&] { return pdf.newPage(); });
        p.end();
    }
    if (!file.commit())
        return makeError(ErrorCode::IoError, Message("could not write " + path.toStdString() + ": " + file.errorString().toStdString()));
    return {};
}

} // namespace skinscreen::ui
