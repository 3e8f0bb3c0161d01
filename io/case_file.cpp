#include "io/case_file.hpp"

#include <toml.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <set>
#include <sstream>
#include <tuple>
#include <utility>

namespace wetdem::io {
namespace {

namespace fs = std::filesystem;
using TomlValue = toml::value;
using TomlTable = toml::value::table_type;

constexpr double k_inf = std::numeric_limits<double>::infinity();
constexpr const char* k_override_origin = "--set ";  // file name given to the parser of each override

/// Shortest text that reads back as the same double.
std::string format_number(double x)
{
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf, x);
    return std::string(buf, res.ptr);
}

/// Four significant digits, for derived quantities quoted in messages.
std::string format_short(double x)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", x);
    return buf;
}

// ---------------------------------------------------------------------------------------------
// Where a value came from, and failing with a one-line message
// ---------------------------------------------------------------------------------------------

bool is_override(const TomlValue& v) { return v.location().file_name().rfind(k_override_origin, 0) == 0; }

/// `v` if it carries a source location, else its first located descendant (tables made by --set have none).
const TomlValue* located(const TomlValue& v)
{
    if (v.location().file_name() != "unknown file" || !v.is_table()) return &v;
    for (const auto& child : v.as_table())
        if (const TomlValue* found = located(child.second); found->location().file_name() != "unknown file")
            return found;
    return &v;
}

/// "case.toml:12" for a value of the file, "--set key=value" for an override, `fallback` otherwise.
std::string origin_of(const TomlValue* v, const std::string& fallback)
{
    if (v == nullptr) return fallback;
    v = located(*v);
    const toml::source_location loc = v->location();
    const std::string file = loc.file_name();
    if (file == "unknown file") return fallback;
    if (is_override(*v)) return file;
    return file + ":" + std::to_string(loc.line());
}

std::string type_phrase(const TomlValue& v)
{
    switch (v.type()) {
    case toml::value_t::boolean: return "a boolean";
    case toml::value_t::integer: return "an integer";
    case toml::value_t::floating: return "a float";
    case toml::value_t::string: return "the string \"" + v.as_string().str + "\"";
    case toml::value_t::array: return "an array of " + std::to_string(v.as_array().size());
    case toml::value_t::table: return "a table";
    case toml::value_t::empty: return "nothing";
    default: return "a date/time";
    }
}

/// A closed, open or half-open interval of allowed values; infinite ends mean "no bound".
struct Bound {
    double lo = -k_inf;
    bool lo_open = true;
    double hi = k_inf;
    bool hi_open = true;

    [[nodiscard]] bool contains(double x) const
    {
        return (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
    }
    [[nodiscard]] std::string describe() const
    {
        if (hi == k_inf) return (lo_open ? "> " : ">= ") + format_number(lo);
        if (lo == -k_inf) return (hi_open ? "< " : "<= ") + format_number(hi);
        return std::string("in ") + (lo_open ? "(" : "[") + format_number(lo) + ", " + format_number(hi) +
               (hi_open ? ")" : "]");
    }
};

constexpr Bound k_any{};
constexpr Bound k_positive{0.0, true, k_inf, true};
constexpr Bound k_non_negative{0.0, false, k_inf, true};
constexpr Bound k_open_unit{0.0, true, 1.0, true};        // (0, 1)
constexpr Bound k_half_open_unit{0.0, true, 1.0, false};  // (0, 1]
constexpr Bound k_poisson{-1.0, true, 0.5, true};         // (-1, 0.5)
constexpr Bound k_at_least_one{1.0, false, k_inf, true};
constexpr Bound k_closed_unit{0.0, false, 1.0, false};    // [0, 1]
constexpr Bound k_contact_angle{0.0, false, 90.0, true};  // [0, 90) degrees

/// Typed access to the values of one case; every failure names the key and its origin.
class CaseReader {
public:
    explicit CaseReader(std::string file) : file_(std::move(file)) {}

