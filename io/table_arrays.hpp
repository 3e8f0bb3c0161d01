#pragma once
// Helpers shared by the readers of a case file's arrays of tables ([[species]], [[pair]],
// [[mesh]]: io/species_tables.cpp, io/mesh_tables.cpp): finding an array, a table's field, and
// the names their messages give ("species[2]", "a, b, c").
#include "io/case_reader.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace wetdem::io::case_detail {

/// "name[k]": how messages name the k-th table of an array (from 0, in file order).
[[nodiscard]] std::string table_name(const char* array, std::size_t k);

/// "a, b, c".
[[nodiscard]] std::string key_list(const std::vector<std::string>& keys);

/// The tables of root's array `name` ([[name]]), nullptr when absent. \throws CaseError when it
/// is not an array of tables
[[nodiscard]] const std::vector<TomlValue>* table_array(const TomlValue& root, const char* name, const CaseReader& reader);

/// table's value `leaf`, or nullptr.
[[nodiscard]] const TomlValue* field(const TomlValue& table, const std::string& leaf);

/// `message` with every 'from' (a quoted flat key, e.g. 'wall.friction') renamed 'to'.
[[nodiscard]] std::string renamed_key(std::string message, const std::string& from, const std::string& to);

}  // namespace wetdem::io::case_detail
