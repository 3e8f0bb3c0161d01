#pragma once
// The typed content of a case file. io/case_file.cpp fills it from TOML (key names in the
// comments, e.g. `time.dt`) and refuses unknown keys, wrong types and impossible values;
// drivers/ turns it into physics parameters. Units: SI, angles in degrees in the file.
//
// The initialisers below are the keys' defaults, the only place they are written: the key table
// (io/case_keys.cpp: type, allowed values, unit and meaning of every key) reads them back from a
// default-constructed SimulationSpec for `wetdem --print-keys markdown` and the README.
#include "core/vec3.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace wetdem::io {

enum class Scenario { Drum, Box };
enum class ContactModel { HertzMindlin, LinearSpringDashpot };
enum class ParticleSource { Lattice, Csv };
/// The law of the bead radii of a lattice insertion (core/radius_distribution.hpp).
enum class RadiusLaw { Single, Uniform, Normal, LogNormal, Discrete };
/// What init.radius_fractions are: number fractions, or volume fractions (p_i ∝ f_i / r_i^3).
enum class FractionBasis { Number, Volume };
/// Rolling-resistance law: the elastic-plastic rolling spring, or LIGGGHTS' constant torque (cdt).
enum class RollingModel { Epsd2, ConstantTorque };

/// Elastic and frictional properties of one body kind ([particle] or [wall]).
struct MaterialSpec {
    double youngs_modulus = 63e6;   ///< E, Pa              (`youngs_modulus`)
    double poisson_ratio = 0.21;    ///< nu, -              (`poisson_ratio`)
    double restitution = 0.9;       ///< e, 0 < e <= 1      (`restitution`)
    double friction = 0.3;          ///< mu_s, >= 0         (`friction`)
    double rolling_friction = 0.01; ///< mu_r, >= 0         (`rolling_friction`)
    RollingModel rolling_model = RollingModel::Epsd2;  ///< "epsd2" | "constant_torque" (`rolling_model`)
    // linear spring-dashpot only: give either stiffness or collision_time (> 0)
    double stiffness = 0.0;         ///< k_n, N/m           (`stiffness`)
    double collision_time = 0.0;    ///< t_c, s             (`collision_time`)
    double tangential_stiffness_ratio = 2.0 / 7.0;  ///< k_t / k_n (`tangential_stiffness_ratio`)
};

struct ParticleSpec {
    /// r, m (`particle.radius`): every bead's with init.radius_distribution "single", the mean
    /// ("normal") or median ("lognormal") before truncation, unused by "uniform" and "discrete".
    double radius = 1.25e-3;
    double density = 2500.0;        ///< rho, kg/m^3                          (`particle.density`)
    MaterialSpec material;          ///< the MaterialSpec keys under [particle]
};

/// Where the initial particles come from ([init]).
struct InitSpec {
    ParticleSource source = ParticleSource::Lattice;  ///< "lattice" | "csv"   (`init.source`)
    std::string csv_file;           ///< header id,x,y,z,vx,vy,vz,wx,wy,wz,radius[,...] (`init.csv_file`), relative to the case file
    std::int64_t count = 0;         ///< particles to insert; 0 = from fill fraction (`init.count`)
    double fill_fraction = 0.35;    ///< of the drum volume (drum only)      (`init.fill_fraction`)
    double packing_fraction = 0.6;  ///< assumed settled packing             (`init.packing_fraction`)
    double lattice_gap = 0.15e-3;   ///< gap between lattice spheres, m      (`init.lattice_gap`)
    double jitter = 0.06e-3;        ///< max random offset per coordinate, m (`init.jitter`)
    double speed = 0.0;             ///< max random initial speed per component, m/s (`init.speed`)
    std::uint64_t seed = 12345;     ///< random numbers are keyed by (seed, particle id) (`init.seed`)
    // The bead radii of the lattice (io/size_distribution.hpp). A key of another law than the
    // chosen one is refused when given; 0 and empty lists stand for "not given".
    RadiusLaw radius_distribution = RadiusLaw::Single;  ///< (`init.radius_distribution`)
    double radius_min = 0.0;        ///< a, m: uniform's lower end, the truncation of normal, lognormal (`init.radius_min`)
    double radius_max = 0.0;        ///< b, m: the upper end, as radius_min (`init.radius_max`)
    double radius_std = 0.0;        ///< normal: sigma of r before truncation, m (`init.radius_std`)
    double radius_log_std = 0.0;    ///< lognormal: standard deviation of ln r before truncation (`init.radius_log_std`)
    std::vector<double> radii;      ///< discrete: r_i, m (`init.radii`)
    std::vector<double> radius_fractions;  ///< discrete: f_i >= 0, normalised (`init.radius_fractions`)
    FractionBasis fraction_basis = FractionBasis::Number;  ///< discrete: f_i by number or volume (`init.fraction_basis`)
};

