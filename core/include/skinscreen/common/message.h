#pragma once
// Message: the words of a core error, kept as an English template and its arguments so that the
// studio can say it in the artist's language (ui/common/errortext.h, the one place that translates it)
// while the CLI, logs and tests read the English. The core has no Qt: SKS_MSG marks a template
// for lupdate, which reads it as QT_TR_NOOP (translations/CMakeLists.txt passes
// -tr-function-alias), so every template of the core lands in the .ts files in the context
// "skinscreen" (namespace-level code; inside a member function lupdate would take the class as
// the context, so there SKS_MSG_IN names it; the translation check test refuses any other).
//
//   return makeError(ErrorCode::ParseError, SKS_MSG("%1:%2: expected %3 columns", path, line, n));
//
// Arguments are numbers (formatted for the reader: "0.5" in files and the CLI, "0,5" in a
// German studio), verbatim text (file names, ink ids, a library's own words) or other messages
// (a nested error: its template is translated too).

#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace skinscreen {

struct Error;

class Message {
public:
    enum class Kind { Verbatim, Template, Integer, Real };

    Message() = default;
    Message(std::string verbatim) : m_text(std::move(verbatim)) {}
    Message(const char* verbatim) : m_text(verbatim ? verbatim : "") {}
    Message(char c) : m_text(1, c) {}
    template <typename T, std::enable_if_t<std::is_integral_v<T> && !std::is_same_v<T, char> && !std::is_same_v<T, bool>, int> = 0>
    Message(T n) : m_kind(Kind::Integer), m_integer(static_cast<long long>(n)) {}
    template <typename T, std::enable_if_t<std::is_floating_point_v<T>, int> = 0>
    Message(T x) : m_kind(Kind::Real), m_real(static_cast<double>(x)) {}
    Message(const Error& nested); // defined in result.h: the nested error's message

    /// A translatable template ("%1 is not a number") with its arguments. Use SKS_MSG.
    template <typename... A> static Message translatable(const char* english, A&&... args) {
        Message m;
        m.m_kind = Kind::Template;
        m.m_text = english;
        m.m_args = {Message(std::forward<A>(args))...};
        return m;
    }

    /// A real number shown to this many significant digits (6 by default).
    static Message number(double x, int significantDigits) {
        Message m(x);
        m.m_digits = significantDigits;
        return m;
    }

    /// The same template with these arguments (for SKS_MSG_IN).
    template <typename... A> Message with(A&&... args) const& {
        Message m = *this;
        m.m_args = {Message(std::forward<A>(args))...};
        return m;
    }

    Kind kind() const { return m_kind; }
    /// The template (Template), the text (Verbatim); empty for numbers.
    const std::string& text() const { return m_text; }
    const std::vector<Message>& args() const { return m_args; }
    long long integer() const { return m_integer; }
    double real() const { return m_real; }
    int significantDigits() const { return m_digits; }

    /// The English words: %1…%n replaced by the arguments' English, numbers in the C locale
    /// whatever the process's locale (std::to_chars), reals to 6 significant digits.
    std::string english() const;

    /// Substitutes %1…%n in a template: the one rule shared by english() and the UI's
    /// translation (a '%' not followed by a digit naming an argument stays as it is).
    template <typename String, typename Arg>
    static String substitute(const String& templ, const std::vector<Arg>& args);

private:
    Kind m_kind = Kind::Verbatim;
    std::string m_text;
    std::vector<Message> m_args;
    long long m_integer = 0;
    double m_real = 0;
    int m_digits = 6;
};

template <typename String, typename Arg>
String Message::substitute(const String& templ, const std::vector<Arg>& args) {
    String out;
    const auto n = templ.size();
    for (decltype(templ.size()) i = 0; i < n; ++i) {
        if (templ[i] == '%' && i + 1 < n && templ[i + 1] >= '1' && templ[i + 1] <= '9') {
            // %1 … %99: the longest number that names an argument
            std::size_t index = std::size_t(templ[i + 1] - '0');
            decltype(templ.size()) end = i + 2;
            if (end < n && templ[end] >= '0' && templ[end] <= '9' &&
                index * 10 + std::size_t(templ[end] - '0') <= args.size()) {
                index = index * 10 + std::size_t(templ[end] - '0');
                ++end;
            }
            if (index <= args.size()) {
                out += args[index - 1];
                i = end - 1;
                continue;
            }
        }
        out += templ[i];
    }
    return out;
}

} // namespace skinscreen

/// Marks an English message template of the core for translation; see the top of this file.
#define SKS_MSG(...) ::skinscreen::Message::translatable(__VA_ARGS__)
/// The same inside a member function, where lupdate would take the class as the context:
/// SKS_MSG_IN("skinscreen", "the %1 ink is empty").with(id). The context must be "skinscreen".
#define SKS_MSG_IN(context, text) ::skinscreen::Message::translatable(text)
