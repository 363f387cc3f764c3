#include "procs/plots/session_plots.h"

#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>

#include "procs/plots/figure_renderer.h"
#include "procs/plots/session_csv.h"
#include "procs/plots/session_figures.h"
#include "procs/plots/svg_canvas.h"

namespace femservo::plots {
namespace {

std::string BaseName(const std::string& path) { return path.substr(path.find_last_of('/') + 1); }

void WriteText(const std::string& path, const std::function<void(std::ostream&)>& write) {
  std::ofstream out(path);
  write(out);
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path);
}

}  // namespace

std::string SessionHtml(const std::string& title, const std::vector<std::string>& notes,
                        const std::vector<std::string>& figures, const std::vector<std::string>& csv) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" << XmlEscape(title)
    << "</title>\n<style>body{font-family:sans-serif;margin:1.5em;max-width:1020px}"
       "img{max-width:100%;border:1px solid #ddd;margin:.5em 0}pre{background:#f6f6f6;padding:.5em}</style>"
       "</head>\n<body>\n<h1>"
    << XmlEscape(title) << "</h1>\n";
  if (!notes.empty()) {
    h << "<pre>";
    for (const std::string& n : notes) h << XmlEscape(n) << "\n";
    h << "</pre>\n";
  }
  for (const std::string& f : figures) {
    h << "<figure><a href=\"" << XmlEscape(f) << ".png\"><img src=\"" << XmlEscape(f) << ".svg\" alt=\"" << XmlEscape(f)
      << "\"></a></figure>\n";
  }
  h << "<p>Plotted data:";
  for (const std::string& c : csv) h << " <a href=\"" << XmlEscape(c) << "\">" << XmlEscape(c) << "</a>";
  h << "</p>\n</body></html>\n";
  return h.str();
}

SessionPlotFiles WriteSessionPlots(const Session& session, const std::string& dir, const std::string& prefix,
                                   const std::vector<std::string>& notes) {
  SessionPlotFiles files;
  const std::pair<const char*, Figure> figures[] = {
      {"error", ErrorFigure(session)}, {"twist", TwistFigure(session)}, {"trajectory", TrajectoryFigure(session)}};
  for (const auto& [name, figure] : figures) {
    const std::string stem = dir + "/" + prefix + name;
    WriteFigure(figure, stem);
    files.figures.push_back(stem);
  }
  const std::pair<const char*, void (*)(const Session&, std::ostream&)> tables[] = {
      {"error", WriteErrorCsv}, {"twist", WriteTwistCsv}, {"trajectory", WriteTrajectoryCsv}};
  for (const auto& [name, write] : tables) {
    const std::string path = dir + "/" + prefix + name + ".csv";
    WriteText(path, [&](std::ostream& out) { write(session, out); });
    files.csv.push_back(path);
  }
  std::vector<std::string> rel_figures, rel_csv;
  for (const std::string& f : files.figures) rel_figures.push_back(BaseName(f));
  for (const std::string& c : files.csv) rel_csv.push_back(BaseName(c));
  files.html = dir + "/" + prefix + "plots.html";
  WriteText(files.html, [&](std::ostream& out) { out << SessionHtml(session.title, notes, rel_figures, rel_csv); });
  return files;
}

}  // namespace femservo::plots
