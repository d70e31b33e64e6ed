/// @file report/gnuplot_process.cc
/// posix_spawnp rather than system(): no shell between suspsim and the script's path.

#include "suspsim/report/gnuplot_process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>

#include <fmt/format.h>

extern char** environ;  // NOLINT: POSIX, for posix_spawnp

namespace suspsim {

namespace fs = std::filesystem;

void RunGnuplotScript(const fs::path& script, const fs::path& working_dir,
                      const std::vector<fs::path>& outputs) {
  if (!working_dir.empty() && !fs::is_directory(working_dir)) {
    throw std::runtime_error(
        fmt::format("gnuplot: the folder {} does not exist", working_dir.string()));
  }
  const fs::path log = fs::absolute(fs::path(script).replace_extension(".log"));
  const std::string script_text = (working_dir.empty() ? script : fs::absolute(script)).string();
  std::vector<char> arg(script_text.begin(), script_text.end());
  arg.push_back('\0');
  char gnuplot[] = "gnuplot";
  char* argv[] = {gnuplot, arg.data(), nullptr};

  // the actions, destroyed on every path; each one's setup checked
  struct Actions {
    posix_spawn_file_actions_t a{};
    Actions() { posix_spawn_file_actions_init(&a); }
    ~Actions() { posix_spawn_file_actions_destroy(&a); }
    Actions(const Actions&) = delete;
    Actions& operator=(const Actions&) = delete;
  } actions;
  int setup = posix_spawn_file_actions_addopen(&actions.a, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  if (setup == 0) {
    setup = posix_spawn_file_actions_addopen(&actions.a, STDOUT_FILENO, log.c_str(),
                                             O_WRONLY | O_CREAT | O_TRUNC, 0644);
  }
  if (setup == 0)
    setup = posix_spawn_file_actions_adddup2(&actions.a, STDOUT_FILENO, STDERR_FILENO);
  if (setup == 0 && !working_dir.empty()) {
    setup = posix_spawn_file_actions_addchdir_np(&actions.a, working_dir.c_str());
  }
  if (setup != 0) {
    throw std::runtime_error(
        fmt::format("gnuplot: cannot set up the process: {}", std::strerror(setup)));
  }
  pid_t pid = -1;
  const int error = posix_spawnp(&pid, "gnuplot", &actions.a, nullptr, argv, environ);
  if (error != 0) {
    // the folders exist, so ENOENT is gnuplot itself (or the log's folder, which is the script's)
    throw std::runtime_error(fmt::format("cannot start gnuplot{}: {}",
                                         error == ENOENT ? " (not on PATH?)" : "",
                                         std::strerror(error)));
  }
  int status = 0;
  pid_t done = 0;
  do {
    done = waitpid(pid, &status, 0);
  } while (done < 0 && errno == EINTR);
  std::error_code ignored;
  if (done < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    for (const fs::path& output : outputs) fs::remove(output, ignored);
    std::ifstream in(log);
    std::ostringstream text;
    text << in.rdbuf();
    std::string s = std::move(text).str();
    constexpr std::size_t kMaxChars = 4000;  // the end of a long log: the error comes last
    if (s.size() > kMaxChars) s = "..." + s.substr(s.size() - kMaxChars);
    throw std::runtime_error(fmt::format("gnuplot failed on {}: {}", script.string(), s));
  }
  fs::remove(log, ignored);
}

}  // namespace suspsim
