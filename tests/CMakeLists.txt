# One test executable per source folder; tests mirror src/.
# No LTO for the tests: they link the libraries' plain code (the root CMakeLists.txt makes
# fat LTO objects); the CLI and the Python module they run stay LTO-built.
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION_RELEASE OFF)
# The test code itself at -O1 (it comes after -O3 and wins): it checks, the libraries it links
# do the work. Measured: sim/modes_test.cpp 10.7 s -> 8.7 s, plugin/plugin_test.cpp 3.8 s both.
add_compile_options($<$<CONFIG:Release>:-O1>)
# Under the sanitizers the test code at -O0: it compiles 2.6 times faster (test_map's unity
# batch 56 s -> 21 s), and the sanitized libraries it links stay at the tree's -O1.
if(STICKSLIP_SANITIZE)
  add_compile_options(-O0)
endif()
function(stickslip_test_dir dir)
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
  if(NOT test_sources)
    return()
  endif()
  add_executable(test_${dir} ${test_sources})
  target_link_libraries(test_${dir} PRIVATE ${ARGN} GTest::gtest_main)
  # GoogleTest's header once per test executable rather than once per test file.
  target_precompile_headers(test_${dir} PRIVATE <gtest/gtest.h>)
  target_compile_definitions(test_${dir} PRIVATE
    STICKSLIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    STICKSLIP_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(test_${dir} WORKING_DIRECTORY ${PROJECT_BINARY_DIR} DISCOVERY_TIMEOUT 60)
  add_dependencies(test_${dir} stickslip_test_plugins)
endfunction()

# Test plugins (tests/plugins): the discrete PI every front end must run alike, one bad
# plugin per way of going wrong, and one that goes wrong in some map cells only. Built into build/test-plugins/.
function(stickslip_test_plugin name source)
  add_library(${name} MODULE ${CMAKE_CURRENT_SOURCE_DIR}/plugins/${source})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src/include)
  set_target_properties(${name} PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/test-plugins
                        C_VISIBILITY_PRESET hidden)
  target_compile_definitions(${name} PRIVATE ${ARGN})
  # A user's plugin is not built with our sanitizers: bad_crash.so must really crash, not stop
  # in UBSan's null check, for the crash guard to be tested.
  set_target_properties(${name} PROPERTIES COMPILE_OPTIONS "" LINK_OPTIONS "")
  list(APPEND stickslip_test_plugins ${name})
  set(stickslip_test_plugins ${stickslip_test_plugins} PARENT_SCOPE)
endfunction()
stickslip_test_plugin(discrete_pi discrete_pi.c)
stickslip_test_plugin(flaky flaky.c)  # fails in some map cells only
stickslip_test_plugin(discrete_pi_abi1 discrete_pi.c OLD_ABI)  # built for controller ABI 1
stickslip_test_plugin(wob_hold wob_hold.c)  # an autodriller
stickslip_test_plugin(bad_command wob_hold.c BAD_COMMAND)
set(bad_kinds none abi null_entry no_step refuse fail_step nan crash abort libc_crash)
foreach(i RANGE 9)
  list(GET bad_kinds ${i} kind)
  stickslip_test_plugin(bad_${kind} bad_plugins.c BAD_KIND=${i})
endforeach()
add_custom_target(stickslip_test_plugins DEPENDS ${stickslip_test_plugins})

stickslip_test_dir(run stickslip_run)
stickslip_test_dir(sim stickslip_sim)
stickslip_test_dir(bits stickslip_io)
stickslip_test_dir(paper stickslip_paper)
stickslip_test_dir(io stickslip_io stickslip_paper stickslip_map)
stickslip_test_dir(plugin stickslip_io stickslip_map)
if(TARGET test_plugin)
  add_dependencies(test_plugin stickslip)  # the CLI tests run the built binary
endif()
# The README's own-controller example: the stickslip target builds its plugin, and it runs.
add_test(NAME plugin_example COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plugin/example_plugin_test.sh
         ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_COMMAND})
