#pragma once
// The wetdem command line:
//   wetdem CASE.toml [--set key=value]... [--out DIR] [--end-time SECONDS] [--profile]
//   wetdem --restart CHECKPOINT.h5 [--set key=value]... [--out DIR] [--end-time SECONDS] [--profile]
//   wetdem --version
//   wetdem --print-keys markdown
#include <optional>
#include <string>
#include <vector>

namespace wetdem::io {

struct CommandLine {
    std::string case_path;                ///< the case file (positional; required unless --restart)
    std::string out_dir = "out";          ///< --out: output directory
    std::string restart;                  ///< --restart: checkpoint to resume from ("" = none)
    std::vector<std::string> overrides;   ///< --set key=value, in command-line order (see load_case)
    std::optional<double> end_time;       ///< --end-time: replaces time.end_time, s
    bool profile = false;                 ///< --profile: print a timing breakdown at the end
};

/// Parses argv. Returns the options, or std::nullopt when the program should stop now with
/// `exit_code` (0 after --help, non-zero after an error). Help and error text are printed on rank 0
/// only (help to stdout, errors to stderr). Never calls exit(), so the caller can MPI_Finalize.
std::optional<CommandLine> parse_command_line(int argc, char** argv, int rank, int& exit_code);

}  // namespace wetdem::io
