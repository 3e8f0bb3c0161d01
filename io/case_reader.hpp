#pragma once
// Typed reading of one case-file value (io/case_file.cpp, io/case_keys.cpp): allowed intervals,
// and failing with one line that names the key and where its value came from
// ("case.toml:12: 'drum.rpm' must be a number (got the string "fast")").
#include "core/vec3.hpp"
#include "io/errors.hpp"

#include <toml.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace wetdem::io::case_detail {

using TomlValue = toml::value;
using TomlTable = toml::value::table_type;

inline constexpr double k_inf = std::numeric_limits<double>::infinity();
inline constexpr const char* k_override_origin = "--set ";  // file name given to the parser of each override

/// Shortest text that reads back as the same double.
std::string format_number(double x);

/// Four significant digits, for derived quantities quoted in messages.
std::string format_short(double x);

/// Whether `v` came from a `--set key=value` override.
bool is_override(const TomlValue& v);

/// `v` if it carries a source location, else its first located descendant (tables made by --set have none).
const TomlValue* located(const TomlValue& v);

/// "case.toml:12" for a value of the file, "--set key=value" for an override, `fallback` otherwise.
std::string origin_of(const TomlValue* v, const std::string& fallback);

/// "a float", "the string \"fast\"", ...: what a value is, for messages.
std::string type_phrase(const TomlValue& v);

/// A TOML basic string holding `raw` exactly.
std::string toml_string(const std::string& raw);

/// The names of an enum's values as a message lists them: "drum", "box".
template <class E>
std::string choice_list(const std::vector<std::pair<std::string, E>>& names)
{
    std::string allowed;
    for (const auto& entry : names) allowed += (allowed.empty() ? "\"" : ", \"") + entry.first + "\"";
    return allowed;
}

/// A closed, open or half-open interval of allowed values; infinite ends mean "no bound".
struct Bound {
    double lo = -k_inf;
    bool lo_open = true;
    double hi = k_inf;
    bool hi_open = true;

    [[nodiscard]] bool contains(double x) const
    {
        return (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
    }
    [[nodiscard]] std::string describe() const
    {
        if (hi == k_inf) return (lo_open ? "> " : ">= ") + format_number(lo);
        if (lo == -k_inf) return (hi_open ? "< " : "<= ") + format_number(hi);
        return std::string("in ") + (lo_open ? "(" : "[") + format_number(lo) + ", " + format_number(hi) +
               (hi_open ? ")" : "]");
    }
};

inline constexpr Bound k_any{};
inline constexpr Bound k_positive{0.0, true, k_inf, true};
inline constexpr Bound k_non_negative{0.0, false, k_inf, true};
inline constexpr Bound k_open_unit{0.0, true, 1.0, true};        // (0, 1)
inline constexpr Bound k_half_open_unit{0.0, true, 1.0, false};  // (0, 1]
inline constexpr Bound k_poisson{-1.0, true, 0.5, true};         // (-1, 0.5)
inline constexpr Bound k_at_least_one{1.0, false, k_inf, true};
inline constexpr Bound k_closed_unit{0.0, false, 1.0, false};    // [0, 1]
inline constexpr Bound k_contact_angle{0.0, false, 90.0, true};  // [0, 90) degrees

/// Typed access to the values of one case; every failure names the key and its origin.
class CaseReader {
public:
    explicit CaseReader(std::string file) : file_(std::move(file)) {}

    [[noreturn]] void fail(const TomlValue* at, const std::string& message) const
    {
        throw CaseError(origin_of(at, file_) + ": " + message);
    }

    [[nodiscard]] double number(const TomlValue& v, const std::string& key, const Bound& bound) const
    {
        double x = 0.0;
        if (v.is_integer()) x = static_cast<double>(v.as_integer());
        else if (v.is_floating()) x = v.as_floating();
        else fail(&v, "'" + key + "' must be a number (got " + type_phrase(v) + ")");
        if (!std::isfinite(x)) fail(&v, "'" + key + "' must be a finite number (got " + format_number(x) + ")");
        if (!bound.contains(x))
            fail(&v, "'" + key + "' must be " + bound.describe() + " (got " + format_number(x) + ")");
        return x;
    }

