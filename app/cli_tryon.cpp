// skinscreen tryon: the predicted tattoo on a photo of the client's skin (core/tryon), and the
// client proof (ui/consult/clientproof).
#include "clisupport.h"

#include <clientproof.h>
#include <designloader.h>

#include <skinscreen/colorimetry/cie.h>
#include <skinscreen/fabrication/jobbuilder.h>
#include <skinscreen/library/library.h>
#include <skinscreen/preview/previewengine.h>
#include <skinscreen/skin/photoskin.h>
#include <skinscreen/tryon/tryon.h>

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>

namespace skinscreen::app {
namespace {

// "X,Y,…": exactly `count` numbers (C locale, whatever the desktop's).
std::optional<std::vector<double>> numbers(const QString& text, int count) {
    const QStringList parts = text.split(QLatin1Char(','));
    if (parts.size() != count) return std::nullopt;
    std::vector<double> v;
    for (const QString& s : parts) {
        bool ok = false;
        const double x = s.trimmed().toDouble(&ok);
        if (!ok || !std::isfinite(x)) return std::nullopt;
        v.push_back(x);
    }
    return v;
}

// A picked point's box: 9 × 9 photo pixels about it, as the studio's pick averages.
PixelBox boxAt(double x, double y) { return {int(std::floor(x)) - 4, int(std::floor(y)) - 4, 9, 9}; }

QJsonArray pointJson(const PhotoPoint& p) { return {std::round(p.x * 1000) / 1000, std::round(p.y * 1000) / 1000}; }

} // namespace

int cmdTryOn(const QStringList& args) {
    QCommandLineParser p;
    p.addPositionalArgument(QStringLiteral("DESIGN"), QStringLiteral("Design image or project (.skinscreen: its design, skin, strategy and try-on photo and placement unless an option overrides them)."));
    p.addOption({QStringLiteral("photo"), QStringLiteral("Photo of the body part (JPEG, PNG, TIFF, HEIC where OpenImageIO reads it; an embedded ICC profile is honoured)."), QStringLiteral("PHOTO")});
    p.addOption({QStringLiteral("substrate"), QStringLiteral("The client's skin: library id or substrate file (default: the project's, else %1).").arg(QLatin1String(kDefaultSubstrateId)), QStringLiteral("NAME|FILE"), QLatin1String(kDefaultSubstrateId)});
    p.addOption({QStringLiteral("skin-at"), QStringLiteral("Pick the skin from the photo instead: the mean of 9 x 9 pixels about X,Y (bare skin near the design)."), QStringLiteral("X,Y")});
    p.addOption({QStringLiteral("white"), QStringLiteral("With --skin-at: a white or grey card in the photo at X,Y, to white-balance the picked skin."), QStringLiteral("X,Y")});
    p.addOption({QStringLiteral("corners"), QStringLiteral("The design's top-left, top-right, bottom-right and bottom-left corners in photo pixels (pixel centres at +0.5)."), QStringLiteral("X1,Y1,X2,Y2,X3,Y3,X4,Y4")});
    p.addOption({QStringLiteral("device"), QStringLiteral("Device JSON file (default: the project's, else the reference device)."), QStringLiteral("FILE")});
    p.addOption({QStringLiteral("strategy"), QStringLiteral("Gamut mapping: direct (default), adapted, morph, sgck, hpminde or none."), QStringLiteral("NAME"), QStringLiteral("direct")});
    p.addOption({QStringLiteral("as-drawn"), QStringLiteral("Put the design's own colours on the photo instead of the prediction (for comparison).")});
    p.addOption({QStringLiteral("width-mm"), QStringLiteral("The design's width on the skin (the size the proof states, and what --bend-radius-mm is measured against)."), QStringLiteral("MM")});
    p.addOption({QStringLiteral("ruler"), QStringLiteral("A known length drawn on the photo: its two ends and its length in mm; the design's size then follows from its corners."), QStringLiteral("X1,Y1,X2,Y2,MM")});
    p.addOption({QStringLiteral("bend-radius-mm"), QStringLiteral("Wrap the design round a limb of this radius (0, the default: flat)."), QStringLiteral("MM"), QStringLiteral("0")});
    p.addOption({QStringLiteral("bend-axis"), QStringLiteral("The limb's axis: height (along the design's height, default) or width."), QStringLiteral("AXIS"), QStringLiteral("height")});
    p.addOption({{QStringLiteral("o"), QStringLiteral("output")}, QStringLiteral("The photo with the tattoo (.png, .tif)."), QStringLiteral("OUT.png")});
    p.addOption({QStringLiteral("proof"), QStringLiteral("Also write the client proof: a PDF (or .png of its first page) with the design, the try-on, the colours and the size."), QStringLiteral("FILE.pdf")});
    p.addOption({QStringLiteral("client"), QStringLiteral("The client's name for the proof."), QStringLiteral("NAME")});
    p.addOption({QStringLiteral("json"), QStringLiteral("Print the skin used, the placement and the tattooed pixel count as JSON.")});
    int code = 0;
    if (!parse(p, args, QStringLiteral("Puts the predicted healed tattoo on a photo of the client's skin: each tattooed pixel is the "
                                       "prediction on the skin times the photo's own shading there (the photo's pixel over the skin's "
                                       "colour, per channel in linear light); pixels away from the design are the photo's, unchanged."), code))
        return code;
    if (p.positionalArguments().size() != 1) return fail(QStringLiteral("tryon needs exactly one DESIGN"));
    if (!p.isSet(QStringLiteral("output"))) return fail(QStringLiteral("tryon needs -o OUT.png"));
    auto input = loadDesignInput(p.positionalArguments().front());
    if (!input) return fail(input.error());
    // A project's try-on (Tools ▸ Try On…) gives the photo and the placement unless the options do.
    const std::optional<ProjectTryOn> saved = input->project ? input->project->tryOn : std::nullopt;
    if (!p.isSet(QStringLiteral("photo")) && !saved) return fail(QStringLiteral("tryon needs --photo PHOTO (or a project with a try-on photo)"));
    if (!p.isSet(QStringLiteral("corners")) && !saved)
        return fail(QStringLiteral("tryon needs --corners X1,Y1,X2,Y2,X3,Y3,X4,Y4 (the design's corners on the photo)"));
    if (p.isSet(QStringLiteral("substrate")) && p.isSet(QStringLiteral("skin-at")))
        return fail(QStringLiteral("give either --substrate or --skin-at, not both"));
    if (p.isSet(QStringLiteral("white")) && !p.isSet(QStringLiteral("skin-at")))
        return fail(QStringLiteral("--white needs --skin-at (it white-balances the skin picked from the photo)"));

    TryOnPlacement placement = saved ? saved->placement : TryOnPlacement{};
    if (p.isSet(QStringLiteral("corners"))) {
        const auto c = numbers(p.value(QStringLiteral("corners")), 8);
        if (!c) return fail(QStringLiteral("--corners needs eight numbers: X1,Y1,X2,Y2,X3,Y3,X4,Y4"));
        for (int i = 0; i < 4; ++i) placement.corners[std::size_t(i)] = {(*c)[std::size_t(2 * i)], (*c)[std::size_t(2 * i + 1)]};
    }
    if (p.isSet(QStringLiteral("width-mm"))) {
        bool ok = false;
        placement.widthMm = p.value(QStringLiteral("width-mm")).toDouble(&ok);
        if (!ok || !(placement.widthMm > 0) || !std::isfinite(placement.widthMm)) return fail(QStringLiteral("--width-mm must be a positive number"));
    }
    if (p.isSet(QStringLiteral("ruler"))) {
        const auto r = numbers(p.value(QStringLiteral("ruler")), 5);
        if (!r || !((*r)[4] > 0)) return fail(QStringLiteral("--ruler needs X1,Y1,X2,Y2,MM with a positive length"));
        placement.ruler = PhotoRuler{{(*r)[0], (*r)[1]}, {(*r)[2], (*r)[3]}, (*r)[4]};
        if (!(placement.ruler->mmPerPixel() > 0)) return fail(QStringLiteral("--ruler's two ends are the same point"));
    }
    if (p.isSet(QStringLiteral("bend-radius-mm")) || p.isSet(QStringLiteral("bend-axis"))) {
        bool ok = false;
        placement.bend.radiusMm = p.value(QStringLiteral("bend-radius-mm")).toDouble(&ok);
        if (!ok || placement.bend.radiusMm < 0 || !std::isfinite(placement.bend.radiusMm))
            return fail(QStringLiteral("--bend-radius-mm must be 0 or a positive number"));
        const QString axis = p.value(QStringLiteral("bend-axis"));
        if (axis == QLatin1String("width")) placement.bend.axis = TryOnBend::Axis::AlongWidth;
        else if (axis != QLatin1String("height")) return fail(QStringLiteral("--bend-axis must be height or width"));
    }

    ImageInfo photoInfo;
    auto photo = p.isSet(QStringLiteral("photo"))
                     ? loadImage(p.value(QStringLiteral("photo")).toStdString(), &photoInfo)
                     : ui::loadDesignData(QByteArray::fromStdString(saved->bytes), QString::fromStdString(saved->fileName), &photoInfo);
    if (!photo) return fail(photo.error());
    const QString photoName = p.isSet(QStringLiteral("photo")) ? p.value(QStringLiteral("photo")) : QString::fromStdString(saved->fileName);
    auto device = deviceFor(p, *input);
    if (!device) return fail(device.error());
    const auto strategy = strategyFor(p, *input);
    if (!strategy) return fail(QStringLiteral("unknown --strategy '%1' (use direct, adapted, morph, sgck, hpminde or none)").arg(p.value(QStringLiteral("strategy"))));

    // The skin: the project's or the option's, or picked from the photo (white-balanced).
    Substrate substrate;
    QString skinSource;
    if (p.isSet(QStringLiteral("skin-at"))) {
        const auto at = numbers(p.value(QStringLiteral("skin-at")), 2);
        if (!at) return fail(QStringLiteral("--skin-at needs X,Y"));
        auto skin = meanColour(*photo, boxAt((*at)[0], (*at)[1]));
        if (!skin) return fail(skin.error());
        std::optional<Rgb> white;
        if (p.isSet(QStringLiteral("white"))) {
            const auto w = numbers(p.value(QStringLiteral("white")), 2);
            if (!w) return fail(QStringLiteral("--white needs X,Y"));
            auto card = meanColour(*photo, boxAt((*w)[0], (*w)[1]));
            if (!card) return fail(card.error());
            white = *card;
        }
        auto picked = substrateFromPhotoColour(*skin, white, *device, "photo-skin", "Skin picked from the photo");
        if (!picked) return fail(picked.error());
        substrate = std::move(picked->substrate);
        skinSource = QStringLiteral("photo");
    } else {
        auto s = substrateFor(p, *input);
        if (!s) return fail(s.error());
        substrate = std::move(s).value();
        skinSource = QStringLiteral("substrate");
    }

    // The prediction of the whole design on that skin (the preview engine's), then the layer.
    auto design = std::make_shared<const Image>(std::move(input->design));
    auto ctx = PreviewContext::create(*device, substrate, *strategy);
    ctx->focus = design;
    if (!bakePreviewLut(*ctx, Executor::shared())) return fail(QStringLiteral("the prediction could not be computed"));
    const Lab skinLab = ctx->pipeline->substrateLab();
    Result<TryOnLayer> layer = makeError(ErrorCode::InvalidArgument, "no layer");
    PreviewImages predicted;
    const bool asDrawn = p.isSet(QStringLiteral("as-drawn")); // a project's "As drawn" is the view's, not the output's
    if (asDrawn) {
        layer = TryOnLayer::asDrawn(*design, skinLab);
    } else {
        applyPreviewLut(*ctx, *design, predicted, Executor::shared());
        layer = TryOnLayer::fromPrediction(*design, predicted.predicted, skinLab);
    }
    if (!layer) return fail(layer.error());
    auto tried = renderTryOn(*photo, *layer, placement);
    if (!tried) return fail(tried.error());

    // The proof first: its job estimate may fail (a design too large for the bed), and then
    // nothing is written.
    if (p.isSet(QStringLiteral("proof"))) {
        const double widthMm = placement.designWidthMm();
        if (!(widthMm > 0)) return fail(QStringLiteral("--proof needs the design's size: --width-mm W or --ruler X1,Y1,X2,Y2,MM"));
        ClientProofInput proof;
        proof.designName = QFileInfo(input->source).fileName();
        proof.locale = QLocale(QLocale::English, QLocale::UnitedKingdom); // the CLI speaks English
        proof.clientName = p.value(QStringLiteral("client"));
        proof.design = design;
        proof.tryOn = std::make_shared<const Image>(tried->image);
        if (predicted.predicted.empty()) applyPreviewLut(*ctx, *design, predicted, Executor::shared());
        proof.predicted = std::make_shared<const Image>(std::move(predicted.predicted));
        proof.skinName = QString::fromStdString(substrate.name);
        proof.skinLab = skinLab;
        proof.widthMm = widthMm;
        proof.heightMm = widthMm * design->height / design->width;
        proof.lut = &ctx->lut;
        proof.strategy = QString::fromStdString(toString(*strategy));
        JobRequest request;
        request.device = *device;
        request.substrate = substrate;
        request.strategy = *strategy;
        request.placement.widthMm = widthMm;
        request.designSource = input->source.toStdString();
        auto job = buildJobFromDesign(*design, request);
        if (!job) return fail(job.error());
        proof.machineSeconds = job->estimatedSeconds();
        if (Status s = writeClientProof(p.value(QStringLiteral("proof")), proof); !s) return fail(s.error());
    }
    if (Status s = saveImage(p.value(QStringLiteral("output")).toStdString(), tried->image, 8); !s) return fail(s.error());

    if (p.isSet(QStringLiteral("json"))) {
        QJsonArray corners;
        for (const PhotoPoint& pt : placement.corners) corners.append(pointJson(pt));
        QJsonObject place{{QStringLiteral("corners"), corners},
                          {QStringLiteral("width_mm"), std::round(placement.designWidthMm() * 100) / 100},
                          {QStringLiteral("bend_radius_mm"), placement.bend.radiusMm},
                          {QStringLiteral("bend_axis"), placement.bend.axis == TryOnBend::Axis::AlongHeight ? QStringLiteral("height") : QStringLiteral("width")}};
        if (placement.ruler)
            place.insert(QStringLiteral("ruler"), QJsonObject{{QStringLiteral("a"), pointJson(placement.ruler->a)},
                                                              {QStringLiteral("b"), pointJson(placement.ruler->b)},
                                                              {QStringLiteral("length_mm"), placement.ruler->lengthMm},
                                                              {QStringLiteral("mm_per_pixel"), placement.ruler->mmPerPixel()}});
        out(QString::fromUtf8(QJsonDocument(QJsonObject{
            {QStringLiteral("design"), p.positionalArguments().front()},
            {QStringLiteral("photo"), photoName},
            {QStringLiteral("output"), p.value(QStringLiteral("output"))},
            {QStringLiteral("photo_width"), photo->width},
            {QStringLiteral("photo_height"), photo->height},
            {QStringLiteral("photo_colour_space"), QString::fromStdString(photoInfo.colourSpace)},
            {QStringLiteral("skin_source"), skinSource},
            {QStringLiteral("substrate"), QString::fromStdString(substrate.id)},
            {QStringLiteral("skin_lab"), labJson(skinLab)},
            {QStringLiteral("strategy"), QString::fromStdString(toString(*strategy))},
            {QStringLiteral("as_drawn"), asDrawn},
            {QStringLiteral("placement"), place},
            {QStringLiteral("tattooed_pixels"), double(tried->tattooedPixels)}}).toJson()));
    } else {
        err(QStringLiteral("%1 on %2 (%3): %4 tattooed pixels\n")
                .arg(p.positionalArguments().front(), photoName, QString::fromStdString(substrate.name))
                .arg(tried->tattooedPixels));
    }
    return 0;
}

} // namespace skinscreen::app
