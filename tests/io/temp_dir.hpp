#pragma once
// A temporary directory for io tests, removed with everything in it when the object goes away.
#include <mpi.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace wetdem::test {

class TempDir {
public:
    /// A fresh directory of this process only.
    TempDir() : path_(make_unique_dir()), owner_(true) {}

    /// One directory for all ranks of comm: rank 0 creates it, the others learn its name.
    /// Destroying it is collective (a barrier, then rank 0 removes it).
    static TempDir shared(MPI_Comm comm)
    {
        int rank = 0;
        MPI_Comm_rank(comm, &rank);
        std::string path = rank == 0 ? make_unique_dir() : std::string();
        int length = static_cast<int>(path.size());
        MPI_Bcast(&length, 1, MPI_INT, 0, comm);
        path.resize(static_cast<std::size_t>(length));
        MPI_Bcast(path.data(), length, MPI_CHAR, 0, comm);
        return TempDir(path, rank == 0, comm);
    }

    TempDir(TempDir&& other) noexcept : path_(std::move(other.path_)), owner_(other.owner_), comm_(other.comm_)
    {
        other.owner_ = false;
        other.comm_ = MPI_COMM_NULL;
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    TempDir& operator=(TempDir&&) = delete;

    ~TempDir()
    {
        if (comm_ != MPI_COMM_NULL) MPI_Barrier(comm_);
        if (owner_) {
            std::error_code ec;
            std::filesystem::remove_all(path_, ec);
        }
    }

    [[nodiscard]] const std::string& path() const noexcept { return path_; }
    [[nodiscard]] std::string file(const std::string& name) const { return path_ + "/" + name; }

    /// Writes `text` to the file `name` in the directory and returns its path.
    std::string write(const std::string& name, const std::string& text) const
    {
        const std::string p = file(name);
        std::ofstream out(p, std::ios::binary);
        out << text;
        if (!out) throw std::runtime_error("TempDir: cannot write " + p);
        return p;
    }

private:
    TempDir(std::string path, bool owner, MPI_Comm comm) : path_(std::move(path)), owner_(owner), comm_(comm) {}

    static std::string make_unique_dir()
    {
        std::string pattern = (std::filesystem::temp_directory_path() / "wetdem-io-test-XXXXXX").string();
        std::vector<char> buf(pattern.begin(), pattern.end());
        buf.push_back('\0');
        if (::mkdtemp(buf.data()) == nullptr) throw std::runtime_error("TempDir: mkdtemp failed for " + pattern);
        return std::string(buf.data());
    }

    std::string path_;
    bool owner_ = false;
    MPI_Comm comm_ = MPI_COMM_NULL;
};

/// The whole content of a text file ("" if it cannot be read).
inline std::string read_text_file(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace wetdem::test
