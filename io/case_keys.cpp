#include "io/case_keys.hpp"
#include "io/case_file.hpp"

#include <cstdint>
#include <type_traits>
#include <utility>

namespace wetdem::io {
namespace case_detail {
namespace {

/// Accessor of a member of a member of SimulationSpec, e.g. member(&SimulationSpec::drum, &DrumSpec::rpm);
/// it takes a const or a mutable spec.
template <class Part, class T>
auto member(Part SimulationSpec::*part, T Part::*field)
{
    return [part, field](auto& s) -> auto& { return (s.*part).*field; };
}

template <class T>
auto member(T SimulationSpec::*field)
{
    return [field](auto& s) -> auto& { return s.*field; };
}

std::string boolean_text(const bool& b) { return b ? "true" : "false"; }

std::string vec3_text(const Vec3& v)
{
    return "[" + format_number(v.x()) + ", " + format_number(v.y()) + ", " + format_number(v.z()) + "]";
}

std::string bool3_text(const std::array<bool, 3>& b)
{
    return "[" + boolean_text(b[0]) + ", " + boolean_text(b[1]) + ", " + boolean_text(b[2]) + "]";
}

template <class Ref>
KeyEntry number_key(const std::string& key, Bound bound, Ref ref, KeyDoc doc, Stage stage = Stage::Main)
{
    return {key, Kind::Number, stage, bound.lo == -k_inf && bound.hi == k_inf ? "any" : bound.describe(), std::move(doc),
            [key, bound, ref](SimulationSpec& s, const TomlValue& v, const CaseReader& r) { ref(s) = r.number(v, key, bound); },
            [ref](const SimulationSpec& s) { return format_number(ref(s)); }};
}

std::string number_list_text(const std::vector<double>& list)
{
    std::string out;
    for (const double x : list) out += (out.empty() ? "" : ", ") + format_number(x);
    return "[" + out + "]";
}

template <class Ref>
KeyEntry number_list_key(const std::string& key, Bound bound, Ref ref, KeyDoc doc)
{
    return {key, Kind::NumberList, Stage::Main, "each " + bound.describe(), std::move(doc),
            [key, bound, ref](SimulationSpec& s, const TomlValue& v, const CaseReader& r) { ref(s) = r.number_list(v, key, bound); },
            [ref](const SimulationSpec& s) { return number_list_text(ref(s)); }};
}

template <class Ref>
KeyEntry integer_key(const std::string& key, std::int64_t lo, Ref ref, KeyDoc doc)
{
    return {key, Kind::Integer, Stage::Main, ">= " + std::to_string(lo), std::move(doc),
            [key, lo, ref](SimulationSpec& s, const TomlValue& v, const CaseReader& r) {
                using T = std::remove_reference_t<decltype(ref(s))>;
                ref(s) = static_cast<T>(r.integer(v, key, lo));
            },
            [ref](const SimulationSpec& s) { return std::to_string(ref(s)); }};
}

/// A key whose value one CaseReader member reads and one function prints.
template <class Ref, class Value>
KeyEntry plain_key(const std::string& key, Kind kind, const char* allowed, Ref ref, KeyDoc doc,
                   Value (CaseReader::*read)(const TomlValue&, const std::string&) const, std::string (*text)(const Value&))
{
    return {key, kind, Stage::Main, allowed, std::move(doc),
            [key, ref, read](SimulationSpec& s, const TomlValue& v, const CaseReader& r) { ref(s) = (r.*read)(v, key); },
            [ref, text](const SimulationSpec& s) { return text(ref(s)); }};
}

template <class Ref>
KeyEntry bool_key(const std::string& key, Ref ref, KeyDoc doc)
{
    return plain_key(key, Kind::Boolean, "true, false", ref, std::move(doc), &CaseReader::boolean, boolean_text);
}

template <class Ref>
KeyEntry string_key(const std::string& key, Ref ref, KeyDoc doc)
{
    return plain_key(key, Kind::String, "any", ref, std::move(doc), &CaseReader::string, toml_string);
}

template <class Ref>
KeyEntry vec3_key(const std::string& key, Ref ref, KeyDoc doc)
{
    return plain_key(key, Kind::Vector3, "any", ref, std::move(doc), &CaseReader::vec3, vec3_text);
}

template <class Ref>
KeyEntry bool3_key(const std::string& key, Ref ref, KeyDoc doc)
{
    return plain_key(key, Kind::Bool3, "any", ref, std::move(doc), &CaseReader::bool3, bool3_text);
}

template <class E, class Ref>
KeyEntry choice_key(const std::string& key, std::vector<std::pair<std::string, E>> names, Ref ref, KeyDoc doc,
                    Stage stage = Stage::Main)
{
    return {key, Kind::String, stage, choice_list(names), std::move(doc),
            [key, names, ref](SimulationSpec& s, const TomlValue& v, const CaseReader& r) { ref(s) = r.choice(v, key, names); },
            [names, ref](const SimulationSpec& s) {
                for (const auto& [name, value] : names)
                    if (value == ref(s)) return toml_string(name);
                return std::string("unknown");
            }};
}

const std::vector<std::pair<std::string, Scenario>> k_scenario_names{{"drum", Scenario::Drum}, {"box", Scenario::Box}};
const std::vector<std::pair<std::string, ContactModel>> k_contact_names{
    {"hertz_mindlin", ContactModel::HertzMindlin}, {"linear", ContactModel::LinearSpringDashpot}};
const std::vector<std::pair<std::string, ParticleSource>> k_source_names{{"lattice", ParticleSource::Lattice},
                                                                         {"csv", ParticleSource::Csv}};
const std::vector<std::pair<std::string, RadiusLaw>> k_radius_law_names{
    {"single", RadiusLaw::Single},       {"uniform", RadiusLaw::Uniform},   {"normal", RadiusLaw::Normal},
    {"lognormal", RadiusLaw::LogNormal}, {"discrete", RadiusLaw::Discrete}};
const std::vector<std::pair<std::string, FractionBasis>> k_fraction_basis_names{{"number", FractionBasis::Number},
                                                                                {"volume", FractionBasis::Volume}};
const std::vector<std::pair<std::string, RollingModel>> k_rolling_model_names{
    {"epsd2", RollingModel::Epsd2}, {"constant_torque", RollingModel::ConstantTorque}};

struct MaterialKey {
    const char* name;
    double MaterialSpec::*field;
    Bound bound;
    KeyDoc doc;
};

/// The numeric keys of a material, accepted under both [particle] and [wall] (and `rolling_model`).
const MaterialKey k_material_keys[] = {
    {"youngs_modulus", &MaterialSpec::youngs_modulus, k_positive, {"Pa", "Young's modulus E"}},
    {"poisson_ratio", &MaterialSpec::poisson_ratio, k_poisson, {"-", "Poisson ratio ν"}},
    {"restitution", &MaterialSpec::restitution, k_half_open_unit, {"-", "normal coefficient of restitution e"}},
    {"friction", &MaterialSpec::friction, k_non_negative, {"-", "sliding friction coefficient μ_s"}},
    {"rolling_friction", &MaterialSpec::rolling_friction, k_non_negative, {"-", "rolling friction coefficient μ_r"}},
    {"stiffness", &MaterialSpec::stiffness, k_non_negative,
     {"N/m", "linear law only: normal stiffness k_n; give it or `collision_time` (not both)"}},
    {"collision_time", &MaterialSpec::collision_time, k_non_negative,
     {"s", "linear law only: collision time t_c; give it or `stiffness` (not both)"}},
    {"tangential_stiffness_ratio", &MaterialSpec::tangential_stiffness_ratio, k_non_negative,
     {"-", "linear law only: k_t / k_n"}},
};

const KeyDoc k_rolling_model_doc{
    "", "`\"epsd2\"`: elastic-plastic rolling spring, limit μ_r R* F_n; `\"constant_torque\"`: torque μ_r R* F_n "
        "against the relative rolling (LIGGGHTS `cdt`; no rest state: ω chatters about 0); see "
        "`physics/rolling_resistance.hpp`"};

/// The [wall] twin of a [particle] material key: its value for particle-wall contacts.
KeyDoc wall_doc(const std::string& name)
{
    return {"", "`particle." + name + "` for particle–wall contacts", "the particle's"};
}

std::vector<KeyEntry> build_key_table()
{
    using S = SimulationSpec;
    std::vector<KeyEntry> t = {
        choice_key("scenario", k_scenario_names, member(&S::scenario), {"", "a rotating drum or a box"}),
        choice_key("contact.model", k_contact_names, member(&S::contact_model),
                   {"", "Hertz–Mindlin or the linear spring–dashpot"}),
        vec3_key("gravity", member(&S::gravity), {"m/s²", "gravitational acceleration [gx, gy, gz]"}),

        number_key("particle.radius", k_positive, member(&S::particle, &ParticleSpec::radius),
                   {"m", "every bead's radius with `init.radius_distribution = \"single\"`; the mean (`\"normal\"`) or "
                         "median (`\"lognormal\"`) before truncation; not used by `\"uniform\"` and `\"discrete\"`; with "
                         "a CSV source the reference radius (see \"Size distributions\")"}),
        number_key("particle.density", k_positive, member(&S::particle, &ParticleSpec::density),
                   {"kg/m³", "particle density ρ"}),

        choice_key("init.source", k_source_names, member(&S::init, &InitSpec::source),
                   {"", "where the initial particles come from: a lattice in the drum or box, or `csv_file`"}),
        string_key("init.csv_file", member(&S::init, &InitSpec::csv_file),
                   {"", "CSV with header `id,x,y,z,vx,vy,vz,wx,wy,wz,radius[,film][,liquid][,...]`, relative to the "
                        "case file; a `liquid` column (final.csv's) is each bead's starting film, else a `film` "
                        "column; a `species` column the bead's species index (with [[species]] tables); other "
                        "columns are ignored; at least one row",
                    "none"}),
        integer_key("init.count", 0, member(&S::init, &InitSpec::count),
                    {"", "particles to insert; 0 = from the fill fraction"}),
        number_key("init.fill_fraction", k_open_unit, member(&S::init, &InitSpec::fill_fraction),
                   {"-", "N = fill × V_container × packing / E[V], E[V] the mean bead volume of the radius distribution"}),
        number_key("init.packing_fraction", k_half_open_unit, member(&S::init, &InitSpec::packing_fraction),
                   {"-", "assumed settled packing fraction (see `fill_fraction`)"}),
        number_key("init.lattice_gap", k_non_negative, member(&S::init, &InitSpec::lattice_gap),
                   {"m", "gap between lattice spheres of the largest radius r_max: the spacing is 2 r_max + gap"}),
        number_key("init.jitter", k_non_negative, member(&S::init, &InitSpec::jitter),
                   {"m", "maximum random offset per coordinate"}),
        number_key("init.speed", k_non_negative, member(&S::init, &InitSpec::speed),
                   {"m/s", "maximum random initial speed per component"}),
        integer_key("init.seed", 0, member(&S::init, &InitSpec::seed),
                    {"", "random numbers are keyed by (seed, particle id)"}),
        choice_key("init.radius_distribution", k_radius_law_names, member(&S::init, &InitSpec::radius_distribution),
                   {"", "the lattice beads' radii: all `particle.radius`, uniform on [`radius_min`, `radius_max`], "
                        "normal or log-normal truncated to [`radius_min`, `radius_max`], or `radii` with "
                        "`radius_fractions` (see \"Size distributions\")"}),
        number_key("init.radius_min", k_positive, member(&S::init, &InitSpec::radius_min),
                   {"m", "`\"uniform\"`, `\"normal\"`, `\"lognormal\"` (required): smallest radius; less than `radius_max`",
                    "none"}),
        number_key("init.radius_max", k_positive, member(&S::init, &InitSpec::radius_max),
                   {"m", "`\"uniform\"`, `\"normal\"`, `\"lognormal\"` (required): largest radius", "none"}),
        number_key("init.radius_std", k_positive, member(&S::init, &InitSpec::radius_std),
                   {"m", "`\"normal\"` (required): standard deviation σ of r before truncation", "none"}),
        number_key("init.radius_log_std", k_positive, member(&S::init, &InitSpec::radius_log_std),
                   {"-", "`\"lognormal\"` (required): standard deviation of ln r before truncation", "none"}),
        number_list_key("init.radii", k_positive, member(&S::init, &InitSpec::radii),
                        {"m", "`\"discrete\"` (required): the radii r_i", "none"}),
        number_list_key("init.radius_fractions", k_non_negative, member(&S::init, &InitSpec::radius_fractions),
                        {"-", "`\"discrete\"` (required): one fraction f_i per radius, normalised (sum > 0)", "none"}),
        choice_key("init.fraction_basis", k_fraction_basis_names, member(&S::init, &InitSpec::fraction_basis),
                   {"", "`\"discrete\"`: `radius_fractions` by number, or by volume (number fraction ∝ f_i / r_i³)",
                    "`\"number\"`; only with `\"discrete\"`"}),

        choice_key("init.species_fraction_basis", k_fraction_basis_names, member(&S::species_fraction_basis),
                   {"", "with [[species]] tables: their `fraction`s by number, or by solid volume (number share ∝ "
                        "fraction / E[V] of the species; see \"Particle species\")"}),

        number_key("drum.radius", k_positive, member(&S::drum, &DrumSpec::radius),
                   {"m", "drum radius R; the axis is y, through the origin"}),
        number_key("drum.width", k_positive, member(&S::drum, &DrumSpec::width),
                   {"m", "drum width; end plates at y = ±width/2, or the period along y with `periodic_axis`"}),
        bool_key("drum.periodic_axis", member(&S::drum, &DrumSpec::periodic_axis),
                 {"", "no end plates: periodic along the axis, particles and bridges wrap across y = ±width/2; "
                      "needs width ≥ 4 × the largest radius (see \"Axially periodic drum\")"}),
        number_key("drum.rpm", k_any, member(&S::drum, &DrumSpec::rpm), {"rev/min", "rotation speed after settling"}),
        number_key("drum.settle_time", k_non_negative, member(&S::drum, &DrumSpec::settle_time),
                   {"s", "time at rest before the drum turns"}),
        bool_key("drum.analytic_walls", member(&S::drum, &DrumSpec::analytic_walls),
                 {"", "the analytic shell and end plates; false: none, `[[mesh]]` tables are the drum's walls (its "
                      "radius and width still set the domain, the insertion lattice and the observables; see \"Mesh walls\")"}),

        vec3_key("box.lo", member(&S::box, &BoxSpec::lo), {"m", "lower corner [x, y, z]"}),
        vec3_key("box.hi", member(&S::box, &BoxSpec::hi), {"m", "upper corner [x, y, z]; greater than `lo` in every component"}),
        bool3_key("box.periodic", member(&S::box, &BoxSpec::periodic), {"", "periodic in x, y, z"}),

        bool_key("liquid.enabled", member(&S::liquid, &LiquidSpec::enabled),
                 {"", "liquid films, capillary bridges and liquid migration on"}),
        number_key("liquid.surface_tension", k_non_negative, member(&S::liquid, &LiquidSpec::surface_tension),
                   {"N/m", "surface tension σ"}),
        number_key("liquid.contact_angle", k_contact_angle, member(&S::liquid, &LiquidSpec::contact_angle_deg),
                   {"degrees", "contact angle θ"}),
        number_key("liquid.beta", k_positive, member(&S::liquid, &LiquidSpec::beta),
                   {"-", "V_max = β R³, R = 2 r_i r_j / (r_i + r_j)"}),
        number_key("liquid.v_max", k_non_negative, member(&S::liquid, &LiquidSpec::v_max),
                   {"m³", "absolute V_max; > 0 replaces `beta`"}),
        number_key("liquid.v_min", k_non_negative, member(&S::liquid, &LiquidSpec::v_min),
                   {"m³", "no bridge forms when film_i + film_j ≤ V_min"}),
        number_key("liquid.distribution_coefficient", k_closed_unit,
                   member(&S::liquid, &LiquidSpec::distribution_coefficient),
                   {"-", "C_D: share of a ruptured half spread over the particle's other bridges"}),
        number_key("liquid.initial_film_fraction", k_closed_unit, member(&S::liquid, &LiquidSpec::initial_film_fraction),
                   {"-", "initial film as a fraction of the particle volume; a CSV `liquid` or `film` column replaces it"}),
        bool_key("liquid.wall_bridges", member(&S::liquid, &LiquidSpec::wall_bridges),
                 {"", "bridges between particles and the analytic walls (all their liquid is the particle's; a mesh: `mesh[k].bridges`)"}),
        number_key("liquid.wall_beta", k_positive, member(&S::liquid, &LiquidSpec::wall_beta),
                   {"-", "wall bridges: V_max = wall_beta r³"}),
        number_key("liquid.wall_v_max", k_non_negative, member(&S::liquid, &LiquidSpec::wall_v_max),
                   {"m³", "absolute wall-bridge V_max; > 0 replaces `wall_beta`"}),
        number_key("liquid.viscosity", k_non_negative, member(&S::liquid, &LiquidSpec::viscosity),
                   {"Pa·s", "dynamic viscosity η of the liquid: > 0 adds the viscous force of the particle–particle "
                            "bridges (Pitois et al. 2000, see \"Viscous bridge force\"); 0 = none"}),
        number_key("liquid.viscous_min_separation", k_positive, member(&S::liquid, &LiquidSpec::viscous_min_separation),
                   {"m", "`viscosity` > 0 (required): the lubrication cut-off s_min; the viscous force takes the "
                         "separation max(S, s_min), touching pairs s_min",
                    "none"}),

        number_key("time.dt", k_positive, member(&S::time, &TimeSpec::dt),
                   {"s", "time step; at most " + format_number(k_max_dt_fraction) +
                            " × the Rayleigh time (Hertz–Mindlin) or the collision time (linear law) of the smallest bead"}),
        number_key("time.end_time", k_non_negative, member(&S::time, &TimeSpec::end_time),
                   {"s", "simulated end time; `--end-time` replaces it"}),
        number_key("time.output_interval", k_positive, member(&S::time, &TimeSpec::output_interval),
                   {"s", "simulated time between rows of `series.csv`"}),

        number_key("neighbor.skin", k_positive, member(&S::neighbor, &NeighborSpec::skin), {"m", "Verlet skin"}),

        number_key("parallel.rebalance_threshold", k_at_least_one, member(&S::parallel, &ParallelSpec::rebalance_threshold),
                   {"-", "re-cut the domain when max/mean work per rank (particles and their pairs, `parallel/work_model.hpp`) exceeds it and what the last cut gave by 1 %"}),
        integer_key("parallel.audit_interval", 1, member(&S::parallel, &ParallelSpec::audit_interval),
                    {"", "steps between conservation audits"}),
        integer_key("parallel.force_rebalance_step", -1, member(&S::parallel, &ParallelSpec::force_rebalance_step),
                    {"", "≥ 0: re-partition once at this step (tests); -1 = never"}),

        number_key("output.progress_interval", k_non_negative, member(&S::output, &OutputSpec::progress_interval),
                   {"s", "wall-clock time between progress lines"}),
        number_key("output.snapshot_interval", k_non_negative, member(&S::output, &OutputSpec::snapshot_interval),
                   {"s", "simulated time between HDF5 snapshots; 0 = none", "not given: `time.output_interval`"}),
        integer_key("output.checkpoint_interval", 0, member(&S::output, &OutputSpec::checkpoint_interval),
                    {"", "steps between checkpoints; 0 = only at the end and on a signal"}),

        number_key("observables.bin_size", k_non_negative, member(&S::observables, &ObservablesSpec::bin_size),
                   {"m", "edge of the cross-section bins (angle of repose, maps); 0 = one particle diameter (of the "
                         "reference radius)"}),
        number_key("observables.temperature_radius", k_positive,
                   member(&S::observables, &ObservablesSpec::temperature_radius),
                   {"radii", "φ_av of the granular temperature is the mean over particles within this distance"}),
        number_key("observables.angle_window", k_half_open_unit, member(&S::observables, &ObservablesSpec::angle_window),
                   {"-", "fraction of the run, at its end, over which the angle of repose is averaged"}),
        number_key("observables.map_window", k_non_negative, member(&S::observables, &ObservablesSpec::map_window),
                   {"s", "simulated time at the end of the run averaged in `maps.h5`"}),
        number_key("observables.map_interval", k_non_negative, member(&S::observables, &ObservablesSpec::map_interval),
                   {"s", "simulated time between map samples in that window; 0 = `time.output_interval`"}),
    };
    for (std::size_t w = 0; w < 6; ++w)
        t.push_back(vec3_key(std::string("box.wall_velocity.") + k_wall_names[w],
                             [w](auto& s) -> auto& { return s.box.wall_velocity[w]; },
                             {"m/s", std::string("velocity [vx, vy, vz] of the ") + k_wall_names[w] +
                                         " plane wall, in its own plane; only for a non-periodic direction"}));
    for (const MaterialKey& m : k_material_keys) {
        const auto field = m.field;
        t.push_back(number_key(std::string("particle.") + m.name, m.bound,
                               [field](auto& s) -> auto& { return s.particle.material.*field; }, m.doc));
        KeyDoc wall = wall_doc(m.name);
        wall.unit = m.doc.unit;
        t.push_back(number_key(std::string("wall.") + m.name, m.bound, [field](auto& s) -> auto& { return s.wall.*field; },
                               wall, Stage::Wall));
    }
    t.push_back(choice_key("particle.rolling_model", k_rolling_model_names,
                           [](auto& s) -> auto& { return s.particle.material.rolling_model; }, k_rolling_model_doc));
    t.push_back(choice_key("wall.rolling_model", k_rolling_model_names,
                           [](auto& s) -> auto& { return s.wall.rolling_model; }, wall_doc("rolling_model"), Stage::Wall));
    return t;
}

}  // namespace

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

}  // namespace case_detail

std::vector<std::string> case_keys()
{
    std::vector<std::string> keys;
    for (const case_detail::KeyEntry& e : case_detail::key_table()) keys.push_back(e.key);
    return keys;
}

std::string rolling_model_name(RollingModel model)
{
    for (const auto& [name, value] : case_detail::k_rolling_model_names)
        if (value == model) return name;
    return "unknown";
}

}  // namespace wetdem::io
