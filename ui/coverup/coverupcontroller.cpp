#include "coverupcontroller.h"
#include "displaycolour.h"
#include "errortext.h"

#include "designloader.h"
#include "previewcontroller.h"
#include "studiodocument.h"

#include <skinscreen/colorimetry/cie.h>
#include <skinscreen/fabrication/job.h>
#include <skinscreen/library/library.h>
#include <skinscreen/lut/previewpipeline.h>

#include <QFile>
#include <QFileInfo>
#include <QUndoStack>

namespace skinscreen::ui {
namespace {

// Old tattoos are designs (at most what a design may be) or job files (a long job is tens of MB).
constexpr qint64 kMaxOldBytes = qint64(256) << 20;

CoverupRegistration registrationOf(const ProjectCoverup& c) { return {c.dx, c.dy, c.scale}; }

// Whether two set-ups plan the same: the opacity is a view setting, drawn, not planned.
bool samePlan(ProjectCoverup a, ProjectCoverup b) {
    a.opacity = b.opacity = 0;
    return a == b;
}

} // namespace

Result<ProjectCoverup> coverupFromFile(const QString& path, std::optional<ProjectCoverup::OldKind> kind, int designWidth, int designHeight) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return makeError(ErrorCode::IoError, "cannot read '" + path.toStdString() + "': " + f.errorString().toStdString());
    if (f.size() > kMaxOldBytes)
        return makeError(ErrorCode::TooLarge, "'" + path.toStdString() + "' is larger than any old tattoo's file (256 MB)");
    const QByteArray bytes = f.readAll();
    ProjectCoverup c;
    c.fileName = QFileInfo(path).fileName().toStdString();
    c.oldKind = kind ? *kind
                     : (path.endsWith(QLatin1String(".json"), Qt::CaseInsensitive) ? ProjectCoverup::OldKind::Job
                                                                                    : ProjectCoverup::OldKind::Image);
    c.bytes = bytes.toStdString();
    c.sha1 = sha1Hex(c.bytes);
    if (c.oldKind == ProjectCoverup::OldKind::Job) {
        auto job = parseJobJson(c.bytes, path.toStdString());
        if (!job) return job.error();
    } else {
        auto img = loadDesignData(bytes, QFileInfo(path).fileName());
        if (!img) return img.error();
        // Same size: on top of each other; otherwise scaled to the design's width, at its top.
        if (img->width != designWidth || img->height != designHeight) {
            c.scale = img->width > 0 ? double(designWidth) / img->width : 1.0;
            c.dx = c.dy = 0;
        }
    }
    return c;
}

