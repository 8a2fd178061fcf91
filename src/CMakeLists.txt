# The engine's rooms, bottom to top. Each is an OBJECT library, airplane_<room>, that links only
# the rooms below it; libairplane (airplane_lib, ../CMakeLists.txt) gathers their objects.
# The test `layers` (tools/check_layers.py) fails when a file of a room includes a header of
# a room above it. A new source goes into its room's list; a new room, here, in pipeline order.
#
#   report   the page, figures, JSON, CSV (its own library, airplane::report, ../CMakeLists.txt)
#   study    io        (study and io both stand on flight; neither includes the other)
#   flight
#   aero
#   model
#   core

# airplane_room(NAME DEPENDS ROOM... SOURCES FILE...): the OBJECT library airplane_NAME,
# compiled as libairplane is (C++20, its include folders, -fno-math-errno -fno-trapping-math:
# the library never reads errno or floating-point exception flags; without them the compiler
# may neither inline sqrt nor turn the selects of the panel loop into vector blends, and neither
# changes a single result, unlike -ffast-math), linking the rooms it stands on.
function(airplane_room name)
  cmake_parse_arguments(PARSE_ARGV 1 ROOM "" "" "DEPENDS;SOURCES")
  set(target airplane_${name})
  add_library(${target} OBJECT ${ROOM_SOURCES})
  target_compile_features(${target} PUBLIC cxx_std_20)
  # src/: the private headers of the rooms, included as "room/header.hpp".
  target_include_directories(${target}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
           $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
    PRIVATE ${PROJECT_SOURCE_DIR}/src)
  list(TRANSFORM ROOM_DEPENDS PREPEND airplane_ OUTPUT_VARIABLE below)
  target_link_libraries(${target} PUBLIC ${below} Eigen3::Eigen Threads::Threads
                        PRIVATE fmt::fmt airplane_warnings)
  if(AIRPLANE_FUZZ)
    # The TOML parser compiled into the library from its headers, so that the fuzzer's
    # instrumentation and sanitizers cover it too.
    target_include_directories(${target} PRIVATE
      $<TARGET_PROPERTY:tomlplusplus::tomlplusplus,INTERFACE_INCLUDE_DIRECTORIES>)
    target_compile_definitions(${target} PRIVATE TOML_HEADER_ONLY=1)
  else()
    target_link_libraries(${target} PRIVATE tomlplusplus::tomlplusplus)
  endif()
  # io/data_folder.cpp finds the installed data beside the program.
  target_compile_definitions(${target} PRIVATE
    AIRPLANE_INSTALL_DATADIR="${CMAKE_INSTALL_DATADIR}/airplane")
  target_compile_options(${target} PRIVATE -fno-math-errno -fno-trapping-math)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  # For the test `layers`: NAME:BELOW,BELOW...
  list(JOIN ROOM_DEPENDS "," below_names)
  set_property(GLOBAL APPEND PROPERTY AIRPLANE_ROOMS "${name}:${below_names}")
  set(objects ${AIRPLANE_ROOM_OBJECTS} $<TARGET_OBJECTS:${target}>)
  set(AIRPLANE_ROOM_OBJECTS ${objects} PARENT_SCOPE)
endfunction()

# core/: the foundation: vectors and frames, errors, the state, units, SIMD dispatch, the wrench
airplane_room(core
  DEPENDS
  SOURCES
    core/error.cpp
    core/math.cpp
    core/simd.cpp
    core/state.cpp
    core/text.cpp
)

# model/: what an airframe is made of, before compiling: the spec and its edits, sections,
# airfoils, mass, the atmosphere
airplane_room(model
  DEPENDS core
  SOURCES
    model/airfoil.cpp
    model/airfoil_polar.cpp
    model/atmosphere.cpp
    model/mass.cpp
    model/sections.cpp
    model/spec.cpp
    model/spec_edit.cpp
)

# aero/: the compiled airframe and its aerodynamics: strip theory, the vortex lattice, controls,
# propulsion
airplane_room(aero
  DEPENDS model
  SOURCES
    aero/aero.cpp
    aero/airframe.cpp
    aero/apparent_mass.cpp
    aero/body.cpp
    aero/body_lattice.cpp
    aero/controls.cpp
    aero/lattice_influence.cpp
    aero/profile_drag.cpp
    aero/propulsion.cpp
    aero/vortex_lattice.cpp
)

# flight/: flight mechanics: equations of motion, integration, pilot inputs, trim, linearisation,
# modes, the dihedral rule
airplane_room(flight
  DEPENDS aero
  SOURCES
    flight/derivatives.cpp
    flight/dynamics.cpp
    flight/flight_record.cpp
    flight/handling.cpp
    flight/inputs.cpp
    flight/integrate.cpp
    flight/lateral_stability.cpp
    flight/linearize.cpp
    flight/modes.cpp
    flight/rule.cpp
    flight/trim.cpp
)

# study/: studies that fly many cases: sweeps, convergence, envelope, planforms
airplane_room(study
  DEPENDS flight
  SOURCES
    study/cases.cpp
    study/convergence.cpp
    study/design.cpp
    study/envelope.cpp
    study/induced_flow.cpp
    study/lattice_convergence.cpp
    study/neutral_dihedral.cpp
    study/planforms.cpp
    study/reproduction.cpp
    study/view_scene.cpp
)

# io/: files in and out: model and airfoil files, AVL (io/avl/), CSV, inputs, the bundled models
airplane_room(io
  DEPENDS flight
  SOURCES
    io/airfoil_file.cpp
    io/atomic_file.cpp
    io/avl/avl_file.cpp
    io/avl/avl_model.cpp
    io/bundled_models.cpp
    io/csv.cpp
    io/data_folder.cpp
    io/flight_csv.cpp
    io/initial_file.cpp
    io/inputs_file.cpp
    io/limits.cpp
    io/load.cpp
    io/model_file.cpp
    io/overrides.cpp
    io/ranges.cpp
    io/text_file.cpp
    io/trim_request.cpp
    io/toml_fields.cpp
    io/toml_parse.cpp
    io/units_table.cpp
)

# report/ stands on every room; its library is airplane_report (../CMakeLists.txt).
set_property(GLOBAL APPEND PROPERTY AIRPLANE_ROOMS "report:study,io")
set(AIRPLANE_ROOM_OBJECTS ${AIRPLANE_ROOM_OBJECTS} PARENT_SCOPE)
