#include "designcolourbutton.h"

#include "backgroundtask.h"
#include "designloader.h"
#include "errortext.h"
#include "studiodocument.h"

#include <skinscreen/project/project.h>

#include <QActionGroup>
#include <QApplication>
#include <QFileDialog>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QMenu>
#include <QMessageBox>
#include <QUndoStack>


namespace skinscreen::ui {

DesignColourButton::DesignColourButton(StudioDocument* document, QWidget* parent) : QToolButton(parent), m_doc(document) {
    connect(this, &DesignColourButton::inputColourSpaceRead, this, [this](bool ok, const QString& error) {
        if (!ok && !error.isEmpty() && QApplication::platformName() != QLatin1String("offscreen"))
            QMessageBox::warning(this, tr("Cannot read the design that way"), error);
    });
    setAutoRaise(true);
    setPopupMode(QToolButton::InstantPopup);
    setMenu(new QMenu(this));
    connect(menu(), &QMenu::aboutToShow, this, &DesignColourButton::rebuildMenu);
    connect(m_doc, &StudioDocument::designChanged, this, &DesignColourButton::refresh);
    if (auto c = OcioConfig::fromEnvironment()) // else the built-in config
        m_config = *c;
    refresh();
}

void DesignColourButton::refresh() {
    const ImageInfo& info = m_doc->designInfo();
    const QString space = QString::fromStdString(info.colourSpace);
    QString text;
    switch (info.colourSource) {
    case ImageInfo::ColourSource::Untagged: text = tr("sRGB (untagged)"); break;
    case ImageInfo::ColourSource::Embedded: text = tr("%1 (embedded profile)").arg(space); break;
    case ImageInfo::ColourSource::Linear: text = tr("Linear Rec.709 (float data)"); break;
    case ImageInfo::ColourSource::Ocio: text = tr("%1 (OpenColorIO)").arg(space); break;
    }
    setText(text);
    const ProjectDesign& source = m_doc->designSource();
    if (!source.ocioConfig.empty() && source.ocioConfig != m_config.path())
        if (auto c = OcioConfig::fromFile(source.ocioConfig))
            m_config = *c;
    const bool choosable = info.sceneData && info.format != "svg" && source.storage != ProjectDesign::Storage::Sample;
    setEnabled(!m_reading);
    setPopupMode(choosable ? QToolButton::InstantPopup : QToolButton::DelayedPopup);
    setToolTip(choosable ? tr("The design's colours are read as %1 and converted to the studio's sRGB. Click to choose its input colour space (OpenColorIO).").arg(space)
                         : tr("The design's colours are read as %1 and converted to the studio's sRGB. The input colour space can be chosen for float and 16-bit designs (EXR, TIFF).").arg(space));
    m_choosable = choosable;
}

void DesignColourButton::rebuildMenu() {
    QMenu* m = menu();
    m->clear();
    if (!m_choosable) {
        m->addAction(toolTip())->setEnabled(false);
        return;
    }
    const ProjectDesign& source = m_doc->designSource();
    auto* group = new QActionGroup(m);
    QAction* automatic = m->addAction(tr("As the File Says"), this, [this] { chooseInputColourSpace(QString()); });
    automatic->setCheckable(true);
    automatic->setChecked(source.inputColourSpace.empty());
    group->addAction(automatic);
    m->addSection(m_config.isBuiltin() ? tr("Built-in OCIO config") : tr("OCIO config %1").arg(QFileInfo(QString::fromStdString(m_config.path())).fileName()));
    for (const std::string& name : m_config.inputSpaces()) {
        const QString space = QString::fromStdString(name);
        QAction* a = m->addAction(space, this, [this, space] { chooseInputColourSpace(space); });
        a->setCheckable(true);
        a->setChecked(source.inputColourSpace == name && source.ocioConfig == m_config.path());
        group->addAction(a);
    }
    m->addSeparator();
    m->addAction(tr("Open OCIO Config…"), this, &DesignColourButton::openConfig);
    if (!m_config.isBuiltin())
        m->addAction(tr("Use the Built-in Config"), this, [this] { m_config = OcioConfig::builtin(); });
    if (const std::string env = OcioConfig::environmentPath(); !env.empty() && m_config.path() != env)
        m->addAction(tr("Use $OCIO (%1)").arg(QString::fromStdString(env)), this, [this] {
            auto c = OcioConfig::fromEnvironment();
            if (c)
                m_config = *c;
            else
                QMessageBox::warning(this, tr("Cannot use the OCIO config"), errorText(c.error()));
        });
}

void DesignColourButton::openConfig() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open OCIO Config"), QString(), tr("OpenColorIO configs (*.ocio)"));
    if (path.isEmpty())
        return;
    auto c = OcioConfig::fromFile(path.toStdString());
    if (!c) {
        QMessageBox::warning(this, tr("Cannot use the OCIO config"), errorText(c.error()));
        return;
    }
    m_config = *c;
    menu()->popup(mapToGlobal(QPoint(0, 0))); // the new config's spaces, at once
}

