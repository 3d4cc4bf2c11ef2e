// paraload plot: the figures of an existing run's CSV.
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "paraload/io/output/plots.hpp"
#include "paraload/io/output/run_csv_reader.hpp"

namespace paraload::app {

int plot_command(const PlotArgs& a) {
    const std::vector<PlotData> runs = read_run_csv(a.csv);
    std::filesystem::create_directories(a.output_dir);
    for (const PlotData& run : runs)
        for (const std::string& f : write_plots(a.output_dir, run))
            std::cerr << "plot: " << f << '\n';
    return kExitOk;
}

}  // namespace paraload::app