struct DrumSpec {             // [drum]: axis along y through the origin, end plates at y = +-width/2
    double radius = 0.0605;   ///< R, m              (`drum.radius`)
    double width = 0.022;     ///< w, m; the period along y when periodic_axis (`drum.width`)
    /// no end plates: particles and bridges wrap across y = +-width/2 (`drum.periodic_axis`)
    bool periodic_axis = false;
    double rpm = 25.0;        ///< rotation speed after settling, rev/min (`drum.rpm`)
    double settle_time = 0.125; ///< time at rest before the drum starts to turn, s (`drum.settle_time`)
    /// the analytic shell and end plates; false: none, the drum's walls are [[mesh]] tables (its
    /// geometry still sets the domain, the insertion lattice and the observables) (`drum.analytic_walls`)
    bool analytic_walls = true;
};

struct BoxSpec {              // [box]
    Vec3 lo = Vec3::Zero();                  ///< (`box.lo` = [x, y, z])
    Vec3 hi = Vec3::Constant(0.05);          ///< (`box.hi`)
    std::array<bool, 3> periodic{{false, false, false}};  ///< (`box.periodic` = [bool, bool, bool])
    /// Velocities of the plane walls of the non-periodic directions, in order xlo xhi ylo yhi zlo zhi
    /// (`box.wall_velocity.xlo` = [vx, vy, vz], ...). A wall moves in its own plane only.
    std::array<Vec3, 6> wall_velocity{{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero(),
                                       Vec3::Zero(), Vec3::Zero()}};
};

/// Liquid films, capillary bridges and liquid migration ([liquid]); off when enabled = false.
struct LiquidSpec {
    bool enabled = false;                 ///< (`liquid.enabled`)
    double surface_tension = 0.01859;     ///< sigma, N/m (`liquid.surface_tension`)
    double contact_angle_deg = 20.0;      ///< theta, degrees, in [0, 90) (`liquid.contact_angle`)
    double beta = 0.6;                    ///< V_max = beta R^3, R the pair's effective radius (`liquid.beta`)
    double v_max = 0.0;                   ///< absolute V_max, m^3; > 0 replaces beta (`liquid.v_max`)
    double v_min = 0.0;                   ///< no bridge when film_i + film_j <= v_min, m^3 (`liquid.v_min`)
    double distribution_coefficient = 0.5;///< C_D in [0, 1] (`liquid.distribution_coefficient`)
    double initial_film_fraction = 0.05;  ///< initial film as a fraction of particle volume (`liquid.initial_film_fraction`);
                                          ///< a CSV `film` column replaces it
    bool wall_bridges = false;            ///< bridges between particles and walls (`liquid.wall_bridges`)
    double wall_beta = 0.6;               ///< wall bridges: V_max = wall_beta r^3 (`liquid.wall_beta`)
    double wall_v_max = 0.0;              ///< absolute wall V_max, m^3; > 0 replaces wall_beta (`liquid.wall_v_max`)
    /// eta, Pa s: the viscous force of particle-particle bridges (physics/viscous_bridge.hpp);
    /// 0 = none (`liquid.viscosity`)
    double viscosity = 0.0;
    /// s_min, m: the lubrication cut-off of the viscous force, required (> 0) when viscosity > 0;
    /// 0 = not given (`liquid.viscous_min_separation`)
    double viscous_min_separation = 0.0;
};

