#include "io/case_reader.hpp"

#include <charconv>
#include <cstdio>

namespace wetdem::io::case_detail {

/// Shortest text that reads back as the same double.
std::string format_number(double x)
{
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf, x);
    return std::string(buf, res.ptr);
}

/// Four significant digits, for derived quantities quoted in messages.
std::string format_short(double x)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", x);
    return buf;
}

bool is_override(const TomlValue& v) { return v.location().file_name().rfind(k_override_origin, 0) == 0; }

/// `v` if it carries a source location, else its first located descendant (tables made by --set have none).
const TomlValue* located(const TomlValue& v)
{
    if (v.location().file_name() != "unknown file" || !v.is_table()) return &v;
    for (const auto& child : v.as_table())
        if (const TomlValue* found = located(child.second); found->location().file_name() != "unknown file")
            return found;
    return &v;
}

/// "case.toml:12" for a value of the file, "--set key=value" for an override, `fallback` otherwise.
std::string origin_of(const TomlValue* v, const std::string& fallback)
{
    if (v == nullptr) return fallback;
    v = located(*v);
    const toml::source_location loc = v->location();
    const std::string file = loc.file_name();
    if (file == "unknown file") return fallback;
    if (is_override(*v)) return file;
    return file + ":" + std::to_string(loc.line());
}

std::string type_phrase(const TomlValue& v)
{
    switch (v.type()) {
    case toml::value_t::boolean: return "a boolean";
    case toml::value_t::integer: return "an integer";
    case toml::value_t::floating: return "a float";
    case toml::value_t::string: return "the string \"" + v.as_string().str + "\"";
    case toml::value_t::array: return "an array of " + std::to_string(v.as_array().size());
    case toml::value_t::table: return "a table";
    case toml::value_t::empty: return "nothing";
    default: return "a date/time";
    }
}

std::string toml_string(const std::string& raw)
{
    std::string out = "\"";
    for (const char c : raw) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
            out += buf;
        } else {
            out += c;
        }
    }
    return out + "\"";
}

}  // namespace wetdem::io::case_detail
