// The [init] radius-distribution keys (io/case_keys.cpp, io/case_file.cpp) and the radii a case
// refers to (io/size_distribution.hpp): each law reads its keys, refuses the others' and the
// missing ones in one line naming the key, the number list reads from the file and from --set,
// and the time-step check takes the smallest radius.
#include "io/case_file.hpp"
#include "io/case_keys.hpp"
#include "io/size_distribution.hpp"

#include "tests/io/case_text.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

using namespace wetdem;
using namespace wetdem::io;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using Catch::Matchers::WithinRel;
using test::case_error_of;
using test::k_minimal_case;
using test::load_case_text;
using test::number_text;

namespace {

const std::vector<std::string> k_normal = {"init.radius_distribution=normal", "init.radius_std=1e-4",
                                           "init.radius_min=1e-3", "init.radius_max=1.5e-3"};

std::vector<std::string> with(std::vector<std::string> base, const std::vector<std::string>& more)
{
    base.insert(base.end(), more.begin(), more.end());
    return base;
}

/// Rayleigh time written out here once more, as in test_case_file.cpp.
double rayleigh_time_of(double r)
{
    const double g = 63e6 / (2.0 * (1.0 + 0.21));
    return k_pi * r * std::sqrt(2500.0 / g) / (0.1631 * 0.21 + 0.8766);
}

}  // namespace

TEST_CASE("Each radius law reads its keys from the file", "[io]")
{
    const test::TempDir dir;
    const SimulationSpec lognormal = load_case_text(dir, k_minimal_case + R"(
[particle]
radius = 1.25e-3
[init]
radius_distribution = "lognormal"
radius_log_std = 0.1
radius_min = 1e-3
radius_max = 1.6e-3
)");
    CHECK(lognormal.init.radius_distribution == RadiusLaw::LogNormal);
    CHECK(lognormal.init.radius_log_std == 0.1);
    const RadiusDistribution d = radius_distribution(lognormal);
    CHECK(d.law() == RadiusDistribution::Law::lognormal);
    CHECK(d.min_radius() == 1e-3);
    CHECK(d.max_radius() == 1.6e-3);
    CHECK(reference_radius(lognormal) == d.mean_radius());
    CHECK(reference_radius(lognormal) > 1.25e-3);  // a log-normal's mean lies above its median

    const SimulationSpec discrete = load_case_text(dir, k_minimal_case + R"(
[init]
radius_distribution = "discrete"
radii = [1e-3, 2e-3]
radius_fractions = [1, 1]
fraction_basis = "volume"
)");
    CHECK(discrete.init.radii == std::vector<double>{1e-3, 2e-3});
    CHECK(discrete.init.radius_fractions == std::vector<double>{1.0, 1.0});  // integers read as numbers
    CHECK(discrete.init.fraction_basis == FractionBasis::Volume);
    const RadiusDistribution two = radius_distribution(discrete);
    CHECK_THAT(two.number_fractions()[0], WithinRel(8.0 / 9.0, 1e-15));  // equal volumes: 8 small beads per large one
    CHECK_THAT(reference_radius(discrete), WithinRel((8.0 * 1e-3 + 2e-3) / 9.0, 1e-15));

    // the default is one radius, particle.radius, and the CSV source keeps it
    const SimulationSpec defaults = load_case_text(dir, k_minimal_case);
    CHECK(defaults.init.radius_distribution == RadiusLaw::Single);
    CHECK(reference_radius(defaults) == defaults.particle.radius);
    CHECK(radius_distribution(defaults).max_radius() == defaults.particle.radius);
}

TEST_CASE("--set gives a number list as a TOML array", "[io]")
{
    const test::TempDir dir;
    const SimulationSpec s = load_case_text(dir, k_minimal_case,
                                            {"init.radius_distribution=discrete", "init.radii=[1e-3, 1.5e-3]",
                                             "init.radius_fractions=[0.25,0.75]"});
    CHECK(s.init.radii == std::vector<double>{1e-3, 1.5e-3});
    CHECK(s.init.radius_fractions == std::vector<double>{0.25, 0.75});
    CHECK(case_detail::find_entry("init.radii")->value_text(s) == "[0.001, 0.0015]");
    CHECK(case_detail::find_entry("init.radii")->kind == case_detail::Kind::NumberList);
}

