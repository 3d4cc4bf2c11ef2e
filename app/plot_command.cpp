// paraload plot: the figures of an existing run's CSV.
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "output_file.hpp"
#include "output_paths.hpp"
#include "paraload/io/output/plots.hpp"
#include "paraload/io/output/run_csv_reader.hpp"

namespace paraload::app {

int plot_command(const PlotArgs& a) {
    const std::vector<PlotData> runs = read_run_csv(a.csv);
    if (auto problem = prepare_plots_folder(a.output_dir))
        throw OutputError("the plots into " + a.output_dir, *problem);
    if (auto missing = program_missing(PlotOptions{}.gnuplot))
        throw PlotError("gnuplot is needed to draw the plots and cannot be run (" + *missing +
                        "; install gnuplot, e.g. the Debian package gnuplot-nox)");
    std::vector<NamedPath> files;
    for (const PlotData& run : runs)
        for (const std::string& f : plot_files(a.output_dir, run.run_number))
            files.push_back({"-o file", f});
    check_distinct({{{"the CSV", a.csv}, identity_of(a.csv)}}, files);
    std::filesystem::create_directories(a.output_dir);
    for (const PlotData& run : runs)
        for (const std::string& f : write_plots(a.output_dir, run))
            std::cerr << "plot: " << f << '\n';
    return kExitOk;
}

}  // namespace paraload::app
