// Renders a PNG from CSV text with one of the committed (embedded) gnuplot scripts.
#pragma once

#include <map>
#include <string>

namespace guidance::apps {

// `script` names an embedded file (e.g. "plots/sim-los"); `vars` are extra
// gnuplot variables (values are gnuplot expressions). Throws OutputError when
// gnuplot is missing or fails; the PNG is then not left behind.
void render_plot(const std::string& script, const std::string& csv_text, const std::string& png_path,
                 const std::map<std::string, std::string>& vars = {});

// Several data files: data maps a gnuplot variable name (f1, f2...) to CSV text.
void render_plot_files(const std::string& script, const std::map<std::string, std::string>& data,
                       const std::string& png_path, const std::map<std::string, std::string>& vars = {});

}  // namespace guidance::apps
