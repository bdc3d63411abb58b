#pragma once
// Result<T>: a value or an Error. The core reports every failure through this type and never
// throws across its API (C++23 std::expected is not in GCC 12's libstdc++).

#include "skinscreen/common/message.h"

#include <cassert>
#include <string>
#include <utility>
#include <variant>

namespace skinscreen {

/// What went wrong, coarsely; the message says exactly what and what to do.
enum class ErrorCode {
    InvalidArgument, ///< a value out of range, NaN, wrong size
    ParseError,      ///< a file's text is malformed; the message names file, line and field
    IoError,         ///< a file could not be read or written
    Unsupported,     ///< a format or feature this build cannot handle
    TooLarge,        ///< input above a safety limit (e.g. image pixels)
    NotConverged,    ///< an iterative solve did not reach its tolerance
    Cancelled,       ///< the caller asked to stop
};

/// What went wrong: a code, the words (a translatable Message; the studio says them in the
/// artist's language through ui/common/errortext.h) and the same words in English for the CLI, logs
/// and tests. Make one with makeError.
struct Error {
    ErrorCode code = ErrorCode::InvalidArgument;
    std::string message; ///< English: detail.english()
    Message detail;
};

inline Error makeError(ErrorCode code, Message detail) {
    std::string english = detail.english();
    return Error{code, std::move(english), std::move(detail)};
}

inline Message::Message(const Error& nested) {
    *this = nested.detail.kind() == Kind::Verbatim && nested.detail.text().empty() ? Message(nested.message) : nested.detail;
}

/// Either a T or an Error. Check with ok() / operator bool before value().
template <typename T> class [[nodiscard]] Result {
public:
    Result(T value) : m_v(std::move(value)) {}
    Result(Error error) : m_v(std::move(error)) {}

    bool ok() const { return std::holds_alternative<T>(m_v); }
    explicit operator bool() const { return ok(); }

    const T& value() const& { assert(ok()); return std::get<T>(m_v); }
    T& value() & { assert(ok()); return std::get<T>(m_v); }
    T&& value() && { assert(ok()); return std::get<T>(std::move(m_v)); }
    const T& operator*() const& { return value(); }
    T& operator*() & { return value(); }
    const T* operator->() const { return &value(); }
    T* operator->() { return &value(); }

    const Error& error() const { assert(!ok()); return std::get<Error>(m_v); }

private:
    std::variant<T, Error> m_v;
};

/// Result<void> equivalent.
class [[nodiscard]] Status {
public:
    Status() = default;
    Status(Error error) : m_error(std::move(error)), m_ok(false) {}
    bool ok() const { return m_ok; }
    explicit operator bool() const { return m_ok; }
    const Error& error() const { assert(!m_ok); return m_error; }

private:
    Error m_error;
    bool m_ok = true;
};

} // namespace skinscreen
