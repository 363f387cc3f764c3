#pragma once
/// @file
/// Everything `femservo plot` and femservo_sim write for one session, in one
/// folder: the three figures (session_figures.h) as SVG and PNG, the plotted
/// series as CSV (session_csv.h) and a one-page HTML showing the figures.

#include <string>
#include <vector>

#include "procs/plots/session.h"

namespace femservo::plots {

struct SessionPlotFiles {
  std::vector<std::string> figures;  ///< path stems: add .svg or .png
  std::vector<std::string> csv;
  std::string html;
};

/// Writes <dir>/<prefix>{error,twist,trajectory}.{svg,png},
/// <prefix>{error,twist,trajectory}.csv and <prefix>plots.html (`notes`: lines
/// of text shown above the figures, e.g. a summary). `dir` must exist.
/// Throws std::runtime_error naming a file it cannot write.
SessionPlotFiles WriteSessionPlots(const Session& session, const std::string& dir, const std::string& prefix,
                                   const std::vector<std::string>& notes);

/// The HTML page of one session: a title, the notes, each figure as its SVG
/// (linking its PNG) and links to the CSV files; paths relative to the page.
std::string SessionHtml(const std::string& title, const std::vector<std::string>& notes,
                        const std::vector<std::string>& figures, const std::vector<std::string>& csv);

}  // namespace femservo::plots
