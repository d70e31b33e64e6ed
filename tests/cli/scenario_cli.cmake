# Scenario files on the command line (included from tests/cli/CMakeLists.txt, which defines
# SUSPSIM_BASH, SUSPSIM_CLI, EXPECT_EXIT and CLI_WORK_DIR):
#  - every shipped scenario runs, writes its outputs, and its resolved scenario.toml dumps
#    to the same scenario;
#  - `suspsim dump paper` is scenarios/paper.toml byte for byte, and the deployment chain of
#    paper and bump is scenarios/deployment/ byte for byte;
#  - every broken file of tests/scenarios_bad exits 2 from run and dump with exactly the
#    message of its first line ("# expect: ...", {dir} = that folder) and writes nothing.

set(SUSPSIM_SCENARIO_DIR ${PROJECT_SOURCE_DIR}/scenarios)
set(SUSPSIM_BAD_SCENARIO_DIR ${PROJECT_SOURCE_DIR}/tests/scenarios_bad)

# ---- shipped scenarios ----------------------------------------------------------------------
file(GLOB SUSPSIM_SHIPPED_SCENARIOS CONFIGURE_DEPENDS ${SUSPSIM_SCENARIO_DIR}/*.toml
     ${SUSPSIM_SCENARIO_DIR}/deployment/*.toml ${SUSPSIM_SCENARIO_DIR}/quarter/*.toml
     ${SUSPSIM_SCENARIO_DIR}/full/*.toml)
if(NOT SUSPSIM_SHIPPED_SCENARIOS)
  message(FATAL_ERROR "no shipped scenarios (scenarios/*.toml) found: the loop below would add no test")
endif()
foreach(scenario IN LISTS SUSPSIM_SHIPPED_SCENARIOS)
  get_filename_component(stem ${scenario} NAME_WE)
  get_filename_component(folder ${scenario} DIRECTORY)
  if(folder MATCHES "/(deployment|quarter|full)$")
    set(stem "${CMAKE_MATCH_1}_${stem}")
  endif()
  add_test(NAME cli.scenario.run.${stem}
    COMMAND ${SUSPSIM_BASH} -c [=[
      set -u
      cli="$1"; file="$2"; dir="$3"
      rm -rf "$dir"; mkdir -p "$(dirname "$dir")"
      "$cli" run "$file" --out "$dir" --quiet || { echo "run exited $?"; exit 1; }
      for f in trajectory.csv summary.json scenario.toml; do
        test -s "$dir/$f" || { echo "no $f"; exit 1; }
      done
      "$cli" dump "$file" > "$dir/expected.toml" || { echo "dump of the file failed"; exit 1; }
      "$cli" dump "$dir/scenario.toml" > "$dir/again.toml" || { echo "dump failed"; exit 1; }
      cmp "$dir/expected.toml" "$dir/again.toml" || { echo "scenario.toml differs"; exit 1; }
      echo ok
    ]=] _ ${SUSPSIM_CLI} ${scenario} ${CLI_WORK_DIR}/scenario_run_${stem})
  set_tests_properties(cli.scenario.run.${stem} PROPERTIES TIMEOUT 120 LABELS cli)
endforeach()

add_test(NAME cli.scenario.dump_paper_is_paper_toml
  COMMAND ${SUSPSIM_BASH} -c [=[
    set -u
    mkdir -p "$(dirname "$3")"
    "$1" dump paper > "$3" || { echo "dump exited $?"; exit 1; }
    cmp "$3" "$2" || { echo "regenerate: suspsim dump paper > scenarios/paper.toml"; exit 1; }
    echo ok
  ]=] _ ${SUSPSIM_CLI} ${SUSPSIM_SCENARIO_DIR}/paper.toml ${CLI_WORK_DIR}/dump_paper.toml)
set_tests_properties(cli.scenario.dump_paper_is_paper_toml PROPERTIES
                     TIMEOUT 60 LABELS cli)

add_test(NAME cli.scenario.dump_paper_toml_is_stable
  COMMAND ${SUSPSIM_BASH} -c [=[
    set -u
    mkdir -p "$(dirname "$3")"
    "$1" dump "$2" > "$3" || { echo "dump exited $?"; exit 1; }
    cmp "$3" "$2" || exit 1
    echo ok
  ]=] _ ${SUSPSIM_CLI} ${SUSPSIM_SCENARIO_DIR}/paper.toml ${CLI_WORK_DIR}/dump_paper_file.toml)
set_tests_properties(cli.scenario.dump_paper_toml_is_stable PROPERTIES
                     TIMEOUT 60 LABELS cli)

# The deployment scenarios are generated: `suspsim dump NAME --chain deployed`.
foreach(pair IN ITEMS "paper=paper" "bump=${SUSPSIM_SCENARIO_DIR}/bump.toml")
  string(REPLACE "=" ";" pair "${pair}")
  list(GET pair 0 stem)
  list(GET pair 1 source)
  add_test(NAME cli.scenario.dump_deployed_${stem}_is_shipped
    COMMAND ${SUSPSIM_BASH} -c [=[
      set -u
      mkdir -p "$(dirname "$4")"
      "$1" dump "$2" --chain deployed > "$4" || { echo "dump exited $?"; exit 1; }
      cmp "$4" "$3" || { echo "regenerate: suspsim dump $2 --chain deployed > $3"; exit 1; }
      echo ok
    ]=] _ ${SUSPSIM_CLI} ${source} ${SUSPSIM_SCENARIO_DIR}/deployment/${stem}.toml
        ${CLI_WORK_DIR}/dump_deployed_${stem}.toml)
  set_tests_properties(cli.scenario.dump_deployed_${stem}_is_shipped PROPERTIES
                       TIMEOUT 60 LABELS cli)
endforeach()

# The options of `run` override the file's values, and the written scenario says so.
add_test(NAME cli.scenario.options_override_file
  COMMAND ${SUSPSIM_BASH} -c [=[
    set -u
    cli="$1"; file="$2"; dir="$3"
    rm -rf "$dir"
    "$cli" run "$file" --controller passive --duration 1 --gain k1=1 --quiet --out "$dir" \
      2>/dev/null && { echo "a gain for passive was accepted"; exit 1; }
    "$cli" run "$file" --controller backstepping --duration 1 --gain k1=50 --integrator rk4 \
      --quiet --out "$dir" || { echo "run exited $?"; exit 1; }
    grep -q '^kind = "backstepping"$' "$dir/scenario.toml" || { echo "kind"; exit 1; }
    grep -q '^duration_s = 1.0$' "$dir/scenario.toml" || { echo "duration"; exit 1; }
    grep -q '^integrator = "rk4"$' "$dir/scenario.toml" || { echo "integrator"; exit 1; }
    grep -q '^k1_per_s = 50.0$' "$dir/scenario.toml" || { echo "gain"; exit 1; }
    grep -q '^type = "bump"$' "$dir/scenario.toml" || { echo "road"; exit 1; }
    echo ok
  ]=] _ ${SUSPSIM_CLI} ${SUSPSIM_SCENARIO_DIR}/bump.toml ${CLI_WORK_DIR}/scenario_override)
set_tests_properties(cli.scenario.options_override_file PROPERTIES
                     TIMEOUT 60 LABELS cli)

suspsim_cli_test(scenario.run_builtin_name_positional 0 "paper / passive / fault off"
                 -- ${SUSPSIM_CLI} run paper --controller passive --fault off --duration 0.2)
suspsim_cli_test(scenario.run_scenario_option_takes_a_file 0 "bump / back-ppf / fault off"
                 -- ${SUSPSIM_CLI} run --scenario ${SUSPSIM_SCENARIO_DIR}/bump.toml
                    --duration 0.2)
suspsim_cli_test(scenario.file_excludes_scenario_option 1 "excludes"
                 -- ${SUSPSIM_CLI} run ${SUSPSIM_SCENARIO_DIR}/bump.toml --scenario paper)
suspsim_cli_test(scenario.dump_needs_a_scenario 1 "scenario"
                 -- ${SUSPSIM_CLI} dump)
suspsim_cli_test(scenario.dump_unknown_name 2 "nosuch.*neither a built-in name nor a file"
                 -- ${SUSPSIM_CLI} dump nosuch)
suspsim_cli_test(scenario.run_missing_file 2 "missing\\.toml: cannot open"
                 -- ${SUSPSIM_CLI} run ${CLI_WORK_DIR}/missing.toml)
suspsim_cli_test(scenario.help_lists_dump 0 "\n  dump " -- ${SUSPSIM_CLI} --help)

# ---- broken scenarios -----------------------------------------------------------------------
file(GLOB SUSPSIM_BAD_SCENARIOS CONFIGURE_DEPENDS ${SUSPSIM_BAD_SCENARIO_DIR}/*.toml)
if(NOT SUSPSIM_BAD_SCENARIOS)
  message(FATAL_ERROR "no bad scenarios (tests/scenarios_bad/*.toml) found: the loop below would add no test")
endif()
foreach(scenario IN LISTS SUSPSIM_BAD_SCENARIOS)
  get_filename_component(stem ${scenario} NAME_WE)
  add_test(NAME cli.scenario.bad.${stem}
    COMMAND ${SUSPSIM_BASH} -c [=[
      set -u
      cli="$1"; file="$2"; dir="$3"
      expect="$(head -n 1 "$file")"
      [[ "$expect" == "# expect: "* ]] || { echo "first line is not '# expect: ...'"; exit 1; }
      expect="${expect#\# expect: }"
      expect="${expect//\{dir\}/$(dirname "$file")}"
      rm -rf "$dir"; mkdir -p "$(dirname "$dir")"
      for cmd in run dump; do
        if [[ $cmd == run ]]; then args=(run "$file" --out "$dir/out"); else args=(dump "$file"); fi
        out="$("$cli" "${args[@]}" 2>"$dir.err")"; code=$?
        err="$(cat "$dir.err")"; rm -f "$dir.err"
        [[ $code == 2 ]] || { echo "$cmd: exit $code, expected 2: $err"; exit 1; }
        want="suspsim $cmd: $(dirname "$file")/$expect"
        [[ "$err" == "$want" ]] || { printf '%s: message\n  %s\nexpected\n  %s\n' "$cmd" "$err" "$want"; exit 1; }
        [[ -z "$out" ]] || { echo "$cmd wrote to stdout: $out"; exit 1; }
      done
      [[ ! -e "$dir" ]] || { echo "output written: $(ls -R "$dir")"; exit 1; }
      echo ok
    ]=] _ ${SUSPSIM_CLI} ${scenario} ${CLI_WORK_DIR}/scenario_bad_${stem})
  set_tests_properties(cli.scenario.bad.${stem} PROPERTIES TIMEOUT 60 LABELS cli)
endforeach()

# ---- --set and --gain: any key by its file name, the same errors as a file ------------------
add_test(NAME cli.scenario.set_and_gain_by_file_keys
  COMMAND ${SUSPSIM_BASH} -c [=[
    set -u
    cli="$1"; dir="$2"
    rm -rf "$dir"
    "$cli" run paper --controller afppf-ftc --duration 0.3 --quiet --out "$dir" \
      --gain barrier_rate_heave_per_s=3.5 --gain k1=41 \
      --set plant.truth.sprung_mass_kg=1400 --set simulation.integrator=rk4 \
      --set 'faults.heave[0].start_s=0.1' || { echo "run exited $?"; exit 1; }
    t="$dir/scenario.toml"
    grep -q '^barrier_rate_heave_per_s = 3.5$' "$t" || { echo "gain by file key"; exit 1; }
    grep -q '^k1_per_s = 41.0$' "$t" || { echo "gain by its unique start"; exit 1; }
    grep -q '^sprung_mass_kg = 1400.0$' "$t" || { echo "set number (provenance dropped)"; exit 1; }
    grep -q '^integrator = "rk4"$' "$t" || { echo "set choice"; exit 1; }
    grep -q '^start_s = 0.1$' "$t" || { echo "set in a table array"; exit 1; }
    exit 0
  ]=] _ ${SUSPSIM_CLI} ${CLI_WORK_DIR}/set_and_gain)
set_tests_properties(cli.scenario.set_and_gain_by_file_keys PROPERTIES TIMEOUT 60 LABELS cli)
suspsim_cli_test(scenario.set_unknown_key 2 "--set" "plant.truth.no_such_kg" "allowed"
                 -- ${SUSPSIM_CLI} run --set plant.truth.no_such_kg=1 --duration 0.1)
suspsim_cli_test(scenario.set_text_for_a_number 2 "plant.truth.sprung_mass_kg" "heavy"
                 -- ${SUSPSIM_CLI} run --set plant.truth.sprung_mass_kg=heavy --duration 0.1)
suspsim_cli_test(scenario.set_value_out_of_range 2 "plant.truth.sprung_mass_kg" "-5"
                 -- ${SUSPSIM_CLI} run --set plant.truth.sprung_mass_kg=-5 --duration 0.1)
suspsim_cli_test(scenario.set_malformed 2 "--set 'duration'" "KEY=VALUE"
                 -- ${SUSPSIM_CLI} run --set duration --duration 0.1)
suspsim_cli_test(scenario.gain_ambiguous_start 2 "ambiguous" "barrier_rate_heave_per_s"
                 -- ${SUSPSIM_CLI} run --controller afppf-ftc --gain barrier=1 --duration 0.1)
suspsim_cli_test(scenario.paper_set_unknown_key 2 "suspsim paper: " "no_such"
                 -- ${SUSPSIM_CLI} paper --set simulation.no_such=1 --no-figures --out
                    ${CLI_WORK_DIR}/paper_set_bad)
