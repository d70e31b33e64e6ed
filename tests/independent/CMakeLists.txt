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
