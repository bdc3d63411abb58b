#include "studiotranslations.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QTranslator>

namespace skinscreen::ui {

QList<QTranslator*> installStudioTranslations(QCoreApplication& app, const QLocale& locale) {
    QList<QTranslator*> installed;
    auto add = [&](const QString& name, const QString& dir) {
        auto* t = new QTranslator(&app);
        if (t->load(locale, name, QStringLiteral("_"), dir) && QCoreApplication::installTranslator(t))
            installed << t;
        else
            delete t;
    };
    add(QStringLiteral("qtbase"), QLibraryInfo::path(QLibraryInfo::TranslationsPath));
    add(QStringLiteral("skinscreen"), QStringLiteral(":/i18n"));
    return installed;
}

} // namespace skinscreen::ui
