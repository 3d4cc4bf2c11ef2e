#include "paraload/io/output/plots.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace paraload {
namespace {

namespace fs = std::filesystem;

std::string shortest(double v) {
    if (!std::isfinite(v)) return "NaN";
    char buffer[32];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
    return std::string(buffer, ec == std::errc{} ? end : buffer);
}

std::string fixed(const char* fmt, double v) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, fmt, v);
    return buffer;
}

void write_file(const fs::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw std::runtime_error("cannot write " + path.string());
}

std::string trimmed(const std::string& s) {
    const std::size_t last = s.find_last_not_of(" \t\r\n");
    if (last == std::string::npos) return "";
    const std::size_t first = s.find_first_not_of(" \t\r\n");
    return s.substr(first, last - first + 1);
}

// The 1-based column of `name` among a data file's `columns`, or 0.
int column_of(const std::vector<std::string>& columns, const std::string& name) {
    for (std::size_t i = 0; i < columns.size(); ++i)
        if (columns[i] == name) return static_cast<int>(i) + 1;
    return 0;
}

std::string label_of(const char* name) {
    for (const PlotColumn& c : plot_columns())
        if (std::string(c.name) == name) return c.label;
    return name;
}

int height_of(const PlotFigure& f, const PlotOptions& o) {
    // The pixels the integer arithmetic before gave (1200 * 2/3 is 800).
    return std::max(f.min_height, static_cast<int>(o.png_height * f.height_share + 1e-9));
}

// The gnuplot script of one figure: every panel is placed by hand (screen
// margins) so the panels line up and share one time axis, labelled once.
std::string script(const PlotFigure& f, const PlotData& d, const std::string& dat,
                   const std::vector<std::string>& dat_columns, double t0, double t1,
                   const PlotOptions& o) {
    const std::string stem = "run" + std::to_string(d.run_number) + "_" + f.name;
    const int height = height_of(f, o);
    const std::string title = (d.title.empty() ? std::string() : d.title + "\n") + "run " +
                              std::to_string(d.run_number) + ": " + f.subtitle;
    std::string s;
    s += "# paraload: " + f.subtitle + ", run " + std::to_string(d.run_number) + ".\n";
    s += "# Data: " + dat + " (columns:";
    int i = 1;
    for (const std::string& c : dat_columns) s += " " + std::to_string(i++) + " " + c;
    s += "; units in its header).\n";
    s += "# Writes " + stem + ".svg and " + stem +
         ".png. To restyle, edit this file and rerun it from its directory:\n";
    s += "#   gnuplot " + stem + ".gp\n";
    s += "set encoding utf8\n";
    s += "datafile = " + gnuplot_string(dat) + "\n";
    s += "page_title = " + gnuplot_string(title) + "\n";
    s += "t_min = " + shortest(t0) + "\nt_max = " + shortest(t1) + "\n";
    double peak = 0, peak_t = 0;
    if (f.mark_peak) {
        if (d.peak_tension && d.peak_tension_time) {
            peak = *d.peak_tension;
            peak_t = *d.peak_tension_time;
        } else {
            bool any = false;
            for (std::size_t k = 0; k < d.TENS.size() && k < d.T.size(); ++k) {
                if (std::isfinite(d.TENS[k]) && (!any || d.TENS[k] > peak)) {
                    peak = d.TENS[k];
                    peak_t = d.T[k];
                    any = true;
                }
            }
        }
        s += "peak_N = " + shortest(peak) + "\npeak_t = " + shortest(peak_t) + "\n";
        s += "peak_text = " +
             gnuplot_string(fixed("peak %.0f N", peak) + fixed(" at T = %.3f s", peak_t) +
                            (d.peak_tension ? " (over every step)" : "")) +
             "\n";
        s += "$peak << EOD\n" + shortest(peak_t) + " " + shortest(peak) + "\nEOD\n";
    }
    const int n = static_cast<int>(f.panels.size());
    // Screen fractions: the title above `top`, the time axis's labels below
    // `bottom`, a small gap between panels.
    const double top = n > 1 ? 0.925 : 0.85, bottom = n > 1 ? 0.075 : 0.13, gap = 0.022;
    const double h = (top - bottom) / n;
    s += "do for [format in \"svg png\"] {\n";
    s += "  if (format eq \"svg\") {\n";
    s += "    set terminal svg size " + std::to_string(o.png_width) + "," + std::to_string(height) +
         " dynamic noenhanced font \"Helvetica,14\" background rgb \"white\"\n";
    s += "    set output " + gnuplot_string(stem + ".svg") + "\n";
    s += "  } else {\n";
    s += "    set terminal pngcairo size " + std::to_string(o.png_width) + "," +
         std::to_string(height) + " noenhanced font \"Helvetica,12\" background rgb \"white\"\n";
    s += "    set output " + gnuplot_string(stem + ".png") + "\n";
    s += "  }\n";
    s += "  reset\n";
    s += "  set multiplot title page_title font \",15\"\n";
    s += "  set grid\n  set key off\n  set xrange [t_min:t_max]\n";
    s += "  set format y \"%.10g\"\n  set ytics nomirror\n";
    s += "  set lmargin at screen 0.14\n  set rmargin at screen 0.96\n";
    s += "  # Each panel's y label is a screen label at one x, so the labels line up\n";
    s += "  # whatever the width of the tic labels.\n";
    s += "  unset ylabel\n";
    for (int p = 0; p < n; ++p) {
        const PlotPanel& panel = f.panels[static_cast<std::size_t>(p)];
        const int column = column_of(dat_columns, panel.column);
        const double ptop = top - p * h, pbottom = top - (p + 1) * h + (p < n - 1 ? gap : 0.0);
        const bool tension = panel.column == "TENS";
        s += "  # panel " + std::to_string(p + 1) + ": " + panel.label + "\n";
        s += "  set tmargin at screen " + fixed("%.4f", ptop) + "\n";
        s += "  set bmargin at screen " + fixed("%.4f", pbottom) + "\n";
        s += "  set label 10 " + gnuplot_string(panel.label) + " at screen 0.035, screen " +
             fixed("%.4f", 0.5 * (ptop + pbottom)) + " center rotate by 90\n";
        // A tension is never negative: start its axis at zero.
        s += tension ? "  set yrange [0:*]\n" : "  set yrange [*:*]\n";
        if (p == n - 1) {
            s += "  set format x \"%g\"\n  set xlabel \"Time [s]\"\n";
        } else {
            s += "  set format x \"\"\n  unset xlabel\n";
        }
        if (f.mark_peak) {
            // Room above the peak for its label.
            s += "  set offsets 0, 0, graph 0.12, 0\n";
            const bool right_half = peak_t > 0.5 * (t0 + t1);
            s += "  set label 1 peak_text at peak_t, peak_N " +
                 std::string(right_half ? "right offset character -1.5, 0.8"
                                        : "left offset character 1.5, 0.8") +
                 " front textcolor rgb \"#c00000\"\n";
            s += "  plot datafile using 1:" + std::to_string(column) +
                 " with lines linewidth 2 linecolor rgb \"#1f4e9c\", \\\n"
                 "       $peak using 1:2 with points pointtype 7 pointsize 1.6 linecolor rgb "
                 "\"#c00000\"\n";
        } else {
            s += "  plot datafile using 1:" + std::to_string(column) +
                 " with lines linewidth 2 linecolor rgb \"#1f4e9c\"\n";
        }
    }
    s += "  unset multiplot\n  set output\n}\n";
    return s;
}

}  // namespace

