# wheelrail: wheel-rail contact mechanics and railway vehicle dynamics (C11).
cmake_minimum_required(VERSION 3.18)
project(wheelrail VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(WR_WERROR "Treat warnings as errors" OFF)
option(WR_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(WR_NATIVE "Optimise for the build machine (-march=native)" OFF)
option(WR_MPI "Build the MPI sweep driver if MPI is found" ON)

set(WR_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
                -Wstrict-prototypes -Wmissing-prototypes -Wundef)
if(WR_WERROR)
  list(APPEND WR_WARNINGS -Werror)
endif()
if(WR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(WR_NATIVE)
  add_compile_options(-march=native)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)
pkg_check_modules(FFTW REQUIRED IMPORTED_TARGET fftw3)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)

# The library: every C file under src/, one folder per layer (see docs/architecture.md).
file(GLOB_RECURSE WR_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.c)
add_library(wheelrail ${WR_SOURCES})
target_include_directories(wheelrail PUBLIC ${CMAKE_SOURCE_DIR}/include
                                     PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_compile_options(wheelrail PRIVATE ${WR_WARNINGS} -fno-math-errno)
string(TOUPPER "${CMAKE_BUILD_TYPE}" WR_BUILD_TYPE_UC)
string(STRIP "${CMAKE_C_FLAGS} ${CMAKE_C_FLAGS_${WR_BUILD_TYPE_UC}} -fno-math-errno" WR_FLAGS_STR)
target_compile_definitions(wheelrail PRIVATE _POSIX_C_SOURCE=200809L
  WR_COMPILER_ID="${CMAKE_C_COMPILER_ID} ${CMAKE_C_COMPILER_VERSION}"
  "WR_COMPILE_FLAGS=\"${WR_FLAGS_STR}, ${CMAKE_BUILD_TYPE} build\"")
target_link_libraries(wheelrail PUBLIC PkgConfig::GSL PkgConfig::FFTW PkgConfig::YAML m)
# -fno-math-errno (above): the library never reads errno after a libm call, and
# without it the square roots in the hot loops (geometry scan, Kik-Piotrowski's
# elastic integral) vectorise (docs/normal.md).

# The command-line tool: uses the public API only.
file(GLOB WR_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/cli/*.c)
add_executable(wheelrail_cli ${WR_CLI_SOURCES})
set_target_properties(wheelrail_cli PROPERTIES OUTPUT_NAME wheelrail)
target_compile_options(wheelrail_cli PRIVATE ${WR_WARNINGS})
target_compile_definitions(wheelrail_cli PRIVATE _POSIX_C_SOURCE=200809L
  WR_TOOLS_DIR="${CMAKE_SOURCE_DIR}/tools")
target_link_libraries(wheelrail_cli PRIVATE wheelrail)

# Benchmarks (not tests): one program per file in bench/.
file(GLOB WR_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.c)
foreach(src ${WR_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(bench_${name} ${src})
  set_target_properties(bench_${name} PROPERTIES OUTPUT_NAME ${name}
                        RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
  target_compile_options(bench_${name} PRIVATE ${WR_WARNINGS})
  target_compile_definitions(bench_${name} PRIVATE _POSIX_C_SOURCE=200809L
    WR_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
  target_link_libraries(bench_${name} PRIVATE wheelrail)
endforeach()

# Tests: every tests/<module>/test_*.c is one CTest test, labelled by module.
enable_testing()
add_library(wr_testutil STATIC ${CMAKE_SOURCE_DIR}/tests/testutil.c)
target_include_directories(wr_testutil PUBLIC ${CMAKE_SOURCE_DIR}/tests)
target_compile_definitions(wr_testutil PUBLIC _POSIX_C_SOURCE=200809L
  WR_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared"
  WR_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  WR_BINARY_DIR="${CMAKE_BINARY_DIR}")
target_link_libraries(wr_testutil PUBLIC wheelrail)
file(GLOB_RECURSE WR_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*/test_*.c)
foreach(src ${WR_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  get_filename_component(dir ${src} DIRECTORY)
  get_filename_component(module ${dir} NAME)
  add_executable(${module}_${name} ${src})
  target_compile_options(${module}_${name} PRIVATE ${WR_WARNINGS})
  target_include_directories(${module}_${name} PRIVATE ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(${module}_${name} PRIVATE wr_testutil)
  add_test(NAME ${module}/${name} COMMAND ${module}_${name}
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(${module}/${name} PROPERTIES LABELS ${module} TIMEOUT 900 SKIP_RETURN_CODE 77
    ENVIRONMENT "WHEELRAIL_BIN=$<TARGET_FILE:wheelrail_cli>")
endforeach()

# Examples are tests: each examples/<name>/run.sh is run and compared to its answer file.
file(GLOB WR_EXAMPLES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/examples/*/run.sh)
foreach(script ${WR_EXAMPLES})
  get_filename_component(dir ${script} DIRECTORY)
  get_filename_component(name ${dir} NAME)
  add_test(NAME examples/${name} COMMAND sh ${script} $<TARGET_FILE:wheelrail_cli>
           ${CMAKE_BINARY_DIR}/examples/${name} WORKING_DIRECTORY ${dir})
  set_tests_properties(examples/${name} PROPERTIES LABELS examples TIMEOUT 900)
endforeach()

# Fuzzing (fuzz/, docs/fuzzing.md): the saved reproducers and seeds are CTest
# tests in every build; -DWR_FUZZ=ON (clang) also builds the libFuzzer harnesses.
option(WR_FUZZ "Build the libFuzzer harnesses in fuzz/ (needs clang)" OFF)
add_subdirectory(fuzz)
