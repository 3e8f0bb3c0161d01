#pragma once
// The [[species]] and [[pair]] tables of a case file (io/case_spec.hpp SpeciesSpec, PairSpec),
// read and checked like the flat keys of io/case_keys.cpp: unknown keys, types and values are
// refused with one line naming the key as `species[k].density` or `pair[k].friction` (k counts
// the tables from 0, in file order). A species table's material, radius and liquid keys are
// the flat keys' twins (`density` is `particle.density`, `radius_distribution` is
// `init.radius_distribution`, `contact_angle` is `liquid.contact_angle`, ...): they are read and
// checked by those keys' entries, on the species' own case (io/species_mixture.hpp species_view).
//
// --set reaches them as species.<k or name>.<key>=value and pair.<k>.<key>=value, and the
// [[mesh]] tables (io/mesh_tables.hpp) as mesh.<k>.<key>=value (apply_table_override).
#include "io/case_keys.hpp"
#include "io/case_reader.hpp"
#include "io/case_spec.hpp"

#include <functional>
#include <string>
#include <vector>

namespace wetdem::io::case_detail {

/// How `wetdem --print-keys` shows a table key that is no flat key's twin
/// (io/case_keys_markdown.hpp); a twin is shown with its flat key's type, values, unit and meaning.
struct TableKeyDoc {
    std::string type;          ///< as the key table's types read: "number", "string", "boolean", ...
    std::string allowed;       ///< the values accepted, worded as the errors word them
    std::string default_text;  ///< Markdown: "`true`", or what a missing key stands for
    KeyDoc doc;                ///< unit and meaning
};

/// A key of a [[species]] table and the flat key it is read as ("" for the species' own keys:
/// name, fraction, bridges, which `own` documents).
struct SpeciesKey {
    const char* leaf;
    const char* flat;
    TableKeyDoc own = {};
};
[[nodiscard]] const std::vector<SpeciesKey>& species_keys();

/// A key of a [[pair]] table: the bound of its number (the `species` names have none) and its doc.
struct PairKey {
    const char* leaf;
    Bound bound;
    TableKeyDoc doc;
};
[[nodiscard]] const std::vector<PairKey>& pair_keys();

/// Whether a `--set` key addresses a [[species]], [[pair]] or [[mesh]] table (its first part).
[[nodiscard]] bool is_table_array_key(const std::string& first_part);

/// Whether that key's value is a string (a bare word on the command line is then a string).
[[nodiscard]] bool table_key_takes_string(const std::vector<std::string>& parts);

/// Applies `--set species.<k or name>.<key>=value`, `pair.<k>.<key>=value` or `mesh.<k>.<key>=value` (parts: the three
/// parts of the key) to the tree: the table must exist (a --set changes a table, it adds none).
/// `origin` names the override in messages. \throws CaseError
void apply_table_override(TomlValue& root, const std::vector<std::string>& parts, const TomlValue& value,
                          const std::string& origin);

/// The checks of io/case_file.cpp that a species' own case goes through (radius law, linear
/// material, time step), given that case and the tree it was read from.
using SpeciesCaseCheck = std::function<void(const SimulationSpec&, const TomlValue&)>;

/// Reads root's [[species]] and [[pair]] tables into spec (whose flat keys are read already).
/// \throws CaseError naming the key
void read_species_tables(const TomlValue& root, SimulationSpec& spec, const CaseReader& reader,
                         const SpeciesCaseCheck& check_species_case);

}  // namespace wetdem::io::case_detail
