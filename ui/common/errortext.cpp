#include "errortext.h"

#include <QCoreApplication>
#include <QLocale>

namespace skinscreen::ui {

QString translated(const Message& message) {
    switch (message.kind()) {
    case Message::Kind::Verbatim: return QString::fromStdString(message.text());
    case Message::Kind::Integer: return QLocale().toString(message.integer());
    case Message::Kind::Real: return QLocale().toString(message.real(), 'g', message.significantDigits());
    case Message::Kind::Template: break;
    }
    // The same %n rule as the English (Message::substitute), applied to UTF-8: the digits and
    // '%' are ASCII, so no multi-byte character can be mistaken for them.
    const QString templ = QCoreApplication::translate("skinscreen", message.text().c_str());
    std::vector<std::string> args;
    args.reserve(message.args().size());
    for (const Message& a : message.args()) args.push_back(translated(a).toStdString());
    return QString::fromStdString(Message::substitute(templ.toStdString(), args));
}

QString errorText(const Error& error) { return translated(Message(error)); } // Message(Error): its words, or its English

} // namespace skinscreen::ui
