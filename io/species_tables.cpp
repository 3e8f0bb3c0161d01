#include "io/species_tables.hpp"

#include "core/particle_fields.hpp"
#include "io/mesh_tables.hpp"
#include "io/species_mixture.hpp"
#include "io/table_arrays.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace wetdem::io::case_detail {
namespace {

const std::vector<SpeciesKey> k_species_keys = {
    {"name", "", {"string", "a word: no dots, spaces, quotes or brackets, not a number", "none (required)",
                  {"", "the species' name, unique; `--set species.<name>.<key>=value` reaches its table by it"}}},
    {"fraction", "", {"number", ">= 0", "`1` for one table, else required",
                      {"-", "the species' share of a lattice insertion, by number or volume "
                            "(`init.species_fraction_basis`); the fractions add up to 1"}}},
    {"bridges", "", {"boolean", "true, false", "`true`",
                     {"", "whether the species takes part in liquid bridges; false: it holds no film and forms no "
                          "bridge, ever (`initial_film_fraction` 0)"}}},
    {"density", "particle.density"},
    {"radius", "particle.radius"},
    {"youngs_modulus", "particle.youngs_modulus"},
    {"poisson_ratio", "particle.poisson_ratio"},
    {"restitution", "particle.restitution"},
    {"friction", "particle.friction"},
    {"rolling_friction", "particle.rolling_friction"},
    {"rolling_model", "particle.rolling_model"},
    {"stiffness", "particle.stiffness"},
    {"collision_time", "particle.collision_time"},
    {"tangential_stiffness_ratio", "particle.tangential_stiffness_ratio"},
    {"radius_distribution", "init.radius_distribution"},
    {"radius_min", "init.radius_min"},
    {"radius_max", "init.radius_max"},
    {"radius_std", "init.radius_std"},
    {"radius_log_std", "init.radius_log_std"},
    {"radii", "init.radii"},
    {"radius_fractions", "init.radius_fractions"},
    {"fraction_basis", "init.fraction_basis"},
    {"contact_angle", "liquid.contact_angle"},
    {"initial_film_fraction", "liquid.initial_film_fraction"},
};

const char* const k_rule = "the mixing rule's";
const std::vector<PairKey> k_pair_keys = {
    {"species", {}, {"[string, string]", "two species names", "none (required)",
                     {"", "the pair's two species (one name twice for a like pair); one table per pair"}}},
    {"restitution", k_half_open_unit, {"number", k_half_open_unit.describe(), k_rule,
                                       {"-", "the pair's e (rule: the mean of the two species'), the damping calibrated for it"}}},
    {"friction", k_non_negative, {"number", k_non_negative.describe(), k_rule,
                                  {"-", "the pair's sliding friction μ_s (rule: the mean)"}}},
    {"rolling_friction", k_non_negative, {"number", k_non_negative.describe(), k_rule,
                                          {"-", "the pair's rolling friction μ_r (rule: the mean)"}}},
    {"effective_youngs_modulus", k_positive,
     {"number", k_positive.describe(), k_rule,
      {"Pa", "Hertz–Mindlin: the pair's E* (rule: Johnson's); `time.dt` ≤ 0.2 × the shorter Rayleigh time of the "
             "two species' smallest beads × √(E*_rule / E*)"}}},
    {"effective_shear_modulus", k_positive,
     {"number", k_positive.describe(), k_rule,
      {"Pa", "Hertz–Mindlin: the pair's G* (rule: Johnson's); `time.dt` checked as for E*, with √(G*_rule / G*)"}}},
    {"stiffness", k_positive,
     {"number", k_positive.describe(), k_rule,
      {"N/m", "linear law: the pair's k_n (rule: from the two species' stiffnesses or collision times); "
              "`time.dt` ≤ 0.2 π √(m*/k_n), m* of the two species' smallest beads"}}},
    {"contact_angle", k_contact_angle, {"number", k_contact_angle.describe(), "from the two species' angles",
                                        {"degrees", "θ of the pair's bridges (rule: physics/mixed_wettability.hpp)"}}},
};

/// The flat radius keys a species gives instead of [init].
const char* const k_radius_keys[] = {"radius_distribution", "radius_min", "radius_max", "radius_std",
                                     "radius_log_std",      "radii",      "radius_fractions", "fraction_basis"};

template <class Key>
std::vector<std::string> leaf_names(const std::vector<Key>& keys)
{
    std::vector<std::string> out;
    for (const Key& k : keys) out.push_back(k.leaf);
    return out;
}

/// The bound of [[pair]] key `leaf`. \pre a key of k_pair_keys
const Bound& pair_bound(const std::string& leaf)
{
    for (const PairKey& k : k_pair_keys)
        if (leaf == k.leaf) return k.bound;
    throw std::logic_error("no [[pair]] key '" + leaf + "'");
}

const SpeciesKey* find_species_key(const std::string& leaf)
{
    for (const SpeciesKey& k : k_species_keys)
        if (leaf == k.leaf) return &k;
    return nullptr;
}

/// `message` with every flat key a species table renames ('particle.density') in its name
/// ('species[2].density').
std::string renamed(std::string message, std::size_t k)
{
    for (const SpeciesKey& key : k_species_keys) {
        if (*key.flat == '\0') continue;
        message = renamed_key(std::move(message), key.flat, table_name("species", k) + "." + key.leaf);
    }
    return message;
}

/// Sets the two-part key `flat` ("particle.density") of `tree` to v.
void put(TomlValue& tree, const std::string& flat, const TomlValue& v)
{
    const std::size_t dot = flat.find('.');
    auto& top = tree.as_table();
    auto it = top.find(flat.substr(0, dot));
    if (it == top.end() || !it->second.is_table()) it = top.insert_or_assign(flat.substr(0, dot), TomlValue(TomlTable{})).first;
    it->second.as_table()[flat.substr(dot + 1)] = v;
}

/// Reads species table k into spec.species[k].
void read_one_species(const TomlValue& root, const TomlValue& table, std::size_t k, std::size_t n, SimulationSpec& spec,
                      const CaseReader& reader, const SpeciesCaseCheck& check)
{
    const std::string self = table_name("species", k);
    // the species' own case: the file's tree with the species' keys in their flat places
    TomlValue tree = root;
    if (auto it = tree.as_table().find("init"); it != tree.as_table().end() && it->second.is_table())
        for (const char* key : k_radius_keys) it->second.as_table().erase(key);
    SimulationSpec view = spec;
    view.init.radius_distribution = InitSpec{}.radius_distribution;
    view.init.radius_min = view.init.radius_max = view.init.radius_std = view.init.radius_log_std = 0.0;
    view.init.radii.clear();
    view.init.radius_fractions.clear();
    view.init.fraction_basis = InitSpec{}.fraction_basis;
    if (field(table, "stiffness") != nullptr || field(table, "collision_time") != nullptr) {
        view.particle.material.stiffness = 0.0;  // a species that sets one of the two does not inherit the other
        view.particle.material.collision_time = 0.0;
    }
    SpeciesSpec out;
    out.fraction = n == 1 ? 1.0 : -1.0;
    bool film_given = false;
    try {
        for (const auto& [leaf, value] : table.as_table()) {
            const std::string key = self + "." + leaf;
            const SpeciesKey* known = find_species_key(leaf);
            if (known == nullptr)
                reader.fail(located(value), "unknown key '" + key + "' (a [[species]] table takes " +
                                                key_list(leaf_names(k_species_keys)) + ")");
            if (leaf == "name") out.name = reader.string(value, key);
            else if (leaf == "fraction") out.fraction = reader.number(value, key, k_non_negative);
            else if (leaf == "bridges") out.bridges = reader.boolean(value, key);
            else {
                put(tree, known->flat, value);
                find_entry(known->flat)->apply(view, value, reader);
                film_given = film_given || leaf == "initial_film_fraction";
            }
        }
        check(view, tree);
    } catch (const CaseError& e) {
        std::string message = renamed(e.what(), k);
        if (message.find(self) == std::string::npos) message += " (" + self + ")";  // e.g. the time step for its beads
        throw CaseError(message);
    }
    const TomlValue* at = located(table);
    if (out.name.empty()) reader.fail(at, "'" + self + ".name' is missing: every [[species]] table needs a name");
    if (out.name.find_first_of(". \t\"'[]") != std::string::npos ||
        std::all_of(out.name.begin(), out.name.end(), [](char c) { return c >= '0' && c <= '9'; }))
        reader.fail(field(table, "name"), "'" + self + ".name' must be a word without dots, spaces, quotes or brackets, "
                                                     "and not a number (got \"" + out.name + "\")");
    if (out.fraction < 0.0)
        reader.fail(at, "'" + self + ".fraction' is missing: with several [[species]] tables each gives its fraction");
    if (!out.bridges && film_given && view.liquid.initial_film_fraction > 0.0)
        reader.fail(field(table, "initial_film_fraction"),
                    "'" + self + ".initial_film_fraction' must be 0 for a species with bridges = false (it holds no liquid)");
    out.particle = view.particle;
    out.init = view.init;
    out.contact_angle_deg = view.liquid.contact_angle_deg;
    out.initial_film_fraction = out.bridges ? view.liquid.initial_film_fraction : 0.0;
    spec.species.push_back(out);
}

std::size_t species_index(const SimulationSpec& spec, const std::string& name)
{
    for (std::size_t k = 0; k < spec.species.size(); ++k)
        if (spec.species[k].name == name) return k;
    return spec.species.size();
}

void read_one_pair(const TomlValue& table, std::size_t k, SimulationSpec& spec, const CaseReader& reader)
{
    const std::string self = table_name("pair", k);
    PairSpec out;
    bool named = false;
    const bool hertz = spec.contact_model == ContactModel::HertzMindlin;
    for (const auto& [leaf, value] : table.as_table()) {
        const std::string key = self + "." + leaf;
        if (leaf == "species") {
            const std::string want = "'" + key + "' must be an array of two species names, e.g. [\"glass\", \"steel\"]";
            if (!value.is_array() || value.as_array().size() != 2) reader.fail(located(value), want + " (got " + type_phrase(value) + ")");
            std::size_t ends[2];
            for (std::size_t e = 0; e < 2; ++e) {
                const std::string name = reader.string(value.as_array()[e], key + "[" + std::to_string(e) + "]");
                ends[e] = species_index(spec, name);
                if (ends[e] == spec.species.size())
                    reader.fail(located(value), "'" + key + "' names \"" + name + "\", which no [[species]] table is");
            }
            out.a = std::min(ends[0], ends[1]);
            out.b = std::max(ends[0], ends[1]);
            named = true;
        } else if (leaf == "restitution") out.restitution = reader.number(value, key, pair_bound(leaf));
        else if (leaf == "friction") out.friction = reader.number(value, key, pair_bound(leaf));
        else if (leaf == "rolling_friction") out.rolling_friction = reader.number(value, key, pair_bound(leaf));
        else if (leaf == "contact_angle") out.contact_angle_deg = reader.number(value, key, pair_bound(leaf));
        else if (leaf == "effective_youngs_modulus" || leaf == "effective_shear_modulus") {
            if (!hertz) reader.fail(located(value), "'" + key + "' is a Hertz-Mindlin parameter; contact.model = \"linear\" takes 'stiffness'");
            (leaf == "effective_youngs_modulus" ? out.effective_youngs_modulus : out.effective_shear_modulus) =
                reader.number(value, key, pair_bound(leaf));
        } else if (leaf == "stiffness") {
            if (hertz) reader.fail(located(value), "'" + key + "' is a linear-law parameter; Hertz-Mindlin takes "
                                                                "'effective_youngs_modulus' and 'effective_shear_modulus'");
            out.stiffness = reader.number(value, key, pair_bound(leaf));
        } else {
            reader.fail(located(value), "unknown key '" + key + "' (a [[pair]] table takes " + key_list(leaf_names(k_pair_keys)) + ")");
        }
    }
    if (!named) reader.fail(located(table), "'" + self + ".species' is missing: name the pair's two species");
    for (std::size_t j = 0; j < spec.pairs.size(); ++j)
        if (spec.pairs[j].a == out.a && spec.pairs[j].b == out.b)
            reader.fail(field(table, "species"), "'" + self + ".species' repeats the pair of " + table_name("pair", j));
    spec.pairs.push_back(out);
}

}  // namespace

