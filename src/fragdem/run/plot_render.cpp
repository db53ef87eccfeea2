#include "fragdem/run/plot_render.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "fragdem/run/plot_gnuplot.hpp"

namespace fragdem::run {

namespace fs = std::filesystem;

std::string plot_commands(const std::string& title, const std::string& xlabel,
                          const std::string& ylabel) {
  std::string s =
      title.empty() ? "unset title\n" : fmt::format("set title {}\n", gnuplot_quote(title));
  // Okabe and Ito's colour-blind-safe colours, without their yellow (too pale on white paper).
  constexpr const char* kColours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                      "#E69F00", "#56B4E9", "#000000", "#999999"};
  for (int k = 0; k < 8; ++k)
    s += fmt::format("set linetype {} lc rgb '{}' lw 2\n", k + 1, kColours[k]);
  // Outward tics, a light grid and a key that does not hide the data: what a journal's figure
  // check looks for besides labelled axes with units.
  return s + fmt::format(
                 "set xlabel {}\nset ylabel {}\nset grid lc rgb '#d0d0d0' lw 0.5\nset tics out "
                 "nomirror\n"
                 "set border 3\nset key top left box opaque Left reverse\n",
                 gnuplot_quote(xlabel), gnuplot_quote(ylabel));
}

std::string figure_stem(const std::string& path) {
  const fs::path p(path);
  for (const char* ext : kFigureFormats)
    if (p.extension() == ext) return (p.parent_path() / p.stem()).string();
  return path;
}

int render(const std::vector<Figure>& figures, const std::string& gnuplot) {
  std::string script;
  for (const auto& f : figures) {
    std::error_code ec;
    if (const auto parent = fs::path(f.stem).parent_path(); !parent.empty())
      fs::create_directories(parent, ec);
    for (const char* ext : kFigureFormats) {
      fs::remove(f.stem + ext, ec);
      script += "reset\n" + gnuplot_terminal(f.stem + ext) + f.body + "unset output\n";
    }
  }
  if (const std::string err = run_gnuplot(gnuplot, script); !err.empty()) {
    std::cerr << "fragdem plot: " << err << "\n";
    return 1;
  }
  int code = 0;
  for (const auto& f : figures)
    for (const char* ext : kFigureFormats) {
      std::error_code ec;
      const std::string path = f.stem + ext;
      if (!fs::exists(path, ec) || fs::file_size(path, ec) == 0) {
        std::cerr << "fragdem plot: gnuplot did not write " << path << "\n";
        code = 1;
      } else {
        std::cout << "wrote " << path << "\n";
      }
    }
  return code;
}

}  // namespace fragdem::run
