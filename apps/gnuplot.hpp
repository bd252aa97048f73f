// Renders a PNG from CSV text with one of the committed (embedded) gnuplot scripts.
#pragma once

#include <map>
#include <string>

namespace guidance::apps {

// True when a `gnuplot` executable is on PATH. Programs asked for a plot check this before
// their run, so a missing gnuplot costs no time and leaves no other file behind.
bool gnuplot_available();

// Throws OutputError (naming `what`, e.g. "--plot run.png") unless gnuplot is on PATH.
void require_gnuplot(const std::string& what);

// `script` names an embedded file (e.g. "plots/sim-los"); `data` maps a gnuplot variable name
// (csv, f1, grid...) to CSV text; `vars` are extra gnuplot variables (values are gnuplot
// expressions). Returns the PNG's bytes; throws OutputError when gnuplot is missing or fails.
std::string render_png(const std::string& script, const std::map<std::string, std::string>& data,
                       const std::map<std::string, std::string>& vars = {});

// The text of an embedded plot script (e.g. "plots/colav-grid"); OutputError when there is none.
std::string embedded_plot_script(const std::string& script);

// A figure named by its title, for programs that draw many from one script (colav grid, colav
// imazu): `script_text` is the script itself (embedded_plot_script, or a program's own), `title`
// is passed as the gnuplot string variable `title`, `data` as for render_png. Returns
// the PNG's bytes; a failed run throws OutputError naming the plot by its title, which tells the
// user which of the figures it was, with gnuplot's messages as it wrote them.
std::string render_titled_png(const std::string& script_text, const std::map<std::string, std::string>& data,
                              const std::string& title);

// One CSV (variable `csv`), rendered and written whole to png_path.
void render_plot(const std::string& script, const std::string& csv_text, const std::string& png_path,
                 const std::map<std::string, std::string>& vars = {});

// Several data files, rendered and written whole to png_path.
void render_plot_files(const std::string& script, const std::map<std::string, std::string>& data,
                       const std::string& png_path, const std::map<std::string, std::string>& vars = {});

}  // namespace guidance::apps
