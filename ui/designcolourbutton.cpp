#include "designcolourbutton.h"

#include "commands/setdesigncommand.h"
#include "designloader.h"
#include "errortext.h"
#include "studiodocument.h"

#include <skinscreen/project/project.h>

#include <QActionGroup>
#include <QApplication>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QUndoStack>

#include <cstdlib>

namespace skinscreen::ui {

DesignColourButton::DesignColourButton(StudioDocument* document, QWidget* parent) : QToolButton(parent), m_doc(document) {
    setAutoRaise(true);
    setPopupMode(QToolButton::InstantPopup);
    setMenu(new QMenu(this));
    connect(menu(), &QMenu::aboutToShow, this, &DesignColourButton::rebuildMenu);
    connect(m_doc, &StudioDocument::designChanged, this, &DesignColourButton::refresh);
    if (const char* env = std::getenv("OCIO"); env && *env)
        if (auto c = OcioConfig::fromFile(env))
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
    if (!source.ocioConfig.empty())
        if (auto c = OcioConfig::fromFile(source.ocioConfig))
            m_config = *c;
    const bool choosable = info.sceneData && info.format != "svg" && source.storage != ProjectDesign::Storage::Sample;
    setEnabled(true);
    setPopupMode(choosable ? QToolButton::InstantPopup : QToolButton::DelayedPopup);
    setToolTip(choosable ? tr("The design's colours are read as %1 and converted to the studio's sRGB. Click to choose its input colour space (OpenColorIO).").arg(space)
                         : tr("The design's colours are read as %1 and converted to the studio's sRGB. The input colour space can be chosen for float and 16-bit designs (EXR, TIFF).").arg(space));
    setProperty("choosable", choosable);
}

void DesignColourButton::rebuildMenu() {
    QMenu* m = menu();
    m->clear();
    if (!property("choosable").toBool()) {
        m->addAction(toolTip())->setEnabled(false);
        return;
    }
    const ProjectDesign& source = m_doc->designSource();
    auto* group = new QActionGroup(m);
    QAction* automatic = m->addAction(tr("As the File Says"), this, [this] { setInputColourSpace(QString()); });
    automatic->setCheckable(true);
    automatic->setChecked(source.inputColourSpace.empty());
    group->addAction(automatic);
    m->addSection(m_config.isBuiltin() ? tr("Built-in OCIO config") : tr("OCIO config %1").arg(QFileInfo(QString::fromStdString(m_config.path())).fileName()));
    for (const std::string& name : m_config.inputSpaces()) {
        const QString space = QString::fromStdString(name);
        QAction* a = m->addAction(space, this, [this, space] {
            QString error;
            if (!setInputColourSpace(space, QString(), &error))
                QMessageBox::warning(this, tr("Cannot read the design that way"), error);
        });
        a->setCheckable(true);
        a->setChecked(source.inputColourSpace == name && source.ocioConfig == m_config.path());
        group->addAction(a);
    }
    m->addSeparator();
    m->addAction(tr("Open OCIO Config…"), this, &DesignColourButton::openConfig);
    if (!m_config.isBuiltin())
        m->addAction(tr("Use the Built-in Config"), this, [this] { m_config = OcioConfig::builtin(); });
    if (const char* env = std::getenv("OCIO"); env && *env && m_config.path() != env)
        m->addAction(tr("Use $OCIO (%1)").arg(QString::fromLocal8Bit(env)), this, [this, env] {
            auto c = OcioConfig::fromFile(env);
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

bool DesignColourButton::setInputColourSpace(const QString& space, const QString& configPath, QString* error) {
    auto fail = [error](const QString& why) {
        if (error) *error = why;
        return false;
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
    ProjectDesign source = m_doc->designSource();
    if (source.storage == ProjectDesign::Storage::Sample)
        return fail(tr("The sample design is sRGB."));
    if (!space.isEmpty() && !m_config.hasSpace(space.toStdString()))
        return fail(tr("The OCIO config has no colour space '%1'.").arg(space));
    source.inputColourSpace = space.toStdString();
    source.ocioConfig = space.isEmpty() || m_config.isBuiltin() ? std::string() : m_config.path();
    if (source.inputColourSpace == m_doc->designSource().inputColourSpace && source.ocioConfig == m_doc->designSource().ocioConfig)
        return true; // nothing changes
    auto bytes = projectDesignBytes(Project{.design = source}, m_doc->filePath().toStdString());
    if (!bytes) return fail(errorText(bytes.error()));
    ImageLoadOptions options;
    options.inputColourSpace = source.inputColourSpace;
    if (!m_config.isBuiltin()) options.ocio = m_config;
    ImageInfo info;
    QApplication::setOverrideCursor(Qt::WaitCursor);
    auto img = loadDesignData(QByteArray::fromStdString(*bytes), QString::fromStdString(source.fileName), &info, options);
    QApplication::restoreOverrideCursor();
    if (!img) return fail(errorText(img.error()));
    m_doc->undoStack()->push(new SetDesignCommand(m_doc, std::make_shared<const Image>(std::move(img).value()), source, info,
                                                  space.isEmpty() ? tr("Read the Design as Its File Says")
                                                                  : tr("Read the Design as %1").arg(space)));
    return true;
}

} // namespace skinscreen::ui
