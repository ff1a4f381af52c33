#pragma once
// The flight report as JSON, as a static HTML page and as a plain-text summary, and the inputs of its
// plots (gnuplot data and scripts; running gnuplot is the caller's business).
#include <cstddef>
#include <string>
#include <vector>

#include "mavstack/report/flight_report.hpp"
#include "mavstack/report/recording.hpp"

namespace mavstack::report {
/// One JSON object (keys: file, messages, undecodable, phases, overall, estimator, topics, latency_us,
/// rotors, components, plots, warnings). Lengths in m, times in s, latencies in us; non-finite numbers as null.
std::string to_json(const FlightReport& report, const std::vector<std::string>& plots);

/// A self-contained page (no scripts): the tables of the report and an <img> per plot (file names
/// relative to the page).
std::string to_html(const FlightReport& report, const std::vector<std::string>& plots);

/// The tables for a terminal.
std::string to_text(const FlightReport& report);

/// A plot to draw: `gnuplot script` run in the output folder writes `image`.
struct PlotFile {
  std::string image;   // e.g. "top_view.png"
  std::string script;  // e.g. "top_view.gp"
  std::string title;
};

/// Writes the plots' data (whitespace-separated .dat, every `decimation`-th sample) and gnuplot scripts
/// (pngcairo, 1000x600) into `dir`, which must exist; returns the plots that have data, in a fixed
/// order: top_view, position, velocity, tracking_error (need references), rotor_speeds, estimator_error.
/// @throws std::runtime_error naming a file that cannot be written.
std::vector<PlotFile> write_plot_inputs(const Recording& recording, const FlightReport& report, const std::string& dir,
                                        std::size_t decimation = 10);
}  // namespace mavstack::report
