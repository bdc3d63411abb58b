#include "preferences.h"
#include "errortext.h"

#include "previewcontroller.h"
#include "studiodocument.h"

#include <skinscreen/fabrication/job.h>
#include <skinscreen/io/materialio.h>

#include <QComboBox>
#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>

namespace skinscreen::ui {

Preferences Preferences::load() {
    const QSettings s;
    Preferences p;
    p.devicePath = s.value(QStringLiteral("defaults/device")).toString();
    p.profilePath = s.value(QStringLiteral("defaults/machineProfile")).toString();
    p.strategy = parseMappingStrategy(s.value(QStringLiteral("defaults/strategy"), QStringLiteral("direct")).toString().toStdString())
                     .value_or(MappingStrategy::Direct);
    p.lutSize = s.value(QStringLiteral("highAccuracyPreview"), false).toBool() ? 65 : 33;
    p.inches = s.value(QStringLiteral("units")).toString() == QLatin1String("in");
    p.language = s.value(QStringLiteral("language")).toString();
    p.monitorProfile = s.value(QStringLiteral("monitorProfile"), QStringLiteral("system")).toString();
    return p;
}

void Preferences::save() const {
    QSettings s;
    s.setValue(QStringLiteral("defaults/device"), devicePath);
    s.setValue(QStringLiteral("defaults/machineProfile"), profilePath);
    s.setValue(QStringLiteral("defaults/strategy"), QString::fromStdString(toString(strategy)));
    s.setValue(QStringLiteral("highAccuracyPreview"), lutSize == 65);
    s.setValue(QStringLiteral("units"), inches ? QStringLiteral("in") : QStringLiteral("mm"));
    s.setValue(QStringLiteral("language"), language);
    s.setValue(QStringLiteral("monitorProfile"), monitorProfile);
}

void Preferences::applyTo(StudioDocument& doc, QString* warning) const {
    QStringList problems;
    if (!devicePath.isEmpty()) {
        if (auto d = loadDeviceFile(devicePath.toStdString()))
            doc.setDevice(*d);
        else
            problems << errorText(d.error());
    }
    if (!profilePath.isEmpty()) {
        auto p = loadMachineProfileFile(profilePath.toStdString());
        if (p)
            doc.setMachineProfile(*p);
        else
            problems << errorText(p.error());
    }
    doc.setStrategy(strategy);
    doc.setLutSize(lutSize);
    if (warning)
        *warning = problems.isEmpty() ? QString()
                                      : QCoreApplication::translate("Preferences", "A default in Preferences was skipped: %1")
                                            .arg(problems.join(QStringLiteral("; ")));
}

namespace {
QWidget* fileRow(QWidget* parent, QLineEdit* edit, const QString& title, const QString& filter) {
    auto* w = new QWidget(parent);
    auto* l = new QHBoxLayout(w);
    l->setContentsMargins(0, 0, 0, 0);
    auto* browse = new QPushButton(PreferencesDialog::tr("Browse…"), w);
    auto* clear = new QPushButton(PreferencesDialog::tr("Bundled"), w);
    QObject::connect(browse, &QPushButton::clicked, w, [=] {
        const QString path = QFileDialog::getOpenFileName(w, title, edit->text(), filter);
        if (!path.isEmpty()) edit->setText(path);
    });
    QObject::connect(clear, &QPushButton::clicked, edit, &QLineEdit::clear);
    l->addWidget(edit, 1);
    l->addWidget(browse);
    l->addWidget(clear);
    return w;
}
} // namespace

PreferencesDialog::PreferencesDialog(const Preferences& p, QWidget* parent) : QDialog(parent) {
    setWindowTitle(tr("Preferences"));
    auto* form = new QFormLayout(this);
    m_device = new QLineEdit(p.devicePath, this);
    m_device->setPlaceholderText(tr("the bundled reference device"));
    m_profile = new QLineEdit(p.profilePath, this);
    m_profile->setPlaceholderText(tr("the default machine profile"));
    form->addRow(tr("Default &device:"), fileRow(this, m_device, tr("Default Device"), tr("Devices (*.json)")));
    form->addRow(tr("Default &machine profile:"), fileRow(this, m_profile, tr("Default Machine Profile"), tr("Machine profiles (*.json)")));
    m_strategy = new QComboBox(this);
    for (MappingStrategy st : allMappingStrategies()) m_strategy->addItem(strategyDisplayName(st), int(st));
    m_strategy->setCurrentIndex(m_strategy->findData(int(p.strategy)));
    form->addRow(tr("Default &mapping:"), m_strategy);
    m_lut = new QComboBox(this);
    m_lut->addItem(tr("Standard (33³ LUT)"), 33);
    m_lut->addItem(tr("High accuracy (65³ LUT, slower)"), 65);
    m_lut->setCurrentIndex(m_lut->findData(p.lutSize));
    form->addRow(tr("&Preview:"), m_lut);
    m_units = new QComboBox(this);
    m_units->addItem(tr("Millimetres"), false);
    m_units->addItem(tr("Inches"), true);
    m_units->setCurrentIndex(p.inches ? 1 : 0);
    form->addRow(tr("Ruler &units:"), m_units);
    m_language = new QComboBox(this);
    m_language->addItem(tr("System language"), QString());
    m_language->addItem(QStringLiteral("English"), QStringLiteral("en"));
    m_language->addItem(QStringLiteral("Deutsch"), QStringLiteral("de"));
    m_language->addItem(QStringLiteral("Español"), QStringLiteral("es"));
    m_language->addItem(QStringLiteral("Français"), QStringLiteral("fr"));
    m_language->addItem(QStringLiteral("Português (Brasil)"), QStringLiteral("pt_BR"));
    m_language->setCurrentIndex(std::max(0, m_language->findData(p.language)));
    form->addRow(tr("&Language:"), m_language);
    m_monitor = new QComboBox(this);
    m_monitor->addItem(tr("System (sRGB when the system reports none)"), QStringLiteral("system"));
    m_monitor->addItem(QStringLiteral("sRGB"), QStringLiteral("srgb"));
    m_monitor->addItem(QStringLiteral("Display P3"), QStringLiteral("display-p3"));
    m_monitor->addItem(QStringLiteral("Adobe RGB (1998)"), QStringLiteral("adobe-rgb"));
    if (m_monitor->findData(p.monitorProfile) < 0 && !p.monitorProfile.isEmpty())
        m_monitor->addItem(QFileInfo(p.monitorProfile).fileName(), p.monitorProfile);
    m_monitor->addItem(tr("ICC profile file…"), QStringLiteral("<file>"));
    m_monitor->setCurrentIndex(std::max(0, m_monitor->findData(p.monitorProfile)));
    connect(m_monitor, &QComboBox::activated, this, [this, previous = m_monitor->currentIndex()](int index) mutable {
        if (m_monitor->itemData(index).toString() != QLatin1String("<file>")) {
            previous = index;
            return;
        }
        const QString path = QFileDialog::getOpenFileName(this, tr("Monitor Profile"), QStringLiteral("/usr/share/color/icc"),
                                                          tr("ICC profiles (*.icc *.icm)"));
        if (path.isEmpty()) {
            m_monitor->setCurrentIndex(previous);
            return;
        }
        m_monitor->insertItem(index, QFileInfo(path).fileName(), path);
        m_monitor->setCurrentIndex(index);
        previous = index;
    });
    m_monitor->setToolTip(tr("The colour space of your monitor: the design and the prediction are converted to it before they are shown, so that a wide-gamut or calibrated display shows them right."));
    form->addRow(tr("M&onitor profile:"), m_monitor);
    form->addRow(QString(), new QLabel(tr("A new language applies when the studio is restarted. Devices, profiles, "
                                          "mapping and preview apply to new projects."), this));
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    form->addRow(buttons);
}

Preferences PreferencesDialog::preferences() const {
    Preferences p;
    p.devicePath = m_device->text().trimmed();
    p.profilePath = m_profile->text().trimmed();
    p.strategy = static_cast<MappingStrategy>(m_strategy->currentData().toInt());
    p.lutSize = m_lut->currentData().toInt();
    p.inches = m_units->currentData().toBool();
    p.language = m_language->currentData().toString();
    p.monitorProfile = m_monitor->currentData().toString();
    return p;
}

} // namespace skinscreen::ui
