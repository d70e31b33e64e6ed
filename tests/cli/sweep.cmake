# `suspsim sweep` on the command line (included from tests/cli/CMakeLists.txt, which defines
# SUSPSIM_BASH, SUSPSIM_CLI, EXPECT_EXIT and CLI_WORK_DIR), on studies/quick.toml (8 runs x 6
# cases of 2 s):
#  - 1 and 2 threads give the same runs.csv (sorted at the end: byte for byte);
#  - mpirun -np 1 and -np 2 give the same runs.csv as the threads (when mpirun is found);
#  - a study stopped midway (--stop-after, then a torn line appended, as a kill leaves it) or
#    killed by SIGKILL, then resumed, ends with the same runs.csv as an uninterrupted one;
#  - every broken study of tests/studies_bad exits 2 with exactly its "# expect:" message and
#    runs nothing; an existing runs.csv without --resume is refused;
#  - --keep-trajectories writes trajectories.h5 (read back by tests/python/test_hdf5.py), none
#    when the study stops early, and is refused with --resume and several MPI ranks.

set(SUSPSIM_QUICK_STUDY ${PROJECT_SOURCE_DIR}/studies/quick.toml)
set(SUSPSIM_BAD_STUDY_DIR ${PROJECT_SOURCE_DIR}/tests/studies_bad)

suspsim_cli_test(sweep_help 0 "--out" "--draws" "--threads" "--resume" "--keep-trajectories"
                 "!--stop-after"
                 -- ${SUSPSIM_CLI} sweep --help)

# The uninterrupted reference run, with figures (when gnuplot is there) and every file.
add_test(NAME cli.sweep.reference
  COMMAND ${SUSPSIM_BASH} -c [=[
    set -u
    cli="$1"; study="$2"; dir="$3/sweep_ref"
    rm -rf "$dir"
    "$cli" sweep "$study" --out "$dir" --threads 2 -q || { echo "sweep exited $?"; exit 1; }
    for f in runs.csv summary.md summary.json study.toml scenario.toml; do
      test -s "$dir/$f" || { echo "no $f"; exit 1; }
    done
    rows=$(($(wc -l < "$dir/runs.csv") - 1))
    [ "$rows" -eq 48 ] || { echo "runs.csv has $rows rows, expected 8 runs x 6 cases"; exit 1; }
    head -n 1 "$dir/runs.csv" | grep -q '^run,draw,controller,fault,status,t_end_s,cause,road.amplitude_m,plant.truth.sprung_mass_kg,' \
      || { echo "bad header"; exit 1; }
    grep -q '"share_left_envelope"' "$dir/summary.json" || { echo "no shares"; exit 1; }
    grep -q '| afppf | on |' "$dir/summary.md" || { echo "no afppf row"; exit 1; }
    if command -v gnuplot > /dev/null; then
      for f in boxplots histograms worst_runs; do
        test -s "$dir/figures/$f.png" || { echo "no figures/$f.png"; exit 1; }
        test -s "$dir/figures/$f.svg" || { echo "no figures/$f.svg"; exit 1; }
      done
    fi
    if find "$dir" -name '*.tmp*' | grep -q .; then echo "temporary file left"; exit 1; fi
    echo ok
  ]=] _ ${SUSPSIM_CLI} ${SUSPSIM_QUICK_STUDY} ${CLI_WORK_DIR})
set_tests_properties(cli.sweep.reference PROPERTIES TIMEOUT 120 LABELS "cli;sweep" FIXTURES_SETUP sweep_ref)

add_test(NAME cli.sweep.threads_1_equals_2
  COMMAND ${SUSPSIM_BASH} -c [=[
    set -u
    cli="$1"; study="$2"; dir="$3/sweep_threads1"
    rm -rf "$dir"
    "$cli" sweep "$study" --out "$dir" --threads 1 --no-figures -q || { echo "exit $?"; exit 1; }
    cmp "$dir/runs.csv" "$3/sweep_ref/runs.csv" || { echo "1 thread differs from 2"; exit 1; }
    cmp "$dir/summary.json" "$3/sweep_ref/summary.json" || { echo "summary differs"; exit 1; }
    echo ok
  ]=] _ ${SUSPSIM_CLI} ${SUSPSIM_QUICK_STUDY} ${CLI_WORK_DIR})
set_tests_properties(cli.sweep.threads_1_equals_2 PROPERTIES TIMEOUT 120 LABELS "cli;sweep" FIXTURES_REQUIRED sweep_ref)