struct TimeSpec {             // [time]
    double dt = 2.5e-6;                ///< s, at most k_max_dt_fraction of the Rayleigh time (`time.dt`)
    double end_time = 1.5;             ///< s (`time.end_time`, or --end-time)
    double output_interval = 0.01;     ///< s between series rows (`time.output_interval`)
};

struct NeighborSpec {         // [neighbor]
    double skin = 0.5e-3;              ///< m (`neighbor.skin`)
};

struct ParallelSpec {         // [parallel]
    double rebalance_threshold = 1.05; ///< re-cut when max/mean work per rank exceeds it (`parallel.rebalance_threshold`)
    std::int64_t audit_interval = 1000;///< steps between conservation audits (`parallel.audit_interval`)
    std::int64_t force_rebalance_step = -1;  ///< >= 0: re-partition once at this step (tests) (`parallel.force_rebalance_step`)
};

struct OutputSpec {           // [output]
    double progress_interval = 2.0;    ///< wall-clock seconds between progress lines (`output.progress_interval`)
    /// Simulated seconds between HDF5 snapshots (`output.snapshot_interval`); 0 = no snapshots;
    /// not given (< 0) = time.output_interval.
    double snapshot_interval = -1.0;
    /// Steps between checkpoints (`output.checkpoint_interval`); 0 = only at the end (and on
    /// SIGTERM / SIGINT / SIGUSR1).
    std::int64_t checkpoint_interval = 0;
};

/// What is measured from the bed ([observables]; see drivers/observer.hpp).
struct ObservablesSpec {
    /// Edge of the square bins of the cross-section maps and the angle of repose, m; 0 = one
    /// particle diameter (`observables.bin_size`).
    double bin_size = 0.0;
    /// phi_av of the granular temperature averages over particles within this many radii of the
    /// particle (`observables.temperature_radius`).
    double temperature_radius = 3.0;
    /// Fraction of the run, at its end, over which the angle of repose is averaged in
    /// summary.json (`observables.angle_window`; the paper: the last 6 of 10 s).
    double angle_window = 0.6;
    /// Simulated seconds at the end of the run averaged in maps.h5 (`observables.map_window`).
    double map_window = 0.3;
    /// Simulated seconds between map samples inside that window (`observables.map_interval`);
    /// 0 = time.output_interval.
    double map_interval = 0.0;
};

/// One particle species: a [[species]] table (io/species_tables.cpp). Keys it does not give take
/// the values of [particle] (density, radius, material), of [liquid] (contact_angle,
/// initial_film_fraction) and "single" for the radius law; species[k] is the k-th table, from 0,
/// and k is the `species` index of its particles in every output.
struct SpeciesSpec {
    std::string name;               ///< unique (`species[k].name`)
    double fraction = 1.0;          ///< share of a lattice insertion, by init.species_fraction_basis (`species[k].fraction`)
    bool bridges = true;            ///< takes part in liquid bridges and holds liquid (`species[k].bridges`)
    ParticleSpec particle;          ///< radius, density and material (`species[k].density`, `.radius`, `.youngs_modulus`, ...)
    InitSpec init;                  ///< only its radius-law keys are the species' (`species[k].radius_distribution`, ...)
    double contact_angle_deg = 20.0;      ///< theta, degrees (`species[k].contact_angle`)
    double initial_film_fraction = 0.05;  ///< (`species[k].initial_film_fraction`); 0 when bridges = false
};

