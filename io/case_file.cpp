#include "io/case_file.hpp"

#include "core/solid_sphere.hpp"
#include "io/case_keys.hpp"
#include "io/case_reader.hpp"
#include "io/mesh_tables.hpp"
#include "io/size_distribution.hpp"
#include "io/table_arrays.hpp"
#include "io/species_tables.hpp"

#include <toml.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>
#include <sstream>
#include <tuple>
#include <utility>

namespace wetdem::io {
namespace {

namespace fs = std::filesystem;
using namespace case_detail;

// ---------------------------------------------------------------------------------------------
// Tree helpers: dotted keys, unknown keys and suggestions
// ---------------------------------------------------------------------------------------------

std::vector<std::string> split_key(const std::string& dotted)
{
    std::vector<std::string> parts;
    std::size_t start = 0;
    while (true) {
        const std::size_t dot = dotted.find('.', start);
        parts.push_back(dotted.substr(start, dot - start));
        if (dot == std::string::npos) break;
        start = dot + 1;
    }
    return parts;
}

/// The value at a dotted key, or nullptr when it (or a table on the way) is absent.
const TomlValue* lookup(const TomlValue& root, const std::string& dotted)
{
    const TomlValue* at = &root;
    for (const std::string& part : split_key(dotted)) {
        if (!at->is_table()) return nullptr;
        const auto it = at->as_table().find(part);
        if (it == at->as_table().end()) return nullptr;
        at = &it->second;
    }
    return at;
}

/// Edit distance with adjacent transpositions counted once ("rmp" -> "rpm" is 1).
std::size_t edit_distance(const std::string& a, const std::string& b)
{
    std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
    for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i)
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    return d[a.size()][b.size()];
}

std::string last_part(const std::string& dotted) { return dotted.substr(dotted.rfind('.') + 1); }

/// " (did you mean 'drum.rpm'?)" for a near miss of a known key, or "".
std::string suggestion_for(const std::string& unknown, const std::set<std::string>& known)
{
    std::string best;
    std::size_t best_distance = unknown.size() <= 4 ? 1 : 2;
    bool found = false;
    for (const std::string& k : known) {
        // a typo in the whole key, or the right name in the wrong table
        const std::size_t d = std::min(edit_distance(unknown, k), edit_distance(last_part(unknown), last_part(k)));
        if (d <= best_distance && (!found || d < best_distance)) {
            best = k;
            best_distance = d;
            found = true;
        }
    }
    return found ? " (did you mean '" + best + "'?)" : "";
}

struct KnownKeys {
    std::set<std::string> leaves;
    std::set<std::string> tables;
};

KnownKeys known_keys()
{
    KnownKeys k;
    for (const KeyEntry& e : key_table()) {
        k.leaves.insert(e.key);
        for (std::size_t dot = e.key.find('.'); dot != std::string::npos; dot = e.key.find('.', dot + 1))
            k.tables.insert(e.key.substr(0, dot));
    }
    return k;
}

struct Problem {
    const TomlValue* at;
    std::string message;
};

void collect_unknown(const TomlValue& table, const std::string& prefix, const KnownKeys& known,
                     std::vector<Problem>& problems)
{
    for (const auto& [name, value] : table.as_table()) {
        const std::string key = prefix.empty() ? name : prefix + "." + name;
        if (known.leaves.count(key) != 0) continue;  // its type is checked when it is applied
        if (prefix.empty() && is_table_array_key(name)) continue;  // io/species_tables.cpp checks them
        if (known.tables.count(key) != 0) {
            if (value.is_table()) collect_unknown(value, key, known, problems);
            else problems.push_back({&value, "'" + key + "' must be a table (got " + type_phrase(value) + ")"});
            continue;
        }
        std::set<std::string> candidates = known.leaves;
        candidates.insert(known.tables.begin(), known.tables.end());
        problems.push_back({located(value), "unknown key '" + key + "'" + suggestion_for(key, candidates)});
    }
}

/// Throws for the first unknown key (file order, file before overrides).
void refuse_unknown_keys(const TomlValue& root, const CaseReader& reader)
{
    std::vector<Problem> problems;
    collect_unknown(root, "", known_keys(), problems);
    if (problems.empty()) return;
    const auto order = [](const Problem& p) {
        const bool from_override = is_override(*p.at);
        return std::make_tuple(from_override, p.at->location().line(), p.message);
    };
    const auto first = std::min_element(problems.begin(), problems.end(),
                                        [&](const Problem& a, const Problem& b) { return order(a) < order(b); });
    reader.fail(first->at, first->message);
}

// ---------------------------------------------------------------------------------------------
// Reading the file and the overrides
// ---------------------------------------------------------------------------------------------

std::string read_text(const std::string& path)
{
    std::error_code ec;
    if (!fs::exists(path, ec)) throw CaseError(path + ": case file not found");
    if (fs::is_directory(path, ec)) throw CaseError(path + ": is a directory, not a case file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw CaseError(path + ": cannot open case file");
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw CaseError(path + ": cannot read case file");
    return text.str();
}

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

/// One line from toml11's multi-line report: "case.toml:3: TOML syntax error: <what> (<hint>)".
std::string describe_syntax_error(const toml::syntax_error& e, const std::string& origin)
{
    const std::string what = e.what();
    std::string head = first_line(what);
    if (head.rfind("[error] ", 0) == 0) head.erase(0, 8);
    if (head.rfind("toml::", 0) == 0 && head.find(": ") != std::string::npos) head.erase(0, head.find(": ") + 2);
    std::string hint;
    const std::size_t caret = what.find("^--- ");
    if (caret != std::string::npos) hint = first_line(what.substr(caret + 5));
    return origin + ":" + std::to_string(e.location().line()) + ": TOML syntax error: " + head +
           (hint.empty() ? "" : " (" + hint + ")");
}

TomlValue parse_toml(const std::string& text, const std::string& name)
{
    std::istringstream in(text);
    try {
        return toml::parse(in, name);
    } catch (const toml::syntax_error& e) {
        throw CaseError(describe_syntax_error(e, name));
    } catch (const std::exception& e) {
        throw CaseError(name + ": TOML error: " + first_line(e.what()));
    }
}

std::string trim(const std::string& s)
{
    const auto b = s.find_first_not_of(" \t\r\n");
    if (b == std::string::npos) return "";
    const auto e = s.find_last_not_of(" \t\r\n");
    return s.substr(b, e - b + 1);
}

/// Parses `text` as the single value `v = text`; false when it is not exactly one TOML value.
bool parse_single_value(const std::string& text, const std::string& origin, TomlValue& out)
{
    try {
        std::istringstream in("v = " + text + "\n");
        const TomlValue doc = toml::parse(in, origin);
        if (!doc.is_table() || doc.as_table().size() != 1 || doc.as_table().count("v") != 1) return false;
        out = doc.as_table().at("v");
        return true;
    } catch (const std::exception&) {
        return false;
    }
}

/// Applies one `--set key=value` to the parsed tree.
void apply_override(TomlValue& root, const std::string& text)
{
    const std::string origin = k_override_origin + text;
    const std::size_t eq = text.find('=');
    const std::string key = override_key(text);
    const std::vector<std::string> parts = split_key(key);
    const bool bad_key = std::any_of(parts.begin(), parts.end(), [](const std::string& p) {
        return p.empty() || p.find_first_of(" \t\"'[]") != std::string::npos;
    });
    if (eq == std::string::npos || bad_key) throw CaseError(origin + ": expected key=value with a dotted key, e.g. drum.rpm=45");
    const std::string raw = trim(text.substr(eq + 1));
    const bool table_array = is_table_array_key(parts.front());

    // String keys take bare words; anything that is not one TOML value is kept as a string, so that a
    // number key given "abc" is refused with the usual type message.
    const KeyEntry* entry = find_entry(key);
    const bool string_key = table_array ? table_key_takes_string(parts) : entry != nullptr && entry->kind == Kind::String;
    const bool already_quoted = !raw.empty() && (raw.front() == '"' || raw.front() == '\'');
    TomlValue value;
    if ((string_key && !already_quoted) || !parse_single_value(raw, origin, value))
        if (!parse_single_value(toml_string(raw), origin, value)) throw CaseError(origin + ": cannot read the value");
    if (table_array) return apply_table_override(root, parts, value, origin);

    TomlValue* at = &root;
    std::string walked;
    for (std::size_t p = 0; p + 1 < parts.size(); ++p) {
        walked += (p == 0 ? "" : ".") + parts[p];
        if (find_entry(walked) != nullptr) throw CaseError(origin + ": '" + walked + "' is not a table");
        auto& table = at->as_table();
        auto it = table.find(parts[p]);
        if (it == table.end()) it = table.emplace(parts[p], TomlValue(TomlTable{})).first;
        if (!it->second.is_table()) throw CaseError(origin + ": '" + walked + "' is not a table");
        at = &it->second;
    }
    at->as_table()[parts.back()] = value;
}

// ---------------------------------------------------------------------------------------------
// Checks that involve several keys
// ---------------------------------------------------------------------------------------------

double particle_mass(const ParticleSpec& p) { return solid_sphere_mass(p.density, p.radius); }

void check_linear_material(const MaterialSpec& m, const std::string& table, const TomlValue& root,
                           const CaseReader& reader)
{
    const std::string k = "'" + table + ".stiffness'";
    const std::string t = "'" + table + ".collision_time'";
    const TomlValue* at = lookup(root, table + ".stiffness");
    if (at == nullptr) at = lookup(root, table + ".collision_time");
    if (m.stiffness > 0.0 && m.collision_time > 0.0)
        reader.fail(at, "contact.model = \"linear\" takes one of " + k + " and " + t + ", not both");
    if (m.stiffness <= 0.0 && m.collision_time <= 0.0)
        reader.fail(at, "contact.model = \"linear\" needs " + k + " > 0 or " + t + " > 0");
}

/// dt <= k_max_dt_fraction x the shortest contact time: that of the smallest beads the case
/// inserts (io/size_distribution.hpp), the Rayleigh time t_R ∝ r for Hertz–Mindlin, the collision
/// time for the linear law, whose stiffness is fixed (given, or from a collision time at the
/// reference mass m(r_ref)): t_c(r_min) = t_c(r_ref) (r_min / r_ref)^(3/2), since t_c ∝ sqrt(m*).
void check_time_step(const SimulationSpec& s, const TomlValue& root, const CaseReader& reader)
{
    const TomlValue* at = lookup(root, "time.dt");
    const std::string dt = "'time.dt' = " + format_number(s.time.dt) + " s";
    const std::string fraction = format_number(k_max_dt_fraction);
    const RadiusDistribution radii = radius_distribution(s);
    ParticleSpec smallest = s.particle, reference = s.particle;
    smallest.radius = radii.min_radius();
    reference.radius = radii.mean_radius();
    const bool one_radius = smallest.radius == reference.radius;
    const std::string beads = one_radius ? "particles of radius " + format_number(smallest.radius) + " m"
                                         : "the smallest particles, of radius " + format_number(smallest.radius) + " m";
    if (s.contact_model == ContactModel::HertzMindlin) {
        const double t_r = rayleigh_time(smallest);
        if (s.time.dt > k_max_dt_fraction * t_r)
            reader.fail(at, dt + " is larger than " + fraction + " x the Rayleigh time " + format_short(t_r) +
                                " s (= " + format_short(k_max_dt_fraction * t_r) + " s) of " + beads);
        return;
    }
    const double scale = one_radius ? 1.0 : std::pow(smallest.radius / reference.radius, 1.5);
    const double t_c = linear_collision_time(reference) * scale;
    if (s.time.dt > k_max_dt_fraction * t_c)
        reader.fail(at, dt + " is larger than " + fraction + " x the collision time " + format_short(t_c) +
                            " s (= " + format_short(k_max_dt_fraction * t_c) + " s) of the linear law" +
                            (one_radius ? "" : " for " + beads));
    // particle-wall contacts: the wall has infinite mass, so m* = m; the [wall] and each mesh's material
    const auto check_wall = [&](const MaterialSpec& wall, const std::string& from) {
        const double t_w = scale * (wall.collision_time > 0.0 ? wall.collision_time
                                                              : k_pi * std::sqrt(particle_mass(reference) / wall.stiffness));
        if (s.time.dt > k_max_dt_fraction * t_w)
            reader.fail(at, dt + " is larger than " + fraction + " x the particle-wall collision time " +
                                format_short(t_w) + " s (= " + format_short(k_max_dt_fraction * t_w) + " s) from " + from +
                                (one_radius ? "" : " for " + beads));
    };
    check_wall(s.wall, "[wall]");
    for (std::size_t k = 0; k < s.meshes.size(); ++k) check_wall(s.meshes[k].material, table_name("mesh", k));
}

void check_box(const SimulationSpec& s, const TomlValue& root, const CaseReader& reader)
{
    const char axis[3] = {'x', 'y', 'z'};
    for (int c = 0; c < 3; ++c)
        if (!(s.box.hi[c] > s.box.lo[c])) {
            const TomlValue* at = lookup(root, "box.hi");
            reader.fail(at != nullptr ? at : lookup(root, "box.lo"),
                        std::string("'box.hi' must be greater than 'box.lo' in every component (") + axis[c] +
                            ": hi " + format_number(s.box.hi[c]) + " <= lo " + format_number(s.box.lo[c]) + ")");
        }
    for (int w = 0; w < 6; ++w) {
        const int c = w / 2;
        const std::string key = std::string("box.wall_velocity.") + k_wall_names[w];
        const TomlValue* at = lookup(root, key);
        if (at == nullptr) continue;
        if (s.box.periodic[static_cast<std::size_t>(c)])
            reader.fail(at, "'" + key + "' is given, but the box is periodic in " + axis[c] + " (there is no such wall)");
        if (s.box.wall_velocity[static_cast<std::size_t>(w)][c] != 0.0)
            reader.fail(at, "'" + key + "' must lie in the wall's plane: its " + axis[c] + " component must be 0");
    }
}

void check_init(const SimulationSpec& s, const TomlValue& root, const CaseReader& reader)
{
    if (s.init.source != ParticleSource::Csv) return;
    const TomlValue* at = lookup(root, "init.csv_file");
    if (s.init.csv_file.empty())
        reader.fail(at != nullptr ? at : lookup(root, "init.source"), "init.source = \"csv\" needs 'init.csv_file'");
    const std::string path = resolve_case_path(s, s.init.csv_file);
    std::ifstream probe(path);
    std::error_code ec;
    if (!probe || fs::is_directory(path, ec)) reader.fail(at, "'init.csv_file': cannot open '" + path + "'");
}

/// An [init] radius key and the laws that take it; given with another law it is refused.
struct RadiusKey {
    std::string key;
    std::vector<RadiusLaw> laws;
    bool required;  ///< with one of its laws
};

const std::vector<RadiusKey>& radius_keys()
{
    using L = RadiusLaw;
    static const std::vector<RadiusKey> keys{
        {"init.radius_min", {L::Uniform, L::Normal, L::LogNormal}, true},
        {"init.radius_max", {L::Uniform, L::Normal, L::LogNormal}, true},
        {"init.radius_std", {L::Normal}, true},
        {"init.radius_log_std", {L::LogNormal}, true},
        {"init.radii", {L::Discrete}, true},
        {"init.radius_fractions", {L::Discrete}, true},
        {"init.fraction_basis", {L::Discrete}, false},
    };
    return keys;
}

void check_radius_distribution(const SimulationSpec& s, const TomlValue& root, const CaseReader& reader)
{
    const InitSpec& init = s.init;
    const TomlValue* law_at = lookup(root, "init.radius_distribution");
    const std::string name = find_entry("init.radius_distribution")->value_text(s);
    const std::string law = "init.radius_distribution = " + name;
    if (init.source == ParticleSource::Csv && init.radius_distribution != RadiusLaw::Single)
        reader.fail(law_at, "'init.radius_distribution' must be \"single\" with init.source = \"csv\": the CSV file gives "
                            "the radii (got " + name + ")");
    for (const RadiusKey& k : radius_keys()) {
        const bool used = std::find(k.laws.begin(), k.laws.end(), init.radius_distribution) != k.laws.end();
        const TomlValue* at = lookup(root, k.key);
        if (at != nullptr && !used) reader.fail(at, "'" + k.key + "' is given, but " + law + " does not use it");
        if (at == nullptr && used && k.required) reader.fail(law_at, law + " needs '" + k.key + "'");
    }
    switch (init.radius_distribution) {
    case RadiusLaw::Single: return;
    case RadiusLaw::Discrete: {
        const TomlValue* at = lookup(root, "init.radius_fractions");
        if (init.radius_fractions.size() != init.radii.size())
            reader.fail(at, "'init.radius_fractions' must give one fraction per radius of 'init.radii' (got " +
                                std::to_string(init.radius_fractions.size()) + " fractions for " +
                                std::to_string(init.radii.size()) + " radii)");
        double sum = 0.0;
        for (const double f : init.radius_fractions) sum += f;
        if (!(sum > 0.0) || !std::isfinite(sum))
            reader.fail(at, "'init.radius_fractions' must add up to a finite number > 0 (got " + format_number(sum) + ")");
        return;
    }
    default: break;
    }
    const TomlValue* at = lookup(root, "init.radius_max");
    if (!(init.radius_min < init.radius_max))
        reader.fail(at, "'init.radius_max' must be greater than 'init.radius_min' (got " + format_number(init.radius_max) +
                            " <= " + format_number(init.radius_min) + ")");
    try {
        (void)radius_distribution(s);
    } catch (const std::invalid_argument& e) {
        reader.fail(at, "'init.radius_min' = " + format_number(init.radius_min) + " m and 'init.radius_max' = " +
                            format_number(init.radius_max) + " m with 'particle.radius' = " +
                            format_number(s.particle.radius) + " m: " + e.what());
    }
}

/// A viscous force (liquid.viscosity > 0) needs its lubrication cut-off: the force grows as 1/s,
/// so the cut-off sets its size at contact and no default would suit every bead and liquid.
void check_viscous_bridges(const SimulationSpec& s, const TomlValue& root, const CaseReader& reader)
{
    if (s.liquid.viscosity > 0.0 && !(s.liquid.viscous_min_separation > 0.0))
        reader.fail(lookup(root, "liquid.viscosity"),
                    "'liquid.viscosity' = " + format_number(s.liquid.viscosity) +
                        " Pa s needs 'liquid.viscous_min_separation' > 0 (m), the separation below which the viscous "
                        "force stops growing (e.g. the beads' surface roughness)");
}

/// The checks of one species' case (the whole case without [[species]] tables): its radius law,
/// its linear-law material and the time step for its beads.
void check_species_case(const SimulationSpec& s, const TomlValue& root, const CaseReader& reader)
{
    check_radius_distribution(s, root, reader);
    if (s.contact_model == ContactModel::LinearSpringDashpot) check_linear_material(s.particle.material, "particle", root, reader);
    check_time_step(s, root, reader);
}

void check_cross_keys(const SimulationSpec& s, const TomlValue& root, const CaseReader& reader)
{
    check_box(s, root, reader);
    check_viscous_bridges(s, root, reader);
    if (s.species.empty()) check_radius_distribution(s, root, reader);  // else each species', as its table is read
    check_init(s, root, reader);
    if (s.contact_model == ContactModel::LinearSpringDashpot) {
        if (s.species.empty()) check_linear_material(s.particle.material, "particle", root, reader);
        check_linear_material(s.wall, "wall", root, reader);
    }
    if (s.species.empty()) check_time_step(s, root, reader);
}

std::string one_line(std::string s)
{
    std::replace(s.begin(), s.end(), '\n', ' ');
    std::replace(s.begin(), s.end(), '\r', ' ');
    return s;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

SimulationSpec load_case(const std::string& path, const std::vector<std::string>& overrides)
{
    const std::string text = read_text(path);
    TomlValue root = parse_toml(text, path);
    // an empty file (or comments only) would run the default drum: most likely the wrong file
    if (root.as_table().empty())
        throw CaseError(path + ": the case file holds no keys (give at least 'scenario'; the defaults are in the README)");
    for (const std::string& o : overrides) apply_override(root, o);

    const CaseReader reader(path);
    refuse_unknown_keys(root, reader);

    SimulationSpec spec;
    spec.case_dir = fs::absolute(fs::path(path)).parent_path().lexically_normal().string();
    for (const KeyEntry& e : key_table())
        if (e.stage == Stage::Main)
            if (const TomlValue* v = lookup(root, e.key)) e.apply(spec, *v, reader);

    spec.wall = spec.particle.material;
    if (lookup(root, "wall.stiffness") != nullptr || lookup(root, "wall.collision_time") != nullptr) {
        spec.wall.stiffness = 0.0;  // a wall that sets one of the two does not inherit the other
        spec.wall.collision_time = 0.0;
    }
    for (const KeyEntry& e : key_table())
        if (e.stage == Stage::Wall)
            if (const TomlValue* v = lookup(root, e.key)) e.apply(spec, *v, reader);
    read_mesh_tables(root, spec, reader);  // before the species: their time-step check takes the meshes' materials
    read_species_tables(root, spec, reader,
                        [&reader](const SimulationSpec& s, const TomlValue& tree) { check_species_case(s, tree, reader); });

    check_cross_keys(spec, root, reader);

    spec.case_text = text;
    if (!spec.case_text.empty() && spec.case_text.back() != '\n') spec.case_text += '\n';
    for (const std::string& o : overrides) spec.case_text += "# --set " + one_line(o) + "\n";
    return spec;
}

std::string override_key(const std::string& text) { return trim(text.substr(0, text.find('='))); }

double rayleigh_time(const ParticleSpec& p)
{
    return wetdem::rayleigh_time(p.radius, p.density, p.material.youngs_modulus, p.material.poisson_ratio);
}

double linear_collision_time(const ParticleSpec& p)
{
    if (p.material.collision_time > 0.0) return p.material.collision_time;
    const double reduced_mass = 0.5 * particle_mass(p);
    return k_pi * std::sqrt(reduced_mass / p.material.stiffness);
}

std::string resolve_case_path(const SimulationSpec& spec, const std::string& file)
{
    const fs::path f(file);
    if (f.is_absolute() || spec.case_dir.empty()) return file;
    return (fs::path(spec.case_dir) / f).lexically_normal().string();
}

}  // namespace wetdem::io
