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
  const fs::path log = fs::path(script).replace_extension(".log");
  const fs::path script_arg = working_dir.empty() ? script : fs::absolute(script);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, fs::absolute(log).c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  if (!working_dir.empty()) posix_spawn_file_actions_addchdir_np(&actions, working_dir.c_str());
  const std::string script_text = script_arg.string();
  char gnuplot[] = "gnuplot";
  std::vector<char> arg(script_text.begin(), script_text.end());
  arg.push_back('\0');
  char* argv[] = {gnuplot, arg.data(), nullptr};
  pid_t pid = -1;
  const int error = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) {
    throw std::runtime_error(fmt::format("cannot start gnuplot{}: {}",
                                         error == ENOENT ? " (not on PATH)" : "",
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
