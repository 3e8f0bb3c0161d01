#include "io/csv_particles.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <system_error>
#include <unordered_map>
#include <utility>

namespace wetdem::io {
namespace {

/// The columns every particle file must have, in the order of the record's fields.
enum Column { c_id, c_x, c_y, c_z, c_vx, c_vy, c_vz, c_wx, c_wy, c_wz, c_radius, c_film, c_liquid, c_species, k_num_columns };
const std::array<const char*, k_num_columns> k_column_names = {"id", "x",  "y",  "z",      "vx",   "vy",    "vz",
                                                              "wx", "wy", "wz", "radius", "film", "liquid", "species"};
constexpr int k_num_required = c_film;  // every column before `film` is required

std::string trim(const std::string& s)
{
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos) return "";
    const auto e = s.find_last_not_of(" \t\r");
    return s.substr(b, e - b + 1);
}

std::vector<std::string> split_fields(const std::string& line)
{
    std::vector<std::string> fields;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = line.find(',', start);
        fields.push_back(trim(line.substr(start, comma - start)));
        if (comma == std::string::npos) return fields;
        start = comma + 1;
    }
}

bool skipped(const std::string& line)
{
    const std::string t = trim(line);
    return t.empty() || t.front() == '#';
}

class CsvReader {
public:
    explicit CsvReader(std::string path) : path_(std::move(path)) {}

    [[noreturn]] void fail(std::size_t line, const std::string& message) const
    {
        throw CaseError(path_ + ":" + std::to_string(line) + ": " + message);
    }

    [[noreturn]] void fail_field(std::size_t line, std::size_t column, const std::string& name,
                                 const std::string& message) const
    {
        fail(line, "column " + std::to_string(column + 1) + " (" + name + "): " + message);
    }

    [[nodiscard]] double number(const std::string& text, std::size_t line, std::size_t column,
                                const std::string& name) const
    {
        const char* first = text.data();
        const char* last = text.data() + text.size();
        if (first != last && *first == '+') ++first;
        double x = 0.0;
        const auto [ptr, ec] = std::from_chars(first, last, x);
        if (text.empty() || ec == std::errc::invalid_argument || ptr != last)
            fail_field(line, column, name, "'" + text + "' is not a number");
        if (ec == std::errc::result_out_of_range) fail_field(line, column, name, "'" + text + "' is out of range");
        if (!std::isfinite(x)) fail_field(line, column, name, "'" + text + "' is not a finite number");
        return x;
    }

    [[nodiscard]] GlobalId id(const std::string& text, std::size_t line, std::size_t column) const
    {
        if (!text.empty() && text.front() == '-') {
            double dummy = 0.0;
            const auto parsed = std::from_chars(text.data(), text.data() + text.size(), dummy);
            if (parsed.ec == std::errc() && parsed.ptr == text.data() + text.size())
                fail_field(line, column, "id", "negative id " + text);
        }
        GlobalId g = 0;
        const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), g);
        if (text.empty() || ec != std::errc() || ptr != text.data() + text.size())
            fail_field(line, column, "id", "'" + text + "' is not a non-negative integer id");
        return g;
    }

    [[nodiscard]] const std::string& path() const noexcept { return path_; }

private:
    std::string path_;
};

}  // namespace

std::vector<ParticleRecord> read_particle_csv(const std::string& path)
{
    const CsvReader reader(path);
    std::ifstream in(path);
    if (!in) throw CaseError(path + ": cannot open particle file");

    std::string line;
    std::size_t line_no = 0;
    while (std::getline(in, line)) {
        ++line_no;
        if (!skipped(line)) break;
    }
    if (skipped(line)) throw CaseError(path + ": no header line (expected id,x,y,z,vx,vy,vz,wx,wy,wz,radius)");

    // header: where each known column is; other columns are ignored
    const std::vector<std::string> header = split_fields(line);
    constexpr std::size_t k_absent = static_cast<std::size_t>(-1);
    std::array<std::size_t, k_num_columns> where;
    where.fill(k_absent);
    for (std::size_t c = 0; c < header.size(); ++c)
        for (int k = 0; k < k_num_columns; ++k)
            if (header[c] == k_column_names[k]) {
                if (where[k] != k_absent)
                    reader.fail(line_no, "duplicate column '" + header[c] + "' (columns " + std::to_string(where[k] + 1) +
                                             " and " + std::to_string(c + 1) + ")");
                where[k] = c;
            }
    for (int k = 0; k < k_num_required; ++k)
        if (where[k] == k_absent)
            reader.fail(line_no, std::string("missing column '") + k_column_names[k] +
                                     "' (the header needs id,x,y,z,vx,vy,vz,wx,wy,wz,radius)");
    // the liquid column (film + bridge shares, final.csv) is the starting film; else the film column
    const int film_column = where[c_liquid] != k_absent ? c_liquid : c_film;
    const bool has_film = where[film_column] != k_absent;

    std::vector<ParticleRecord> records;
    std::unordered_map<GlobalId, std::size_t> line_of_id;
    while (std::getline(in, line)) {
        ++line_no;
        if (skipped(line)) continue;
        const std::vector<std::string> fields = split_fields(line);
        if (fields.size() != header.size())
            reader.fail(line_no, "expected " + std::to_string(header.size()) + " fields as in the header, found " +
                                     std::to_string(fields.size()));

        const auto value = [&](int k) { return reader.number(fields[where[k]], line_no, where[k], k_column_names[k]); };
        ParticleRecord r;
        r.id = reader.id(fields[where[c_id]], line_no, where[c_id]);
        r.x = Vec3(value(c_x), value(c_y), value(c_z));
        r.v = Vec3(value(c_vx), value(c_vy), value(c_vz));
        r.omega = Vec3(value(c_wx), value(c_wy), value(c_wz));
        r.radius = value(c_radius);
        if (!(r.radius > 0.0))
            reader.fail_field(line_no, where[c_radius], "radius", "radius must be > 0 (got " + fields[where[c_radius]] + ")");
        r.has_film = has_film;
        if (has_film) {
            const std::string name = k_column_names[film_column];
            r.film = value(film_column);
            if (r.film < 0.0)
                reader.fail_field(line_no, where[film_column], name,
                                  name + " must be >= 0 (got " + fields[where[film_column]] + ")");
        }
        if (where[c_species] != k_absent) {
            const double species = value(c_species);
            if (!(species >= 0.0 && species < 256.0 && species == std::floor(species)))
                reader.fail_field(line_no, where[c_species], "species",
                                  "species must be a species index 0, 1, ... (got " + fields[where[c_species]] + ")");
            r.species = static_cast<std::uint8_t>(species);
        }
        const auto [it, inserted] = line_of_id.emplace(r.id, line_no);
        if (!inserted)
            reader.fail_field(line_no, where[c_id], "id",
                              "duplicate id " + std::to_string(r.id) + " (first on line " + std::to_string(it->second) + ")");
        records.push_back(r);
    }
    if (in.bad()) throw CaseError(path + ": read error");
    if (records.empty()) throw CaseError(path + ": no particles (the file has a header and no rows)");
    return records;
}

}  // namespace wetdem::io
