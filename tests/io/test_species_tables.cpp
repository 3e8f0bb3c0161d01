// [[species]] and [[pair]] tables (issue #16 items 2 and 6): read into the spec with the flat
// keys' defaults and checks, refused with one line naming species[k].key or pair[k].key, and
// reachable with --set species.<k or name>.<key>=value and pair.<k>.<key>=value.
#include "io/case_file.hpp"

#include "tests/io/case_text.hpp"

#include <catch2/catch.hpp>

using namespace wetdem;
using namespace wetdem::io;
using Catch::Matchers::Contains;
using test::case_error_of;

namespace {

const std::string k_two_species = R"(
scenario = "drum"
[particle]
density = 2500.0
friction = 0.3
[liquid]
enabled = true
contact_angle = 25.0
[[species]]
name = "glass"
fraction = 0.75
radius = 1.25e-3
[[species]]
name = "wax"
fraction = 0.25
radius = 1.0e-3
density = 900.0
bridges = false
[[pair]]
species = ["wax", "glass"]
friction = 0.5
)";

std::string with(const std::string& extra) { return k_two_species + extra; }

}  // namespace

TEST_CASE("Species tables take the [particle] and [liquid] values they do not give", "[io]")
{
    const test::TempDir dir;
    const SimulationSpec s = test::load_case_text(dir, k_two_species);
    REQUIRE(s.species.size() == 2);
    CHECK(s.species[0].name == "glass");
    CHECK(s.species[0].particle.density == 2500.0);
    CHECK(s.species[0].particle.material.friction == 0.3);
    CHECK(s.species[0].contact_angle_deg == 25.0);
    CHECK(s.species[0].initial_film_fraction == 0.05);
    CHECK(s.species[0].init.radius_distribution == RadiusLaw::Single);
    CHECK(s.species[1].particle.density == 900.0);
    CHECK(s.species[1].particle.radius == 1.0e-3);
    CHECK(!s.species[1].bridges);
    CHECK(s.species[1].initial_film_fraction == 0.0);  // a species without bridges holds no liquid
    REQUIRE(s.pairs.size() == 1);
    CHECK(s.pairs[0].a == 0);
    CHECK(s.pairs[0].b == 1);
    CHECK(s.pairs[0].friction == 0.5);
    CHECK(s.pairs[0].restitution < 0.0);  // not given
}

TEST_CASE("--set reaches species keys by index or name, and pair keys by index", "[io]")
{
    const test::TempDir dir;
    const SimulationSpec s = test::load_case_text(
        dir, k_two_species,
        {"species.wax.density=950", "species.0.youngs_modulus=1e8", "species.glass.radius_distribution=uniform",
         "species.glass.radius_min=1e-3", "species.glass.radius_max=1.4e-3", "pair.0.friction=0.45",
         "species.wax.name=paraffin", "pair.0.species=[\"glass\", \"paraffin\"]", "init.species_fraction_basis=volume"});
    CHECK(s.species[1].particle.density == 950.0);
    CHECK(s.species[1].name == "paraffin");
    CHECK(s.species[0].particle.material.youngs_modulus == 1e8);
    CHECK(s.species[0].init.radius_distribution == RadiusLaw::Uniform);
    CHECK(s.species[0].init.radius_max == 1.4e-3);
    CHECK(s.pairs[0].friction == 0.45);
    CHECK(s.species_fraction_basis == FractionBasis::Volume);
}

TEST_CASE("Bad species and pair keys are refused with one line naming the key", "[io]")
{
    CHECK_THAT(case_error_of(k_two_species, {"species.1.densty=3"}), Contains("unknown key 'species[1].densty'"));
    CHECK_THAT(case_error_of(k_two_species, {"species.wax.density=-1"}), Contains("'species[1].density' must be > 0"));
    CHECK_THAT(case_error_of(k_two_species, {"species.glass.poisson_ratio=0.7"}), Contains("'species[0].poisson_ratio'"));
    CHECK_THAT(case_error_of(k_two_species, {"species.glass.bridges=3"}), Contains("'species[0].bridges' must be true or false"));
    CHECK_THAT(case_error_of(k_two_species, {"species.glass.fraction=0.5"}), Contains("must add up to 1 (got 0.75)"));
    CHECK_THAT(case_error_of(k_two_species, {"species.wax.initial_film_fraction=0.1"}),
               Contains("'species[1].initial_film_fraction' must be 0"));
    CHECK_THAT(case_error_of(k_two_species, {"species.wax.name=glass"}), Contains("'species[1].name' repeats \"glass\""));
    CHECK_THAT(case_error_of(k_two_species, {"species.wax.name=a.b"}), Contains("'species[1].name' must be a word"));
    CHECK_THAT(case_error_of(k_two_species, {"species.wax.radius_distribution=normal"}),
               Contains("species[1]."));  // the law's required keys, named in the species
    CHECK_THAT(case_error_of(k_two_species, {"species.wax.rolling_model=constant_torque"}),
               Contains("'species[1].rolling_model' must be that of species[0]"));
    CHECK_THAT(case_error_of(k_two_species, {"species.brass.density=1"}), Contains("no [[species]] table 'brass'"));
    CHECK_THAT(case_error_of(k_two_species, {"species.7.density=1"}), Contains("no [[species]] table '7'"));
    CHECK_THAT(case_error_of(k_two_species, {"species.density=1"}), Contains("expected species.<index or name>.<key>"));
    CHECK_THAT(case_error_of(k_two_species, {"pair.0.species=[\"glass\", \"brass\"]"}),
               Contains("'pair[0].species' names \"brass\""));
    CHECK_THAT(case_error_of(k_two_species, {"pair.0.stiffness=1e3"}), Contains("'pair[0].stiffness' is a linear-law parameter"));
    CHECK_THAT(case_error_of(k_two_species, {"pair.0.restitution=0"}), Contains("'pair[0].restitution' must be in (0, 1]"));
    CHECK_THAT(case_error_of(k_two_species, {"pair.0.colour=1"}), Contains("unknown key 'pair[0].colour'"));
    CHECK_THAT(case_error_of(with("[[pair]]\nspecies = [\"glass\", \"wax\"]\n")), Contains("'pair[1].species' repeats the pair"));
    CHECK_THAT(case_error_of(with("[init]\nradius_distribution = \"uniform\"\n")),
               Contains("'init.radius_distribution' is per species"));
    CHECK_THAT(case_error_of("scenario = \"drum\"\nspecies = 3\n"), Contains("'species' must be an array of tables"));
    CHECK_THAT(case_error_of("scenario = \"drum\"\n[[pair]]\nspecies = [\"a\", \"b\"]\n"),
               Contains("[[pair]] tables need [[species]] tables"));
    CHECK_THAT(case_error_of("scenario = \"drum\"\n[[species]]\nfraction = 1.0\n"), Contains("'species[0].name' is missing"));
    const std::string stiff = case_error_of(k_two_species, {"species.wax.youngs_modulus=1e12"});  // a far shorter Rayleigh time
    CHECK_THAT(stiff, Contains("'time.dt'"));
    CHECK_THAT(stiff, Contains("(species[1])"));
}
