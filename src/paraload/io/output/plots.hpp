// Plots of a run's printed blocks with gnuplot: the users manual's Figure 10
// (altitude, dynamic pressure, velocity and riser tension against time),
// Figure 10a (pitch attitude, pitch velocity, flight-path angle and angle of
// attack against time), and the riser tension with its peak marked.
//
// Each figure is a stack of panels sharing the time axis, one curve per
// panel, each with its own labelled axis and unit; the title is the run's
// HEADER card and run number. For run N in DIR, write_plots() writes
//   DIR/runN.dat               the data: T Z DYPR V TENS THEDEG THEDDE GAMDEG ALPDEG
//                              (the CSV's columns and values, full precision)
//   DIR/runN_figure10.gp       gnuplot scripts, one per figure; each writes its
//   DIR/runN_figure10a.gp      figure as SVG and as PNG. Edit and rerun
//   DIR/runN_tension.gp        (`cd DIR && gnuplot runN_figure10.gp`) to restyle.
//   DIR/runN_figure10.svg .png, DIR/runN_figure10a.svg .png, DIR/runN_tension.svg .png
// The scripts name the data file and the images relative to DIR. The title
// is text from an input (a HEADER card, a case file's header, a CSV's file
// name): it reaches gnuplot only as gnuplot_string(), never as commands, and
// gnuplot is run without a shell. The file names in the scripts are
// paraload's own (runN.dat, runN_*.svg/png), never an input's: gnuplot
// reads a data file named "<cmd" from a command and pipes output named
// "|cmd" into one.
#pragma once

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "paraload/case.hpp"
#include "paraload/run/run_result.hpp"

namespace paraload {

struct PlotData {
    std::string title;  // the HEADER card (or, from a CSV, the file's name)
    int run_number = 1;
    // One value per printed block, in the listing's units (CSV columns).
    std::vector<double> T;       // time [s]
    std::vector<double> Z;       // altitude [m]
    std::vector<double> DYPR;    // dynamic pressure [N/m^2]
    std::vector<double> V;       // velocity [m/s]
    std::vector<double> TENS;    // riser tension [N]
    std::vector<double> THEDEG;  // pitch attitude [deg]
    std::vector<double> THEDDE;  // pitch velocity [deg/s]
    std::vector<double> GAMDEG;  // flight-path angle [deg]
    std::vector<double> ALPDEG;  // angle of attack [deg]
    // The peak riser tension over every step and its time (RunResult); when
    // absent, the tension figure marks the largest printed TENS.
    std::optional<double> peak_tension, peak_tension_time;
    // The drag area CAAP [m^2] per printed block, drawn with the tension in
    // DIR/runN_opening.* (its own runN_opening.dat: T CAAP TENS). From a run:
    // inflation by stages (decelerator.opening) only. From a CSV (which does
    // not say how the case inflates): whenever it has the CAAP column, as
    // paraload's CSV always does. Empty: no such figure.
    std::vector<double> CAAP;
};

// The columns of PlotData, in the .dat file's order.
struct PlotColumn {
    const char* name;   // CSV column
    const char* label;  // axis label with unit
    std::vector<double> PlotData::*values;
};
const std::vector<PlotColumn>& plot_columns();

// One panel of a figure: a CSV column against time, with its axis label.
struct PlotPanel {
    std::string column;  // the CSV column drawn ("TENS")
    std::string label;   // its axis label with unit ("Riser tension [N]")
};

// A figure write_plots() draws (DIR/runN_<name>.svg, .png), and Python's
// Result.plot(name) with matplotlib: one definition for both.
struct PlotFigure {
    std::string name;               // "figure10", "figure10a", "tension", "opening"
    std::string subtitle;           // the title's line under the HEADER card
    std::vector<PlotPanel> panels;  // top to bottom, sharing the time axis
    bool mark_peak = false;         // the peak tension marked (the tension figure)
    double height_share = 1;        // of PlotOptions::png_height ...
    int min_height = 0;             // ... but at least this many pixels
};

// The figures of a run, in the order drawn: Figure 10, Figure 10a, the
// tension and, for inflation by stages (decelerator.opening) only, the
// opening (drag area CAAP and tension).
std::vector<PlotFigure> plot_figures(bool with_opening);

// Text from an input as it is drawn: valid UTF-8 (a byte that is not becomes
// U+FFFD) with no control character but the newline (each becomes a space).
std::string printable_text(const std::string& text);

// Text as a gnuplot string expression that reads back as printable_text(text)
// and runs nothing: single-quoted strings (in which gnuplot substitutes no
// `command`, no @macro and no backslash escape) with ' doubled, each line
// joined by "\n".
std::string gnuplot_string(const std::string& text);

// From a run: the printed blocks, the case's HEADER, the run's peak tension.
PlotData plot_data(const RunResult& result, const Case& c);

struct PlotOptions {
    std::string gnuplot = "gnuplot";          // the program to run (looked up on PATH)
    int png_width = 1000, png_height = 1200;  // pixels (the tension figure is shorter)
};

// Thrown when gnuplot cannot be run or fails; the message says which and
// includes what gnuplot printed.
class PlotError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// Runs `program` (gnuplot, looked up on PATH) on the script `script_name` in
// `dir`, without a shell, so that no file or directory name is ever read as
// shell syntax. Throws PlotError (not found, failed; with what it printed).
void run_gnuplot(const std::string& program, const std::filesystem::path& dir,
                 const std::string& script_name);

// Writes the data, the scripts and the images of one run in `dir` (created
// if missing); returns the paths written (data, scripts, images). Throws
// PlotError (gnuplot missing, failing, or an image not written) or
// std::runtime_error (a file cannot be written; no printed blocks).
std::vector<std::string> write_plots(const std::string& dir, const PlotData& data,
                                     const PlotOptions& options = {});

}  // namespace paraload