TEST_CASE("Radius keys are refused in one line that names the key", "[io]")
{
    struct Refusal {
        std::vector<std::string> overrides;
        const char* expected;
    };
    const Refusal refusals[] = {
        // missing or impossible values of the chosen law
        {{"init.radius_distribution=normal", "init.radius_std=1e-4", "init.radius_max=1.5e-3"},
         "init.radius_distribution = \"normal\" needs 'init.radius_min'"},
        {{"init.radius_distribution=uniform", "init.radius_min=1e-3"}, "needs 'init.radius_max'"},
        {{"init.radius_distribution=lognormal", "init.radius_min=1e-3", "init.radius_max=2e-3"},
         "needs 'init.radius_log_std'"},
        {with(k_normal, {"init.radius_min=0"}), "'init.radius_min' must be > 0 (got 0)"},
        {with(k_normal, {"init.radius_std=-1e-4"}), "'init.radius_std' must be > 0"},
        {with(k_normal, {"init.radius_max=1e-3"}), "'init.radius_max' must be greater than 'init.radius_min'"},
        {with(k_normal, {"init.radius_min=4e-3", "init.radius_max=5e-3", "init.radius_std=1e-6"}),
         "holds no probability of the normal law"},
        {{"init.radius_distribution=discrete", "init.radii=[1e-3, 2e-3]"}, "needs 'init.radius_fractions'"},
        {{"init.radius_distribution=discrete", "init.radii=[1e-3, 2e-3]", "init.radius_fractions=[1]"},
         "'init.radius_fractions' must give one fraction per radius of 'init.radii' (got 1 fractions for 2 radii)"},
        {{"init.radius_distribution=discrete", "init.radii=[1e-3]", "init.radius_fractions=[0]"},
         "'init.radius_fractions' must add up to a finite number > 0"},
        {{"init.radius_distribution=discrete", "init.radii=[1e-3, -2e-3]", "init.radius_fractions=[1, 1]"},
         "'init.radii[1]' must be > 0"},
        {{"init.radius_distribution=discrete", "init.radii=[1e-3]", "init.radius_fractions=[-1]"},
         "'init.radius_fractions[0]' must be >= 0"},
        {{"init.radius_distribution=discrete", "init.radii=[]", "init.radius_fractions=[1]"},
         "'init.radii' must be a non-empty array of numbers"},
        {{"init.radius_distribution=discrete", "init.radii=1e-3", "init.radius_fractions=[1]"},
         "'init.radii' must be a non-empty array of numbers"},
        {{"init.radius_distribution=discrete", "init.radii=[1e-3, \"big\"]", "init.radius_fractions=[1, 1]"},
         "(element 1 is the string \"big\")"},
        {{"init.radius_distribution=gaussian"}, "'init.radius_distribution' must be one of \"single\", \"uniform\""},
        {{"init.radius_distribution=discrete", "init.radii=[1e-3]", "init.radius_fractions=[1]",
          "init.fraction_basis=mass"},
         "'init.fraction_basis' must be one of \"number\", \"volume\""},
        // keys of another law
        {{"init.radius_std=1e-4"}, "'init.radius_std' is given, but init.radius_distribution = \"single\" does not use it"},
        {{"init.fraction_basis=volume"}, "'init.fraction_basis' is given, but init.radius_distribution = \"single\""},
        {with(k_normal, {"init.radius_log_std=0.1"}), "'init.radius_log_std' is given, but init.radius_distribution = \"normal\""},
        {{"init.radius_distribution=uniform", "init.radius_min=1e-3", "init.radius_max=2e-3", "init.radii=[1e-3]"},
         "'init.radii' is given, but init.radius_distribution = \"uniform\" does not use it"},
        // a CSV file gives its own radii
        {with(k_normal, {"init.source=csv", "init.csv_file=beads.csv"}),
         "'init.radius_distribution' must be \"single\" with init.source = \"csv\""},
    };
    for (const Refusal& r : refusals) {
        const std::string message = case_error_of(k_minimal_case, r.overrides);
        INFO(message);
        CHECK_THAT(message, Contains(r.expected));
        CHECK_THAT(message, StartsWith("--set ") || StartsWith("case.toml") || Contains("case.toml"));
        CHECK(message.find('\n') == std::string::npos);
    }
    // the file's line is named for a key of the file
    const std::string from_file = case_error_of(k_minimal_case + "[init]\nradius_distribution = \"uniform\"\nradius_max = 2e-3\n");
    CHECK_THAT(from_file, Contains("case.toml:3") && Contains("needs 'init.radius_min'"));
}

TEST_CASE("The time-step check takes the smallest radius the distribution gives", "[io]")
{
    const test::TempDir dir;
    const double t_small = rayleigh_time_of(0.5e-3), t_reference = rayleigh_time_of(1.25e-3);
    // a step fine for 1.25 mm beads (0.15 t_R) but 0.375 of the Rayleigh time of 0.5 mm ones
    const std::string dt = "time.dt=" + number_text(0.15 * t_reference);
    CHECK_NOTHROW(load_case_text(dir, k_minimal_case, {dt}));
    const std::vector<std::string> uniform = {"init.radius_distribution=uniform", "init.radius_min=0.5e-3",
                                              "init.radius_max=1.25e-3", dt};
    const std::string message = case_error_of(k_minimal_case, uniform);
    CHECK_THAT(message, Contains("'time.dt'") && Contains("Rayleigh time") &&
                            Contains("of the smallest particles, of radius 5e-04 m"));
    CHECK_THAT(message, Contains(case_detail::format_short(t_small)));
    CHECK_NOTHROW(load_case_text(dir, k_minimal_case, with(uniform, {"time.dt=" + number_text(0.15 * t_small)})));

    // the linear law at a fixed stiffness: t_c ∝ sqrt(m*) ∝ r^(3/2)
    const double k_n = 1e4, m_small = 2500.0 * 4.0 / 3.0 * k_pi * std::pow(0.5e-3, 3);
    const double t_c_small = k_pi * std::sqrt(0.5 * m_small / k_n);
    const std::vector<std::string> linear = {"contact.model=linear", "particle.stiffness=1e4", "init.radius_distribution=uniform",
                                             "init.radius_min=0.5e-3", "init.radius_max=1.25e-3"};
    CHECK_THAT(case_error_of(k_minimal_case, with(linear, {"time.dt=" + number_text(0.25 * t_c_small)})),
               Contains("collision time " + case_detail::format_short(t_c_small) + " s") &&
                   Contains("for the smallest particles, of radius 5e-04 m"));
    CHECK_NOTHROW(load_case_text(dir, k_minimal_case, with(linear, {"time.dt=" + number_text(0.15 * t_c_small)})));
}
