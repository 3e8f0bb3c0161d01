// The key table (io/case_keys.hpp): its defaults are the SimulationSpec's and are accepted by
// their own keys; its Markdown rendering has one row per key.
#include "io/case_file.hpp"
#include "io/case_keys.hpp"
#include "io/case_keys_markdown.hpp"
#include "io/species_tables.hpp"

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
    const std::string table = md.substr(0, md.find("\n\n") + 1);  // the note on the --set forms follows
    const long rows = static_cast<long>(key_table().size() + species_keys().size() + pair_keys().size());
    CHECK(std::count(table.begin(), table.end(), '\n') == rows + 2);
    CHECK(md.rfind("| key | type | allowed | default | unit | meaning |\n", 0) == 0);
    CHECK(md.find("| `drum.rpm` | number | any | `25` | rev/min | rotation speed after settling |\n") != std::string::npos);
    CHECK(md.find("| `time.dt` | number | > 0 | `2.5e-6` | s |") != std::string::npos);
    CHECK(md.find("| `particle.youngs_modulus` | number | > 0 | `6.3e7` | Pa |") != std::string::npos);
}

TEST_CASE("The Markdown table lists every [[species]] and [[pair]] key with its unit and meaning, and their --set forms",
          "[io]")
{
    const std::string md = case_keys_markdown();
    // every key of the two tables has its row
    for (const SpeciesKey& k : species_keys()) {
        INFO(k.leaf);
        CHECK(md.find(std::string("| `species[k].") + k.leaf + "` | ") != std::string::npos);
    }
    for (const PairKey& k : pair_keys()) {
        INFO(k.leaf);
        CHECK(md.find(std::string("| `pair[k].") + k.leaf + "` | ") != std::string::npos);
        CHECK(!k.doc.doc.meaning.empty());
        CHECK(k.doc.doc.meaning.find('|') == std::string::npos);
    }
    for (const SpeciesKey& k : species_keys()) {
        INFO(k.leaf);
        CHECK((*k.flat != '\0' || !k.own.doc.meaning.empty()));
        CHECK(k.own.doc.meaning.find('|') == std::string::npos);
    }
    // a twin takes its flat key's type, values, unit and meaning; the pair keys their own units
    CHECK(md.find("| `species[k].density` | number | > 0 | `particle.density`'s | kg/m³ | species k's `particle.density`: ") !=
          std::string::npos);
    CHECK(md.find("| `species[k].contact_angle` | number | in [0, 90) | `liquid.contact_angle`'s | degrees | ") !=
          std::string::npos);
    CHECK(md.find("| `species[k].radius_distribution` | string | ") != std::string::npos);
    CHECK(md.find("| `species[k].bridges` | boolean | true, false | `true` |  | ") != std::string::npos);
    CHECK(md.find("| `pair[k].effective_youngs_modulus` | number | > 0 | the mixing rule's | Pa | ") != std::string::npos);
    CHECK(md.find("| `pair[k].stiffness` | number | > 0 | the mixing rule's | N/m | ") != std::string::npos);
    CHECK(md.find("| `pair[k].restitution` | number | in (0, 1] | ") != std::string::npos);
    // the --set forms, after the table
    CHECK(md.find("`--set species.<k or name>.<key>=value`") != std::string::npos);
    CHECK(md.find("`--set pair.<k>.<key>=value`") != std::string::npos);
    CHECK(md.find(k_table_keys_note) > md.find("| `pair[k].species` |"));
}
