// The studio's languages: every .ts file complete (no unfinished, obsolete or vanished entry),
// no translation losing a placeholder (%1, %n) or its shortcut marker (&), the core's error
// templates all in the context errortext.cpp reads, and a core error said in German with the
// German number format while its English (files, CLI) stays as it was.

#include "errortext.h"

#include "skinscreen/common/csv.h"
#include "skinscreen/fabrication/fabrication.h"
#include "skinscreen/fabrication/gcode.h"

#include <QCoreApplication>
#include <QDir>
#include <QDirIterator>
#include <QProcess>
#include <QTemporaryDir>
#include <QFile>
#include <QLocale>
#include <QRegularExpression>
#include <QTranslator>
#include <QXmlStreamReader>

#include <gtest/gtest.h>

#include <map>
#include <set>

using namespace skinscreen;
using skinscreen::ui::errorText;

namespace {

struct TsMessage {
    QString context, source, comment;
    bool numerus = false;
    QString type;                // "", "unfinished", "obsolete", "vanished"
    QStringList translations;    // one, or the numerus forms
};

struct TsFile {
    QString language;
    std::vector<TsMessage> messages;
    QString error;
};

TsFile readTs(const QString& path) {
    TsFile out;
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        out.error = f.errorString();
        return out;
    }
    QXmlStreamReader xml(&f);
    QString context;
    TsMessage m;
    while (!xml.atEnd()) {
        xml.readNext();
        if (!xml.isStartElement()) continue;
        const auto name = xml.name();
        if (name == QLatin1String("TS")) out.language = xml.attributes().value(QLatin1String("language")).toString();
        else if (name == QLatin1String("name")) context = xml.readElementText();
        else if (name == QLatin1String("message")) {
            m = TsMessage{};
            m.context = context;
            m.numerus = xml.attributes().value(QLatin1String("numerus")) == QLatin1String("yes");
        } else if (name == QLatin1String("source")) m.source = xml.readElementText();
        else if (name == QLatin1String("comment")) m.comment = xml.readElementText();
        else if (name == QLatin1String("translation")) {
            m.type = xml.attributes().value(QLatin1String("type")).toString();
            if (m.numerus) {
                while (xml.readNextStartElement()) {
                    if (xml.name() == QLatin1String("numerusform")) m.translations << xml.readElementText();
                    else xml.skipCurrentElement();
                }
            } else {
                m.translations << xml.readElementText();
            }
            out.messages.push_back(m);
        }
    }
    if (xml.hasError()) out.error = xml.errorString();
    return out;
}

/// %1…%99, %n, %L1 … in a string, sorted (the order may change in a translation).
QStringList placeholders(const QString& s) {
    static const QRegularExpression re(QStringLiteral("%L?(\\d{1,2}|n)"));
    QStringList out;
    for (auto it = re.globalMatch(s); it.hasNext();) out << it.next().captured(0);
    out.sort();
    return out;
}

/// The number of shortcut markers: '&' before a letter or digit ("&&" is a literal '&').
int shortcutMarkers(const QString& s) {
    int n = 0;
    for (qsizetype i = 0; i + 1 < s.size(); ++i) {
        if (s[i] != QLatin1Char('&')) continue;
        if (s[i + 1] == QLatin1Char('&')) { ++i; continue; }
        if (s[i + 1].isLetterOrNumber()) ++n;
    }
    return n;
}

QStringList languages() { return QString::fromLatin1(SKINSCREEN_LANGUAGES).split(QLatin1Char(',')); }

QString tsPath(const QString& lang) { return QStringLiteral(SKINSCREEN_TS_DIR "/skinscreen_%1.ts").arg(lang); }

} // namespace

TEST(Translations, TheFourLanguagesAreThere) {
    EXPECT_EQ(languages(), (QStringList{QStringLiteral("de"), QStringLiteral("es"), QStringLiteral("fr"), QStringLiteral("pt_BR")}));
    for (const QString& lang : languages()) {
        const TsFile ts = readTs(tsPath(lang));
        ASSERT_TRUE(ts.error.isEmpty()) << tsPath(lang).toStdString() << ": " << ts.error.toStdString();
        EXPECT_EQ(ts.language, lang) << "the language attribute of " << tsPath(lang).toStdString();
        EXPECT_GT(ts.messages.size(), 900u) << lang.toStdString();
    }
}