find_program(SUSPSIM_MPIRUN NAMES mpirun mpiexec)
if(SUSPSIM_MPIRUN AND MPI_CXX_FOUND)
  add_test(NAME cli.sweep.mpi_1_equals_2
    COMMAND ${SUSPSIM_BASH} -c [=[
      set -u
      cli="$1"; study="$2"; work="$3"; mpirun="$4"
      export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
      mpi=("$mpirun" --oversubscribe --mca btl self,vader)
      for np in 1 2; do
        dir="$work/sweep_mpi$np"; rm -rf "$dir"
        "${mpi[@]}" -np $np "$cli" sweep "$study" --out "$dir" --threads 1 --no-figures \
          > "$dir.log" 2>&1 || { cat "$dir.log"; echo "mpirun -np $np exited $?"; exit 1; }
        cmp "$dir/runs.csv" "$work/sweep_ref/runs.csv" || { echo "-np $np differs"; exit 1; }
      done
      grep -q "1 thread x 2 processes" "$work/sweep_mpi2.log" || { cat "$work/sweep_mpi2.log"; echo "not 2 ranks"; exit 1; }
      # the trajectories of other ranks' runs are not gathered: refused before anything runs
      dir="$work/sweep_mpi_keep"; rm -rf "$dir"
      "${mpi[@]}" -np 2 "$cli" sweep "$study" --out "$dir" --threads 1 --keep-trajectories \
        > "$dir.log" 2>&1
      code=$?; [ $code -eq 2 ] || { cat "$dir.log"; echo "-np 2 --keep-trajectories exited $code"; exit 1; }
      grep -q "keep-trajectories with 2 MPI ranks" "$dir.log" || { cat "$dir.log"; exit 1; }
      test -e "$dir" && { echo "created $dir"; exit 1; }
      echo ok
    ]=] _ ${SUSPSIM_CLI} ${SUSPSIM_QUICK_STUDY} ${CLI_WORK_DIR} ${SUSPSIM_MPIRUN})
  set_tests_properties(cli.sweep.mpi_1_equals_2 PROPERTIES TIMEOUT 120 LABELS "cli;sweep" FIXTURES_REQUIRED sweep_ref)
  if(SUSPSIM_SANITIZE)
    # Open MPI's dlopen()ed components leave allocations at exit that LeakSanitizer cannot
    # even name (<unknown module>), so no suppression file matches them. Leaks stay checked
    # for our own sweep code by every other sweep test, which runs the same engine.
    set_tests_properties(cli.sweep.mpi_1_equals_2 PROPERTIES ENVIRONMENT
      "ASAN_OPTIONS=detect_leaks=0:strict_string_checks=1:detect_stack_use_after_return=1")
  endif()
endif()

# Stopped after 3 runs (exit 3), a torn row appended as a kill mid-write leaves it, resumed.
add_test(NAME cli.sweep.resume_after_stop
  COMMAND ${SUSPSIM_BASH} -c [=[
    set -u
    cli="$1"; study="$2"; dir="$3/sweep_resume"
    rm -rf "$dir"
    "$cli" sweep "$study" --out "$dir" --threads 2 --no-figures -q --stop-after 3
    code=$?; [ $code -eq 3 ] || { echo "--stop-after exited $code, expected 3"; exit 1; }
    rows=$(($(wc -l < "$dir/runs.csv") - 1))
    [ "$rows" -eq 18 ] || { echo "$rows rows after 3 runs, expected 18"; exit 1; }
    test -e "$dir/summary.json" && { echo "summary written by a stopped study"; exit 1; }
    printf '7,3,passive,on,reached_' >> "$dir/runs.csv"
    "$cli" sweep "$study" --out "$dir" --threads 2 --no-figures --resume > "$dir.log" 2>&1 \
      || { cat "$dir.log"; echo "resume exited $?"; exit 1; }
    grep -q "5 to do (3 done before)" "$dir.log" || { cat "$dir.log"; echo "not resumed"; exit 1; }
    grep -q "dropped 1 torn" "$dir.log" || { cat "$dir.log"; echo "torn row not dropped"; exit 1; }
    cmp "$dir/runs.csv" "$3/sweep_ref/runs.csv" || { echo "resumed runs.csv differs"; exit 1; }
    cmp "$dir/summary.json" "$3/sweep_ref/summary.json" || { echo "summary differs"; exit 1; }
    # resuming a finished study does nothing and changes nothing
    "$cli" sweep "$study" --out "$dir" --no-figures --resume -q || { echo "exit $?"; exit 1; }
    cmp "$dir/runs.csv" "$3/sweep_ref/runs.csv" || { echo "changed by a second resume"; exit 1; }
    echo ok
  ]=] _ ${SUSPSIM_CLI} ${SUSPSIM_QUICK_STUDY} ${CLI_WORK_DIR})
