#include "fragdem/run/plot_gnuplot.hpp"

#include <fmt/format.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>

extern char** environ;

namespace fragdem::run {

std::optional<std::string> find_gnuplot() {
  const char* path = std::getenv("PATH");
  std::string_view rest = path ? path : "";
  while (true) {
    const auto colon = rest.find(':');
    const std::string_view dir = rest.substr(0, colon);  // empty: the current directory
    const std::string candidate =
        dir.empty() ? std::string("gnuplot") : std::string(dir) + "/gnuplot";
    struct stat st {};
    if (stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
        access(candidate.c_str(), X_OK) == 0)
      return candidate;
    if (colon == std::string_view::npos) break;
    rest.remove_prefix(colon + 1);
  }
  return std::nullopt;
}

std::string run_gnuplot(const std::string& gnuplot, const std::string& script) {
  int fds[2];
  if (pipe(fds) != 0) return fmt::format("cannot create a pipe: {}", std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  std::string arg0 = gnuplot;
  char* argv[] = {arg0.data(), nullptr};
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, gnuplot.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[0]);
  if (rc != 0) {
    close(fds[1]);
    return fmt::format("cannot start {}: {}", gnuplot, std::strerror(rc));
  }
  // gnuplot may stop reading early (a script error): a write then fails instead of killing us.
  using SigAction = struct sigaction;
  SigAction ignore{}, old{};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  sigaction(SIGPIPE, &ignore, &old);
  std::size_t done = 0;
  while (done < script.size()) {
    const ssize_t n = write(fds[1], script.data() + done, script.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      break;
    }
    done += static_cast<std::size_t>(n);
  }
  close(fds[1]);
  sigaction(SIGPIPE, &old, nullptr);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return fmt::format("waiting for gnuplot: {}", std::strerror(errno));
  if (WIFSIGNALED(status)) return fmt::format("gnuplot was killed by signal {}", WTERMSIG(status));
  if (WEXITSTATUS(status) != 0)
    return fmt::format("gnuplot exited with code {}", WEXITSTATUS(status));
  if (done < script.size()) return "gnuplot stopped reading its script";
  return "";
}

std::string gnuplot_quote(std::string_view text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'') out += '\'';
    if (c == '\n') {
      out += ' ';
      continue;
    }
    out += c;
  }
  return out + "'";
}

std::string gnuplot_terminal(const std::string& path) {
  const std::string ext = path.size() > 4 ? path.substr(path.size() - 4) : "";
  // Sizes and fonts for a journal column: the PDF is 16 x 11.2 cm with 10 pt text and lines of
  // at least 1 pt (most journals ask for >= 0.5 pt lines and 6-8 pt text at print size); the
  // SVG the same at 96 dpi; the PNG for screens and slides.
  if (ext == ".pdf")
    return fmt::format(
        "set terminal pdfcairo size 16cm,11.2cm font 'Helvetica,10' linewidth 1.5 rounded\n"
        "set termoption noenhanced\nset output {}\n",
        gnuplot_quote(path));
  if (ext == ".svg")
    return fmt::format(
        "set terminal svg size 640,448 dynamic font 'Helvetica,13' linewidth 1.5 rounded\n"
        "set termoption noenhanced\nset output {}\n",
        gnuplot_quote(path));
  return gnuplot_png(path);
}

std::string gnuplot_png(const std::string& path, int width, int height) {
  return fmt::format(
      "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {{\n"
      "  set terminal pngcairo size {0},{1} font ',14' linewidth 1.5\n"
      "}} else {{\n"
      "  set terminal png size {0},{1}\n"
      "}}\n"
      "set termoption noenhanced\n"
      "set output {2}\n",
      width, height, gnuplot_quote(path));
}

std::string gnuplot_datablock(const std::string& name,
                              const std::vector<std::vector<double>>& columns) {
  std::string s = "$" + name + " << EOD\n";
  const std::size_t rows = columns.empty() ? 0 : columns.front().size();
  for (std::size_t r = 0; r < rows; ++r) {
    bool finite = true;
    for (const auto& c : columns) finite = finite && r < c.size() && std::isfinite(c[r]);
    if (!finite) continue;
    for (std::size_t c = 0; c < columns.size(); ++c)
      s += fmt::format("{}{:.17g}", c ? " " : "", columns[c][r]);
    s += '\n';
  }
  return s + "EOD\n";
}

}  // namespace fragdem::run
