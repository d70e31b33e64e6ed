# Command-line tests: run the real binary, check its output and exit code (CLI11 style).
#
# Exit codes (apps/suspsim/main.cc): 0 ok, 1 usage, 2 bad input, 3 stopped early, 4 cannot write.
# expect_exit.sh CODE REGEX... -- COMMAND checks the exact exit code and that every regex
# matches the combined stdout + stderr. The bash scripts below exit non-zero at the first failed
# check and the exit code alone decides: no test here sets PASS_REGULAR_EXPRESSION, because
# CTest then ignores the exit code and a script that printed a matching line before failing
# would pass.

find_program(SUSPSIM_BASH bash REQUIRED)
set(SUSPSIM_CLI $<TARGET_FILE:suspsim_cli>)
set(EXPECT_EXIT ${SUSPSIM_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.sh)
set(CLI_WORK_DIR ${CMAKE_CURRENT_BINARY_DIR}/work)

function(suspsim_cli_test name code)
  add_test(NAME cli.${name} COMMAND ${EXPECT_EXIT} ${code} ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES TIMEOUT 60 LABELS cli)
endfunction()

# ---- help and listing --------------------------------------------------------------------------
suspsim_cli_test(help 0 "Subcommands:" "\n  run " "\n  list " "\n  paper " "Exit codes"
                 -- ${SUSPSIM_CLI} --help)
suspsim_cli_test(run_help 0 "--controller" "--fault" "on, off, scenario|on,off,scenario"
                 "--out" "--format" "--duration" "--gain"
                 -- ${SUSPSIM_CLI} run --help)
suspsim_cli_test(list_controllers 0 "(^|\n)passive " "(^|\n)backstepping " "(^|\n)back-ppf "
                 "(^|\n)afppf-printed " "(^|\n)afppf "
                 -- ${SUSPSIM_CLI} list controllers)
suspsim_cli_test(list_scenarios 0 "(^|\n)paper " -- ${SUSPSIM_CLI} list scenarios)
suspsim_cli_test(version 0 "suspsim 0\\.1\\.0" -- ${SUSPSIM_CLI} --version)

# The executable links neither MPI (suspsim-mpi does) nor libhdf5 (loaded when a file is
# written): their dozens of shared libraries would cost every process start (docs/sweeps.md,
# docs/trajectory_files.md). ldd lists what the loader maps at start.
add_test(NAME cli.starts_without_mpi_and_hdf5
         COMMAND ${SUSPSIM_BASH} -c "l=$(ldd \"$1\") || exit 1; echo \"$l\" | grep -q libstdc || exit 1; ! echo \"$l\" | grep -E 'libmpi|libhdf5|libcurl'"
                 _ ${SUSPSIM_CLI})
set_tests_properties(cli.starts_without_mpi_and_hdf5 PROPERTIES TIMEOUT 60 LABELS cli)

# ---- a run -------------------------------------------------------------------------------------
suspsim_cli_test(run_passive 0 "reached_end" "paper / passive / fault off" "rms_zs_m"
                 -- ${SUSPSIM_CLI} run --controller passive --fault off --duration 1)
suspsim_cli_test(run_rk4_exact_arms 0 "reached_end" "paper / backstepping / fault on"
                 -- ${SUSPSIM_CLI} run --controller backstepping --fault on --integrator rk4
                    --arms exact --duration 0.5)
suspsim_cli_test(run_quiet 0 "!reached_end" "!rms_zs_m"
                 -- ${SUSPSIM_CLI} run --controller passive --fault off --duration 0.2 --quiet)

# ---- bad input: exit 2 with the allowed values named ------------------------------------------
suspsim_cli_test(bad_controller 2 "nosuch"
                 "allowed.*passive, backstepping, back-ppf, afppf-printed, afppf"
                 -- ${SUSPSIM_CLI} run --controller nosuch)
suspsim_cli_test(bad_gain_name 2 "k9" "back-ppf" "allowed.*k1_per_s, k2_per_s, heave.delta_0"
                 -- ${SUSPSIM_CLI} run --gain k9=1 --controller back-ppf)
suspsim_cli_test(bad_gain_syntax 2 "k1"
                 -- ${SUSPSIM_CLI} run --gain k1 --controller backstepping --duration 0.1)
suspsim_cli_test(bad_gain_value_names_its_key 2
                 "suspsim run: controller\\.afppf_ftc\\.k1_per_s = -5: must be finite and > 0"
                 -- ${SUSPSIM_CLI} run --gain k1=-5 --controller afppf-ftc --duration 0.1)
suspsim_cli_test(bad_scenario 2 "nosuch_scenario" "paper"
                 -- ${SUSPSIM_CLI} run --scenario nosuch_scenario)
add_test(NAME cli.bad_controller_will_fail COMMAND ${SUSPSIM_CLI} run --controller nosuch)
set_tests_properties(cli.bad_controller_will_fail PROPERTIES WILL_FAIL TRUE LABELS cli)

# ---- usage errors: exit 1 ----------------------------------------------------------------------
suspsim_cli_test(bad_fault 1 "--fault" "maybe" -- ${SUSPSIM_CLI} run --fault maybe)
suspsim_cli_test(negative_duration 1 "--duration" -- ${SUSPSIM_CLI} run --duration -1)
suspsim_cli_test(zero_duration 1 "--duration" -- ${SUSPSIM_CLI} run --duration 0)
suspsim_cli_test(bad_integrator 1 "--integrator" -- ${SUSPSIM_CLI} run --integrator euler)
suspsim_cli_test(bad_format 1 "--format" "xml" "csv.*hdf5"
                 -- ${SUSPSIM_CLI} run --format xml --out ${CLI_WORK_DIR}/bad_format)
suspsim_cli_test(format_needs_out 1 "--format.*--out"
                 -- ${SUSPSIM_CLI} run --format hdf5 --duration 0.1)
suspsim_cli_test(paper_bad_format 1 "--format" "csv.*hdf5"
                 -- ${SUSPSIM_CLI} paper --format parquet --out ${CLI_WORK_DIR}/bad_format)
suspsim_cli_test(no_subcommand 1 "subcommand" -- ${SUSPSIM_CLI})
suspsim_cli_test(unknown_subcommand 1 "subcommand" -- ${SUSPSIM_CLI} frobnicate)
suspsim_cli_test(unknown_option 1 "--nosuch" -- ${SUSPSIM_CLI} run --nosuch)

# ---- output files ------------------------------------------------------------------------------
# run --out DIR writes trajectory.csv (header, then one row per 1 ms sample: 501 rows for 0.5 s)
# and summary.json (with the termination reason), and no temporary file stays behind.
add_test(NAME cli.out_dir
  COMMAND ${SUSPSIM_BASH} -c [=[
    set -eu
    cli="$1"; dir="$2/out_dir"
    rm -rf "$dir"
    "$cli" run --controller passive --fault off --duration 0.5 --out "$dir" --quiet
    test -s "$dir/trajectory.csv" || { echo "no trajectory.csv"; exit 1; }
    test -s "$dir/summary.json" || { echo "no summary.json"; exit 1; }
    head -n 1 "$dir/trajectory.csv" | grep -q '^t_s,z_s_m,' || { echo "bad CSV header"; exit 1; }
    rows=$(($(wc -l < "$dir/trajectory.csv") - 1))
    [ "$rows" -eq 501 ] || { echo "trajectory.csv has $rows rows, expected 501"; exit 1; }
    grep -q '"reason": *"reached_end"' "$dir/summary.json" || { echo "no reached_end"; exit 1; }
    if ls "$dir" | grep -q '\.tmp'; then echo "temporary file left: $(ls "$dir")"; exit 1; fi
    echo ok
  ]=] _ ${SUSPSIM_CLI} ${CLI_WORK_DIR})
set_tests_properties(cli.out_dir PROPERTIES TIMEOUT 60
                                           LABELS cli)

# A run that cannot write its output (the out dir is an existing regular file) exits 4 naming the
# path, leaves the file untouched and creates nothing next to it.
add_test(NAME cli.out_dir_unwritable
  COMMAND ${SUSPSIM_BASH} -c [=[
    set -u
    cli="$1"; expect="$2"; base="$3/unwritable"
    rm -rf "$base"; mkdir -p "$base"
    printf 'not a directory\n' > "$base/out"
    "$expect" 4 "suspsim run: .*out" -- "$cli" run --controller passive --fault off \
        --duration 0.2 --quiet --out "$base/out" || exit 1
    [ "$(cat "$base/out")" = "not a directory" ] || { echo "the file was modified"; exit 1; }
    left=$(ls -A "$base")
    [ "$left" = "out" ] || { echo "partial files left: $left"; exit 1; }
    echo ok
  ]=] _ ${SUSPSIM_CLI} ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.sh ${CLI_WORK_DIR})
set_tests_properties(cli.out_dir_unwritable PROPERTIES TIMEOUT 60 LABELS cli)

# A file that cannot be written inside an existing directory (summary.json is a directory):
# exit 4, and no temporary file is left behind.
add_test(NAME cli.out_file_unwritable
  COMMAND ${SUSPSIM_BASH} -c [=[
    set -u
    cli="$1"; expect="$2"; dir="$3/file_unwritable"
    rm -rf "$dir"; mkdir -p "$dir/summary.json"
    "$expect" 4 "summary.json" -- "$cli" run --controller passive --fault off --duration 0.2 \
        --quiet --out "$dir" || exit 1
    if ls -A "$dir" | grep -q '\.tmp'; then echo "temporary file left: $(ls -A "$dir")"; exit 1; fi
    echo ok
  ]=] _ ${SUSPSIM_CLI} ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.sh ${CLI_WORK_DIR})
set_tests_properties(cli.out_file_unwritable PROPERTIES TIMEOUT 60 LABELS cli)

# run --format hdf5 writes trajectory.h5 (an HDF5 file: its signature) instead of trajectory.csv,
# and no temporary; its contents are read back by tests/python/test_hdf5.py and the unit tests.
add_test(NAME cli.out_dir_hdf5
  COMMAND ${SUSPSIM_BASH} -c [=[
    set -eu
    cli="$1"; dir="$2/out_dir_hdf5"
    rm -rf "$dir"
    "$cli" run --controller back-ppf --fault on --duration 0.5 --out "$dir" --format hdf5 --quiet
    test -s "$dir/trajectory.h5" || { echo "no trajectory.h5"; exit 1; }
    [ "$(head -c 4 "$dir/trajectory.h5" | tail -c 3)" = "HDF" ] || { echo "not HDF5"; exit 1; }
    test -e "$dir/trajectory.csv" && { echo "trajectory.csv written too"; exit 1; }
    test -s "$dir/summary.json" || { echo "no summary.json"; exit 1; }
    if ls -A "$dir" | grep -q '\.tmp'; then echo "temporary file left: $(ls -A "$dir")"; exit 1; fi
    echo ok
  ]=] _ ${SUSPSIM_CLI} ${CLI_WORK_DIR})
set_tests_properties(cli.out_dir_hdf5 PROPERTIES TIMEOUT 60 LABELS cli)

# trajectory.h5 cannot be put in place (a folder holds its name): exit 4 naming it, the folder
# is untouched and no temporary is left; an out dir that is a file exits 4 as with the CSV.
add_test(NAME cli.out_hdf5_unwritable
  COMMAND ${SUSPSIM_BASH} -c [=[
    set -u
    cli="$1"; expect="$2"; dir="$3/hdf5_unwritable"
    rm -rf "$dir"; mkdir -p "$dir/out/trajectory.h5/occupied"
    "$expect" 4 "suspsim run: .*trajectory\.h5" -- "$cli" run --controller passive --fault off \
        --duration 0.2 --quiet --format hdf5 --out "$dir/out" || exit 1
    test -d "$dir/out/trajectory.h5/occupied" || { echo "the folder was modified"; exit 1; }
    if ls -A "$dir/out" | grep -q '\.tmp'; then echo "temporary left: $(ls -A "$dir/out")"; exit 1; fi
    printf 'not a directory\n' > "$dir/file"
    "$expect" 4 "suspsim run: .*file" -- "$cli" run --controller passive --fault off \
        --duration 0.2 --quiet --format hdf5 --out "$dir/file" || exit 1
    [ "$(ls -A "$dir")" = "$(printf 'file\nout')" ] || { echo "files left: $(ls -A "$dir")"; exit 1; }
    echo ok
  ]=] _ ${SUSPSIM_CLI} ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.sh ${CLI_WORK_DIR})
set_tests_properties(cli.out_hdf5_unwritable PROPERTIES TIMEOUT 60 LABELS cli)

# paper --format hdf5 --no-figures: runs/STEM.h5 for every case instead of runs/STEM.csv, and
# summary.json names them.
add_test(NAME cli.paper_hdf5
  COMMAND ${SUSPSIM_BASH} -c [=[
    set -u
    cli="$1"; dir="$2/paper_hdf5"
    rm -rf "$dir"
    "$cli" paper --format hdf5 --no-figures --out "$dir" -q || { echo "paper exited $?"; exit 1; }
    n=$(ls "$dir/runs" | grep -c '\.h5$')
    [ "$n" -eq 12 ] || { echo "$n HDF5 files in runs/, expected 6 controllers x 2"; exit 1; }
    test -s "$dir/runs/back-ppf_fault-on.h5" || { echo "no back-ppf_fault-on.h5"; exit 1; }
    ls "$dir/runs" | grep -q '\.csv$' && { echo "CSVs written without figures"; exit 1; }
    grep -q '"run_hdf5": "runs/afppf_fault-off.h5"' "$dir/summary.json" || { echo "no run_hdf5"; exit 1; }
    grep -q '"run_csv"' "$dir/summary.json" && { echo "run_csv of a file not written"; exit 1; }
    if find "$dir" -name '*.tmp*' | grep -q .; then echo "temporary file left"; exit 1; fi
    echo ok
  ]=] _ ${SUSPSIM_CLI} ${CLI_WORK_DIR})
set_tests_properties(cli.paper_hdf5 PROPERTIES TIMEOUT 120 LABELS cli)

# A diverging run (back-ppf behind a 30 Hz actuator lag) stops as physically invalid: exit 3,
# the message names the quantity, its key and the time, and the partial trajectory and the
# summary are written with that status.
add_test(NAME cli.physically_invalid_exits_3
  COMMAND ${SUSPSIM_BASH} -c [=[
    set -u
    cli="$1"; expect="$2"; dir="$3/physically_invalid"
    rm -rf "$dir"
    "$expect" 3 "physically invalid at t = [0-9.]+ s: the front actuator force" \
        "plant.validity_force_N" -- "$cli" run paper --controller back-ppf \
        --set actuators.bandwidth_Hz=30 --quiet --out "$dir" || exit 1
    grep -q '"reason": "physically_invalid"' "$dir/summary.json" || { echo "status"; exit 1; }
    rows=$(wc -l < "$dir/trajectory.csv")
    [ "$rows" -gt 1000 ] && [ "$rows" -lt 15000 ] || { echo "trajectory rows: $rows"; exit 1; }
    echo ok
  ]=] _ ${SUSPSIM_CLI} ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.sh ${CLI_WORK_DIR})
set_tests_properties(cli.physically_invalid_exits_3 PROPERTIES TIMEOUT 60 LABELS cli)

include(${CMAKE_CURRENT_SOURCE_DIR}/scenario_cli.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/sweep.cmake)

# No test of the project may decide by a regex on its output (see the top of this file).
add_test(NAME cli.no_test_sets_a_pass_regex
  COMMAND ${SUSPSIM_BASH} -c [=[
    found=$(grep -rnE '^[^#]*PASS_REGULAR''_EXPRESSION' --include=CMakeLists.txt --include='*.cmake' \
              tests examples CMakeLists.txt)
    [ -z "$found" ] || { echo "a pass regex ignores the exit code: $found"; exit 1; }
  ]=])
set_tests_properties(cli.no_test_sets_a_pass_regex PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                                                               TIMEOUT 30 LABELS cli)

# The library's layers include only downwards (src/CMakeLists.txt).
find_program(SUSPSIM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
add_test(NAME cli.layers_include_only_downwards
         COMMAND ${SUSPSIM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.layers_include_only_downwards PROPERTIES TIMEOUT 30 LABELS cli)

# ---- a controller from a shared library (suspsim/plugin.h) --------------------------------------
suspsim_cli_test(plugin_missing_library 2 "controller.plugin.path: plugin '/nonexistent/libnone.so': no such file"
                 -- ${SUSPSIM_CLI} run paper --set controller.kind=plugin
                    --set controller.plugin.path=/nonexistent/libnone.so)
suspsim_cli_test(plugin_step_error 3 "controller_error at t = 0.500 s"
                 "simulation stopped early: plugin '[^']*libfaulty_plugin_4.so' failed at t = 0.5 s: its step returned 7: the law diverged"
                 -- ${SUSPSIM_CLI} run paper --duration 1 --set simulation.control_period_s=0.001
                    --set controller.kind=plugin
                    --set controller.plugin.path=$<TARGET_FILE:suspsim_faulty_plugin_4>)
suspsim_cli_test(plugin_skyhook_runs 0 "paper / plugin / fault on: reached_end"
                 -- ${SUSPSIM_CLI} run paper --duration 1 --set controller.kind=plugin
                    --set controller.plugin.path=$<TARGET_FILE:suspsim_skyhook_plugin>)
suspsim_cli_test(list_controllers_baselines 0 "(^|\n)skyhook " "(^|\n)groundhook " "(^|\n)hybrid "
                 "(^|\n)lqr " "(^|\n)plugin "
                 -- ${SUSPSIM_CLI} list controllers)

# ---- suspsim compare ---------------------------------------------------------------------------
suspsim_cli_test(compare_two_laws 0 "\\| lqr \\| 1\\.[0-9][0-9] \\|" "30 runs in"
                 -- ${SUSPSIM_CLI} compare --scenarios ${PROJECT_SOURCE_DIR}/scenarios
                    --controllers passive,lqr --out ${CLI_WORK_DIR}/compare)
suspsim_cli_test(compare_unknown_controller 2 "controller = 'pid': unknown; allowed: passive, "
                 -- ${SUSPSIM_CLI} compare --controllers passive,pid --out ${CLI_WORK_DIR}/compare_bad)
suspsim_cli_test(compare_plugin_needs_its_path 2 "--controllers has plugin: --plugin PATH is required"
                 -- ${SUSPSIM_CLI} compare --controllers plugin --out ${CLI_WORK_DIR}/compare_bad)
# compare draws league.png (and frontier.png with --frontier) with gnuplot; --no-figures and a
# PATH without gnuplot leave only the data and scripts, the latter with a notice.
add_test(NAME cli.compare_figures
  COMMAND ${SUSPSIM_BASH} -c [=[
    set -u
    cli="$1"; scenarios="$2"; dir="$3/compare_figures"
    rm -rf "$dir"
    png() { [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ]; }
    "$cli" compare --scenarios "$scenarios" --controllers passive,skyhook --frontier \
        --out "$dir/drawn" -q || { echo "compare exited $?"; exit 1; }
    png "$dir/drawn/league.png" || { echo "no league.png"; exit 1; }
    png "$dir/drawn/frontier.png" || { echo "no frontier.png"; exit 1; }
    ls "$dir/drawn" | grep -q '\.log$' && { echo "gnuplot log left"; exit 1; }
    "$cli" compare --scenarios "$scenarios" --controllers passive,skyhook --no-figures \
        --out "$dir/scripts" -q || { echo "compare --no-figures exited $?"; exit 1; }
    test -s "$dir/scripts/league.gp" || { echo "no league.gp"; exit 1; }
    ls "$dir/scripts" | grep -q '\.png$' && { echo "png with --no-figures"; exit 1; }
    "$cli" compare --scenarios "$scenarios" --controllers passive --out "$dir/one" -q \
        || { echo "compare of one law exited $?"; exit 1; }
    png "$dir/one/league.png" || { echo "no league.png for one controller"; exit 1; }
    err=$(PATH=/nonexistent "$cli" compare --scenarios "$scenarios" --controllers passive \
        --out "$dir/no_gnuplot" -q 2>&1) || { echo "compare without gnuplot exited $?"; exit 1; }
    echo "$err" | grep -q "figures skipped: no gnuplot" || { echo "no notice: $err"; exit 1; }
    ls "$dir/no_gnuplot" | grep -q '\.png$' && { echo "png without gnuplot"; exit 1; }
    echo ok
  ]=] _ ${SUSPSIM_CLI} ${PROJECT_SOURCE_DIR}/scenarios ${CLI_WORK_DIR})
set_tests_properties(cli.compare_figures PROPERTIES TIMEOUT 120 LABELS cli)
suspsim_cli_test(compare_frontier 0 "# The LQ frontier" "\\| skyhook \\| 0\\.3468 \\| 12\\.25 \\| 2\\.4 \\| 0\\.541 \\|"
                 "\\| backstepping \\| [0-9.e-]+ \\| 36\\.5[0-9] \\| nan \\| nan \\| [0-9.]+ \\| nan \\| nan \\| simulated \\|"
                 -- ${SUSPSIM_CLI} compare --scenarios ${PROJECT_SOURCE_DIR}/scenarios
                    --controllers skyhook,backstepping --frontier --out ${CLI_WORK_DIR}/compare_frontier)

# ---- the quarter and the full car ---------------------------------------------------------------
# Every shipped scenario of scenarios/quarter and scenarios/full runs to the end (exit 0) with the
# model's columns in its CSV and the model named in summary.json; the loop asserts it found files.
add_test(NAME cli.vehicle_model_scenarios_run
  COMMAND ${SUSPSIM_BASH} -c [=[
    set -u
    cli="$1"; scenarios="$2"; dir="$3/vehicle_models"
    rm -rf "$dir"
    n=0
    for model in quarter full; do
      for f in "$scenarios/$model"/*.toml; do
        [ -f "$f" ] || continue
        out="$dir/$model/$(basename "$f" .toml)"
        "$cli" run "$f" --out "$out" -q 2>/dev/null || { echo "$f exited $?"; exit 1; }
        grep -q "\"model\": \"$model\"" "$out/summary.json" || { echo "$f: no model"; exit 1; }
        header=$(head -n 1 "$out/trajectory.csv")
        case "$model" in
          quarter) want="t_s,z_s_m,z_s_dot_m_per_s,z_u_m,z_u_dot_m_per_s,z_s_ddot_m_per_s2" ;;
          full) want="t_s,z_s_m,z_s_dot_m_per_s,theta_rad,theta_dot_rad_per_s,phi_rad" ;;
        esac
        case "$header" in "$want"*) ;; *) echo "$f: header $header"; exit 1 ;; esac
        rows=$(($(wc -l < "$out/trajectory.csv") - 1))
        [ "$rows" -gt 1000 ] || { echo "$f: $rows rows"; exit 1; }
        n=$((n + 1))
      done
    done
    [ "$n" -ge 6 ] || { echo "found $n scenario files, expected at least 6"; exit 1; }
    echo "ok: $n"
  ]=] _ ${SUSPSIM_CLI} ${PROJECT_SOURCE_DIR}/scenarios ${CLI_WORK_DIR})
set_tests_properties(cli.vehicle_model_scenarios_run PROPERTIES TIMEOUT 120 LABELS cli)
suspsim_cli_test(vehicle_model_no_html 2 "--html: available for the half car only"
                 -- ${SUSPSIM_CLI} run ${PROJECT_SOURCE_DIR}/scenarios/quarter/bump.toml --html
                    --out ${CLI_WORK_DIR}/vehicle_no_html)
suspsim_cli_test(vehicle_model_law_not_yet 2
                 "controller.kind: \"lqr\" is not available for plant.model = \"full\" yet"
                 -- ${SUSPSIM_CLI} run ${PROJECT_SOURCE_DIR}/scenarios/full/bump.toml --controller lqr)