set_tests_properties(plugin_example PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
stickslip_test_dir(tune stickslip_tune)
stickslip_test_dir(cli stickslip_io)
if(TARGET test_cli)
  add_dependencies(test_cli stickslip)  # runs the built binary
  if(STICKSLIP_RENDER)
    target_link_libraries(test_cli PRIVATE stickslip_video stickslip_render)
    target_compile_definitions(test_cli PRIVATE STICKSLIP_HAVE_RENDER=1)
  endif()
endif()
# Fault injection against the built binary (file-size limits, unwritable folders, signals).
stickslip_test_dir(fault stickslip_io)
# The explorer (tests/explore): the module's number formatting against GCC's, `stickslip
# explore`'s folder and refusals; with the module built, its metrics against the CLI's on every
# shipped scenario (Node) and the page in headless Chromium (chromedriver, python3-selenium).
stickslip_test_dir(explore stickslip_explore)
target_include_directories(test_explore PRIVATE ${PROJECT_SOURCE_DIR}/src)
if(STICKSLIP_EXPLORER_MODULE)
  target_compile_definitions(test_explore PRIVATE STICKSLIP_EXPLORER_MODULE_BUILT=1)
else()
  target_compile_definitions(test_explore PRIVATE STICKSLIP_EXPLORER_MODULE_BUILT=0)
endif()
if(STICKSLIP_EXPLORER_MODULE)
  find_program(STICKSLIP_NODE node)
  if(STICKSLIP_NODE)
    add_test(NAME explore_wasm_metrics
             COMMAND ${STICKSLIP_NODE} --no-experimental-fetch ${CMAKE_CURRENT_SOURCE_DIR}/explore/wasm_metrics_test.js
                     ${STICKSLIP_EXPLORER_KIT}/wasm/stickslip_core.js $<TARGET_FILE:stickslip> ${PROJECT_SOURCE_DIR}
                     ${PROJECT_BINARY_DIR}/explore-test/wasm)
    set_tests_properties(explore_wasm_metrics PROPERTIES TIMEOUT 600)
  endif()
  if(EXISTS /usr/bin/chromedriver AND EXISTS /usr/bin/python3)
    add_test(NAME explore_browser
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/explore/browser_test.py $<TARGET_FILE:stickslip>
                     ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/explore-test/browser)
    set_tests_properties(explore_browser PROPERTIES TIMEOUT 600)
  endif()
endif()
if(TARGET test_fault)
  add_dependencies(test_fault stickslip)
  if(STICKSLIP_RENDER)
    target_link_libraries(test_fault PRIVATE stickslip_video stickslip_render)
    target_compile_definitions(test_fault PRIVATE STICKSLIP_HAVE_RENDER=1)
  endif()
endif()
if(STICKSLIP_RENDER)
  # Which libraries each command loads: no OSMesa or FFmpeg for the commands that draw nothing
  # (issue 11); the module found beside the executable and after `cmake --install`.
  add_test(NAME cli_lazy_loading
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/lazy_loading_test.sh $<TARGET_FILE:stickslip>
                   ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_COMMAND})
  set_tests_properties(cli_lazy_loading PROPERTIES TIMEOUT 300)
endif()
# The man pages made from the --help texts (src/cli/make_man_pages.sh).
if(STICKSLIP_MAN_DIR)
  add_test(NAME man_pages COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/man_pages_test.sh $<TARGET_FILE:stickslip>
           ${STICKSLIP_MAN_DIR})
endif()
stickslip_test_dir(map stickslip_map)
stickslip_test_dir(batch stickslip_map)  # the SIMD lanes against simulate on the shipped maps
if(TARGET test_map)
  add_dependencies(test_map stickslip)  # the CLI tests run the built binary
  if(STICKSLIP_RENDER)
    target_compile_definitions(test_map PRIVATE STICKSLIP_HAVE_RENDER=1)  # `stickslip map` exists
  endif()
