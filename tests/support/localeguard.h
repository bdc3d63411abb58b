#pragma once
// Sets the process's C locale (as QCoreApplication does from LC_ALL on a user's desktop) for the
// length of a scope, and restores the previous one.

#include <clocale>
#include <string>

namespace skinscreen::test {

/// The locales the locale tests run every writer under: German and French write "0,5".
inline constexpr const char* kCommaLocales[] = {"de_DE.UTF-8", "fr_FR.UTF-8"};

class LocaleGuard {
public:
    explicit LocaleGuard(const char* name) {
        if (const char* cur = std::setlocale(LC_ALL, nullptr))
            m_previous = cur;
        m_ok = std::setlocale(LC_ALL, name) != nullptr;
    }
    ~LocaleGuard() { std::setlocale(LC_ALL, m_previous.c_str()); }
    LocaleGuard(const LocaleGuard&) = delete;
    LocaleGuard& operator=(const LocaleGuard&) = delete;

    /// False when the locale is not installed (packaging/install-deps.sh generates both).
    bool ok() const { return m_ok; }

private:
    std::string m_previous = "C";
    bool m_ok = false;
};

} // namespace skinscreen::test