Result<CoverupOutcome> planStudioCoverup(const CoverupRequest& r, const RunControl& run) {
    const std::atomic<bool>* cancel = run.cancelFlag();
    auto step = [&](double x, const QString& what) { run.report(x, what.toStdString()); };
    if (!r.design || r.design->empty()) return makeError(ErrorCode::InvalidArgument, "there is no design to tattoo over the old one");
    const ProjectCoverup& c = r.setup;
    const Image design = r.design->toImage(); // on the pool, for the plan at the design's every pixel
    const Mixer skin(r.device, r.skin, Colorimeter());
    const CoverupRegistration reg = registrationOf(c);
    step(0.02, CoverupController::tr("Reading the old tattoo"));
    Result<OldInk> old = makeError(ErrorCode::InvalidArgument, "no old tattoo");
    CoverupOptions options;
    if (c.oldKind == ProjectCoverup::OldKind::Job) {
        auto job = parseJobJson(c.bytes, c.fileName);
        if (!job) return job.error();
        step(0.1, CoverupController::tr("Reading the old job's G-code"));
        old = oldInkFromJob(*job, r.device, Mixer(r.device, r.oldSkin, Colorimeter()), design.width, design.height, reg, cancel);
    } else {
        auto img = loadDesignData(QByteArray::fromStdString(c.bytes), QString::fromStdString(c.fileName));
        if (!img) return img.error();
        step(0.1, CoverupController::tr("Separating the old ink"));
        if (c.oldKind == ProjectCoverup::OldKind::Photo) {
            options.oldKind = CoverupOptions::OldKind::Photo;
            old = oldInkFromPhoto(*img, skin, r.device, design.width, design.height, reg, options, cancel);
        } else {
            const PreviewPipeline oldPipeline(r.device, r.oldSkin, r.strategy);
            old = oldInkFromDesign(*img, oldPipeline, design.width, design.height, reg, cancel);
        }
    }
    if (!old) return old.error();
    step(0.3, CoverupController::tr("Planning the new ink over the old (Eq. 10)"));
    auto plan = planCoverup(*old, design, skin, r.device, options,
                            run.part(0.3, 0.9, [what = CoverupController::tr("Planning the new ink over the old (Eq. 10)").toStdString()](
                                                   const Message&) { return Message(what); }));
    if (!plan) return plan.error();
    step(0.92, CoverupController::tr("Drawing the results"));
    CoverupOutcome out;
    out.setup = c;
    out.design = r.design;
    out.oldOnSkin = toDisplayImage(oldInkImage(*old, skin));
    out.planned = toDisplayImage(coverupResultImage(*plan, skin, *old));
    out.rule = toDisplayImage(coverupResultImage(*plan, skin, *old, true));
    out.heat = toDisplayImage(coverupHeatMap(*plan, skin));
    out.designImage = toDisplayImage(design);
    out.plan = std::make_shared<const CoverupPlan>(std::move(plan).value());
    step(1.0, CoverupController::tr("Done"));
    return out;
}

CoverupController::CoverupController(StudioDocument* document, QObject* parent) : QObject(parent), m_doc(document) {
    m_debounce.setSingleShot(true);
    m_debounce.setInterval(120); // one plan for a burst of alignment steps
    connect(&m_debounce, &QTimer::timeout, this, &CoverupController::start);
    connect(&m_watcher, &QFutureWatcher<Result<CoverupOutcome>>::finished, this, &CoverupController::onFinished);
    connect(&m_watcher, &QFutureWatcher<Result<CoverupOutcome>>::progressValueChanged, this,
            [this](int v) { emit progress(v, m_watcher.progressText()); });
    for (auto sig : {&StudioDocument::coverupChanged, &StudioDocument::effectiveDesignChanged, &StudioDocument::designChanged,
                     &StudioDocument::substrateChanged, &StudioDocument::deviceChanged, &StudioDocument::strategyChanged,
                     &StudioDocument::userSubstratesChanged})
        connect(m_doc, sig, this, &CoverupController::schedule);
}

CoverupController::~CoverupController() {
    m_task.cancel();
    m_task.waitForFinished();
}

bool CoverupController::loadOld(const QString& path, std::optional<ProjectCoverup::OldKind> kind, QString* error) {
    const auto design = m_doc->effectiveDesign();
    auto c = coverupFromFile(path, kind, design ? design->width() : 0, design ? design->height() : 0);
    if (!c) {
        if (error) *error = errorText(c.error());
        return false;
    }
    if (m_doc->coverup()) {
        c->opacity = m_doc->coverup()->opacity;
        c->oldSubstrateId = m_doc->coverup()->oldSubstrateId;
    }
    m_doc->editCoverup(*c, tr("Load Old Tattoo"));
    return true;
}

void CoverupController::setAlignment(double dx, double dy, double scale) {
    if (!m_doc->coverup()) return;
    ProjectCoverup c = *m_doc->coverup();
    c.dx = dx, c.dy = dy, c.scale = scale;
    m_doc->editCoverup(c, tr("Align Old Tattoo"), true);
}

