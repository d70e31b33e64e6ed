#pragma once
/// @file report/gnuplot_process.h
/// Running gnuplot on a script file (for the figures of sweeps and of `suspsim compare`):
/// a child process with stdin from /dev/null and its output in SCRIPT.log, which is removed
/// when gnuplot succeeds and quoted in the error when it fails.

#include <filesystem>
#include <vector>

namespace suspsim {

/// Runs `gnuplot script` in `working_dir` (the current folder when empty), so that a script
/// naming its data and images without a folder reads and writes there. On failure removes
/// `outputs` (the images the script writes, so that none is left half-written) and throws
/// std::runtime_error with the end of gnuplot's output.
void RunGnuplotScript(const std::filesystem::path& script,
                      const std::filesystem::path& working_dir = {},
                      const std::vector<std::filesystem::path>& outputs = {});

}  // namespace suspsim
