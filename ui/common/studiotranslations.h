#pragma once
// The studio's languages: Qt's own strings (the standard buttons Save, Discard and Cancel, the
// file and colour dialogs: qtbase_<lang>.qm from Debian's qt6-translations-l10n) and the
// studio's (compiled in as :/i18n/skinscreen_<lang>.qm), for the window and for --help alike.

#include <QList>
#include <QLocale>

class QCoreApplication;
class QTranslator;

namespace skinscreen::ui {

/// Installs the translations of `locale`'s language on `app` (which owns them) and returns
/// them, so that a test can take them off again. A language without Qt's own file still gets
/// the studio's strings.
QList<QTranslator*> installStudioTranslations(QCoreApplication& app, const QLocale& locale);

} // namespace skinscreen::ui
