#include "io/command_line.hpp"

#include "core/build_info.hpp"
#include "io/case_keys_markdown.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

namespace wetdem::io {

std::optional<CommandLine> parse_command_line(int argc, char** argv, int rank, int& exit_code)
{
    CommandLine cl;
    double end_time = 0.0;

    CLI::App app{"wetdem: discrete element simulation of wet granular matter", "wetdem"};
    // required unless --restart gives a checkpoint, which holds its case (checked after parsing)
    app.add_option("case", cl.case_path, "case file (TOML); left out with --restart")->type_name("CASE.toml");
    app.add_option("--set", cl.overrides,
                   "override a case key, e.g. --set drum.rpm=45 or --set contact.model=linear (repeatable)")
        ->type_name("KEY=VALUE")
        ->allow_extra_args(false)
        ->check(CLI::Validator(
            [](std::string& s) { return s.find('=') == std::string::npos ? "expected KEY=VALUE, got '" + s + "'" : std::string(); },
            "", "key_value"));
    app.add_option("--out", cl.out_dir, "output directory (created if missing)")->type_name("DIR")->capture_default_str();
    auto* end_opt = app.add_option("--end-time", end_time, "simulated end time, s (replaces time.end_time)")
                        ->type_name("SECONDS")
                        ->check(CLI::NonNegativeNumber);
    app.add_option("--restart", cl.restart, "resume from a checkpoint (checkpoint_*.h5), with the case it holds")
        ->type_name("FILE")
        ->check(CLI::ExistingFile);
    app.add_flag("--profile", cl.profile, "print a timing breakdown at the end");
    // like --version: prints (on rank 0) and ends the parse with CLI11's "success" exit
    app.add_option_function<std::string>(
           "--print-keys",
           [rank](const std::string&) {
               if (rank == 0) std::cout << case_keys_markdown() << std::flush;
               throw CLI::Success();
           },
           "print every case key (type, allowed values, default, unit, meaning) as a Markdown table, then exit")
        ->type_name("markdown")
        ->check(CLI::IsMember({"markdown"}));
    app.set_version_flag("--version", build_description(), "print the version and the git commit of this build, then exit");

    try {
        app.parse(argc, argv);
        if (end_opt->count() > 0 && !(std::isfinite(end_time) && end_time >= 0.0))  // NaN passes CLI11's check
            throw CLI::ValidationError("--end-time", "must be a finite number >= 0");
        if (cl.case_path.empty() && cl.restart.empty()) throw CLI::RequiredError("case (or --restart FILE)");
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) {  // --help, --version
            std::ostringstream sink;  // other ranks stay silent but return the same code
            exit_code = rank == 0 ? app.exit(e, std::cout, std::cerr) : app.exit(e, sink, sink);
            return std::nullopt;
        }
        // a mistake: one line in wetdem's form, like every other error (drivers/run.cpp)
        std::string message = e.what();
        std::replace(message.begin(), message.end(), '\n', ' ');
        if (rank == 0) std::cerr << "wetdem: error: " << message << " (wetdem --help lists the options)" << std::endl;
        exit_code = e.get_exit_code();
        return std::nullopt;
    }
    if (end_opt->count() > 0) cl.end_time = end_time;
    exit_code = 0;
    return cl;
}

}  // namespace wetdem::io
