#pragma once
// The key table: every key a case file may contain, declared once, with its type, the values it
// accepts, its unit, its meaning and where it is stored in SimulationSpec. The loader
// (io/case_file.cpp) reads and checks keys through it; `wetdem --print-keys markdown`
// (io/case_keys_markdown.hpp) prints it as the README's table.
//
// Defaults are not repeated here: a key's default is the value its SimulationSpec member has in
// a default-constructed SimulationSpec (the initialisers of io/case_spec.hpp), read back through
// the entry's value_text. Where that value is a placeholder (the [wall] keys take the particle's
// values; output.snapshot_interval < 0 means "not given"), the entry's doc says what it stands for.
#include "io/case_reader.hpp"
#include "io/case_spec.hpp"

#include <functional>
#include <string>
#include <vector>

namespace wetdem::io::case_detail {

enum class Kind { Number, Integer, Boolean, String, Vector3, Bool3, NumberList };
/// [wall] entries are applied after the wall has been given the particle's material values.
enum class Stage { Main, Wall };

/// What a key means, for people: the README's table and --print-keys.
struct KeyDoc {
    std::string unit;          ///< SI unit ("m", "kg/m³", "-" for a pure number, "" for switches and names)
    std::string meaning;       ///< one line
    std::string default_note = {};  ///< shown instead of the default when that is a placeholder ("" = show the value)
};

struct KeyEntry {
    std::string key;      ///< dotted key, e.g. "drum.rpm"
    Kind kind;
    Stage stage;
    std::string allowed;  ///< the values accepted, worded as the error messages word them ("> 0", "\"drum\", \"box\"")
    KeyDoc doc;
    /// Reads the key's value into the spec, or throws CaseError naming the key.
    std::function<void(SimulationSpec&, const TomlValue&, const CaseReader&)> apply;
    /// The key's value in a spec, as TOML text ("25", "[0, 0, -9.81]", "\"drum\"").
    std::function<std::string(const SimulationSpec&)> value_text;
};

/// Every accepted key, in the order they are applied.
const std::vector<KeyEntry>& key_table();

/// The entry of a dotted key, or nullptr.
const KeyEntry* find_entry(const std::string& key);

/// Names of the six plane walls of a box, in the order of BoxSpec::wall_velocity.
inline constexpr const char* k_wall_names[6] = {"xlo", "xhi", "ylo", "yhi", "zlo", "zhi"};

}  // namespace wetdem::io::case_detail
