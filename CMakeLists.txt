cmake_minimum_required(VERSION 3.25)
project(imbbop VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Ideal-model-based behavior outcome prediction for simulated robot soccer")

option(IMBBOP_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(IMBBOP_BENCH "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(IMBBOP_TOOLS "Build the imbbop command-line program" ${PROJECT_IS_TOP_LEVEL})
option(IMBBOP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# warnings are errors in imbbop's own build, not in a project that adds imbbop as a subdirectory
option(IMBBOP_WERROR "Treat warnings as errors" ${PROJECT_IS_TOP_LEVEL})
# the Python module (pybind11, Debian's pybind11-dev and python3-dev; not with the sanitizers:
# an extension module under ASan needs the runtime preloaded into the interpreter)
if(IMBBOP_SANITIZE)
  set(IMBBOP_PYTHON_DEFAULT OFF)
else()
  set(IMBBOP_PYTHON_DEFAULT ${PROJECT_IS_TOP_LEVEL})
endif()
option(IMBBOP_PYTHON "Build the Python module imbbop (pybind11)" ${IMBBOP_PYTHON_DEFAULT})

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)

find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# checks -fsanitize=undefined leaves out: float-to-int conversions out of range (GCC and clang)
# and, with clang, the integer group (signed overflow, shifts, division by zero, implicit
# truncations and sign changes in imbbop's code; cmake/sanitize-ignorelist.txt spares the
# third-party headers). Unsigned wraparound is defined and used on purpose (random numbers,
# hashes), so unsigned-integer-overflow and unsigned-shift-base are not checked.
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  set(IMBBOP_SANITIZE_EXTRA -fsanitize=float-cast-overflow,integer
      -fno-sanitize=unsigned-integer-overflow,unsigned-shift-base
      -fsanitize-ignorelist=${PROJECT_SOURCE_DIR}/cmake/sanitize-ignorelist.txt)
else()
  set(IMBBOP_SANITIZE_EXTRA -fsanitize=float-cast-overflow)
endif()

# common compile settings for every imbbop target
add_library(imbbop_options INTERFACE)
target_compile_options(imbbop_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  # GCC 12 reports std::string concatenations as overlapping memcpy (a false positive, GCC bug
  # 105651), notably under the sanitizers
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
  # determinism: no fused multiply-add, so every machine computes the same bits
  -ffp-contract=off
  $<$<BOOL:${IMBBOP_WERROR}>:-Werror>
  $<$<BOOL:${IMBBOP_SANITIZE}>:-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all>
  $<$<BOOL:${IMBBOP_SANITIZE}>:${IMBBOP_SANITIZE_EXTRA}>)
target_link_options(imbbop_options INTERFACE
  $<$<BOOL:${IMBBOP_SANITIZE}>:-fsanitize=address,undefined ${IMBBOP_SANITIZE_EXTRA}>)

# imbbop_add_layer(NAME SOURCES... DEPS ...): one library target per design.md layer
function(imbbop_add_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;DEPS" ${ARGN})
  add_library(imbbop_${name} ${L_SOURCES})
  add_library(imbbop::${name} ALIAS imbbop_${name})
  set_target_properties(imbbop_${name} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(imbbop_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(imbbop_${name} PUBLIC ${L_DEPS} PRIVATE $<BUILD_INTERFACE:imbbop_options>)
  install(TARGETS imbbop_${name} EXPORT imbbopTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

imbbop_add_layer(geom SOURCES src/geom/vec2.cc)
imbbop_add_layer(sim
  SOURCES src/sim/params.cc src/sim/play_mode.cc src/sim/rng.cc src/sim/world.cc src/sim/step.cc
          src/sim/referee.cc src/sim/referee_ball_stuck.cc src/sim/referee_offside.cc
          src/sim/referee_free_kick.cc src/sim/referee_touch.cc src/sim/referee_catch.cc
          src/sim/referee_foul.cc src/sim/referee_illegal_defense.cc src/sim/referee_penalty.cc
          src/sim/referee_time.cc src/sim/view.cc src/sim/server_real.cc
  DEPS imbbop::geom)
imbbop_add_layer(model
  SOURCES src/model/imbbop.cc src/model/ball.cc src/model/estimate.cc src/model/shot.cc
          src/model/steal.cc src/model/breakaway.cc src/model/kick.cc src/model/intercept.cc
          src/model/pass.cc
  DEPS imbbop::sim)
# the build list of strategies: FILE here is src/agent/FILE.cc, which registers itself with
# IMBBOP_REGISTER_STRATEGY(FILE) (src/agent/strategies.h; README "Adding a strategy").
# Strategies() calls each registration function in this order, then sorts them by role.
set(IMBBOP_STRATEGIES
  striker_imbbop striker_steal striker_margin striker_distance
  goalie_wait goalie_runout)
set(IMBBOP_STRATEGY_LIST "// generated from IMBBOP_STRATEGIES in CMakeLists.txt\n")
set(IMBBOP_STRATEGY_SOURCES)
foreach(s ${IMBBOP_STRATEGIES})
  string(APPEND IMBBOP_STRATEGY_LIST "IMBBOP_STRATEGY(${s})\n")
  list(APPEND IMBBOP_STRATEGY_SOURCES src/agent/${s}.cc)
endforeach()
file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/generated/agent/strategy_list.inc
     CONTENT "${IMBBOP_STRATEGY_LIST}" @ONLY)
imbbop_add_layer(agent
  SOURCES src/agent/belief.cc src/agent/world_model.cc src/agent/skills.cc src/agent/strategy.cc src/agent/striker.cc
          src/agent/formation.cc src/agent/team.cc src/agent/team_player.cc
          src/agent/team_goalie.cc
          src/agent/goalie.cc src/agent/random_agent.cc src/agent/learner.cc
          ${IMBBOP_STRATEGY_SOURCES}
  DEPS imbbop::model)
target_include_directories(imbbop_agent PRIVATE
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated/agent>)
imbbop_add_layer(io
  SOURCES src/io/server_conf.cc src/io/protocol.cc src/io/trace.cc src/io/rcg.cc
          src/io/input_file.cc src/io/explain_json.cc src/io/report_text.cc
          src/io/rcg_read.cc src/io/replay_json.cc
  DEPS imbbop::model nlohmann_json::nlohmann_json PRIVATE fmt::fmt)
# the pictures (the shot picture and its SVG / matplotlib writer), shared by the CLI and others
imbbop_add_layer(draw
  SOURCES src/draw/svg.cc src/draw/shot_picture.cc
  DEPS imbbop::model imbbop::io PRIVATE fmt::fmt)
imbbop_add_layer(experiment
  SOURCES src/experiment/stats.cc src/experiment/breakaway.cc src/experiment/findings.cc
          src/experiment/results.cc src/experiment/report.cc src/experiment/trials.cc
          src/experiment/result_set.cc src/experiment/trial_replays.cc src/experiment/annotate.cc
          src/experiment/game.cc src/experiment/match.cc src/experiment/games.cc
  DEPS imbbop::agent imbbop::io PRIVATE fmt::fmt)

# the learning environments (the breakaway trial driven by actions from outside)
imbbop_add_layer(env
  SOURCES src/env/breakaway_env.cc
  DEPS imbbop::experiment)

install(DIRECTORY include/imbbop DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# imbbop::imbbop: every layer at once (the CLI executable owns the plain name "imbbop")
add_library(imbbop_umbrella INTERFACE)
add_library(imbbop::imbbop ALIAS imbbop_umbrella)
set_target_properties(imbbop_umbrella PROPERTIES EXPORT_NAME imbbop)
target_link_libraries(imbbop_umbrella INTERFACE imbbop::geom imbbop::sim imbbop::model imbbop::io
                      imbbop::agent imbbop::draw imbbop::experiment imbbop::env)
install(TARGETS imbbop_umbrella EXPORT imbbopTargets)

install(EXPORT imbbopTargets NAMESPACE imbbop:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/imbbop)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/imbbopConfig.cmake.in
  ${PROJECT_BINARY_DIR}/imbbopConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/imbbop)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/imbbopConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/imbbopConfig.cmake ${PROJECT_BINARY_DIR}/imbbopConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/imbbop)

if(IMBBOP_TOOLS)
  find_package(CLI11 REQUIRED)
  add_executable(imbbop
    tools/imbbop/main.cc tools/imbbop/cmd_demo.cc tools/imbbop/cmd_params.cc
    tools/imbbop/cmd_conformance.cc tools/imbbop/cmd_shot.cc
    tools/imbbop/cmd_breakaway.cc tools/imbbop/cmd_reproduce.cc tools/imbbop/python.cc
    tools/imbbop/sim_options.cc tools/imbbop/cmd_view.cc tools/imbbop/cmd_match.cc
    tools/imbbop/cmd_games.cc)
  # the figure script, embedded so that an installed imbbop needs no source tree
  file(READ ${PROJECT_SOURCE_DIR}/scripts/figure2.py IMBBOP_FIGURE2_PY)
  file(WRITE ${PROJECT_BINARY_DIR}/generated/figure2_py.h
       "// generated from scripts/figure2.py\n#pragma once\ninline constexpr const char* kFigure2Script = R\"PY(${IMBBOP_FIGURE2_PY})PY\";\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scripts/figure2.py)
  file(READ ${PROJECT_SOURCE_DIR}/scripts/table1.py IMBBOP_TABLE1_PY)
  file(WRITE ${PROJECT_BINARY_DIR}/generated/table1_py.h
       "// generated from scripts/table1.py\n#pragma once\ninline constexpr const char* kTable1Script = R\"PY(${IMBBOP_TABLE1_PY})PY\";\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scripts/table1.py)
  # the replay viewer's page, script and styles (imbbop view inlines them into every page)
  set(IMBBOP_VIEWER_ASSETS "// generated from tools/imbbop/view/\n#pragma once\n")
  foreach(asset html css js)
    set(asset_file ${PROJECT_SOURCE_DIR}/tools/imbbop/view/viewer.${asset})
    file(READ ${asset_file} IMBBOP_ASSET)
    string(TOUPPER ${asset} ASSET)
    string(APPEND IMBBOP_VIEWER_ASSETS
           "inline constexpr const char* kViewer${ASSET} = R\"IMBBOPVIEW(${IMBBOP_ASSET})IMBBOPVIEW\";\n")
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${asset_file})
  endforeach()
  file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/generated/viewer_assets.h
       CONTENT "${IMBBOP_VIEWER_ASSETS}" @ONLY)
  target_include_directories(imbbop PRIVATE ${PROJECT_BINARY_DIR}/generated)
  target_compile_definitions(imbbop PRIVATE IMBBOP_VERSION="${PROJECT_VERSION}")
  target_link_libraries(imbbop PRIVATE imbbop::sim imbbop::model imbbop::agent imbbop::experiment imbbop::io imbbop::draw CLI11::CLI11 fmt::fmt imbbop_options)
  install(TARGETS imbbop RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

if(IMBBOP_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# after enable_testing: python/ registers its pytest files as tests
if(IMBBOP_PYTHON)
  add_subdirectory(python)
endif()

if(IMBBOP_BENCH)
  add_subdirectory(bench)
endif()