TEST(Translations, EveryFileIsCompleteAndKeepsPlaceholdersAndShortcuts) {
    std::map<QString, std::size_t> counts;
    for (const QString& lang : languages()) {
        const TsFile ts = readTs(tsPath(lang));
        ASSERT_TRUE(ts.error.isEmpty()) << ts.error.toStdString();
        counts[lang] = ts.messages.size();
        int bad = 0;
        for (const TsMessage& m : ts.messages) {
            const std::string where = lang.toStdString() + " [" + m.context.toStdString() + "] \"" + m.source.toStdString() + "\"";
            if (!m.type.isEmpty()) {
                ADD_FAILURE() << where << ": " << m.type.toStdString()
                              << " (translate it, or run the update_translations target to drop what the code no longer has)";
                ++bad;
                continue;
            }
            if (m.numerus) EXPECT_GE(m.translations.size(), 2) << where << ": a %n string needs its plural forms";
            for (const QString& t : m.translations) {
                if (t.isEmpty()) { ADD_FAILURE() << where << ": empty translation"; ++bad; continue; }
                if (placeholders(t) != placeholders(m.source)) {
                    ADD_FAILURE() << where << ": placeholders " << placeholders(m.source).join(QLatin1Char(' ')).toStdString()
                                  << " became " << placeholders(t).join(QLatin1Char(' ')).toStdString() << " in \"" << t.toStdString() << "\"";
                    ++bad;
                }
                if (shortcutMarkers(m.source) != shortcutMarkers(t)) {
                    ADD_FAILURE() << where << ": " << shortcutMarkers(m.source) << " shortcut marker(s), the translation \""
                                  << t.toStdString() << "\" has " << shortcutMarkers(t);
                    ++bad;
                }
            }
            if (bad > 20) FAIL() << "more than 20 problems in " << lang.toStdString();
        }
    }
    for (const auto& [lang, n] : counts) EXPECT_EQ(n, counts.begin()->second) << lang.toStdString() << " has another set of strings";
}

TEST(Translations, EveryStringOfTheCodeIsInEveryFileAndNoOtherIs) {
    // lupdate, with the options of translations/CMakeLists.txt, into a scratch file.
    QStringList sources;
    const QString root = QStringLiteral(SKINSCREEN_SOURCE_DIR);
    for (const QString& dir : {QStringLiteral("/ui"), QStringLiteral("/app"), QStringLiteral("/core/src")}) {
        const QStringList filters = dir == QLatin1String("/ui") ? QStringList{QStringLiteral("*.cpp"), QStringLiteral("*.h")}
                                                                 : QStringList{QStringLiteral("*.cpp")};
        for (QDirIterator it(root + dir, filters, QDir::Files, QDirIterator::Subdirectories); it.hasNext();) sources << it.next();
    }
    ASSERT_GT(sources.size(), 50);
    QTemporaryDir tmp;
    ASSERT_TRUE(tmp.isValid());
    const QString scratch = tmp.filePath(QStringLiteral("fresh.ts"));
    QProcess lupdate;
    lupdate.start(QStringLiteral(SKINSCREEN_LUPDATE),
                  QStringList{QStringLiteral("-silent"), QStringLiteral("-no-obsolete"), QStringLiteral("-locations"), QStringLiteral("none"),
                              QStringLiteral("-tr-function-alias"), QStringLiteral(SKINSCREEN_LUPDATE_ALIASES)}
                      + sources + QStringList{QStringLiteral("-ts"), scratch});
    ASSERT_TRUE(lupdate.waitForFinished(120000));
    ASSERT_EQ(lupdate.exitCode(), 0) << lupdate.readAllStandardError().toStdString();
    const TsFile fresh = readTs(scratch);
    ASSERT_TRUE(fresh.error.isEmpty()) << fresh.error.toStdString();
    auto keysOf = [](const TsFile& ts) {
        std::set<std::pair<QString, QString>> keys;
        for (const TsMessage& m : ts.messages) keys.insert({m.context, m.source + QLatin1Char('|') + m.comment});
        return keys;
    };
    const auto code = keysOf(fresh);
    EXPECT_GT(code.size(), 900u);
    for (const QString& lang : languages()) {
        const auto committed = keysOf(readTs(tsPath(lang)));
        int shown = 0;
        for (const auto& k : code)
            if (!committed.count(k) && shown++ < 10)
                ADD_FAILURE() << lang.toStdString() << ": the code's [" << k.first.toStdString() << "] \"" << k.second.toStdString()
                              << "\" is not in the .ts file: run the update_translations target and translate it";
        for (const auto& k : committed)
            if (!code.count(k) && shown++ < 10)
                ADD_FAILURE() << lang.toStdString() << ": [" << k.first.toStdString() << "] \"" << k.second.toStdString()
                              << "\" is no longer in the code: run the update_translations target";
    }
}

