# The report's front end (docs/report.md): `npm ci` installs the libraries pinned in
# report/package-lock.json into the build tree (never a browser: PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD),
# and cmake/embed_report_assets.cmake writes them, the page's script and style and the 1:110m
# land map into a C++ source of the report layer.
find_program(SIMSPACE_NPM npm REQUIRED)
find_program(SIMSPACE_NODE node REQUIRED)
set(SIMSPACE_NPM_DIR "${PROJECT_BINARY_DIR}/report_npm")
set(report_src "${PROJECT_SOURCE_DIR}/report")
set(npm_stamp "${SIMSPACE_NPM_DIR}/npm-ci.stamp")
file(MAKE_DIRECTORY "${SIMSPACE_NPM_DIR}")
add_custom_command(
  OUTPUT "${npm_stamp}"
  COMMAND ${CMAKE_COMMAND} -E copy "${report_src}/package.json" "${report_src}/package-lock.json"
          "${SIMSPACE_NPM_DIR}"
  COMMAND ${CMAKE_COMMAND} -E env PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 "${SIMSPACE_NPM}" ci
          --ignore-scripts --no-audit --no-fund --loglevel=error
  COMMAND ${CMAKE_COMMAND} -E touch "${npm_stamp}"
  WORKING_DIRECTORY "${SIMSPACE_NPM_DIR}"
  DEPENDS "${report_src}/package.json" "${report_src}/package-lock.json"
  COMMENT "npm ci: the report's front-end libraries (report/package-lock.json)"
  VERBATIM)

set(nm "${SIMSPACE_NPM_DIR}/node_modules")
# In the order of ReportAssets' fields (report_assets.hpp); '|' separates them on the way.
set(assets
    "uplot_css=${nm}/uplot/dist/uPlot.min.css"
    "page_css=${report_src}/page.css"
    "d3_array_js=${nm}/d3-array/dist/d3-array.min.js"
    "d3_geo_js=${nm}/d3-geo/dist/d3-geo.min.js"
    "topojson_js=${nm}/topojson-client/dist/topojson-client.min.js"
    "uplot_js=${nm}/uplot/dist/uPlot.iife.min.js"
    "page_js=${report_src}/page.js"
    "land_topojson=${nm}/world-atlas/land-110m.json")
string(JOIN "|" assets_arg ${assets})
set(assets_cpp "${SIMSPACE_GENERATED_DIR}/report/report_assets.cpp")
add_custom_command(
  OUTPUT "${assets_cpp}"
  COMMAND ${CMAKE_COMMAND} "-DOUTPUT=${assets_cpp}" "-DASSETS=${assets_arg}"
          -P "${PROJECT_SOURCE_DIR}/cmake/embed_report_assets.cmake"
  DEPENDS "${npm_stamp}" "${report_src}/page.js" "${report_src}/page.css"
          "${PROJECT_SOURCE_DIR}/cmake/embed_report_assets.cmake"
  COMMENT "Embedding the report's libraries, page and land map"
  VERBATIM)
target_sources(simspace_report PRIVATE "${assets_cpp}")
