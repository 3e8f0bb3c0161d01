#include "io/summary_json.hpp"

#include "io/root_status.hpp"

#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <set>
#include <stdexcept>

namespace wetdem::io {
namespace {

std::string json_string(const std::string& s)
{
    std::string out = "\"";
    for (const char c : s) {
        switch (c) {
        case '"': out += "\\\""; break;
        case '\\': out += "\\\\"; break;
        case '\n': out += "\\n"; break;
        case '\r': out += "\\r"; break;
        case '\t': out += "\\t"; break;
        case '\b': out += "\\b"; break;
        case '\f': out += "\\f"; break;
        default:
            if (static_cast<unsigned char>(c) < 0x20) {
                char buf[8];
                std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
                out += buf;
            } else {
                out += c;  // bytes >= 0x80 pass through: UTF-8 stays UTF-8
            }
        }
    }
    return out + "\"";
}

std::string json_number(double x)
{
    if (!std::isfinite(x)) return "null";
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf, x);
    return std::string(buf, res.ptr);
}

struct ScalarText {
    std::string operator()(double x) const { return json_number(x); }
    std::string operator()(std::int64_t n) const { return std::to_string(n); }
    std::string operator()(std::uint64_t n) const { return std::to_string(n); }
    std::string operator()(const std::string& s) const { return json_string(s); }
    std::string operator()(bool b) const { return b ? "true" : "false"; }
};

}  // namespace

std::string format_summary_json(const std::vector<SummaryEntry>& entries)
{
    std::set<std::string> seen;
    std::string out = "{";
    for (std::size_t k = 0; k < entries.size(); ++k) {
        if (!seen.insert(entries[k].key).second)
            throw std::invalid_argument("summary.json: key '" + entries[k].key + "' appears twice");
        out += k == 0 ? "\n  " : ",\n  ";
        out += json_string(entries[k].key) + ": " + std::visit(ScalarText{}, entries[k].value.value());
    }
    return out + (entries.empty() ? "}\n" : "\n}\n");
}

void write_summary_json(MPI_Comm comm, const std::string& path, const std::vector<SummaryEntry>& entries)
{
    int rank = 0;
    MPI_Comm_rank(comm, &rank);
    std::string error;
    if (rank == 0) {
        std::string text;
        try {
            text = format_summary_json(entries);
        } catch (const std::exception& e) {
            error = e.what();
        }
        const std::string tmp = path + ".tmp";
        std::FILE* f = error.empty() ? std::fopen(tmp.c_str(), "w") : nullptr;
        if (error.empty() && f == nullptr) error = "cannot write '" + tmp + "': " + std::strerror(errno);
        if (f != nullptr) {
            const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
            const int write_errno = errno;
            if (std::fclose(f) != 0 || !ok) {
                error = "error writing '" + tmp + "': " + std::strerror(ok ? errno : write_errno);
                std::remove(tmp.c_str());
            } else if (std::rename(tmp.c_str(), path.c_str()) != 0) {
                error = "cannot rename '" + tmp + "' to '" + path + "': " + std::strerror(errno);
            }
        }
    }
    broadcast_root_error(comm, error);
}

}  // namespace wetdem::io
