// Figures as gnuplot scripts, and their drawing: every figure is written three times, as PNG
// (screens, slides), SVG and PDF (vector, for papers), from one script body.
#pragma once
#include <string>
#include <vector>

namespace fragdem::run {

struct Figure {
  std::string stem;  // path without extension: STEM.png, STEM.svg, STEM.pdf
  std::string body;  // gnuplot commands after the terminal is opened
};

inline constexpr const char* kFigureFormats[] = {".png", ".svg", ".pdf"};

// The title, axis labels, grid and key every figure starts with (an empty title: none).
std::string plot_commands(const std::string& title, const std::string& xlabel,
                          const std::string& ylabel);

// Draws every figure in every format with one gnuplot process and checks that each file was
// written; prints "wrote FILE" for each.  Returns 0, or 1 after saying what failed.
int render(const std::vector<Figure>& figures, const std::string& gnuplot);

// "out/fig.png" -> "out/fig": --out names the PNG; the SVG and PDF go beside it.
std::string figure_stem(const std::string& path);

}  // namespace fragdem::run