void run_gnuplot(const std::string& gnuplot, const fs::path& dir, const std::string& script_name) {
    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0)
        throw PlotError("cannot run gnuplot (" + gnuplot + "): " + std::strerror(errno));
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, fds[1], 1);
    posix_spawn_file_actions_adddup2(&actions, fds[1], 2);
    std::string program = gnuplot, argument = script_name;
    char* argv[] = {program.data(), argument.data(), nullptr};
    pid_t pid = 0;
    const int error = posix_spawnp(&pid, program.c_str(), &actions, nullptr, argv, environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[1]);
    if (error != 0) {
        ::close(fds[0]);
        if (error == ENOENT)
            throw PlotError("gnuplot not found: cannot run '" + gnuplot +
                            "' (install gnuplot, e.g. the Debian package gnuplot-nox)");
        throw PlotError("cannot run gnuplot (" + gnuplot + "): " + std::strerror(error));
    }
    std::string output;
    char buffer[512];
    for (;;) {
        const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
        if (n > 0) {
            output.append(buffer, static_cast<std::size_t>(n));
        } else if (n == 0 || errno != EINTR) {
            break;
        }
    }
    ::close(fds[0]);
    int status = 0;
    while (::waitpid(pid, &status, 0) == -1)
        if (errno != EINTR)
            throw PlotError("cannot run gnuplot (" + gnuplot + "): " + std::strerror(errno));
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    if (code != 0)
        throw PlotError("gnuplot failed (exit status " + std::to_string(code) + ") on " +
                        (dir / script_name).string() + (output.empty() ? "" : ":\n" + output));
}

