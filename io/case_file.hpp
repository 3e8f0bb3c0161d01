#pragma once
// Reading a case file (TOML) into a typed SimulationSpec.
//
// Every key the file may contain is listed once, in the key table of io/case_keys.cpp (type,
// allowed values, unit, meaning); case_keys() returns that list. load_case() refuses, with a one-line CaseError that names the key (or says
// that the file holds no keys at all):
// unknown keys (with a "did you mean" hint), wrong types, impossible values, unknown enum strings,
// TOML syntax errors (with the line), a missing file, and a time step too large for the contact law.
#include "io/case_spec.hpp"
#include "io/errors.hpp"

#include <string>
#include <vector>

namespace wetdem::io {

/// Reads and validates the case file at `path`.
///
/// `overrides` are `--set` strings `key=value`: a dotted key and a TOML value (`drum.rpm=45`,
/// `box.periodic=[true,false,false]`, `contact.model="linear"`); for string keys the quotes may be
/// left out (`contact.model=linear`). They are applied in order, after the file and before
/// validation, so they are checked exactly like keys of the file.
///
/// [wall] keys that are not given take the particle's material values; if [wall] gives either
/// `stiffness` or `collision_time`, the other one is not inherited (it stays 0).
///
/// Fills spec.case_text (the file's text, then one `# --set key=value` line per override) and
/// spec.case_dir (absolute directory of the case file).
/// \throws CaseError with one line naming the offending key, file and (where known) line.
SimulationSpec load_case(const std::string& path, const std::vector<std::string>& overrides);

/// The dotted key of a `--set key=value` string (the text before the first '=', trimmed).
std::string override_key(const std::string& text);

/// Every accepted dotted key, in the order of the key table.
std::vector<std::string> case_keys();

/// The case-file name of a rolling model ("epsd2", "constant_torque").
std::string rolling_model_name(RollingModel model);

/// Rayleigh time of a particle, s: T_R = pi r sqrt(rho / G) / (0.1631 nu + 0.8766), G = E / (2 (1 + nu)).
double rayleigh_time(const ParticleSpec& particle);

/// Collision time of the linear law for two particles of the case radius, s: material.collision_time
/// when it is > 0, otherwise pi sqrt(m* / k_n) with m* = m / 2 (m: core/solid_sphere.hpp).
double linear_collision_time(const ParticleSpec& particle);

/// `file` resolved against spec.case_dir unless it is absolute (e.g. for init.csv_file).
std::string resolve_case_path(const SimulationSpec& spec, const std::string& file);

}  // namespace wetdem::io