/// Explicit parameters of one species pair (a [[pair]] table); a value < 0 is "not given" (the
/// mixing rule's value stays, drivers/species_model.hpp).
struct PairSpec {
    std::size_t a = 0, b = 0;               ///< species indices (`pair[k].species` = ["name_a", "name_b"])
    double restitution = -1.0;              ///< e (`pair[k].restitution`)
    double friction = -1.0;                 ///< mu_s (`pair[k].friction`)
    double rolling_friction = -1.0;         ///< mu_r (`pair[k].rolling_friction`)
    double effective_youngs_modulus = -1.0; ///< E*, Pa, Hertz-Mindlin (`pair[k].effective_youngs_modulus`)
    double effective_shear_modulus = -1.0;  ///< G*, Pa, Hertz-Mindlin (`pair[k].effective_shear_modulus`)
    double stiffness = -1.0;                ///< k_n, N/m, linear law (`pair[k].stiffness`)
    double contact_angle_deg = -1.0;        ///< theta of the pair's bridges, degrees (`pair[k].contact_angle`)
};

/// How a mesh wall moves ([[mesh]] `motion`).
enum class MeshMotionKind { Fixed, Rotate, Translate };

/// One mesh wall: a [[mesh]] table (io/mesh_tables.cpp). The surface is the STL file's
/// triangles x scale + offset; the material keys not given take the [wall] values; a motion
/// starts at start_time (at rest before, as the drum settles).
struct MeshSpec {
    std::string file;               ///< STL, ASCII or binary, relative to the case file (`mesh[k].file`)
    double scale = 1.0;             ///< file units to m (`mesh[k].scale`)
    Vec3 offset = Vec3::Zero();     ///< added after scaling, m (`mesh[k].offset`)
    double weld_tolerance = 1e-9;   ///< corners closer than this are one vertex, m (`mesh[k].weld_tolerance`)
    MaterialSpec material;          ///< as [wall] (`mesh[k].youngs_modulus`, `.friction`, ...)
    bool bridges = false;           ///< takes wall bridges (`mesh[k].bridges`, liquid.wall_beta / wall_v_max; a wet case only)
    MeshMotionKind motion = MeshMotionKind::Fixed;  ///< "fixed" | "rotate" | "translate" (`mesh[k].motion`)
    Vec3 axis = Vec3::UnitY();      ///< rotate: the axis direction, normalised (`mesh[k].axis`)
    Vec3 centre = Vec3::Zero();     ///< rotate: a point of the axis, m (`mesh[k].centre`)
    double rpm = 0.0;               ///< rotate: rev/min, right hand about axis (`mesh[k].rpm`)
    Vec3 velocity = Vec3::Zero();   ///< translate: m/s (`mesh[k].velocity`)
    double start_time = 0.0;        ///< at rest before this time, s (`mesh[k].start_time`)
};

/// Upper bound on dt / t_Rayleigh (Hertz-Mindlin) and on dt / t_c (linear law); larger is refused.
constexpr double k_max_dt_fraction = 0.2;

struct SimulationSpec {
    Scenario scenario = Scenario::Drum;       ///< "drum" | "box" (`scenario`)
    ContactModel contact_model = ContactModel::HertzMindlin;  ///< "hertz_mindlin" | "linear" (`contact.model`)
    Vec3 gravity = Vec3(0.0, 0.0, -9.81);     ///< m/s^2 (`gravity` = [gx, gy, gz])
    ParticleSpec particle;
    MaterialSpec wall;                        ///< [wall]; keys not given default to the particle's
    InitSpec init;
    LiquidSpec liquid;
    DrumSpec drum;
    BoxSpec box;
    TimeSpec time;
    NeighborSpec neighbor;
    ParallelSpec parallel;
    OutputSpec output;
    ObservablesSpec observables;
    /// [[species]] tables; empty: one species, the [particle] and [liquid] keys (as before species existed)
    std::vector<SpeciesSpec> species;
    std::vector<PairSpec> pairs;              ///< [[pair]] tables
    std::vector<MeshSpec> meshes;             ///< [[mesh]] tables, in file order
    /// species[k].fraction by number, or by volume (number share ∝ fraction / E_k[V]) (`init.species_fraction_basis`)
    FractionBasis species_fraction_basis = FractionBasis::Number;
    std::string case_text;                    ///< the case file as read (plus --set lines), for provenance
    std::string case_dir;                     ///< directory of the case file (csv paths are relative to it)
};

}  // namespace wetdem::io
