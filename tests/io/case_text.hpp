#pragma once
// Loading a case from text in the io tests: the spec, or the one-line refusal.
#include "io/case_file.hpp"

#include "tests/io/temp_dir.hpp"

#include <cstdio>
#include <string>
#include <vector>

namespace wetdem::test {

/// The smallest case file that is not empty: every other key takes its default.
inline const std::string k_minimal_case = "scenario = \"drum\"\n";

/// The CaseError text of loading `text` (with overrides), or "(accepted)".
inline std::string case_error_of(const std::string& text, const std::vector<std::string>& overrides = {})
{
    const TempDir dir;
    const std::string path = dir.write("case.toml", text);
    try {
        io::load_case(path, overrides);
    } catch (const io::CaseError& e) {
        return e.what();
    }
    return "(accepted)";
}

/// The spec of `text` (with overrides), written to case.toml in `dir`.
inline io::SimulationSpec load_case_text(const TempDir& dir, const std::string& text,
                                         const std::vector<std::string>& overrides = {})
{
    return io::load_case(dir.write("case.toml", text), overrides);
}

/// x with 17 significant digits, for a --set value that reads back as the same double.
inline std::string number_text(double x)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    return buf;
}

}  // namespace wetdem::test