const std::vector<SpeciesKey>& species_keys() { return k_species_keys; }
const std::vector<PairKey>& pair_keys() { return k_pair_keys; }

bool is_table_array_key(const std::string& first_part)
{
    return first_part == "species" || first_part == "pair" || first_part == "mesh";
}

bool table_key_takes_string(const std::vector<std::string>& parts)
{
    if (parts.size() == 3 && parts[0] == "mesh") return mesh_key_takes_string(parts[2]);
    if (parts.size() != 3 || parts[0] != "species") return false;
    if (parts[2] == "name") return true;
    const SpeciesKey* k = find_species_key(parts[2]);
    const KeyEntry* e = k != nullptr && *k->flat != '\0' ? find_entry(k->flat) : nullptr;
    return e != nullptr && e->kind == Kind::String;
}

void apply_table_override(TomlValue& root, const std::vector<std::string>& parts, const TomlValue& value,
                          const std::string& origin)
{
    const std::string& array = parts[0];
    if (parts.size() != 3)
        throw CaseError(origin + ": expected " + array + ".<" + (array == "species" ? "index or name" : "index") + ">.<key>=value, e.g. " +
                        (array == "species" ? "species.glass.density=2600" : array == "mesh" ? "mesh.0.rpm=30" : "pair.0.friction=0.4"));
    auto it = root.as_table().find(array);
    if (it == root.as_table().end() || !it->second.is_array() || it->second.as_array().empty())
        throw CaseError(origin + ": the case has no [[" + array + "]] tables (a --set changes a table, it adds none)");
    auto& tables = it->second.as_array();
    const std::string& which = parts[1];
    std::size_t k = tables.size();
    if (std::all_of(which.begin(), which.end(), [](char c) { return c >= '0' && c <= '9'; })) {
        k = std::stoul(which);
    } else if (array == "species") {
        for (std::size_t j = 0; j < tables.size(); ++j)
            if (tables[j].is_table())
                if (const TomlValue* name = field(tables[j], "name"); name != nullptr && name->is_string() && name->as_string().str == which)
                    k = j;
    }
    if (k >= tables.size() || !tables[k].is_table())
        throw CaseError(origin + ": no [[" + array + "]] table '" + which + "' (the case has " + std::to_string(tables.size()) +
                        ", " + array + "[0] to " + array + "[" + std::to_string(tables.size() - 1) + "]" +
                        (array == "species" ? ", or give a species name" : "") + ")");
    tables[k].as_table()[parts[2]] = value;
}