    [[noreturn]] void fail(const TomlValue* at, const std::string& message) const
    {
        throw CaseError(origin_of(at, file_) + ": " + message);
    }

    [[nodiscard]] double number(const TomlValue& v, const std::string& key, const Bound& bound) const
    {
        double x = 0.0;
        if (v.is_integer()) x = static_cast<double>(v.as_integer());
        else if (v.is_floating()) x = v.as_floating();
        else fail(&v, "'" + key + "' must be a number (got " + type_phrase(v) + ")");
        if (!std::isfinite(x)) fail(&v, "'" + key + "' must be a finite number (got " + format_number(x) + ")");
        if (!bound.contains(x))
            fail(&v, "'" + key + "' must be " + bound.describe() + " (got " + format_number(x) + ")");
        return x;
    }

    [[nodiscard]] std::int64_t integer(const TomlValue& v, const std::string& key, std::int64_t lo) const
    {
        if (!v.is_integer()) fail(&v, "'" + key + "' must be an integer (got " + type_phrase(v) + ")");
        const std::int64_t n = v.as_integer();
        if (n < lo) fail(&v, "'" + key + "' must be >= " + std::to_string(lo) + " (got " + std::to_string(n) + ")");
        return n;
    }

    [[nodiscard]] bool boolean(const TomlValue& v, const std::string& key) const
    {
        if (!v.is_boolean()) fail(&v, "'" + key + "' must be true or false (got " + type_phrase(v) + ")");
        return v.as_boolean();
    }

    [[nodiscard]] std::string string(const TomlValue& v, const std::string& key) const
    {
        if (!v.is_string()) fail(&v, "'" + key + "' must be a string (got " + type_phrase(v) + ")");
        return v.as_string().str;
    }

    [[nodiscard]] Vec3 vec3(const TomlValue& v, const std::string& key) const
    {
        const std::string want = "'" + key + "' must be an array of 3 numbers, e.g. [0.0, 0.0, -9.81]";
        if (!v.is_array() || v.as_array().size() != 3) fail(&v, want + " (got " + type_phrase(v) + ")");
        Vec3 out;
        for (int c = 0; c < 3; ++c) {
            const TomlValue& e = v.as_array()[static_cast<std::size_t>(c)];
            if (!e.is_integer() && !e.is_floating()) fail(&v, want + " (element " + std::to_string(c) + " is " + type_phrase(e) + ")");
            out[c] = number(e, key + "[" + std::to_string(c) + "]", k_any);
        }
        return out;
    }

    [[nodiscard]] std::array<bool, 3> bool3(const TomlValue& v, const std::string& key) const
    {
        const std::string want = "'" + key + "' must be an array of 3 booleans, e.g. [true, false, false]";
        if (!v.is_array() || v.as_array().size() != 3) fail(&v, want + " (got " + type_phrase(v) + ")");
        std::array<bool, 3> out{};
        for (std::size_t c = 0; c < 3; ++c) {
            const TomlValue& e = v.as_array()[c];
            if (!e.is_boolean()) fail(&v, want + " (element " + std::to_string(c) + " is " + type_phrase(e) + ")");
            out[c] = e.as_boolean();
        }
        return out;
    }

    template <class E>
    [[nodiscard]] E choice(const TomlValue& v, const std::string& key,
                           const std::vector<std::pair<std::string, E>>& names) const
    {
        std::string allowed;
        for (const auto& entry : names) allowed += (allowed.empty() ? "\"" : ", \"") + entry.first + "\"";
        if (!v.is_string()) fail(&v, "'" + key + "' must be one of " + allowed + " (got " + type_phrase(v) + ")");
        for (const auto& entry : names)
            if (v.as_string().str == entry.first) return entry.second;
        fail(&v, "'" + key + "' must be one of " + allowed + " (got \"" + v.as_string().str + "\")");
    }

