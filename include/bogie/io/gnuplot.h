#pragma once
/// @file
/// Plots through gnuplot (Debian package gnuplot-nox): a script is piped to `gnuplot`, which writes
/// PNG files with the pngcairo terminal (falling back to png). Every plot has a title and axes with
/// units.

#include <string>
#include <vector>

namespace bogie {

/// True if a `gnuplot` executable is on PATH.
bool gnuplotAvailable();

/// Runs a gnuplot script (the terminal line is prepended: 1000x650 PNG).
/// @throws InputError if gnuplot is missing or fails (its stderr is included).
void runGnuplot(const std::string& script);

/// One curve of a line plot: data file, x and y column expressions (gnuplot `using`), legend.
struct PlotSeries {
    std::string file;
    std::string using_;   ///< e.g. "1:2" or "1:($2*1000)"
    std::string title;
    std::string style = "lines";
};

/// Writes PNG `out` with the given series.
void linePlot(const std::string& out, const std::string& title, const std::string& xlabel,
              const std::string& ylabel, const std::vector<PlotSeries>& series,
              const std::string& extra = "");

}  // namespace bogie
