# The HTML report's browser code, embedded into the library at build time so that report.html
# works offline: uPlot (from the npm registry, installed by scripts/setup.sh into web/node_modules)
# and suspsim's own script and styles (web/src). Without web/node_modules the library is built
# without the report; `--html` then says how to get it.
#
# Defines suspsim_html_assets_source: the generated .cc to add to the report layer.

set(_web ${PROJECT_SOURCE_DIR}/web)
set(_assets
  UPLOT_JS ${_web}/node_modules/uplot/dist/uPlot.iife.min.js
  UPLOT_CSS ${_web}/node_modules/uplot/dist/uPlot.min.css
  REPORT_JS ${_web}/src/report.js
  REPORT_CSS ${_web}/src/report.css)

set(SUSPSIM_HTML_ASSETS_PRESENT true)
set(_delimiter ")suspsim_asset\"")
while(_assets)
  list(POP_FRONT _assets _name _file)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_file})
  if(EXISTS ${_file})
    file(READ ${_file} ${_name})
    string(FIND "${${_name}}" "${_delimiter}" _at)
    if(NOT _at EQUAL -1)
      message(FATAL_ERROR "${_file} contains the raw-string delimiter ${_delimiter}")
    endif()
    string(FIND "${${_name}}" "</script" _at)
    if(NOT _at EQUAL -1 AND _name MATCHES "_JS$")
      message(FATAL_ERROR "${_file} contains </script: it cannot be inlined into a page")
    endif()
  else()
    set(${_name} "")
    set(SUSPSIM_HTML_ASSETS_PRESENT false)
    message(STATUS "HTML report: ${_file} not found (run scripts/setup.sh); built without --html")
  endif()
endwhile()
if(SUSPSIM_HTML_ASSETS_PRESENT)
  file(READ ${_web}/node_modules/uplot/package.json _uplot_package)
  string(JSON SUSPSIM_UPLOT_VERSION GET "${_uplot_package}" version)
  message(STATUS "HTML report: uPlot ${SUSPSIM_UPLOT_VERSION}")
else()
  set(SUSPSIM_UPLOT_VERSION "")
endif()
set(suspsim_html_assets_source ${PROJECT_BINARY_DIR}/generated/html_assets.cc)
configure_file(${PROJECT_SOURCE_DIR}/src/report/html_assets.cc.in ${suspsim_html_assets_source}
               @ONLY)
