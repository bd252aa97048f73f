#include "gnuplot.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "guidance/config.hpp"
#include "output_files.hpp"

namespace guidance::apps {

namespace fs = std::filesystem;

namespace {
std::string quote_shell(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}
void write(const fs::path& p, const std::string& text) {
  std::ofstream o(p, std::ios::binary);
  o << text;
  if (!o) throw OutputError("cannot write temporary file '" + p.string() + "'");
}
}  // namespace

void render_plot(const std::string& script, const std::string& csv_text, const std::string& png_path,
                 const std::map<std::string, std::string>& vars) {
  render_plot_files(script, {{"csv", csv_text}}, png_path, vars);
}

void render_plot_files(const std::string& script, const std::map<std::string, std::string>& data,
                       const std::string& png_path, const std::map<std::string, std::string>& vars) {
  const auto text = embedded_config_text(script);
  if (!text) throw OutputError("no embedded plot script '" + script + "'");
  check_writable(png_path);
  const fs::path dir = fs::temp_directory_path() / ("guidance-plot-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path gp = dir / "plot.gp", png = dir / "out.png";
  write(gp, *text);
  std::string expr = "out='" + png.string() + "'";
  for (const auto& [name, csv_text] : data) {
    const fs::path csv = dir / (name + ".csv");
    write(csv, csv_text);
    expr += "; " + name + "='" + csv.string() + "'";
  }
  for (const auto& [k, v] : vars) expr += "; " + k + "=" + v;
  const std::string cmd = "gnuplot -e " + quote_shell(expr) + " " + quote_shell(gp.string()) + " 2>" +
                          quote_shell((dir / "err.txt").string());
  const int rc = std::system(cmd.c_str());
  std::error_code ec;
  if (rc != 0 || !fs::exists(png)) {
    std::ifstream err(dir / "err.txt");
    std::string line, all;
    while (std::getline(err, line)) all += line + " ";
    fs::remove_all(dir, ec);
    throw OutputError("gnuplot failed for '" + png_path + "' (is gnuplot installed? scripts/install-deps.sh installs it): " + all);
  }
  fs::copy_file(png, png_path + ".tmp", fs::copy_options::overwrite_existing, ec);
  if (!ec) fs::rename(png_path + ".tmp", png_path, ec);
  fs::remove_all(dir, ec);
  if (!fs::exists(png_path)) throw OutputError("cannot write '" + png_path + "'");
}

}  // namespace guidance::apps