// Text from an input (a HEADER card, a case file's header, a CSV's file
// name) made safe to draw: valid UTF-8 (a byte that is not becomes U+FFFD)
// with no control character but the newline (each other becomes a space), so
// that neither gnuplot nor the SVG it writes can read it as anything but text.
// Hand-written: a few lines, which no library the core links offers.
std::string printable_text(const std::string& s) {
    std::string out;
    const auto byte = [&](std::size_t i) {
        return i < s.size() ? static_cast<unsigned char>(s[i]) : 0u;
    };
    const auto continuation = [&](std::size_t i) { return (byte(i) & 0xC0u) == 0x80u; };
    for (std::size_t i = 0; i < s.size();) {
        const unsigned c = byte(i);
        if (c < 0x80) {
            out += (c < 0x20 && c != '\n') || c == 0x7F ? ' ' : static_cast<char>(c);
            ++i;
            continue;
        }
        // The length of a well-formed sequence starting with c (RFC 3629:
        // no overlong forms, no surrogates, nothing above U+10FFFF), or 0.
        std::size_t n = 0;
        if (c >= 0xC2 && c <= 0xDF && continuation(i + 1)) {
            n = 2;
        } else if (c >= 0xE0 && c <= 0xEF && continuation(i + 1) && continuation(i + 2)) {
            const unsigned c1 = byte(i + 1);
            if ((c != 0xE0 || c1 >= 0xA0) && (c != 0xED || c1 < 0xA0)) n = 3;
        } else if (c >= 0xF0 && c <= 0xF4 && continuation(i + 1) && continuation(i + 2) &&
                   continuation(i + 3)) {
            const unsigned c1 = byte(i + 1);
            if ((c != 0xF0 || c1 >= 0x90) && (c != 0xF4 || c1 < 0x90)) n = 4;
        }
        if (n == 0) {
            out += "\xEF\xBF\xBD";  // U+FFFD
            ++i;
        } else if (n == 2 && c == 0xC2 && byte(i + 1) < 0xA0) {
            out += ' ';  // a C1 control character
            i += n;
        } else {
            out.append(s, i, n);
            i += n;
        }
    }
    return out;
}

// Text as a gnuplot string expression that gnuplot reads as text and nothing
// else. A single-quoted string is the only kind gnuplot substitutes nothing
// in: no `command` (backquotes run a shell command anywhere else on a line,
// double-quoted strings included), no @macro, no backslash escape; a ' is
// written ''. A newline would end the command, so each line is its own
// single-quoted string, joined by the double-quoted "\n". The terminals are
// noenhanced, so { } ^ _ @ & are drawn as they are.
std::string gnuplot_string(const std::string& text) {
    const std::string s = printable_text(text);
    std::string out = "'";
    for (char c : s) {
        if (c == '\'')
            out += "''";
        else if (c == '\n')
            out += "' . \"\\n\" . '";
        else
            out += c;
    }
    return out + "'";
}

const std::vector<PlotColumn>& plot_columns() {
    static const std::vector<PlotColumn> columns{
        {"T", "Time [s]", &PlotData::T},
        {"Z", "Altitude [m]", &PlotData::Z},
        {"DYPR", "Dynamic pressure [N/m²]", &PlotData::DYPR},
        {"V", "Velocity [m/s]", &PlotData::V},
        {"TENS", "Riser tension [N]", &PlotData::TENS},
        {"THEDEG", "Pitch attitude [deg]", &PlotData::THEDEG},
        {"THEDDE", "Pitch velocity [deg/s]", &PlotData::THEDDE},
        {"GAMDEG", "Flight-path angle [deg]", &PlotData::GAMDEG},
        {"ALPDEG", "Angle of attack [deg]", &PlotData::ALPDEG},
    };
    return columns;
}

std::vector<PlotFigure> plot_figures(bool with_opening) {
    std::vector<PlotFigure> figures{
        {"figure10",
         "altitude, dynamic pressure, velocity and riser tension (Figure 10)",
         {{"Z", label_of("Z")},
          {"DYPR", label_of("DYPR")},
          {"V", label_of("V")},
          {"TENS", label_of("TENS")}},
         false,
         1.0,
         0},
        {"figure10a",
         "pitch attitude, pitch velocity, flight-path angle and angle of attack (Figure 10a)",
         {{"THEDEG", label_of("THEDEG")},
          {"THEDDE", label_of("THEDDE")},
          {"GAMDEG", label_of("GAMDEG")},
          {"ALPDEG", label_of("ALPDEG")}},
         false,
         1.0,
         0},
        {"tension", "riser tension", {{"TENS", label_of("TENS")}}, true, 0.5, 300},
    };
    if (with_opening)
        figures.push_back({"opening",
                           "drag area and riser tension",
                           {{"CAAP", "Drag area [m²]"}, {"TENS", label_of("TENS")}},
                           false,
                           2.0 / 3.0,
                           500});
    return figures;
}