endif()
if(STICKSLIP_RENDER)
  # A real single-node Slurm cluster runs a map as an array job (issue 8 §5). Skips (77)
  # unless root with slurmctld, slurmd and munge installed; not under the sanitizers.
  add_test(NAME map_slurm_cluster
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/map/slurm_cluster_test.sh $<TARGET_FILE:stickslip>
                   ${CMAKE_CURRENT_SOURCE_DIR}/map/fixtures)
  set_tests_properties(map_slurm_cluster PROPERTIES LABELS no-sanitizer SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
if(STICKSLIP_RENDER)
  stickslip_test_dir(render stickslip_render)
  stickslip_test_dir(video stickslip_video)
  stickslip_test_dir(report stickslip_report)
  if(TARGET test_report)
    add_dependencies(test_report stickslip)  # runs the built binary
  endif()
  stickslip_test_dir(lesson stickslip_lesson stickslip_report)
  if(TARGET test_lesson)
    add_dependencies(test_lesson stickslip)  # runs the built binary
  endif()
  stickslip_test_dir(check stickslip_check)
  # The editors' JSON Schemas (docs/schemas.md): the committed ones are generated, `stickslip
  # schema` prints them, the shipped files and fixtures validate, and on the fuzz corpus the
  # schemas and the loaders agree but for the rules only a loader checks (Debian's python3-jsonschema).
  stickslip_test_dir(schema stickslip_drawn_schemas)
  if(TARGET test_schema)
    add_dependencies(test_schema stickslip)  # runs the built binary
  endif()
  add_executable(schema_verdicts ${CMAKE_CURRENT_SOURCE_DIR}/schema/schema_verdicts.cpp)
  target_link_libraries(schema_verdicts PRIVATE stickslip_report stickslip_map)
  if(EXISTS /usr/bin/python3)
    add_test(NAME schema_validate COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/schema/validate.py
             ${PROJECT_SOURCE_DIR} $<TARGET_FILE:schema_verdicts> ${PROJECT_BINARY_DIR}/test-schema)
    set_tests_properties(schema_validate PROPERTIES TIMEOUT 120)
  endif()
  if(TARGET test_check)
    add_dependencies(test_check stickslip)  # runs the built binary
  endif()
  # Dogfood: the shipped scenarios against the committed baselines (docs/check.md: regenerate with --update).
  add_test(NAME CheckShippedScenarios
           COMMAND stickslip check ${PROJECT_SOURCE_DIR}/tests/check/paper.json
                   --baseline ${PROJECT_SOURCE_DIR}/tests/check/baseline
                   --out ${PROJECT_BINARY_DIR}/check-diff --junit ${PROJECT_BINARY_DIR}/check-report.xml)
  # The seven controllers on the string: the industrial loops' metrics, stills and page.
  add_test(NAME CheckShippedStringScenarios
           COMMAND stickslip check ${PROJECT_SOURCE_DIR}/tests/check/string.json
                   --baseline ${PROJECT_SOURCE_DIR}/tests/check/string-baseline
                   --out ${PROJECT_BINARY_DIR}/check-string-diff)
endif()

# The Python module: pytest, `pip install .` offline into a virtual environment, and the worked
# notebook executed headless (Debian's python3-pytest, python3-venv, jupyter-nbconvert).
if(STICKSLIP_PYTHON)
  set(python_env PYTHONPATH=${PROJECT_BINARY_DIR}/python STICKSLIP_BINARY_DIR=${PROJECT_BINARY_DIR}
      PYTHONDONTWRITEBYTECODE=1 MPLBACKEND=Agg)
  add_test(NAME python_pytest COMMAND ${STICKSLIP_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
           ${CMAKE_CURRENT_SOURCE_DIR}/python)
  add_test(NAME python_pip_install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python/pip_install_test.sh
           ${STICKSLIP_PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  add_test(NAME python_notebook COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python/notebook_test.sh
           ${STICKSLIP_PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  set_tests_properties(python_pytest python_pip_install python_notebook PROPERTIES
                       ENVIRONMENT "${python_env}" LABELS python TIMEOUT 900)
endif()

# Every relative link and anchor in README.md and docs/ resolves (Python 3, no modules).
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  add_test(NAME docs_links COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_links.py ${PROJECT_SOURCE_DIR})
endif()

# The fuzz targets' seeds and regression inputs, replayed through their invariant checks
# (the targets themselves are built with clang in build-fuzz/: tests/fuzz/run.sh).
if(STICKSLIP_RENDER)
  set(fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)
  add_executable(test_fuzz_replay ${fuzz_dir}/replay_test.cpp ${fuzz_dir}/fuzz_json.cpp
                 ${fuzz_dir}/fuzz_scenario.cpp ${fuzz_dir}/fuzz_report.cpp ${fuzz_dir}/fuzz_map.cpp
                 ${fuzz_dir}/fuzz_lesson.cpp ${fuzz_dir}/fuzz_dict.cpp)
  foreach(target json scenario report map lesson dict)
    set_source_files_properties(${fuzz_dir}/fuzz_${target}.cpp PROPERTIES
      COMPILE_DEFINITIONS LLVMFuzzerTestOneInput=fuzz_${target}_input)
  endforeach()
  target_link_libraries(test_fuzz_replay PRIVATE stickslip_report stickslip_map stickslip_lesson GTest::gtest_main)
  target_compile_definitions(test_fuzz_replay PRIVATE STICKSLIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(test_fuzz_replay DISCOVERY_TIMEOUT 60)
endif()
