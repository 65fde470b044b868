# The report a person opens, in a real headless browser: `walkmate-bench run` writes index.html,
# chromium loads it with no console message and no window error (scripts, failed loads), shows
# every row of results.json, and sorts every table by every column both ways without losing a
# row or putting one out of order (the page's self-test, on #selftest). A page that throws is
# checked first, so a checker that cannot see errors fails the test instead of passing it.
#   cmake -DBENCH=<walkmate-bench> -DCHROME=<chromium> -DSUITE=<maps/scenarios> -DWORK=<scratch dir>
#         -P report_in_browser.cmake
if(NOT CHROME)
  message(FATAL_ERROR "chromium not found: install it (scripts/install-deps.sh) and re-run cmake")
endif()
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}/out")
file(WRITE "${WORK}/broken.yaml" "version: 1\nname: broken\nmap: missing.yaml\nstart: {x: 0, y: 0, yaw: 0}\nmode: assisted\nroute: [{x: 1, y: 0}]\n")

# Loads a page headless; sets <prefix>_dom and <prefix>_console (the page's console lines).
function(load_page url prefix)
  execute_process(
    COMMAND "${CHROME}" --headless --no-sandbox --disable-gpu --disable-background-networking
      --disable-component-update --disable-sync --no-first-run --user-data-dir=${WORK}/chrome-profile
      --enable-logging=stderr --v=0 --dump-dom "${url}"
    RESULT_VARIABLE rc OUTPUT_VARIABLE dom ERROR_VARIABLE log TIMEOUT 180)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "chromium ${url}: exit ${rc}\n${log}")
  endif()
  string(REGEX MATCHALL "CONSOLE[^\n]*" console "${log}")
  set(${prefix}_dom "${dom}" PARENT_SCOPE)
  set(${prefix}_console "${console}" PARENT_SCOPE)
endfunction()

# The attribute name of the page's #report-check element (empty when absent).
function(check_attribute dom name out)
  string(REGEX MATCH "<div id=\"report-check\"[^>]*>" tag "${dom}")
  string(REGEX MATCH "${name}=\"([^\"]*)\"" m "${tag}")
  set(${out} "${CMAKE_MATCH_1}" PARENT_SCOPE)
endfunction()

# 1. The checker sees a script error, a failed load and a console message.
file(WRITE "${WORK}/throws.html" "<!DOCTYPE html><html><head><script>window.reportErrors=[];window.addEventListener('error',function(e){window.reportErrors.push(e.message||'load')},true);</script></head><body><img src='missing.png'><div id='report-check'></div><script>console.log('said something');window.addEventListener('load',function(){document.getElementById('report-check').setAttribute('data-errors',String(window.reportErrors.length))});notDefined();</script></body></html>")
load_page("file://${WORK}/throws.html" control)
check_attribute("${control_dom}" data-errors control_errors)
if(NOT control_errors EQUAL 2 OR NOT control_console)
  message(FATAL_ERROR "the checker missed the control page's errors: data-errors '${control_errors}', console '${control_console}'")
endif()

# 2. A run writes the report (a broken file, a collision, a follow walk and two seeds among its rows).
execute_process(COMMAND "${BENCH}" run "${WORK}/broken.yaml" "${SUITE}/care_home_chair_non_assisted.yaml"
    "${SUITE}/care_home_corridor_straight.yaml" "${SUITE}/follow_care_home_corner_crutch.yaml" --seeds 2 --jobs 2
    --out "${WORK}/out"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT EXISTS "${WORK}/out/index.html")
  message(FATAL_ERROR "walkmate-bench run: exit ${rc} (expected 2: one file cannot run), index.html written: "
    "${out}\n${err}")
endif()
file(READ "${WORK}/out/results.json" json)
string(JSON rows LENGTH "${json}" scenarios)

# 3. The report in the browser.
load_page("file://${WORK}/out/index.html#selftest" report)
check_attribute("${report_dom}" data-errors errors)
check_attribute("${report_dom}" data-rows-shown shown)
check_attribute("${report_dom}" data-rows-expected expected)
check_attribute("${report_dom}" data-selftest selftest)
string(REGEX MATCH "<div id=\"report-check\"[^>]*>([^<]*)</div>" m "${report_dom}")
set(listed "${CMAKE_MATCH_1}")
if(NOT errors STREQUAL "0" OR report_console)
  message(FATAL_ERROR "index.html: ${errors} window error(s): ${listed}\nconsole: ${report_console}")
endif()
if(NOT shown EQUAL rows OR NOT expected EQUAL rows)
  message(FATAL_ERROR "index.html shows ${shown} of ${expected} rows; results.json has ${rows}")
endif()
if(NOT selftest STREQUAL "ok")
  message(FATAL_ERROR "index.html sort self-test: '${selftest}'")
endif()
# Every run that ran has its section with the four plots, the follow walk its fifth.
string(REGEX MATCHALL "<svg class=\"plots\"" plots "${report_dom}")
list(LENGTH plots n_plots)
math(EXPR ran "${rows} - 1")
if(NOT n_plots EQUAL ran)
  message(FATAL_ERROR "index.html has ${n_plots} plot panels for ${ran} runs that ran")
endif()
# A picture of the page for a person to look at (the test only checks one was taken).
execute_process(
  COMMAND "${CHROME}" --headless --no-sandbox --disable-gpu --disable-background-networking
    --disable-component-update --disable-sync --no-first-run --user-data-dir=${WORK}/chrome-profile
    --hide-scrollbars --window-size=1400,2000 --screenshot=${WORK}/index.png "file://${WORK}/out/index.html"
  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET TIMEOUT 180)
set(png_bytes 0)
if(EXISTS "${WORK}/index.png")
  file(SIZE "${WORK}/index.png" png_bytes)
endif()
if(NOT rc EQUAL 0 OR png_bytes LESS 10000)
  message(FATAL_ERROR "chromium --screenshot of index.html: exit ${rc}, ${png_bytes} bytes")
endif()
message(STATUS "index.html: ${rows} rows shown, no errors, sort self-test ok, ${n_plots} runs plotted; "
  "screenshot ${WORK}/index.png")
