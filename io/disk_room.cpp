// Free space and file-size limit before a large write (see disk_room.hpp).
#include "io/disk_room.hpp"

#include <sys/resource.h>
#include <sys/statvfs.h>

#include <cstdio>
#include <filesystem>
#include <system_error>

namespace wetdem::io {

namespace {

std::string megabytes(std::uint64_t bytes)
{
    const double mb = static_cast<double>(bytes) / 1e6;
    char text[32];
    std::snprintf(text, sizeof text, mb < 10.0 ? "%.2f MB" : "%.0f MB", mb);
    return text;
}

}  // namespace

std::string why_no_room_for(const std::string& path, std::uint64_t bytes)
{
    namespace fs = std::filesystem;
    struct rlimit limit {};
    if (getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY &&
        static_cast<std::uint64_t>(limit.rlim_cur) < bytes)
        return "the file needs up to " + megabytes(bytes) + " but the file-size limit (ulimit -f) is " +
               megabytes(static_cast<std::uint64_t>(limit.rlim_cur));

    const fs::path file(path);
    const fs::path dir = file.has_parent_path() ? file.parent_path() : fs::path(".");
    struct statvfs disk {};
    if (statvfs(dir.c_str(), &disk) != 0) return {};  // unknown: let the write itself report
    std::uint64_t free_bytes = static_cast<std::uint64_t>(disk.f_bavail) * static_cast<std::uint64_t>(disk.f_frsize);
    std::error_code ec;
    const std::uintmax_t replaced = fs::file_size(file, ec);
    if (!ec) free_bytes += static_cast<std::uint64_t>(replaced);
    if (free_bytes < bytes)
        return "no room on the disk: the file needs up to " + megabytes(bytes) + ", " + megabytes(free_bytes) +
               " are free in '" + dir.string() + "'";
    return {};
}

}  // namespace wetdem::io