set_tests_properties(cli.sweep.resume_after_stop PROPERTIES TIMEOUT 120 LABELS "cli;sweep" FIXTURES_REQUIRED sweep_ref)

# Killed by SIGKILL once some rows exist (40 draws x 2 amplitudes, one thread), then resumed:
# the same runs.csv as an uninterrupted study of 40 draws.
add_test(NAME cli.sweep.resume_after_kill
  COMMAND ${SUSPSIM_BASH} -c [=[
    set -u
    cli="$1"; study="$2"; work="$3"
    full="$work/sweep_kill_full"; dir="$work/sweep_kill"
    rm -rf "$full" "$dir"
    "$cli" sweep "$study" --out "$full" --draws 40 --threads 2 --no-figures -q \
      || { echo "uninterrupted exited $?"; exit 1; }
    "$cli" sweep "$study" --out "$dir" --draws 40 --threads 1 --no-figures -q &
    pid=$!
    for i in $(seq 1 600); do
      [ -f "$dir/runs.csv" ] && [ "$(wc -l < "$dir/runs.csv")" -gt 60 ] && break
      sleep 0.05
    done
    kill -KILL $pid 2>/dev/null; wait $pid 2>/dev/null
    rows=$(($(wc -l < "$dir/runs.csv") - 1))
    echo "killed with $rows rows"
    "$cli" sweep "$study" --out "$dir" --draws 40 --threads 2 --no-figures --resume -q \
      || { echo "resume exited $?"; exit 1; }
    cmp "$dir/runs.csv" "$full/runs.csv" || { echo "resumed runs.csv differs"; exit 1; }
    echo ok
  ]=] _ ${SUSPSIM_CLI} ${SUSPSIM_QUICK_STUDY} ${CLI_WORK_DIR})
set_tests_properties(cli.sweep.resume_after_kill PROPERTIES TIMEOUT 180 LABELS "cli;sweep")

add_test(NAME cli.sweep.existing_out_needs_resume
  COMMAND ${SUSPSIM_BASH} -c [=[
    set -u
    cli="$1"; expect="$2"; study="$3"; dir="$4/sweep_exists"
    rm -rf "$dir"; mkdir -p "$dir"; printf 'keep\n' > "$dir/runs.csv"
    "$expect" 2 "runs.csv exists; allowed: --resume" -- "$cli" sweep "$study" --out "$dir" || exit 1
    [ "$(cat "$dir/runs.csv")" = "keep" ] || { echo "runs.csv was changed"; exit 1; }
    "$expect" 2 "written by another study" -- "$cli" sweep "$study" --out "$dir" --resume || exit 1
    echo ok
  ]=] _ ${SUSPSIM_CLI} ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.sh ${SUSPSIM_QUICK_STUDY}
       ${CLI_WORK_DIR})
set_tests_properties(cli.sweep.existing_out_needs_resume PROPERTIES
                     TIMEOUT 60 LABELS "cli;sweep")

# --keep-trajectories: trajectories.h5 beside runs.csv; a study stopped early (--stop-after)
# leaves neither it nor its temporary; with --resume it is refused (exit 2) before anything runs.
add_test(NAME cli.sweep.keep_trajectories
  COMMAND ${SUSPSIM_BASH} -c [=[
    set -u
    cli="$1"; expect="$2"; study="$3"; work="$4"
    dir="$work/sweep_keep"; rm -rf "$dir"
    "$cli" sweep "$study" --out "$dir" --threads 2 --no-figures --keep-trajectories > "$dir.log" \
      2>&1 || { cat "$dir.log"; echo "sweep exited $?"; exit 1; }
    test -s "$dir/trajectories.h5" || { echo "no trajectories.h5"; exit 1; }
    grep -q "trajectories.h5" "$dir.log" || { cat "$dir.log"; echo "not reported"; exit 1; }
    cmp "$dir/runs.csv" "$work/sweep_ref/runs.csv" || { echo "runs.csv differs"; exit 1; }
    if find "$dir" -name '*.tmp*' | grep -q .; then echo "temporary file left"; exit 1; fi
    stopped="$work/sweep_keep_stopped"; rm -rf "$stopped"
    "$cli" sweep "$study" --out "$stopped" --threads 2 --no-figures -q --keep-trajectories \
      --stop-after 2
    code=$?; [ $code -eq 3 ] || { echo "--stop-after exited $code, expected 3"; exit 1; }
    ls -A "$stopped" | grep -q trajectories && { echo "stopped: $(ls -A "$stopped")"; exit 1; }
    "$expect" 2 "--keep-trajectories with --resume" "allowed: " -- \
      "$cli" sweep "$study" --out "$stopped" --resume --keep-trajectories -q || exit 1
    rows=$(($(wc -l < "$stopped/runs.csv") - 1))
    [ "$rows" -eq 12 ] || { echo "the refused resume changed runs.csv: $rows rows"; exit 1; }
    echo ok
  ]=] _ ${SUSPSIM_CLI} ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.sh ${SUSPSIM_QUICK_STUDY}
       ${CLI_WORK_DIR})