    [[nodiscard]] std::int64_t integer(const TomlValue& v, const std::string& key, std::int64_t lo) const
    {
        if (!v.is_integer()) fail(&v, "'" + key + "' must be an integer (got " + type_phrase(v) + ")");
        const std::int64_t n = v.as_integer();
        if (n < lo) fail(&v, "'" + key + "' must be >= " + std::to_string(lo) + " (got " + std::to_string(n) + ")");
        return n;
    }

    [[nodiscard]] bool boolean(const TomlValue& v, const std::string& key) const
    {
        if (!v.is_boolean()) fail(&v, "'" + key + "' must be true or false (got " + type_phrase(v) + ")");
        return v.as_boolean();
    }

    [[nodiscard]] std::string string(const TomlValue& v, const std::string& key) const
    {
        if (!v.is_string()) fail(&v, "'" + key + "' must be a string (got " + type_phrase(v) + ")");
        return v.as_string().str;
    }

    [[nodiscard]] Vec3 vec3(const TomlValue& v, const std::string& key) const
    {
        const std::string want = "'" + key + "' must be an array of 3 numbers, e.g. [0.0, 0.0, -9.81]";
        if (!v.is_array() || v.as_array().size() != 3) fail(&v, want + " (got " + type_phrase(v) + ")");
        Vec3 out;
        for (int c = 0; c < 3; ++c) {
            const TomlValue& e = v.as_array()[static_cast<std::size_t>(c)];
            if (!e.is_integer() && !e.is_floating()) fail(&v, want + " (element " + std::to_string(c) + " is " + type_phrase(e) + ")");
            out[c] = number(e, key + "[" + std::to_string(c) + "]", k_any);
        }
        return out;
    }

    /// A non-empty array of numbers, each inside `bound` (an element's error names it: "'init.radii[1]'").
    [[nodiscard]] std::vector<double> number_list(const TomlValue& v, const std::string& key, const Bound& bound) const
    {
        const std::string want = "'" + key + "' must be a non-empty array of numbers, e.g. [1e-3, 1.5e-3]";
        if (!v.is_array() || v.as_array().empty()) fail(&v, want + " (got " + type_phrase(v) + ")");
        std::vector<double> out;
        for (std::size_t i = 0; i < v.as_array().size(); ++i) {
            const TomlValue& e = v.as_array()[i];
            if (!e.is_integer() && !e.is_floating()) fail(&v, want + " (element " + std::to_string(i) + " is " + type_phrase(e) + ")");
            out.push_back(number(e, key + "[" + std::to_string(i) + "]", bound));
        }
        return out;
    }

    [[nodiscard]] std::array<bool, 3> bool3(const TomlValue& v, const std::string& key) const
    {
        const std::string want = "'" + key + "' must be an array of 3 booleans, e.g. [true, false, false]";
        if (!v.is_array() || v.as_array().size() != 3) fail(&v, want + " (got " + type_phrase(v) + ")");
        std::array<bool, 3> out{};
        for (std::size_t c = 0; c < 3; ++c) {
            const TomlValue& e = v.as_array()[c];
            if (!e.is_boolean()) fail(&v, want + " (element " + std::to_string(c) + " is " + type_phrase(e) + ")");
            out[c] = e.as_boolean();
        }
        return out;
    }

    template <class E>
    [[nodiscard]] E choice(const TomlValue& v, const std::string& key,
                           const std::vector<std::pair<std::string, E>>& names) const
    {
        const std::string allowed = choice_list(names);
        if (!v.is_string()) fail(&v, "'" + key + "' must be one of " + allowed + " (got " + type_phrase(v) + ")");
        for (const auto& entry : names)
            if (v.as_string().str == entry.first) return entry.second;
        fail(&v, "'" + key + "' must be one of " + allowed + " (got \"" + v.as_string().str + "\")");
    }

    [[nodiscard]] const std::string& file() const noexcept { return file_; }

private:
    std::string file_;
};

}  // namespace wetdem::io::case_detail
