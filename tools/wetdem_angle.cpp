// wetdem_angle: the dynamic angle of repose of particle frames, measured with exactly the routine
// behind the angle_of_repose_deg column of wetdem's series.csv (physics::bin_solid_volume +
// physics::angle_of_repose_deg on physics::CrossSection::for_drum; bin edge from
// physics::angle_bin_size). Used to measure other codes' dumps (validation/peers/).
//
// Input: one or more files ("-" = standard input) in the wetdem frame format that
// validation/peers/frames.py writes; a file may hold several frames, one after the other:
//     # time = 0.125            (seconds, required; starts a frame)
//     id,x,y,z,radius           (header, required, exactly this)
//     1,0.0123,-0.004,-0.05,0.00125
//     ...
// Blank lines and other lines starting with '#' are ignored. The drum axis is y (wetdem's).
// Output (stdout): "time,angle_of_repose_deg" and one row per frame, printed "%.17g" as
// series.csv is ("nan" when no surface is found).
//   wetdem_angle --drum-radius 0.0605 --drum-width 0.022 [--bin 0] frames.csv ...
#include "core/particle_store.hpp"
#include "physics/angle_of_repose.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

struct Frame {
    double time = 0.0;
    wetdem::ParticleStore particles;
    double max_radius = 0.0;
};

double parse_double(const std::string& text, const std::string& where)
{
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || errno == ERANGE || end == text.c_str() || *end != '\0')
        throw std::runtime_error(where + ": not a number: '" + text + "'");
    return v;
}

std::string trim(const std::string& s)
{
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos) return {};
    return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

class FrameReader {
public:
    FrameReader(std::istream& in, std::string name) : in_(in), name_(std::move(name)) {}

    /// Reads the next frame; false at the end of the input.
    bool next(Frame& frame)
    {
        frame = Frame{};
        bool in_frame = false, have_header = false;
        if (pending_time_) {
            frame.time = *pending_time_;
            pending_time_.reset();
            in_frame = true;
        }
        std::string line;
        while (std::getline(in_, line)) {
            ++line_no_;
            const std::string t = trim(line);
            const std::string where = name_ + ":" + std::to_string(line_no_);
            if (t.empty()) continue;
            if (t[0] == '#') {
                const std::string body = trim(t.substr(1));
                if (body.rfind("time", 0) != 0) continue;  // a comment
                const auto eq = body.find('=');
                if (eq == std::string::npos) throw std::runtime_error(where + ": expected '# time = <seconds>'");
                const double time = parse_double(trim(body.substr(eq + 1)), where);
                if (in_frame) {  // the next frame starts: this one is complete
                    if (!have_header) throw std::runtime_error(where + ": frame without the header line");
                    pending_time_ = time;
                    return true;
                }
                frame.time = time;
                in_frame = true;
                continue;
            }
            if (!in_frame) throw std::runtime_error(where + ": data before the first '# time = ...' line");
            if (!have_header) {
                std::string h = t;
                h.erase(std::remove(h.begin(), h.end(), ' '), h.end());
                if (h != "id,x,y,z,radius") throw std::runtime_error(where + ": expected the header 'id,x,y,z,radius'");
                have_header = true;
                continue;
            }
            std::vector<std::string> cells;
            std::string::size_type start = 0;
            for (;;) {
                const auto comma = t.find(',', start);
                cells.push_back(trim(t.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
                if (comma == std::string::npos) break;
                start = comma + 1;
            }
            if (cells.size() != 5) throw std::runtime_error(where + ": expected 5 columns id,x,y,z,radius");
            const double id = parse_double(cells[0], where);
            const wetdem::Vec3 x(parse_double(cells[1], where), parse_double(cells[2], where), parse_double(cells[3], where));
            const double r = parse_double(cells[4], where);
            if (!(r > 0.0)) throw std::runtime_error(where + ": radius must be positive");
            frame.particles.add_owned(static_cast<wetdem::GlobalId>(id), x, wetdem::Vec3::Zero(), wetdem::Vec3::Zero(), r, 0.0, 0.0);
            frame.max_radius = std::max(frame.max_radius, r);
        }
        if (in_frame && !have_header) throw std::runtime_error(name_ + ": frame without the header line at the end");
        return in_frame;
    }

private:
    std::istream& in_;
    std::string name_;
    long line_no_ = 0;
    std::optional<double> pending_time_;
};

}  // namespace

int main(int argc, char** argv)
{
    CLI::App app{"wetdem_angle: angle of repose of particle frames with wetdem's own routine"};
    double radius = 0.0, width = 0.0, bin = 0.0;
    std::vector<std::string> files;
    app.add_option("--drum-radius", radius, "drum radius R, m")->required()->check(CLI::PositiveNumber);
    app.add_option("--drum-width", width, "drum axial width w, m")->required()->check(CLI::PositiveNumber);
    app.add_option("--bin", bin, "bin edge, m (0: one particle diameter, the largest radius of each frame x 2, "
                                 "as observables.bin_size = 0 does in wetdem)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("files", files, "frame files ('-' = standard input; none = standard input)");
    CLI11_PARSE(app, argc, argv);
    if (files.empty()) files.push_back("-");

    try {
        std::printf("time,angle_of_repose_deg\n");
        for (const std::string& name : files) {
            std::ifstream file;
            if (name != "-") {
                file.open(name);
                if (!file) throw std::runtime_error(name + ": cannot open");
            }
            FrameReader reader(name == "-" ? std::cin : file, name == "-" ? "<stdin>" : name);
            Frame frame;
            while (reader.next(frame)) {
                double angle = std::numeric_limits<double>::quiet_NaN();
                if (frame.particles.num_owned() > 0) {
                    const auto section = wetdem::physics::CrossSection::for_drum(
                        radius, width, wetdem::physics::angle_bin_size(bin, frame.max_radius));
                    angle = wetdem::physics::angle_of_repose_deg(wetdem::physics::bin_solid_volume(frame.particles, section),
                                                                 section);
                }
                std::printf("%.17g,%.17g\n", frame.time, angle);
            }
        }
        if (std::fflush(stdout) != 0) throw std::runtime_error("cannot write the output");
    } catch (const std::exception& e) {
        std::fprintf(stderr, "wetdem_angle: error: %s\n", e.what());
        return 1;
    }
    return 0;
}