set_tests_properties(cli.sweep.keep_trajectories PROPERTIES TIMEOUT 120 LABELS "cli;sweep"
                     FIXTURES_REQUIRED sweep_ref)

file(GLOB SUSPSIM_BAD_STUDIES CONFIGURE_DEPENDS ${SUSPSIM_BAD_STUDY_DIR}/*.toml)
if(NOT SUSPSIM_BAD_STUDIES)
  message(FATAL_ERROR "no bad studies (tests/studies_bad/*.toml) found: the loop below would add no test")
endif()
foreach(study IN LISTS SUSPSIM_BAD_STUDIES)
  get_filename_component(stem ${study} NAME_WE)
  add_test(NAME cli.sweep.bad.${stem}
    COMMAND ${SUSPSIM_BASH} -c [=[
      set -u
      cli="$1"; file="$2"; dir="$3"
      rm -rf "$dir"
      expected="suspsim sweep: $(dirname "$file")/$(head -n 1 "$file" | sed 's/^# expect: //')"
      out=$("$cli" sweep "$file" --out "$dir" 2>&1); code=$?
      [ $code -eq 2 ] || { echo "exit $code, expected 2: $out"; exit 1; }
      [ "$out" = "$expected" ] || { printf 'got:      %s\nexpected: %s\n' "$out" "$expected"; exit 1; }
      test -e "$dir" && { echo "created $dir"; exit 1; }
      echo ok
    ]=] _ ${SUSPSIM_CLI} ${study} ${CLI_WORK_DIR}/sweep_bad_${stem})
  set_tests_properties(cli.sweep.bad.${stem} PROPERTIES TIMEOUT 60 LABELS "cli;sweep")
endforeach()

# A study of the full car: runs.csv with the model's per-corner metrics, the summaries, the
# figures skipped with a notice (they are the half car's); --html and --keep-trajectories are
# refused with exit 2 and no output folder.
add_test(NAME cli.sweep.full_car
  COMMAND ${SUSPSIM_BASH} -c [=[
    set -u
    cli="$1"; src="$2"; work="$3/sweep_full"
    rm -rf "$work"; mkdir -p "$work"
    cat > "$work/study.toml" <<TOML
name = "full-car"
scenario = "$src/scenarios/full/one_sided_bump_corner_fault.toml"
controllers = ["passive", "back-ppf"]
faults = ["on"]
draws = 2
[set]
"simulation.duration_s" = 1.0
[[vary]]
key = "plant.truth.sprung_mass_kg"
apply = "scale"
uniform = { min = 0.9, max = 1.1 }
TOML
    "$cli" sweep "$work/study.toml" --out "$work/out" --threads 2 2> "$work/err" \
      || { echo "sweep exited $?"; cat "$work/err"; exit 1; }
    rows=$(($(wc -l < "$work/out/runs.csv") - 1))
    [ "$rows" -eq 4 ] || { echo "runs.csv has $rows rows, expected 2 runs x 2 cases"; exit 1; }
    head -n 1 "$work/out/runs.csv" | grep -q ',peak_rsd_fl@' || { echo "no per-corner RSD"; exit 1; }
    head -n 1 "$work/out/runs.csv" | grep -q ',rms_phi_ddot_rad_per_s2@' || { echo "no roll"; exit 1; }
    grep -q '| back-ppf | on |' "$work/out/summary.md" || { echo "no back-ppf row"; exit 1; }
    grep -q 'figures skipped: the sweep figures are drawn for the half car only' "$work/err" \
      || { echo "no figures notice"; cat "$work/err"; exit 1; }
    test ! -e "$work/out/figures/boxplots.png" || { echo "figures drawn"; exit 1; }
    for flag in --html --keep-trajectories; do
      "$cli" sweep "$work/study.toml" --out "$work/refused" $flag 2> "$work/err"
      status=$?
      [ "$status" -eq 2 ] || { echo "$flag: exit $status, expected 2"; exit 1; }
      grep -q -e "$flag: available for the half car only" "$work/err" \
        || { echo "$flag: message"; cat "$work/err"; exit 1; }
      test ! -e "$work/refused" || { echo "$flag: output written"; exit 1; }
    done
  ]=] bash ${SUSPSIM_CLI} ${PROJECT_SOURCE_DIR} ${CLI_WORK_DIR})
