find_package(GTest REQUIRED)
include(GoogleTest)

# one test program per tests/<layer>/<file>_test.cc, mirroring src/<layer>/<file>.cc
file(GLOB IMBBOP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*_test.cc)
foreach(src ${IMBBOP_TEST_SOURCES})
  get_filename_component(layer_dir ${src} DIRECTORY)
  get_filename_component(layer ${layer_dir} NAME)
  get_filename_component(name ${src} NAME_WE)
  set(target ${layer}_${name})
  add_executable(${target} ${src})
  # a layer's tests link that layer only (it brings the layers below it); the CLI's tests
  # (tests/tools) run the program and may read the result files with every layer
  if(layer STREQUAL "tools")
    set(layer_libs imbbop::experiment imbbop::draw)
  else()
    set(layer_libs imbbop::${layer})
  endif()
  target_link_libraries(${target} PRIVATE ${layer_libs} GTest::gtest GTest::gtest_main
                        fmt::fmt nlohmann_json::nlohmann_json imbbop_options)
  target_compile_definitions(${target} PRIVATE
    IMBBOP_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    IMBBOP_BINARY="$<TARGET_FILE:imbbop>")
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${layer})
endforeach()

# the real-server conformance check, through the command-line program, on every trace
file(GLOB IMBBOP_TRACES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/traces/*.jsonl)
add_test(NAME conformance_all_traces COMMAND imbbop conformance ${IMBBOP_TRACES})

# another project can find_package(imbbop) an installed copy and use it (not with sanitizers:
# the consumer is built without them)
if(NOT IMBBOP_SANITIZE)
  add_test(NAME install_and_find_package
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.sh ${PROJECT_BINARY_DIR})
endif()

# the include graph: layers only include layers below them, no include loops, and the agent
# headers strategies are written against never reach the World (scripts/check_includes.py)
add_test(NAME include_layering
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_includes.py ${PROJECT_SOURCE_DIR})
add_test(NAME include_layering_self_test
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_includes.py --self-test)

# the replay viewer in a real browser (headless Debian chromium, selenium, pytest); the
# screenshots stay in build/browser
add_test(NAME browser_viewer
         COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider -rA ${CMAKE_CURRENT_SOURCE_DIR}/browser)
set_tests_properties(browser_viewer PROPERTIES
  ENVIRONMENT "IMBBOP=$<TARGET_FILE:imbbop>;IMBBOP_BROWSER_OUT=${PROJECT_BINARY_DIR}/browser"
  LABELS browser TIMEOUT 900)