std::optional<DesignColourButton::Reread> DesignColourButton::prepare(const QString& space, const QString& configPath, QString* error) {
    auto fail = [error](const QString& why) -> std::optional<Reread> {
        if (error) *error = why;
        return std::nullopt;
    };
    if (!configPath.isEmpty()) {
        if (configPath == QLatin1String("builtin")) {
            m_config = OcioConfig::builtin();
        } else {
            auto c = OcioConfig::fromFile(configPath.toStdString());
            if (!c) return fail(errorText(c.error()));
            m_config = *c;
        }
    }
    Reread r;
    r.space = space;
    r.source = m_doc->designSource();
    if (r.source.storage == ProjectDesign::Storage::Sample)
        return fail(tr("The sample design is sRGB."));
    if (!space.isEmpty() && !m_config.hasSpace(space.toStdString()))
        return fail(tr("The OCIO config has no colour space '%1'.").arg(space));
    r.source.inputColourSpace = space.toStdString();
    r.source.ocioConfig = space.isEmpty() || m_config.isBuiltin() ? std::string() : m_config.path();
    if (r.source.inputColourSpace == m_doc->designSource().inputColourSpace && r.source.ocioConfig == m_doc->designSource().ocioConfig)
        return r; // nothing changes: no bytes
    auto bytes = projectDesignBytes(Project{.design = r.source}, m_doc->filePath().toStdString());
    if (!bytes) return fail(errorText(bytes.error()));
    r.bytes = std::move(bytes).value();
    r.options.inputColourSpace = r.source.inputColourSpace;
    if (!m_config.isBuiltin()) r.options.ocio = std::make_shared<const OcioConfig>(m_config);
    return r;
}

DesignColourButton::Loaded DesignColourButton::load(const Reread& r) {
    Loaded out;
    auto img = loadDesignData(QByteArray::fromStdString(r.bytes), QString::fromStdString(r.source.fileName), &out.info, r.options);
    if (img)
        out.image = StudioDocument::tiledDesign(*img, out.info);
    else
        out.error = errorText(img.error());
    return out;
}

void DesignColourButton::apply(const Reread& r, const Loaded& loaded) {
    m_doc->replaceDesign(loaded.image, r.source, loaded.info,
                         r.space.isEmpty() ? tr("Read the Design as Its File Says") : tr("Read the Design as %1").arg(r.space));
}

bool DesignColourButton::setInputColourSpace(const QString& space, const QString& configPath, QString* error) {
    const auto r = prepare(space, configPath, error);
    if (!r) return false;
    if (r->bytes.empty()) return true;
    const Loaded loaded = load(*r);
    if (!loaded.image) {
        if (error) *error = loaded.error;
        return false;
    }
    apply(*r, loaded);
    return true;
}

void DesignColourButton::chooseInputColourSpace(const QString& space) {
    QString error;
    auto r = prepare(space, QString(), &error);
    if (!r || r->bytes.empty()) {
        emit inputColourSpaceRead(r.has_value(), error);
        return;
    }
    m_reading = true;
    setEnabled(false);
    setText(tr("Reading the design as %1…").arg(space.isEmpty() ? tr("its file says") : space));
    const ProjectDesign before = m_doc->designSource();
    const auto design = m_doc->design();
    auto* watcher = new QFutureWatcher<Loaded>(this);
    connect(watcher, &QFutureWatcherBase::finished, this, [this, watcher, reread = *r, before, design] {
        watcher->deleteLater();
        m_reading = false;
        const Loaded loaded = watcher->result();
        const bool current = m_doc->design() == design && m_doc->designSource() == before;
        if (current && loaded.image)
            apply(reread, loaded);
        refresh();
        if (!loaded.image)
            emit inputColourSpaceRead(false, loaded.error);
        else
            emit inputColourSpaceRead(current, current ? QString() : tr("The design changed meanwhile; it was not read again."));
    });
    watcher->setFuture(BackgroundTask<Loaded>::start([reread = *r](const RunControl&) { return load(reread); }).future());
}

} // namespace skinscreen::ui
