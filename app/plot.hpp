// Plots rendered with gnuplot (PNG and SVG) from the CSV files heavesim writes.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace heavesim::app {

/// True when a `gnuplot` executable is on PATH.
bool gnuplotAvailable();

/// One figure: curves y(x) read from columns of a CSV file (header names).
struct PlotSpec {
  std::string title;
  std::string xlabel, ylabel;
  std::string x_column;
  std::vector<std::string> y_columns;
  bool points = false;  ///< markers instead of lines
};

/// Renders `stem`.png and `stem`.svg next to each other from `csv`. Returns false (and sets
/// `message`) when gnuplot is missing or fails; writes nothing half-done (tmp + rename).
bool renderPlot(const std::filesystem::path& csv, const PlotSpec& spec, const std::filesystem::path& stem,
                std::string& message);

}  // namespace heavesim::app
