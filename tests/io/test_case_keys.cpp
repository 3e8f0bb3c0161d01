// The key table (io/case_keys.hpp): its defaults are the SimulationSpec's and are accepted by
// their own keys; its Markdown rendering has one row per key.
#include "io/case_file.hpp"
#include "io/case_keys.hpp"
#include "io/case_keys_markdown.hpp"

#include "tests/io/temp_dir.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>

using namespace wetdem::io;
using namespace wetdem::io::case_detail;

TEST_CASE("Every key given its shown default reads back as the default spec", "[io]")
{
    const SimulationSpec defaults;
    std::vector<std::string> overrides;
    for (const KeyEntry& e : key_table())
        if (e.doc.default_note.empty()) overrides.push_back(e.key + "=" + e.value_text(defaults));
    CHECK(overrides.size() > 50);

    const wetdem::test::TempDir dir;
    const SimulationSpec loaded = load_case(dir.write("case.toml", "scenario = \"drum\"\n"), overrides);
    for (const KeyEntry& e : key_table()) {
        INFO(e.key);
        CHECK(e.value_text(loaded) == e.value_text(defaults));
    }
}

TEST_CASE("Every key has a meaning, and placeholders say what they stand for", "[io]")
{
    for (const KeyEntry& e : key_table()) {
        INFO(e.key);
        CHECK(!e.doc.meaning.empty());
        CHECK(!e.allowed.empty());
        CHECK(e.doc.meaning.find('|') == std::string::npos);  // would split the Markdown cell
    }
    const SimulationSpec defaults;
    CHECK(find_entry("output.snapshot_interval")->value_text(defaults) == "-1");
    CHECK(!find_entry("output.snapshot_interval")->doc.default_note.empty());
    CHECK(find_entry("drum.rpm")->value_text(defaults) == "25");
    CHECK(find_entry("scenario")->value_text(defaults) == "\"drum\"");
    CHECK(find_entry("gravity")->value_text(defaults) == "[0, 0, -9.81]");
}

TEST_CASE("The Markdown table has one row per key", "[io]")
{
    const std::string md = case_keys_markdown();
    CHECK(std::count(md.begin(), md.end(), '\n') == static_cast<long>(key_table().size()) + 2);
    CHECK(md.rfind("| key | type | allowed | default | unit | meaning |\n", 0) == 0);
    CHECK(md.find("| `drum.rpm` | number | any | `25` | rev/min | rotation speed after settling |\n") != std::string::npos);
    CHECK(md.find("| `time.dt` | number | > 0 | `2.5e-6` | s |") != std::string::npos);
    CHECK(md.find("| `particle.youngs_modulus` | number | > 0 | `6.3e7` | Pa |") != std::string::npos);
}
