// STL files (issue #17 item 7): ASCII and binary read to the same triangles; every broken file
// refused with one line naming the file.
#include "io/errors.hpp"
#include "io/stl_file.hpp"
#include "temp_dir.hpp"

#include <catch2/catch.hpp>

#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>

using namespace wetdem;
using wetdem::test::TempDir;

namespace {

void write_text(const std::string& path, const std::string& text)
{
    std::ofstream(path, std::ios::binary) << text;
}

const char* const k_two_facets = R"(solid square
  facet normal 0 0 1
    outer loop
      vertex 0 0 0
      vertex 1 0 0
      vertex 1 1 0
    endloop
  endfacet
  facet normal 0 0 1
    outer loop
      vertex 0 0 0
      vertex 1.0e0 1 0
      vertex 0 1 -2.5e-1
    endloop
  endfacet
endsolid square
)";

std::string message_of(const std::string& path)
{
    try {
        (void)io::read_stl(path);
    } catch (const io::CaseError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST_CASE("ASCII and binary STL files give the same triangles", "[io][mesh]")
{
    TempDir dir;
    const std::string ascii = dir.file("square.stl");
    write_text(ascii, k_two_facets);
    const auto from_ascii = io::read_stl(ascii);
    REQUIRE(from_ascii.size() == 2);
    CHECK(from_ascii[0][2] == Vec3(1, 1, 0));
    CHECK(from_ascii[1][2] == Vec3(0, 1, -0.25));

    const std::string binary = dir.file("square_binary.stl");
    io::write_binary_stl(binary, from_ascii);
    const auto from_binary = io::read_stl(binary);
    REQUIRE(from_binary.size() == 2);
    for (int t = 0; t < 2; ++t)
        for (int k = 0; k < 3; ++k) CHECK(from_binary[t][k] == from_ascii[t][k]);  // exact in float32

    // a binary file whose 80-byte header starts with "solid" is still binary: its size decides
    std::string bytes;
    {
        std::ifstream in(binary, std::ios::binary);
        bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    bytes.replace(0, 5, "solid");
    write_text(dir.file("solid_header.stl"), bytes);
    CHECK(io::read_stl(dir.file("solid_header.stl")).size() == 2);
}

TEST_CASE("Broken STL files are refused with one line naming the file", "[io][mesh]")
{
    TempDir dir;
    CHECK(message_of(dir.file("missing.stl")).find("missing.stl: cannot open") != std::string::npos);
    CHECK(message_of(dir.path()).find(": cannot read it: it is a directory") != std::string::npos);  // not a std::ios failure

    // binary: the size disagrees with the triangle count
    io::write_binary_stl(dir.file("ok.stl"), {{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)}});
    std::string bytes;
    {
        std::ifstream in(dir.file("ok.stl"), std::ios::binary);
        bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    write_text(dir.file("short.stl"), bytes.substr(0, bytes.size() - 1));
    CHECK(message_of(dir.file("short.stl")).find("a binary STL of 1 triangles has 134 bytes, this file 133") !=
          std::string::npos);

    // binary: a NaN coordinate
    std::string nan_bytes = bytes;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::memcpy(&nan_bytes[84 + 12 + 4], &nan, sizeof nan);
    write_text(dir.file("nan.stl"), nan_bytes);
    CHECK(message_of(dir.file("nan.stl")).find("triangle 1 has a coordinate that is not a finite number") !=
          std::string::npos);

    // ASCII: a syntax error names its line; a NaN and a word in place of a number; no triangles
    std::string broken = k_two_facets;
    broken.replace(broken.find("endloop"), 7, "endlop");
    write_text(dir.file("typo.stl"), broken);
    CHECK(message_of(dir.file("typo.stl")).find("line 7: expected 'endloop', found 'endlop'") != std::string::npos);
    std::string with_nan = k_two_facets;
    with_nan.replace(with_nan.find("vertex 1 1 0"), 12, "vertex 1 nan 0");
    write_text(dir.file("ascii_nan.stl"), with_nan);
    CHECK(message_of(dir.file("ascii_nan.stl")).find("line 6: 'nan' is not a finite number") != std::string::npos);
    std::string with_word = k_two_facets;
    with_word.replace(with_word.find("vertex 1 0 0"), 12, "vertex 1 x 0");
    write_text(dir.file("word.stl"), with_word);
    CHECK(message_of(dir.file("word.stl")).find("line 5: 'x' is not a number") != std::string::npos);
    write_text(dir.file("empty.stl"), "solid nothing\nendsolid nothing\n");
    CHECK(message_of(dir.file("empty.stl")).find("holds no triangle") != std::string::npos);
    write_text(dir.file("cut.stl"), std::string(k_two_facets).substr(0, 120));
    CHECK(message_of(dir.file("cut.stl")).find("the file ends where") != std::string::npos);
    write_text(dir.file("junk.stl"), "hello");
    CHECK(message_of(dir.file("junk.stl")).find("neither an ASCII STL") != std::string::npos);
    // every message is one line
    CHECK(message_of(dir.file("typo.stl")).find('\n') == std::string::npos);
}