void CoverupController::setOpacity(double opacity) {
    if (!m_doc->coverup()) return;
    ProjectCoverup c = *m_doc->coverup();
    c.opacity = std::clamp(opacity, 0.0, 1.0);
    m_doc->editCoverup(c, tr("Align Old Tattoo"), true);
}

void CoverupController::setOldSubstrate(const QString& id) {
    if (!m_doc->coverup()) return;
    ProjectCoverup c = *m_doc->coverup();
    c.oldSubstrateId = id.toStdString();
    m_doc->editCoverup(c, tr("Set Old Tattoo's Skin"));
}

void CoverupController::setOldKind(ProjectCoverup::OldKind kind) {
    if (!m_doc->coverup() || m_doc->coverup()->oldKind == ProjectCoverup::OldKind::Job || kind == ProjectCoverup::OldKind::Job) return;
    ProjectCoverup c = *m_doc->coverup();
    c.oldKind = kind;
    m_doc->editCoverup(c, kind == ProjectCoverup::OldKind::Photo ? tr("Old Tattoo Is a Photo") : tr("Old Tattoo Is Its Design"));
}

void CoverupController::remove() {
    if (!m_doc->coverup()) return;
    m_doc->editCoverup(std::nullopt, tr("Remove Old Tattoo"));
}

void CoverupController::cancel() {
    m_debounce.stop();
    m_again = false;
    m_task.cancel();
}

bool CoverupController::isCurrent() const {
    if (!m_outcome || !m_doc->coverup()) return false;
    return samePlan(m_outcome->setup, *m_doc->coverup()) && m_outcome->design == m_doc->effectiveDesign() && !isPlanning();
}

CoverupRequest CoverupController::request() const {
    CoverupRequest r;
    r.setup = *m_doc->coverup();
    r.design = m_doc->effectiveDesign();
    r.device = m_doc->device();
    r.skin = m_doc->substrate();
    r.oldSkin = r.skin;
    const std::string& id = r.setup.oldSubstrateId;
    if (!id.empty()) {
        bool found = false;
        for (const Substrate& s : m_doc->userSubstrates())
            if (s.id == id) r.oldSkin = s, found = true;
        if (!found)
            if (const Substrate* s = findSubstrate(id)) r.oldSkin = *s;
    }
    r.strategy = m_doc->strategy();
    return r;
}

void CoverupController::schedule() {
    if (!m_doc->coverup()) {
        cancel();
        const bool had = m_outcome != nullptr || !m_error.isEmpty();
        m_outcome.reset();
        m_error.clear();
        if (had) emit outcomeChanged();
        return;
    }
    if (m_outcome) {
        if (samePlan(m_outcome->setup, *m_doc->coverup()) && m_outcome->design == m_doc->effectiveDesign() && !m_running) {
            emit outcomeChanged(); // the opacity: drawn, not planned
            return;
        }
    }
    m_debounce.start();
}

void CoverupController::start() {
    if (!m_doc->coverup()) return;
    if (m_running) {
        m_again = true; // once this one stops
        m_task.cancel();
        return;
    }
    m_error.clear();
    const CoverupRequest r = request();
    emit planningStarted();
    m_running = true;
    m_task = BackgroundTask<Result<CoverupOutcome>>::start(
        [r](const RunControl& run) { return planStudioCoverup(r, run); });
    m_watcher.setFuture(m_task.future());
}

void CoverupController::onFinished() {
    m_running = false;
    Result<CoverupOutcome> r = m_task.result();
    if (m_again) {
        m_again = false;
        start();
        return;
    }
    if (r.ok()) {
        m_outcome = std::make_shared<const CoverupOutcome>(std::move(r).value());
        m_error.clear();
    } else if (r.error().code == ErrorCode::Cancelled) {
        m_error = tr("Planning the cover-up was cancelled.");
    } else {
        m_outcome.reset();
        m_error = errorText(r.error());
    }
    emit outcomeChanged();
}

} // namespace skinscreen::ui