    [[nodiscard]] const std::string& file() const noexcept { return file_; }

private:
    std::string file_;
};

// ---------------------------------------------------------------------------------------------
// The key table: every accepted key, its kind and how it is stored
// ---------------------------------------------------------------------------------------------

enum class Kind { Number, Integer, Boolean, String, Vector3, Bool3 };
/// [wall] entries are applied after the wall has been given the particle's material values.
enum class Stage { Main, Wall };

struct KeyEntry {
    std::string key;
    Kind kind;
    Stage stage;
    std::function<void(SimulationSpec&, const TomlValue&, const CaseReader&)> apply;
};

/// Accessor of a member of a member of SimulationSpec, e.g. member(&SimulationSpec::drum, &DrumSpec::rpm).
template <class Part, class T>
auto member(Part SimulationSpec::*part, T Part::*field)
{
    return [part, field](SimulationSpec& s) -> T& { return (s.*part).*field; };
}

template <class T>
auto member(T SimulationSpec::*field)
{
    return [field](SimulationSpec& s) -> T& { return s.*field; };
}

template <class Ref>
KeyEntry number_key(const std::string& key, Bound bound, Ref ref, Stage stage = Stage::Main)
{
    return {key, Kind::Number, stage,
            [key, bound, ref](SimulationSpec& s, const TomlValue& v, const CaseReader& r) { ref(s) = r.number(v, key, bound); }};
}

template <class Ref>
KeyEntry integer_key(const std::string& key, std::int64_t lo, Ref ref)
{
    return {key, Kind::Integer, Stage::Main, [key, lo, ref](SimulationSpec& s, const TomlValue& v, const CaseReader& r) {
                using T = std::remove_reference_t<decltype(ref(s))>;
                ref(s) = static_cast<T>(r.integer(v, key, lo));
            }};
}

template <class Ref>
KeyEntry bool_key(const std::string& key, Ref ref)
{
    return {key, Kind::Boolean, Stage::Main,
            [key, ref](SimulationSpec& s, const TomlValue& v, const CaseReader& r) { ref(s) = r.boolean(v, key); }};
}

template <class Ref>
KeyEntry string_key(const std::string& key, Ref ref)
{
    return {key, Kind::String, Stage::Main,
            [key, ref](SimulationSpec& s, const TomlValue& v, const CaseReader& r) { ref(s) = r.string(v, key); }};
}

template <class Ref>
KeyEntry vec3_key(const std::string& key, Ref ref)
{
    return {key, Kind::Vector3, Stage::Main,
            [key, ref](SimulationSpec& s, const TomlValue& v, const CaseReader& r) { ref(s) = r.vec3(v, key); }};
}

template <class Ref>
KeyEntry bool3_key(const std::string& key, Ref ref)
{
    return {key, Kind::Bool3, Stage::Main,
            [key, ref](SimulationSpec& s, const TomlValue& v, const CaseReader& r) { ref(s) = r.bool3(v, key); }};
}

template <class E, class Ref>
KeyEntry choice_key(const std::string& key, std::vector<std::pair<std::string, E>> names, Ref ref,
                    Stage stage = Stage::Main)
{
    return {key, Kind::String, stage, [key, names, ref](SimulationSpec& s, const TomlValue& v, const CaseReader& r) {
                ref(s) = r.choice(v, key, names);
            }};
}

const std::vector<std::pair<std::string, Scenario>> k_scenario_names{{"drum", Scenario::Drum}, {"box", Scenario::Box}};
const std::vector<std::pair<std::string, ContactModel>> k_contact_names{
    {"hertz_mindlin", ContactModel::HertzMindlin}, {"linear", ContactModel::LinearSpringDashpot}};
const std::vector<std::pair<std::string, ParticleSource>> k_source_names{{"lattice", ParticleSource::Lattice},
                                                                         {"csv", ParticleSource::Csv}};
const std::vector<std::pair<std::string, RollingModel>> k_rolling_model_names{
    {"epsd2", RollingModel::Epsd2}, {"constant_torque", RollingModel::ConstantTorque}};

struct MaterialKey {
    const char* name;
    double MaterialSpec::*field;
    Bound bound;
};

/// The numeric keys of a material, accepted under both [particle] and [wall] (and `rolling_model`).
const MaterialKey k_material_keys[] = {
    {"youngs_modulus", &MaterialSpec::youngs_modulus, k_positive},
    {"poisson_ratio", &MaterialSpec::poisson_ratio, k_poisson},
    {"restitution", &MaterialSpec::restitution, k_half_open_unit},
    {"friction", &MaterialSpec::friction, k_non_negative},
    {"rolling_friction", &MaterialSpec::rolling_friction, k_non_negative},
    {"stiffness", &MaterialSpec::stiffness, k_non_negative},
    {"collision_time", &MaterialSpec::collision_time, k_non_negative},
    {"tangential_stiffness_ratio", &MaterialSpec::tangential_stiffness_ratio, k_non_negative},
};

const char* const k_wall_names[6] = {"xlo", "xhi", "ylo", "yhi", "zlo", "zhi"};

std::vector<KeyEntry> build_key_table()
{
    using S = SimulationSpec;
    std::vector<KeyEntry> t = {
        choice_key("scenario", k_scenario_names, member(&S::scenario)),
        choice_key("contact.model", k_contact_names, member(&S::contact_model)),
        vec3_key("gravity", member(&S::gravity)),

        number_key("particle.radius", k_positive, member(&S::particle, &ParticleSpec::radius)),
        number_key("particle.density", k_positive, member(&S::particle, &ParticleSpec::density)),

        choice_key("init.source", k_source_names, member(&S::init, &InitSpec::source)),
        string_key("init.csv_file", member(&S::init, &InitSpec::csv_file)),
        integer_key("init.count", 0, member(&S::init, &InitSpec::count)),
        number_key("init.fill_fraction", k_open_unit, member(&S::init, &InitSpec::fill_fraction)),
        number_key("init.packing_fraction", k_half_open_unit, member(&S::init, &InitSpec::packing_fraction)),
        number_key("init.lattice_gap", k_non_negative, member(&S::init, &InitSpec::lattice_gap)),
        number_key("init.jitter", k_non_negative, member(&S::init, &InitSpec::jitter)),
        number_key("init.speed", k_non_negative, member(&S::init, &InitSpec::speed)),
        integer_key("init.seed", 0, member(&S::init, &InitSpec::seed)),

        number_key("drum.radius", k_positive, member(&S::drum, &DrumSpec::radius)),
        number_key("drum.width", k_positive, member(&S::drum, &DrumSpec::width)),
        number_key("drum.rpm", k_any, member(&S::drum, &DrumSpec::rpm)),
        number_key("drum.settle_time", k_non_negative, member(&S::drum, &DrumSpec::settle_time)),

        vec3_key("box.lo", member(&S::box, &BoxSpec::lo)),
        vec3_key("box.hi", member(&S::box, &BoxSpec::hi)),
        bool3_key("box.periodic", member(&S::box, &BoxSpec::periodic)),

        bool_key("liquid.enabled", member(&S::liquid, &LiquidSpec::enabled)),
        number_key("liquid.surface_tension", k_non_negative, member(&S::liquid, &LiquidSpec::surface_tension)),
        number_key("liquid.contact_angle", k_contact_angle, member(&S::liquid, &LiquidSpec::contact_angle_deg)),
        number_key("liquid.beta", k_positive, member(&S::liquid, &LiquidSpec::beta)),
        number_key("liquid.v_max", k_non_negative, member(&S::liquid, &LiquidSpec::v_max)),
        number_key("liquid.v_min", k_non_negative, member(&S::liquid, &LiquidSpec::v_min)),
        number_key("liquid.distribution_coefficient", k_closed_unit,
                   member(&S::liquid, &LiquidSpec::distribution_coefficient)),
        number_key("liquid.initial_film_fraction", k_closed_unit,
                   member(&S::liquid, &LiquidSpec::initial_film_fraction)),
        bool_key("liquid.wall_bridges", member(&S::liquid, &LiquidSpec::wall_bridges)),
        number_key("liquid.wall_beta", k_positive, member(&S::liquid, &LiquidSpec::wall_beta)),
        number_key("liquid.wall_v_max", k_non_negative, member(&S::liquid, &LiquidSpec::wall_v_max)),

        number_key("time.dt", k_positive, member(&S::time, &TimeSpec::dt)),
        number_key("time.end_time", k_non_negative, member(&S::time, &TimeSpec::end_time)),
        number_key("time.output_interval", k_positive, member(&S::time, &TimeSpec::output_interval)),

        number_key("neighbor.skin", k_positive, member(&S::neighbor, &NeighborSpec::skin)),

        number_key("parallel.rebalance_threshold", k_at_least_one,
                   member(&S::parallel, &ParallelSpec::rebalance_threshold)),
        integer_key("parallel.audit_interval", 1, member(&S::parallel, &ParallelSpec::audit_interval)),
        integer_key("parallel.force_rebalance_step", -1, member(&S::parallel, &ParallelSpec::force_rebalance_step)),

        number_key("output.progress_interval", k_non_negative, member(&S::output, &OutputSpec::progress_interval)),
        number_key("output.snapshot_interval", k_non_negative, member(&S::output, &OutputSpec::snapshot_interval)),
        integer_key("output.checkpoint_interval", 0, member(&S::output, &OutputSpec::checkpoint_interval)),

        number_key("observables.bin_size", k_non_negative, member(&S::observables, &ObservablesSpec::bin_size)),
        number_key("observables.temperature_radius", k_positive,
                   member(&S::observables, &ObservablesSpec::temperature_radius)),
        number_key("observables.angle_window", k_half_open_unit, member(&S::observables, &ObservablesSpec::angle_window)),
        number_key("observables.map_window", k_non_negative, member(&S::observables, &ObservablesSpec::map_window)),
        number_key("observables.map_interval", k_non_negative, member(&S::observables, &ObservablesSpec::map_interval)),
    };
    for (std::size_t w = 0; w < 6; ++w)
        t.push_back(vec3_key(std::string("box.wall_velocity.") + k_wall_names[w],
                             [w](S& s) -> Vec3& { return s.box.wall_velocity[w]; }));
    for (const MaterialKey& m : k_material_keys) {
        const auto field = m.field;
        t.push_back(number_key(std::string("particle.") + m.name, m.bound,
                               [field](S& s) -> double& { return s.particle.material.*field; }));
        t.push_back(number_key(std::string("wall.") + m.name, m.bound,
                               [field](S& s) -> double& { return s.wall.*field; }, Stage::Wall));
    }
    t.push_back(choice_key("particle.rolling_model", k_rolling_model_names,
                           [](S& s) -> RollingModel& { return s.particle.material.rolling_model; }));
    t.push_back(choice_key("wall.rolling_model", k_rolling_model_names,
                           [](S& s) -> RollingModel& { return s.wall.rolling_model; }, Stage::Wall));
    return t;
}

const std::vector<KeyEntry>& key_table()
{
    static const std::vector<KeyEntry> table = build_key_table();
    return table;
}

const KeyEntry* find_entry(const std::string& key)
{
    for (const KeyEntry& e : key_table())
        if (e.key == key) return &e;
    return nullptr;
}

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

/// A TOML basic string holding `raw` exactly.
std::string quoted(const std::string& raw)
{
    std::string out = "\"";
    for (const char c : raw) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
            out += buf;
        } else {
            out += c;
        }
    }
    return out + "\"";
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

    // String keys take bare words; anything that is not one TOML value is kept as a string, so that a
    // number key given "abc" is refused with the usual type message.
    const KeyEntry* entry = find_entry(key);
    const bool string_key = entry != nullptr && entry->kind == Kind::String;
    const bool already_quoted = !raw.empty() && (raw.front() == '"' || raw.front() == '\'');
    TomlValue value;
    if ((string_key && !already_quoted) || !parse_single_value(raw, origin, value))
        if (!parse_single_value(quoted(raw), origin, value)) throw CaseError(origin + ": cannot read the value");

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

