#pragma once
// Integers from JSON without undefined behaviour: nlohmann's get<int>() converts any number, and a
// float beyond the integer's range (1.3e61 as a job's row count) is undefined behaviour (found by
// fuzz_json under UBSan). integerOf accepts integers, and floats with no fraction, within T's
// range; anything else throws a json::out_of_range, which the readers' catch turns into the
// field's error message.
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <limits>

namespace skinscreen::detail {

template <typename T> T integerOf(const nlohmann::json& v) {
    using L = std::numeric_limits<T>;
    if (v.is_number_integer() || v.is_number_unsigned()) {
        if (v.is_number_unsigned()) {
            const auto u = v.get<std::uint64_t>();
            if (u <= static_cast<std::uint64_t>(L::max()))
                return static_cast<T>(u);
        } else {
            const auto i = v.get<std::int64_t>();
            if (i >= static_cast<std::int64_t>(L::min()) && (i < 0 || static_cast<std::uint64_t>(i) <= static_cast<std::uint64_t>(L::max())))
                return static_cast<T>(i);
        }
    } else if (v.is_number_float()) {
        const double d = v.get<double>();
        if (std::isfinite(d) && d == std::floor(d) && d >= static_cast<double>(L::min()) && d <= static_cast<double>(L::max()))
            return static_cast<T>(d);
    } else {
        return v.get<T>(); // the library's type_error for a string, an array…
    }
    throw nlohmann::json::out_of_range::create(406, "the number " + v.dump() + " is not an integer in range", nullptr);
}

} // namespace skinscreen::detail
