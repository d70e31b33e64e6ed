# Command-line tests: run the real binary, check its output and exit code (CLI11 style).
