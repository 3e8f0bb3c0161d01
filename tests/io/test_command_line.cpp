#include "io/command_line.hpp"

#include "tests/io/temp_dir.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using namespace wetdem;
using namespace wetdem::io;

namespace {

/// Parses `args` (after the program name) as rank `rank` would.
std::optional<CommandLine> parse(std::vector<std::string> args, int& exit_code, int rank = 1)
{
    args.insert(args.begin(), "wetdem");
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    return parse_command_line(static_cast<int>(args.size()), argv.data(), rank, exit_code);
}

}  // namespace

TEST_CASE("The command line reads every option", "[io]")
{
    const test::TempDir dir;
    const std::string restart = dir.write("state.csv", "id\n");
    int code = -1;
    const auto cl = parse({"--set", "drum.rpm=45", "case.toml", "--set=contact.model=linear", "--out", "results/run1",
                           "--end-time", "0.75", "--restart", restart, "--profile", "--set", "box.periodic=[true,false,false]"},
                          code);
    REQUIRE(cl.has_value());
    CHECK(code == 0);
    CHECK(cl->case_path == "case.toml");
    CHECK(cl->overrides == std::vector<std::string>{"drum.rpm=45", "contact.model=linear", "box.periodic=[true,false,false]"});
    CHECK(cl->out_dir == "results/run1");
    REQUIRE(cl->end_time.has_value());
    CHECK(*cl->end_time == 0.75);
    CHECK(cl->restart == restart);
    CHECK(cl->profile);
}

TEST_CASE("The command line has defaults for everything but the case file", "[io]")
{
    int code = -1;
    const auto cl = parse({"drum.toml"}, code);
    REQUIRE(cl.has_value());
    CHECK(code == 0);
    CHECK(cl->case_path == "drum.toml");
    CHECK(cl->out_dir == "out");
    CHECK(cl->restart.empty());
    CHECK(cl->overrides.empty());
    CHECK_FALSE(cl->end_time.has_value());
    CHECK_FALSE(cl->profile);
}

TEST_CASE("Help and command-line errors stop the run with an exit code", "[io]")
{
    int code = -1;
    CHECK_FALSE(parse({"--help"}, code).has_value());
    CHECK(code == 0);

    code = -1;
    CHECK_FALSE(parse({"--print-keys", "markdown"}, code).has_value());  // prints on rank 0 only (here rank 1)
    CHECK(code == 0);

    code = 0;
    CHECK_FALSE(parse({"--print-keys", "html"}, code).has_value());
    CHECK(code != 0);

    code = 0;
    CHECK_FALSE(parse({}, code).has_value());  // no case file
    CHECK(code != 0);

    code = 0;
    CHECK_FALSE(parse({"case.toml", "--set", "drum.rpm"}, code).has_value());  // no '='
    CHECK(code != 0);

    code = 0;
    CHECK_FALSE(parse({"case.toml", "--end-time", "-1"}, code).has_value());
    CHECK(code != 0);

    code = 0;
    CHECK_FALSE(parse({"case.toml", "--end-time", "nan"}, code).has_value());
    CHECK(code != 0);

    code = 0;
    CHECK_FALSE(parse({"case.toml", "--end-time", "soon"}, code).has_value());
    CHECK(code != 0);

    code = 0;
    CHECK_FALSE(parse({"case.toml", "--restart", "/no/such/checkpoint.h5"}, code).has_value());
    CHECK(code != 0);

    code = 0;
    CHECK_FALSE(parse({"case.toml", "--frobnicate"}, code).has_value());
    CHECK(code != 0);

    code = 0;
    CHECK_FALSE(parse({"a.toml", "b.toml"}, code).has_value());
    CHECK(code != 0);
}
