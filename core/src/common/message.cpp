#include "skinscreen/common/message.h"

#include <charconv>

namespace skinscreen {

std::string Message::english() const {
    switch (m_kind) {
    case Kind::Verbatim: return m_text;
    case Kind::Integer: return std::to_string(m_integer);
    case Kind::Real: {
        // std::to_chars: never the process's locale (Qt sets LC_ALL from the desktop)
        char buf[64];
        const auto r = std::to_chars(buf, buf + sizeof buf, m_real, std::chars_format::general, m_digits);
        return std::string(buf, r.ptr);
    }
    case Kind::Template: {
        std::vector<std::string> args;
        args.reserve(m_args.size());
        for (const Message& a : m_args) args.push_back(a.english());
        return substitute(m_text, args);
    }
    }
    return m_text;
}

} // namespace skinscreen