TEST(Translations, TheCoreMessagesAreAllInTheContextErrorTextReads) {
    // A template marked with SKS_MSG inside a member function lands in the class's context
    // ("skinscreen::Device"), where errortext.cpp never looks: use SKS_MSG_IN there.
    const TsFile ts = readTs(tsPath(QStringLiteral("de")));
    ASSERT_TRUE(ts.error.isEmpty());
    int core = 0;
    for (const TsMessage& m : ts.messages) {
        if (m.context == QLatin1String("skinscreen")) ++core;
        EXPECT_FALSE(m.context.startsWith(QLatin1String("skinscreen::")) && !m.context.startsWith(QLatin1String("skinscreen::ui::")))
            << "core message in context " << m.context.toStdString() << ": \"" << m.source.toStdString() << "\"";
    }
    EXPECT_GT(core, 250) << "the core's error templates are missing from the .ts files";
}

TEST(Translations, TheMarkersAreCounted) {
    // The checks above must be able to fail.
    EXPECT_EQ(placeholders(QStringLiteral("%2 of %1, %n and %L3")), (QStringList{QStringLiteral("%1"), QStringLiteral("%2"), QStringLiteral("%L3"), QStringLiteral("%n")}));
    EXPECT_NE(placeholders(QStringLiteral("%1 von %2")), placeholders(QStringLiteral("%1 von")));
    EXPECT_EQ(shortcutMarkers(QStringLiteral("&File")), 1);
    EXPECT_EQ(shortcutMarkers(QStringLiteral("Save && Quit")), 0);
    EXPECT_EQ(shortcutMarkers(QStringLiteral("A & B")), 0);
}

class CoreErrorsInGerman : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(m_translator.load(QStringLiteral(SKINSCREEN_QM_DIR "/skinscreen_de.qm"))) << "build the .qm files first";
        QCoreApplication::installTranslator(&m_translator);
        QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
    }
    void TearDown() override {
        QCoreApplication::removeTranslator(&m_translator);
        QLocale::setDefault(QLocale::c());
    }
    QTranslator m_translator;
};

TEST_F(CoreErrorsInGerman, AMeasurementFileErrorIsSaidInGermanAndStaysEnglishForFiles) {
    auto table = parseNumericCsv("wavelength,value\n380,0.5\n390,abc\n", "skin.csv");
    ASSERT_FALSE(table.ok());
    EXPECT_EQ(table.error().message, "skin.csv:3: column 'value': 'abc' is not a finite number");
    EXPECT_EQ(errorText(table.error()), QStringLiteral("skin.csv:3: Spalte „value“: „abc“ ist keine endliche Zahl"));
}

TEST_F(CoreErrorsInGerman, NumbersFollowTheDesktopAndNestedErrorsAreTranslatedToo) {
    const MachineProfile p;
    Placement pl;
    pl.widthMm = 1000.5;
    auto grid = machineGrid(400, 200, pl, p);
    ASSERT_FALSE(grid.ok());
    const QString german = errorText(grid.error());
    // 1000.5 mm on the 0.209 mm pitch: 1000 x 500.3 mm, 4 significant digits
    EXPECT_EQ(german, QStringLiteral("das Motiv (1.000 x 500,3 mm bei 10, 10 mm) passt nicht auf das Bett von 300 x 180 mm; "
                                     "verkleinern oder verschieben Sie es"));
    EXPECT_EQ(grid.error().message, "the design (1000 x 500.3 mm at 10, 10 mm) does not fit on the 300 x 180 mm bed; make it smaller or move it");

    // A nested error: the G-code checker's line around the parser's own complaint.
    Status s = checkProgram({"G21 G90", "G0 Z10", "G1 X1 Y1 Z1 Q5"}, p, nullptr, 0.0);
    ASSERT_FALSE(s.ok());
    const QString nested = errorText(s.error());
    EXPECT_TRUE(nested.startsWith(QStringLiteral("G-Code-Zeile 3 „G1 X1 Y1 Z1 Q5“: Wort Q"))) << nested.toStdString();
    EXPECT_EQ(s.error().message.rfind("G-code line 3 'G1 X1 Y1 Z1 Q5': word Q", 0), 0u) << s.error().message;
}

TEST(CoreErrors, AnUntranslatedTemplateFallsBackToEnglishWithTheDesktopsNumbers) {
    QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
    const Error e = makeError(ErrorCode::InvalidArgument, SKS_MSG("%1 is %2, above %3", std::string("x"), 0.25, 12000));
    EXPECT_EQ(e.message, "x is 0.25, above 12000");
    EXPECT_EQ(errorText(e), QStringLiteral("x is 0,25, above 12.000"));
    QLocale::setDefault(QLocale::c());
    // A library's own words stay as they came; %-signs in arguments are not placeholders.
    EXPECT_EQ(errorText(makeError(ErrorCode::IoError, std::string("disk 100% full"))), QStringLiteral("disk 100% full"));
    EXPECT_EQ(makeError(ErrorCode::IoError, SKS_MSG("%1: %2", std::string("%2"), std::string("%1"))).message, "%2: %1");
}

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