double particle_mass(const ParticleSpec& p) { return p.density * 4.0 / 3.0 * k_pi * p.radius * p.radius * p.radius; }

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

void check_time_step(const SimulationSpec& s, const TomlValue& root, const CaseReader& reader)
{
    const TomlValue* at = lookup(root, "time.dt");
    const std::string dt = "'time.dt' = " + format_number(s.time.dt) + " s";
    const std::string fraction = format_number(k_max_dt_fraction);
    if (s.contact_model == ContactModel::HertzMindlin) {
        const double t_r = rayleigh_time(s.particle);
        if (s.time.dt > k_max_dt_fraction * t_r)
            reader.fail(at, dt + " is larger than " + fraction + " x the Rayleigh time " + format_short(t_r) +
                                " s (= " + format_short(k_max_dt_fraction * t_r) + " s) of particles of radius " +
                                format_number(s.particle.radius) + " m");
        return;
    }
    const double t_c = linear_collision_time(s.particle);
    if (s.time.dt > k_max_dt_fraction * t_c)
        reader.fail(at, dt + " is larger than " + fraction + " x the collision time " + format_short(t_c) +
                            " s (= " + format_short(k_max_dt_fraction * t_c) + " s) of the linear law");
    // particle-wall contacts: the wall has infinite mass, so m* = m
    const double t_w = s.wall.collision_time > 0.0 ? s.wall.collision_time
                                                   : k_pi * std::sqrt(particle_mass(s.particle) / s.wall.stiffness);
    if (s.time.dt > k_max_dt_fraction * t_w)
        reader.fail(at, dt + " is larger than " + fraction + " x the particle-wall collision time " +
                            format_short(t_w) + " s (= " + format_short(k_max_dt_fraction * t_w) + " s) from [wall]");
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

void check_cross_keys(const SimulationSpec& s, const TomlValue& root, const CaseReader& reader)
{
    check_box(s, root, reader);
    check_init(s, root, reader);
    if (s.contact_model == ContactModel::LinearSpringDashpot) {
        check_linear_material(s.particle.material, "particle", root, reader);
        check_linear_material(s.wall, "wall", root, reader);
    }
    check_time_step(s, root, reader);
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

    check_cross_keys(spec, root, reader);

    spec.case_text = text;
    if (!spec.case_text.empty() && spec.case_text.back() != '\n') spec.case_text += '\n';
    for (const std::string& o : overrides) spec.case_text += "# --set " + one_line(o) + "\n";
    return spec;
}

std::string rolling_model_name(RollingModel model)
{
    for (const auto& [name, value] : k_rolling_model_names)
        if (value == model) return name;
    return "unknown";
}

std::string override_key(const std::string& text) { return trim(text.substr(0, text.find('='))); }

std::vector<std::string> case_keys()
{
    std::vector<std::string> keys;
    for (const KeyEntry& e : key_table()) keys.push_back(e.key);
    return keys;
}

double rayleigh_time(const ParticleSpec& p)
{
    const double nu = p.material.poisson_ratio;
    const double shear_modulus = p.material.youngs_modulus / (2.0 * (1.0 + nu));
    return k_pi * p.radius * std::sqrt(p.density / shear_modulus) / (0.1631 * nu + 0.8766);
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
