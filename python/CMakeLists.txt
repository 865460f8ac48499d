# The Python module: imbbop._imbbop (pybind11) and the pure-Python package around it
# (python/imbbop), assembled in ${PROJECT_BINARY_DIR}/python so that
# PYTHONPATH=build/python /usr/bin/python3 -c "import imbbop" works after a build.
# Debian's interpreter by default (another python3 may come first on PATH without numpy).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)

set(IMBBOP_PYTHON_OUT ${PROJECT_BINARY_DIR}/python/imbbop)
pybind11_add_module(_imbbop NO_EXTRAS
  src/module.cc src/convert.cc src/bind_sim.cc src/bind_model.cc src/bind_experiment.cc
  src/bind_env.cc)
target_link_libraries(_imbbop PRIVATE imbbop::env imbbop::experiment imbbop::io imbbop_options)
target_compile_definitions(_imbbop PRIVATE IMBBOP_VERSION="${PROJECT_VERSION}")
set_target_properties(_imbbop PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${IMBBOP_PYTHON_OUT})

# the package's Python files, copied next to the module whenever one changes
file(GLOB IMBBOP_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/imbbop/*.py)
set(IMBBOP_PY_COPIES)
foreach(f ${IMBBOP_PY_FILES})
  get_filename_component(n ${f} NAME)
  add_custom_command(OUTPUT ${IMBBOP_PYTHON_OUT}/${n}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${IMBBOP_PYTHON_OUT}/${n}
    DEPENDS ${f} VERBATIM)
  list(APPEND IMBBOP_PY_COPIES ${IMBBOP_PYTHON_OUT}/${n})
endforeach()
add_custom_target(imbbop_python_files ALL DEPENDS ${IMBBOP_PY_COPIES})
add_dependencies(_imbbop imbbop_python_files)

if(IMBBOP_TESTS)
  # one ctest per test file, so that they run in parallel (Debian's pytest)
  file(GLOB IMBBOP_PY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(t ${IMBBOP_PY_TESTS})
    get_filename_component(n ${t} NAME_WE)
    add_test(NAME python_${n}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider -rs ${t})
    set_tests_properties(python_${n} PROPERTIES LABELS python TIMEOUT 600
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;IMBBOP=$<TARGET_FILE:imbbop>;IMBBOP_EXAMPLES=${CMAKE_CURRENT_SOURCE_DIR}/examples")
  endforeach()
endif()
