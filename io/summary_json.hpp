#pragma once
// summary.json: the final figures of a run as one flat JSON object, keys in the order given.
#include "io/errors.hpp"

#include <mpi.h>

#include <cstdint>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

namespace wetdem::io {

/// One JSON scalar: a number (double), an integer, a string or a boolean. The constructors are
/// chosen so that `{"steps", 1000}` stores an integer and `{"case", "drum.toml"}` a string.
class JsonScalar {
public:
    using Value = std::variant<double, std::int64_t, std::uint64_t, std::string, bool>;

    JsonScalar(double x) : value_(x) {}
    JsonScalar(float x) : value_(static_cast<double>(x)) {}
    template <class I, std::enable_if_t<std::is_integral_v<I> && !std::is_same_v<I, bool>, int> = 0>
    JsonScalar(I n)
        : value_(std::is_signed_v<I> ? Value(static_cast<std::int64_t>(n)) : Value(static_cast<std::uint64_t>(n)))
    {
    }
    JsonScalar(bool b) : value_(b) {}
    JsonScalar(std::string s) : value_(std::move(s)) {}
    JsonScalar(const char* s) : value_(std::string(s)) {}

    [[nodiscard]] const Value& value() const noexcept { return value_; }

private:
    Value value_;
};

struct SummaryEntry {
    std::string key;
    JsonScalar value;
};

/// The JSON text: an object with one member per entry, in order, one member per line. Strings are
/// escaped; doubles use the shortest text that reads back exactly; nan and inf become null.
/// \throws std::invalid_argument if a key appears twice.
std::string format_summary_json(const std::vector<SummaryEntry>& entries);

/// Rank 0 writes format_summary_json(entries) to `path` (via `path`.tmp and a rename).
/// \pre collective over comm; only rank 0's entries are used.
/// \post on return (on every rank) the complete file exists under `path`.
/// \throws OutputError on every rank when rank 0 cannot write the file (or its entries repeat a key).
void write_summary_json(MPI_Comm comm, const std::string& path, const std::vector<SummaryEntry>& entries);

}  // namespace wetdem::io
