#include "io/mesh_tables.hpp"

#include "io/case_keys.hpp"
#include "io/table_arrays.hpp"

#include <algorithm>
#include <utility>

namespace wetdem::io::case_detail {
namespace {

const char* const k_material_leaves[] = {"youngs_modulus", "poisson_ratio", "restitution", "friction", "rolling_friction",
                                         "rolling_model", "stiffness", "collision_time", "tangential_stiffness_ratio"};

const std::vector<std::pair<std::string, MeshMotionKind>> k_motion_names{
    {"fixed", MeshMotionKind::Fixed}, {"rotate", MeshMotionKind::Rotate}, {"translate", MeshMotionKind::Translate}};

std::vector<std::string> all_keys()
{
    std::vector<std::string> keys{"file", "scale", "offset", "weld_tolerance", "bridges", "motion",
                                  "axis", "centre", "rpm",    "velocity",       "start_time"};
    for (const char* m : k_material_leaves) keys.emplace_back(m);
    return keys;
}

const std::vector<std::string> k_mesh_keys = all_keys();

bool is_material(const std::string& leaf)
{
    return std::any_of(std::begin(k_material_leaves), std::end(k_material_leaves), [&](const char* m) { return leaf == m; });
}

/// The motion keys, and the motion that uses each.
struct MotionKey {
    const char* leaf;
    MeshMotionKind used_by;
};
const MotionKey k_motion_keys[] = {{"axis", MeshMotionKind::Rotate},
                                   {"centre", MeshMotionKind::Rotate},
                                   {"rpm", MeshMotionKind::Rotate},
                                   {"velocity", MeshMotionKind::Translate}};

void read_one_mesh(const TomlValue& table, std::size_t k, SimulationSpec& spec, const CaseReader& reader)
{
    const std::string self = table_name("mesh", k);
    SimulationSpec view = spec;  // its [wall] is the mesh's material, the [wall] values by default
    if (field(table, "stiffness") != nullptr || field(table, "collision_time") != nullptr) {
        view.wall.stiffness = 0.0;  // a mesh that sets one of the two does not inherit the other
        view.wall.collision_time = 0.0;
    }
    MeshSpec out;
    bool has_file = false;
    for (const auto& [leaf, value] : table.as_table()) {
        const std::string key = self + "." + leaf;
        if (leaf == "file") {
            out.file = reader.string(value, key);
            has_file = true;
            if (out.file.empty()) reader.fail(&value, "'" + key + "' must name an STL file (got \"\")");
        } else if (leaf == "scale") out.scale = reader.number(value, key, k_positive);
        else if (leaf == "offset") out.offset = reader.vec3(value, key);
        else if (leaf == "weld_tolerance") out.weld_tolerance = reader.number(value, key, k_non_negative);
        else if (leaf == "bridges") out.bridges = reader.boolean(value, key);
        else if (leaf == "motion") out.motion = reader.choice(value, key, k_motion_names);
        else if (leaf == "axis") out.axis = reader.vec3(value, key);
        else if (leaf == "centre") out.centre = reader.vec3(value, key);
        else if (leaf == "rpm") out.rpm = reader.number(value, key, k_any);
        else if (leaf == "velocity") out.velocity = reader.vec3(value, key);
        else if (leaf == "start_time") out.start_time = reader.number(value, key, k_non_negative);
        else if (is_material(leaf)) {
            try {
                find_entry("wall." + leaf)->apply(view, value, reader);
            } catch (const CaseError& e) {
                throw CaseError(renamed_key(e.what(), "wall." + leaf, key));
            }
        } else {
            reader.fail(located(value), "unknown key '" + key + "' (a [[mesh]] table takes " + key_list(k_mesh_keys) + ")");
        }
    }
    const TomlValue* at = located(table);
    if (!has_file) reader.fail(at, "'" + self + ".file' is missing: every [[mesh]] table names an STL file");
    for (const MotionKey& m : k_motion_keys)
        if (const TomlValue* v = field(table, m.leaf); v != nullptr && out.motion != m.used_by)
            reader.fail(located(*v), "'" + self + "." + m.leaf + "' is given, but " + self + ".motion = " +
                                         find_motion_name(out.motion) + " does not use it");
    if (out.motion == MeshMotionKind::Rotate) {
        if (!(out.axis.norm() > 0.0))
            reader.fail(field(table, "axis"), "'" + self + ".axis' must not be the zero vector");
        out.axis.normalize();
    }
    if (out.bridges && !spec.liquid.enabled)
        reader.fail(field(table, "bridges"), "'" + self + ".bridges' = true needs liquid.enabled = true (a dry case has no "
                                                              "liquid to bridge with)");
    if (spec.contact_model == ContactModel::LinearSpringDashpot && (view.wall.stiffness > 0.0) == (view.wall.collision_time > 0.0))
        reader.fail(at, "contact.model = \"linear\" takes one of '" + self + ".stiffness' and '" + self +
                            ".collision_time' (or the [wall] one)");
    out.material = view.wall;
    spec.meshes.push_back(out);
}

}  // namespace

std::string find_motion_name(MeshMotionKind kind)
{
    for (const auto& [name, value] : k_motion_names)
        if (value == kind) return toml_string(name);
    return "unknown";
}

const std::vector<std::string>& mesh_keys() { return k_mesh_keys; }

bool mesh_key_takes_string(const std::string& leaf) { return leaf == "file" || leaf == "motion" || leaf == "rolling_model"; }

void read_mesh_tables(const TomlValue& root, SimulationSpec& spec, const CaseReader& reader)
{
    const std::vector<TomlValue>* meshes = table_array(root, "mesh", reader);
    if (meshes == nullptr) return;
    for (std::size_t k = 0; k < meshes->size(); ++k) read_one_mesh((*meshes)[k], k, spec, reader);
}

}  // namespace wetdem::io::case_detail
