# An independent check of the golden paper metrics: paper_metrics.py recomputes every metric of
# tests/regression/golden/paper_metrics.csv with a Python model written from docs/model.md (not
# from src/) and fails if any value differs by more than 1e-6 (relative). It reads the paper
# scenario from scenarios/paper.toml, which is `suspsim dump paper` byte for byte. Needs
# /usr/bin/python3 with numpy and scipy (scripts/setup.sh); about 30 s of CPU.
add_test(NAME independent.paper_metrics
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/paper_metrics.py
                 --golden ${PROJECT_SOURCE_DIR}/tests/regression/golden/paper_metrics.csv
                 --scenario ${PROJECT_SOURCE_DIR}/scenarios/paper.toml)
set_tests_properties(independent.paper_metrics PROPERTIES
  TIMEOUT 400 LABELS independent
  ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")

# The Kalman filter's Riccati solution and gain (SLICOT's SB02OD) against scipy's
# solve_discrete_are on the same discrete model, to 1e-8 relative.
add_executable(kalman_design_dump kalman_design_dump.cc)
target_link_libraries(kalman_design_dump PRIVATE suspsim_core suspsim_warnings fmt::fmt)
add_test(NAME independent.kalman_gain
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/kalman_gain.py
                 $<TARGET_FILE:kalman_design_dump>)
set_tests_properties(independent.kalman_gain PROPERTIES
  TIMEOUT 120 LABELS independent ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