PlotData plot_data(const RunResult& result, const Case& c) {
    PlotData d;
    d.title = trimmed(c.titles.header);
    d.run_number = result.run_number;
    for (const PrintRecord& b : result.blocks) {
        d.T.push_back(b.time);
        d.Z.push_back(b.altitude);
        d.DYPR.push_back(b.dynamic_pressure);
        d.V.push_back(b.speed);
        d.TENS.push_back(b.riser_tension);
        d.THEDEG.push_back(b.pitch_deg);
        d.THEDDE.push_back(b.pitch_rate_deg);
        d.GAMDEG.push_back(b.flight_path_deg);
        d.ALPDEG.push_back(b.angle_of_attack_deg);
        if (c.decelerator.opening) d.CAAP.push_back(b.decel_drag_area);
    }
    d.peak_tension = result.peak_tension;
    d.peak_tension_time = result.peak_tension_time;
    return d;
}

std::vector<std::string> write_plots(const std::string& dir, const PlotData& d,
                                     const PlotOptions& o) {
    const std::size_t rows = d.T.size();
    if (rows == 0)
        throw std::runtime_error("run " + std::to_string(d.run_number) +
                                 ": no printed blocks to plot");
    for (const PlotColumn& c : plot_columns())
        if ((d.*c.values).size() != rows)
            throw std::runtime_error("run " + std::to_string(d.run_number) + ": column " + c.name +
                                     " has " + std::to_string((d.*c.values).size()) +
                                     " values, T has " + std::to_string(rows));
    const fs::path root(dir.empty() ? "." : dir);
    std::error_code ec;
    fs::create_directories(root, ec);
    if (!fs::is_directory(root)) throw std::runtime_error("cannot create directory " + dir);

    const std::string run = "run" + std::to_string(d.run_number);
    std::vector<std::string> written;

    // The data: the CSV's columns and values (shortest round-trip text).
    std::string dat = "# paraload plot data, run " + std::to_string(d.run_number);
    if (!d.title.empty()) {
        // One comment line: the title's line breaks become " / ".
        std::string title = printable_text(d.title);
        for (std::size_t at; (at = title.find('\n')) != std::string::npos;)
            title.replace(at, 1, " / ");
        dat += ": " + title;
    }
    dat += "\n# one row per printed block; columns (CSV names, units):\n#";
    for (const PlotColumn& c : plot_columns()) dat += std::string(" ") + c.name;
    dat += "\n#";
    for (const PlotColumn& c : plot_columns()) {
        const std::string label = c.label;
        dat += " " + label.substr(label.find('['));
    }
    dat += "\n";
    for (std::size_t r = 0; r < rows; ++r) {
        bool first = true;
        for (const PlotColumn& c : plot_columns()) {
            if (!first) dat += ' ';
            first = false;
            dat += shortest((d.*c.values)[r]);
        }
        dat += '\n';
    }
    const std::string dat_name = run + ".dat";
    write_file(root / dat_name, dat);
    written.push_back((root / dat_name).string());

    double t0 = INFINITY, t1 = -INFINITY;
    for (double t : d.T) {
        if (!std::isfinite(t)) continue;
        t0 = std::min(t0, t);
        t1 = std::max(t1, t);
    }
    if (!(t0 <= t1)) t0 = 0, t1 = 1;
    if (t0 == t1) t0 -= 0.5, t1 += 0.5;

    const bool opening = !d.CAAP.empty() && d.CAAP.size() == rows;
    std::vector<std::string> dat_columns;
    for (const PlotColumn& c : plot_columns()) dat_columns.emplace_back(c.name);
    const std::vector<std::string> opening_columns{"T", "CAAP", "TENS"};
    const std::string opening_name = run + "_opening.dat";
    if (opening) {
        std::string text = "# paraload plot data, run " + std::to_string(d.run_number) +
                           ": drag area and tension\n# T CAAP TENS\n# [s] [m2] [N]\n";
        for (std::size_t r = 0; r < rows; ++r)
            text += shortest(d.T[r]) + ' ' + shortest(d.CAAP[r]) + ' ' + shortest(d.TENS[r]) + '\n';
        write_file(root / opening_name, text);
        written.push_back((root / opening_name).string());
    }
    for (const PlotFigure& f : plot_figures(opening)) {
        const bool own_data = f.name == "opening";
        const std::string& data = own_data ? opening_name : dat_name;
        const std::string stem = run + "_" + f.name;
        const std::string gp = stem + ".gp";
        write_file(root / gp,
                   script(f, d, data, own_data ? opening_columns : dat_columns, t0, t1, o));
        written.push_back((root / gp).string());
        // So that an image left by an earlier run cannot pass for this one's.
        for (const char* ext : {".svg", ".png"}) fs::remove(root / (stem + ext), ec);
        run_gnuplot(o.gnuplot, root, gp);
        for (const char* ext : {".svg", ".png"}) {
            const fs::path image = root / (stem + ext);
            if (!fs::exists(image) || fs::file_size(image) == 0)
                throw PlotError("gnuplot ran " + (root / gp).string() + " but did not write " +
                                image.string());
            written.push_back(image.string());
        }
    }
    return written;
}

}  // namespace paraload
