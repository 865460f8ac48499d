# libFuzzer targets for every parser of outside input, built with clang and its sanitizers:
#   cmake -S fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ && cmake --build build-fuzz
# (or `make fuzz`, which also runs them; see fuzz/run.sh). The normal build stays with g++.
cmake_minimum_required(VERSION 3.25)
project(imbbop_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "fuzz/ needs clang++ (libFuzzer); configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

# every translation unit (the imbbop libraries too) with ASan, UBSan and clang's checks that GCC
# lacks: float-cast-overflow and the integer group. unsigned-integer-overflow is left out: the
# random-number generator and hashes wrap on purpose. Implicit conversions are checked in
# imbbop's own code only (cmake/sanitize-ignorelist.txt: fmt, nlohmann_json and the standard
# library narrow on purpose).
set(IMBBOP_FUZZ_SANITIZE
    -fsanitize=address,undefined,float-cast-overflow,integer
    -fno-sanitize=unsigned-integer-overflow,unsigned-shift-base
    -fsanitize-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/../cmake/sanitize-ignorelist.txt
    -fno-sanitize-recover=all)
add_compile_options(-fsanitize=fuzzer-no-link ${IMBBOP_FUZZ_SANITIZE} -fno-omit-frame-pointer -g)
add_link_options(${IMBBOP_FUZZ_SANITIZE})

# the imbbop libraries only (no tools, tests or benchmarks); clang's warnings differ from GCC's,
# so they are not errors here
set(IMBBOP_WERROR OFF CACHE BOOL "" FORCE)
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/.. imbbop EXCLUDE_FROM_ALL)

foreach(name conf trace protocol replay)
  add_executable(${name}_fuzz ${name}_fuzz.cc)
  target_link_libraries(${name}_fuzz PRIVATE imbbop::io imbbop::sim)
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
endforeach()
