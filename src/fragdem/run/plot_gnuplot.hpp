// gnuplot as a child process, fed its script on stdin (no temporary files).  The script
// helpers write PNGs with the pngcairo terminal where gnuplot has it, else png.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fragdem::run {

// The gnuplot executable found on PATH, or nullopt.
std::optional<std::string> find_gnuplot();

// Runs `gnuplot` with `script` on its stdin; its own messages go to our stderr.  Returns an
// empty string on success, else what went wrong.
std::string run_gnuplot(const std::string& gnuplot, const std::string& script);

// 'text' as a gnuplot single-quoted string ('' stands for ').
std::string gnuplot_quote(std::string_view text);

// Commands that open a PNG of `width` x `height` pixels at `path` (plain text: no enhanced mode,
// so underscores in column names stay underscores).
std::string gnuplot_png(const std::string& path, int width = 1000, int height = 700);

// Commands that open `path` with the terminal its extension names: .pdf (pdfcairo, vector),
// .svg (vector), else PNG (gnuplot_png).
std::string gnuplot_terminal(const std::string& path);

// A datablock `$name` holding the given columns, one row per index; rows with a non-finite
// value are left out.
std::string gnuplot_datablock(const std::string& name,
                              const std::vector<std::vector<double>>& columns);

}  // namespace fragdem::run
