#pragma once
// Provenance: the version of wetdem and the git commit the running binary was built from, so that
// every result (summary.json, snapshots, checkpoints, `wetdem --version`) names the code that made
// it. The definition is generated at every build by cmake/build_info.cmake.
#include <string>

namespace wetdem {

struct BuildInfo {
    const char* version;     ///< project version, "major.minor.patch" (CMakeLists.txt)
    const char* git_commit;  ///< full hash of the commit built, or "unknown" outside a git tree
    bool tree_modified;      ///< tracked files differed from that commit when it was built
};

[[nodiscard]] const BuildInfo& build_info() noexcept;

/// One line: "wetdem 0.1.0 (commit 0123...abcd)" or "... (commit 0123...abcd, modified tree)".
[[nodiscard]] inline std::string build_description()
{
    const BuildInfo& b = build_info();
    return std::string("wetdem ") + b.version + " (commit " + b.git_commit + (b.tree_modified ? ", modified tree)" : ")");
}

/// The commit as recorded in outputs: the hash, with "+modified" appended for a modified tree.
[[nodiscard]] inline std::string build_commit_label()
{
    const BuildInfo& b = build_info();
    return std::string(b.git_commit) + (b.tree_modified ? "+modified" : "");
}

}  // namespace wetdem
