#include "io/stl_file.hpp"

#include "io/errors.hpp"

#include <cctype>
#include <filesystem>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

namespace wetdem::io {
namespace {

constexpr std::size_t k_header_bytes = 80;
constexpr std::size_t k_record_bytes = 50;

[[noreturn]] void fail(const std::string& path, const std::string& message)
{
    throw CaseError("mesh file " + path + ": " + message);
}

std::uint32_t read_u32_le(const unsigned char* p) noexcept
{
    return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
           (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}

double read_f32_le(const unsigned char* p) noexcept
{
    const std::uint32_t bits = read_u32_le(p);
    float value;
    std::memcpy(&value, &bits, sizeof value);
    return static_cast<double>(value);
}

void check_corner(const std::string& path, std::size_t triangle, const Vec3& corner)
{
    if (!corner.allFinite())
        fail(path, "triangle " + std::to_string(triangle + 1) + " has a coordinate that is not a finite number");
}

std::vector<std::array<Vec3, 3>> parse_binary(const std::string& path, const std::string& bytes, std::uint32_t count)
{
    std::vector<std::array<Vec3, 3>> triangles(count);
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data()) + k_header_bytes + 4;
    for (std::uint32_t t = 0; t < count; ++t) {
        const unsigned char* record = data + std::size_t{t} * k_record_bytes + 12;  // skip the normal
        for (int k = 0; k < 3; ++k) {
            const unsigned char* c = record + 12 * k;
            triangles[t][k] = Vec3(read_f32_le(c), read_f32_le(c + 4), read_f32_le(c + 8));
            check_corner(path, t, triangles[t][k]);
        }
    }
    return triangles;
}

/// Reads the ASCII format word by word, keeping the line number for messages.
class AsciiStl {
public:
    AsciiStl(std::string path, const std::string& text) : path_(std::move(path)), in_(text) {}

    std::vector<std::array<Vec3, 3>> parse()
    {
        expect("solid");
        skip_line();
        std::vector<std::array<Vec3, 3>> triangles;
        while (true) {
            const std::string word = next("'facet' or 'endsolid'");
            if (word == "endsolid") break;
            if (word != "facet") fail_here("expected 'facet' or 'endsolid', found '" + word + "'");
            expect("normal");
            for (int k = 0; k < 3; ++k) number();
            expect("outer");
            expect("loop");
            std::array<Vec3, 3> tri;
            for (int k = 0; k < 3; ++k) {
                expect("vertex");
                const double x = number(), y = number(), z = number();
                tri[k] = Vec3(x, y, z);
            }
            expect("endloop");
            expect("endfacet");
            check_corner(path_, triangles.size(), tri[0]);
            check_corner(path_, triangles.size(), tri[1]);
            check_corner(path_, triangles.size(), tri[2]);
            triangles.push_back(tri);
        }
        return triangles;
    }

private:
    [[noreturn]] void fail_here(const std::string& message) const
    {
        fail(path_, "line " + std::to_string(line_) + ": " + message);
    }

    std::string next(const char* what)
    {
        std::string word;
        while (true) {
            const int c = in_.get();
            if (c == EOF) break;
            if (c == '\n') {
                if (!word.empty()) {
                    in_.unget();
                    break;
                }
                ++line_;
                continue;
            }
            if (std::isspace(c)) {
                if (!word.empty()) break;
                continue;
            }
            word.push_back(static_cast<char>(c));
        }
        if (word.empty()) fail_here(std::string("the file ends where ") + what + " was expected");
        return word;
    }

    void expect(const char* keyword)
    {
        const std::string word = next(keyword);
        if (word != keyword) fail_here(std::string("expected '") + keyword + "', found '" + word + "'");
    }

    double number()
    {
        const std::string word = next("a number");
        char* end = nullptr;
        const double value = std::strtod(word.c_str(), &end);
        if (end == word.c_str() || *end != '\0') fail_here("'" + word + "' is not a number");
        if (!std::isfinite(value)) fail_here("'" + word + "' is not a finite number");
        return value;
    }

    void skip_line()
    {
        int c;
        while ((c = in_.get()) != EOF && c != '\n') {
        }
        if (c == '\n') ++line_;
    }

    std::string path_;
    std::istringstream in_;
    std::size_t line_ = 1;
};

}  // namespace

std::vector<std::array<Vec3, 3>> read_stl(const std::string& path)
{
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) fail(path, "cannot read it: it is a directory");
    std::ifstream in(path, std::ios::binary);
    if (!in) fail(path, "cannot open it (missing or unreadable)");
    std::string bytes;
    try {  // a read error (EIO, ...) throws from the stream buffer
        bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    } catch (const std::exception&) {
        fail(path, "cannot read it");
    }
    if (in.bad()) fail(path, "cannot read it");

    std::vector<std::array<Vec3, 3>> triangles;
    const bool has_count = bytes.size() >= k_header_bytes + 4;
    const std::uint32_t count =
        has_count ? read_u32_le(reinterpret_cast<const unsigned char*>(bytes.data()) + k_header_bytes) : 0;
    const std::size_t first = bytes.find_first_not_of(" \t\r\n");
    const bool says_solid = first != std::string::npos && bytes.compare(first, 5, "solid") == 0;
    if (has_count && bytes.size() == k_header_bytes + 4 + std::size_t{count} * k_record_bytes) {
        triangles = parse_binary(path, bytes, count);
    } else if (says_solid) {
        triangles = AsciiStl(path, bytes.substr(first)).parse();
    } else if (has_count) {
        fail(path, "a binary STL of " + std::to_string(count) + " triangles has " +
                       std::to_string(k_header_bytes + 4 + std::size_t{count} * k_record_bytes) + " bytes, this file " +
                       std::to_string(bytes.size()));
    } else {
        fail(path, "neither an ASCII STL (starting with 'solid') nor a binary one (too short: " +
                       std::to_string(bytes.size()) + " bytes)");
    }
    if (triangles.empty()) fail(path, "holds no triangle");
    return triangles;
}

void write_binary_stl(const std::string& path, const std::vector<std::array<Vec3, 3>>& triangles)
{
    std::string bytes(k_header_bytes + 4 + triangles.size() * k_record_bytes, '\0');
    const std::string title = "wetdem binary STL";
    std::memcpy(bytes.data(), title.data(), title.size());
    auto put_u32 = [&](std::size_t at, std::uint32_t v) {
        for (int k = 0; k < 4; ++k) bytes[at + k] = static_cast<char>((v >> (8 * k)) & 0xffu);
    };
    put_u32(k_header_bytes, static_cast<std::uint32_t>(triangles.size()));
    for (std::size_t t = 0; t < triangles.size(); ++t)
        for (int k = 0; k < 3; ++k)
            for (int d = 0; d < 3; ++d) {
                const float value = static_cast<float>(triangles[t][k][d]);
                std::uint32_t bits;
                std::memcpy(&bits, &value, sizeof bits);
                put_u32(k_header_bytes + 4 + t * k_record_bytes + 12 + 12 * k + 4 * d, bits);
            }
    std::ofstream out(path, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out) throw OutputError("cannot write " + path);
}

}  // namespace wetdem::io
