#include "gnuplot.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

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
  o.close();
  if (!o) throw OutputError("cannot write temporary file '" + p.string() + "'");
}
// A private working folder for gnuplot's inputs and output, removed on every path out.
struct TempDir {
  fs::path path;
  TempDir() {
    std::string t = (fs::temp_directory_path() / "guidance-plot-XXXXXX").string();
    if (!::mkdtemp(t.data())) throw OutputError("cannot create a temporary folder for gnuplot in '" + fs::temp_directory_path().string() + "'");
    path = t;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// A gnuplot single-quoted string: a quote inside is written twice.
std::string gnuplot_string(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += (c == '\'') ? std::string("''") : std::string(1, c);
  return out + "'";
}

// What one gnuplot run left: its exit status, the PNG (empty when it wrote none) and what it
// said on stderr, kept whole so each caller words the failure its own way.
struct GnuplotRun {
  int status = 0;
  std::string png;
  std::string messages;
};

// Runs `script_text` in a private folder with `out` set to the PNG's path, each data entry
// written to a CSV whose path is the gnuplot variable of that name, then the extra `vars`
// (gnuplot expressions), in that order.
GnuplotRun run_gnuplot(const std::string& script_text, const std::map<std::string, std::string>& data,
                       const std::map<std::string, std::string>& vars) {
  TempDir dir;
  const fs::path gp = dir.path / "plot.gp", png = dir.path / "out.png";
  write(gp, script_text);
  std::string expr = "out='" + png.string() + "'";
  for (const auto& [name, csv_text] : data) {
    const fs::path csv = dir.path / (name + ".csv");
    write(csv, csv_text);
    expr += "; " + name + "='" + csv.string() + "'";
  }
  for (const auto& [k, v] : vars) expr += "; " + k + "=" + v;
  const std::string cmd = "gnuplot -e " + quote_shell(expr) + " " + quote_shell(gp.string()) + " 2>" +
                          quote_shell((dir.path / "err.txt").string());
  GnuplotRun run;
  run.status = std::system(cmd.c_str());
  std::ifstream in(png, std::ios::binary);
  run.png.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (run.status != 0 || run.png.empty()) {
    std::ifstream err(dir.path / "err.txt");
    run.messages.assign(std::istreambuf_iterator<char>(err), std::istreambuf_iterator<char>());
  }
  return run;
}
}  // namespace

bool gnuplot_available() {
  const char* p = std::getenv("PATH");
  std::stringstream dirs(p ? p : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const std::string exe = (dir.empty() ? std::string(".") : dir) + "/gnuplot";
    struct stat st {};
    if (::stat(exe.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(exe.c_str(), X_OK) == 0) return true;
  }
  return false;
}

void require_gnuplot(const std::string& what) {
  if (!gnuplot_available())
    throw OutputError("cannot write " + what + ": gnuplot is not on PATH (scripts/install-deps.sh installs it)");
}

std::string embedded_plot_script(const std::string& script) {
  const auto text = embedded_config_text(script);
  if (!text) throw OutputError("no embedded plot script '" + script + "'");
  return *text;
}

std::string render_png(const std::string& script, const std::map<std::string, std::string>& data,
                       const std::map<std::string, std::string>& vars) {
  const GnuplotRun run = run_gnuplot(embedded_plot_script(script), data, vars);
  if (run.status != 0 || run.png.empty()) {
    std::istringstream err(run.messages);
    std::string line, all;
    while (std::getline(err, line)) all += line + " ";
    throw OutputError("gnuplot failed on script '" + script + "' (is gnuplot installed? scripts/install-deps.sh installs it): " + all);
  }
  return run.png;
}

std::string render_titled_png(const std::string& script_text, const std::map<std::string, std::string>& data,
                              const std::string& title) {
  const GnuplotRun run = run_gnuplot(script_text, data, {{"title", gnuplot_string(title)}});
  if (run.status != 0 || run.png.empty()) throw OutputError("gnuplot failed on the plot '" + title + "': " + run.messages);
  return run.png;
}

void render_plot(const std::string& script, const std::string& csv_text, const std::string& png_path,
                 const std::map<std::string, std::string>& vars) {
  render_plot_files(script, {{"csv", csv_text}}, png_path, vars);
}

void render_plot_files(const std::string& script, const std::map<std::string, std::string>& data,
                       const std::string& png_path, const std::map<std::string, std::string>& vars) {
  check_writable(png_path);
  write_file_atomically(png_path, render_png(script, data, vars));
}

}  // namespace guidance::apps
