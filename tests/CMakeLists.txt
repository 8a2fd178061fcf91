find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(airplane_tests
  unit/aero_test.cpp
  unit/apparent_mass_test.cpp
  unit/body_test.cpp
  unit/body_lattice_test.cpp
  unit/airfoil_file_test.cpp
  unit/airfoil_polar_test.cpp
  unit/airfoil_test.cpp
  unit/airframe_test.cpp
  unit/controls_test.cpp
  unit/propulsion_test.cpp
  unit/envelope_test.cpp
  unit/atomic_file_test.cpp
  unit/avl_file_test.cpp
  unit/avl_model_test.cpp
  unit/csv_test.cpp
  unit/dynamics_test.cpp
  unit/derivatives_test.cpp
  unit/initial_file_test.cpp
  unit/inputs_test.cpp
  unit/integrate_test.cpp
  unit/json_test.cpp
  unit/limits_test.cpp
  unit/lattice_convergence_test.cpp
  unit/load_test.cpp
  unit/linearize_test.cpp
  unit/mass_test.cpp
  unit/math_test.cpp
  unit/model_file_test.cpp
  unit/drag_items_test.cpp
  unit/trim_request_test.cpp
  unit/modes_test.cpp
  unit/handling_test.cpp
  unit/rule_test.cpp
  unit/sections_test.cpp
  unit/svg_test.cpp
  unit/template_test.cpp
  unit/text_test.cpp
  unit/text_file_test.cpp
  unit/trim_test.cpp
  unit/units_test.cpp
  unit/view_test.cpp
  unit/vortex_lattice_test.cpp
  property/conservation_test.cpp
  property/long_run_test.cpp
  property/mass_properties_test.cpp
  property/trim_steady_test.cpp
  reference/atmosphere_test.cpp
  reference/avl_apparent_mass_test.cpp
  reference/avl_test.cpp
  reference/nesc_test.cpp
  reference/note_test.cpp
  reference/pilot_inputs_test.cpp
)
# ${PROJECT_SOURCE_DIR}/src: the library's private headers (the aerodynamics' panel arrays).
target_include_directories(airplane_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
# AIRPLANE_TEST_DATA_DIR (tests/data, an absolute path) is defined only for the sources that
# use it, so that the compiler cache reuses every other test's object in a clone elsewhere.
get_target_property(_airplane_test_sources airplane_tests SOURCES)
foreach(_source IN LISTS _airplane_test_sources)
  file(READ ${_source} _text)
  string(FIND "${_text}" "AIRPLANE_TEST_DATA_DIR" _at)
  if(_at GREATER -1)
    set_property(SOURCE ${_source} APPEND PROPERTY COMPILE_DEFINITIONS
                 AIRPLANE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  endif()
endforeach()
target_link_libraries(airplane_tests PRIVATE airplane::report fmt::fmt GTest::gtest_main
                      GTest::gmock airplane_warnings)
gtest_discover_tests(airplane_tests DISCOVERY_TIMEOUT 60)

# The multithreaded sweeps and studies (Study.*, Shard.*): a program of their own so that the
# ThreadSanitizer preset builds these tests alone, not the whole suite it does not run.
add_executable(airplane_thread_tests unit/study_test.cpp)
target_include_directories(airplane_thread_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(airplane_thread_tests PRIVATE airplane::airplane GTest::gtest_main
                      GTest::gmock airplane_warnings)
gtest_discover_tests(airplane_thread_tests DISCOVERY_TIMEOUT 60)

# Counts heap allocations with a replaced global operator new, so it is a program of its own.
add_executable(airplane_allocation_tests property/allocation_test.cpp)
target_include_directories(airplane_allocation_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(airplane_allocation_tests PRIVATE airplane::airplane GTest::gtest_main
                      airplane_warnings)
gtest_discover_tests(airplane_allocation_tests DISCOVERY_TIMEOUT 60)

# The bundled airfoil table is exactly what its documented generator writes.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME airfoil_table_is_generated
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/make_airfoil_table.py --check)
# So is the example's illustrative polar (examples/airfoils).
add_test(NAME example_polar_is_generated
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/make_example_polar.py --check)

# The command line, end to end (pytest): one CTest test per file of tests/cli, so that ctest -j
# runs them side by side.
file(GLOB _airplane_cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_*.py)
foreach(_file IN LISTS _airplane_cli_tests)
  get_filename_component(_name ${_file} NAME_WE)
  string(REGEX REPLACE "^test_" "cli." _name ${_name})
  add_test(NAME ${_name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${_file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  # -p no:cacheprovider and PYTHONDONTWRITEBYTECODE: pytest writes nothing into the source tree.
  set_tests_properties(${_name} PROPERTIES
                       ENVIRONMENT "AIRPLANE_BIN=$<TARGET_FILE:airplane>;PYTHONDONTWRITEBYTECODE=1")
endforeach()

# The 3-D view: the page's data against the command line's output, and the page opened in
# headless Chromium (skipped, saying so, when no Chromium is installed).
add_test(NAME view_data
         COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider -k "not browser"
                 ${CMAKE_CURRENT_SOURCE_DIR}/view
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME view_browser
         COMMAND ${Python3_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider -k browser
                 ${CMAKE_CURRENT_SOURCE_DIR}/view
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(view_data view_browser PROPERTIES
                     ENVIRONMENT "AIRPLANE_BIN=$<TARGET_FILE:airplane>;PYTHONDONTWRITEBYTECODE=1")
set_tests_properties(view_browser PROPERTIES SKIP_REGULAR_EXPRESSION "no headless Chromium")
# Its script, linted with Debian's eslint (web/view/.eslintrc.json) where eslint is installed.
# NODE_PATH: Debian's node modules, for a node that does not search /usr/share/nodejs itself.
find_program(AIRPLANE_ESLINT eslint)
if(AIRPLANE_ESLINT)
  # (eslint 6 wants the files it lints below its working directory.)
  add_test(NAME view_lint COMMAND ${AIRPLANE_ESLINT} -f unix view.js
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/web/view)
  set_tests_properties(view_lint PROPERTIES ENVIRONMENT "NODE_PATH=/usr/share/nodejs")
else()
  message(STATUS "eslint not found: the 3-D view's script will not be linted (Debian: eslint)")
endif()

# The fuzz targets without libFuzzer: their committed corpus and regression inputs, replayed.
add_subdirectory(fuzz)

# The engine's layers: no file of a room includes a header of a room above it (the rooms and
# what each stands on as src/CMakeLists.txt declares them), and the check fails when one does.
get_property(_airplane_rooms GLOBAL PROPERTY AIRPLANE_ROOMS)
list(JOIN _airplane_rooms " " _airplane_rooms)
add_test(NAME layers
         COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/layers
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(layers PROPERTIES
                     ENVIRONMENT "AIRPLANE_ROOMS=${_airplane_rooms};PYTHONDONTWRITEBYTECODE=1")
