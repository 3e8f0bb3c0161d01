#pragma once
// The key table (io/case_keys.hpp) as the README's Markdown table: `wetdem --print-keys markdown`
// prints it, and tests/docs/readme_case_keys.py checks (ctest docs_case_keys) or rewrites the
// README's copy between its markers.
#include <string>

namespace wetdem::io {

/// One row per key, grouped by TOML table (in the order the tables first appear in the key table):
/// | key | type | allowed | default | unit | meaning |, defaults from a default-constructed
/// SimulationSpec. Ends with a newline.
std::string case_keys_markdown();

}  // namespace wetdem::io
