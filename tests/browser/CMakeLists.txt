# The HTML report in a real browser: Debian's Chromium, driven by playwright-core (web/), on
# report.html of `suspsim paper`, of a run and a study whose texts look like markup, and of
# `suspsim compare`.
# scripts/setup.sh installs all three; a build that is to be checked (SUSPSIM_WERROR, as in CI)
# refuses to configure without them rather than skip the test.
find_program(SUSPSIM_NODE node)
find_program(SUSPSIM_CHROMIUM chromium)
set(_playwright ${PROJECT_SOURCE_DIR}/web/node_modules/playwright-core/package.json)
if(SUSPSIM_NODE AND SUSPSIM_CHROMIUM AND EXISTS ${_playwright} AND SUSPSIM_HTML_ASSETS_PRESENT)
  add_test(NAME browser.report
    COMMAND ${SUSPSIM_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/report_test.mjs
      --web ${PROJECT_SOURCE_DIR}/web --suspsim $<TARGET_FILE:suspsim_cli>
      --source ${PROJECT_SOURCE_DIR}
      --work ${CMAKE_CURRENT_BINARY_DIR}/report)
  set_tests_properties(browser.report PROPERTIES TIMEOUT 300 LABELS browser
    ENVIRONMENT "SUSPSIM_CHROMIUM=${SUSPSIM_CHROMIUM}")
elseif(SUSPSIM_WERROR)
  message(FATAL_ERROR "the browser test needs node, chromium and web/node_modules "
                      "(playwright-core, uplot): run scripts/setup.sh")
else()
  message(STATUS "browser test skipped: node, chromium or web/node_modules missing "
                 "(scripts/setup.sh installs them)")
endif()
