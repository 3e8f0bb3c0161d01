#include "io/output_dir.hpp"

#include <filesystem>
#include <fstream>
#include <random>
#include <system_error>

#include <unistd.h>

namespace wetdem::io {

void prepare_output_dir(const std::string& dir)
{
    namespace fs = std::filesystem;
    if (dir.empty()) throw CaseError("output directory: the name is empty");
    std::error_code ec;
    if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
        throw CaseError("output directory '" + dir + "': exists but is not a directory");
    fs::create_directories(dir, ec);
    if (ec && !fs::is_directory(dir)) throw CaseError("output directory '" + dir + "': cannot create it: " + ec.message());
    if (!fs::is_directory(dir, ec)) throw CaseError("output directory '" + dir + "': exists but is not a directory");

    // a probe name of our own, so that ranks (even on other hosts) never share one
    std::random_device entropy;
    const fs::path probe = fs::path(dir) / (".wetdem-probe-" + std::to_string(::getpid()) + "-" + std::to_string(entropy()));
    {
        std::ofstream out(probe);
        out << "probe\n";
        out.flush();
        if (!out) {
            fs::remove(probe, ec);
            throw CaseError("output directory '" + dir + "': not writable");
        }
    }
    fs::remove(probe, ec);
}

}  // namespace wetdem::io
