#pragma once
// The [[mesh]] tables of a case file (io/case_spec.hpp MeshSpec): mesh walls from STL files,
// read and checked like the flat keys, with one line naming the key as `mesh[k].rpm` (k counts
// the tables from 0, in file order). The material keys are [wall]'s twins (`friction` is
// `wall.friction`, ...), read by those keys' entries and defaulting to the [wall] values. The
// file itself is read when the run is set up (drivers/mesh_walls.hpp). --set reaches them as
// mesh.<k>.<key>=value (io/species_tables.hpp apply_table_override).
#include "io/case_reader.hpp"
#include "io/case_spec.hpp"

#include <string>
#include <vector>

namespace wetdem::io::case_detail {

/// The keys of a [[mesh]] table.
[[nodiscard]] const std::vector<std::string>& mesh_keys();

/// Whether a [[mesh]] key's value is a string (a bare word on the command line is then a string).
[[nodiscard]] bool mesh_key_takes_string(const std::string& leaf);

/// "\"rotate\"": a motion as the case file writes it.
[[nodiscard]] std::string find_motion_name(MeshMotionKind kind);

/// Reads root's [[mesh]] tables into spec (whose [wall] is read already). \throws CaseError naming the key
void read_mesh_tables(const TomlValue& root, SimulationSpec& spec, const CaseReader& reader);

}  // namespace wetdem::io::case_detail