void read_species_tables(const TomlValue& root, SimulationSpec& spec, const CaseReader& reader, const SpeciesCaseCheck& check)
{
    const std::vector<TomlValue>* species = table_array(root, "species", reader);
    const std::vector<TomlValue>* pairs = table_array(root, "pair", reader);
    if (species == nullptr || species->empty()) {
        if (pairs != nullptr && !pairs->empty())
            reader.fail(located(root.as_table().at("pair")), "[[pair]] tables need [[species]] tables to name");
        return;
    }
    const std::size_t n = species->size();
    if (n > wetdem::k_max_species)
        reader.fail(located(root.as_table().at("species")),
                    "at most " + std::to_string(wetdem::k_max_species) + " [[species]] tables (got " + std::to_string(n) + ")");
    if (const auto init = root.as_table().find("init"); init != root.as_table().end() && init->second.is_table())
        for (const char* key : k_radius_keys)
            if (const TomlValue* v = field(init->second, key))
                reader.fail(located(*v), std::string("'init.") + key + "' is per species with [[species]] tables: give '" + key +
                                             "' in each [[species]] table");
    for (std::size_t k = 0; k < n; ++k) read_one_species(root, (*species)[k], k, n, spec, reader, check);
    for (std::size_t k = 0; k < n; ++k) {
        for (std::size_t j = 0; j < k; ++j)
            if (spec.species[j].name == spec.species[k].name)
                reader.fail(field((*species)[k], "name"), "'" + table_name("species", k) + ".name' repeats \"" +
                                                               spec.species[k].name + "\" of " + table_name("species", j));
        if (spec.species[k].particle.material.rolling_model != spec.species[0].particle.material.rolling_model)
            reader.fail(located((*species)[k]), "'" + table_name("species", k) +
                                                    ".rolling_model' must be that of species[0]: one rolling law for every pair");
    }
    double sum = 0.0;
    for (const SpeciesSpec& sp : spec.species) sum += sp.fraction;
    if (spec.init.source == ParticleSource::Lattice && !(std::abs(sum - 1.0) <= 1e-9))
        reader.fail(located((*species)[0]), "the 'species[k].fraction' must add up to 1 (got " + format_number(sum) + ")");
    if (pairs != nullptr)
        for (std::size_t k = 0; k < pairs->size(); ++k) read_one_pair((*pairs)[k], k, spec, reader);
}

}  // namespace wetdem::io::case_detail
