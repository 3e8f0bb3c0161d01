#pragma once
// The key table (io/case_keys.hpp) as the README's Markdown table: `wetdem --print-keys markdown`
// prints it, and tests/docs/readme_case_keys.py checks (ctest docs_case_keys) or rewrites the
// README's copy between its markers.
#include <string>

namespace wetdem::io {

/// One row per key, grouped by TOML table (in the order the tables first appear in the key table):
/// | key | type | allowed | default | unit | meaning |, defaults from a default-constructed
/// SimulationSpec; then one row per key of a [[species]] table (`species[k].density`) and of a
/// [[pair]] table (`pair[k].friction`), and after the table k_table_keys_note, which gives their
/// `--set` forms. Ends with a newline.
std::string case_keys_markdown();

/// The paragraph after the table: how `species[k].<key>` and `pair[k].<key>` read, and their
/// `--set species.<k or name>.<key>=value` and `--set pair.<k>.<key>=value` forms.
extern const char* const k_table_keys_note;

}  // namespace wetdem::io
