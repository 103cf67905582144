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

set(WR_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
                -Wstrict-prototypes -Wmissing-prototypes -Wundef)
if(WR_WERROR)
  list(APPEND WR_WARNINGS -Werror)
endif()
if(WR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(WR_NATIVE)
  add_compile_options(-march=native)
endif()

# The library's dependencies as pkg-config modules: found here, linked below and listed in
# wheelrail.pc's Requires.private (changing a dependency is this one line).
set(WR_DEPENDENCIES gsl fftw3 yaml-0.1)
find_package(PkgConfig REQUIRED)
pkg_check_modules(WR_DEPS REQUIRED IMPORTED_TARGET ${WR_DEPENDENCIES})

# The library: every C file under src/, one folder per layer (see docs/architecture.md),
# compiled once as position-independent objects and packed twice: libwheelrail.a (target
# wheelrail, which the CLI, the tests and the benchmarks link) and libwheelrail.so
# (target wheelrail_shared). The generated wheelrail/version.h sits in the build tree.
include(GNUInstallDirs)
include(CheckCCompilerFlag)
configure_file(${CMAKE_SOURCE_DIR}/include/wheelrail/version.h.in
               ${CMAKE_BINARY_DIR}/include/wheelrail/version.h @ONLY)
file(GLOB_RECURSE WR_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.c)
add_library(wheelrail_objects OBJECT ${WR_SOURCES})
set_target_properties(wheelrail_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(wheelrail_objects
  PUBLIC ${CMAKE_SOURCE_DIR}/include ${CMAKE_BINARY_DIR}/include
  PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_compile_options(wheelrail_objects PRIVATE ${WR_WARNINGS} -fno-math-errno)
# -fPIC alone would stop the compiler inlining the library's own exported functions (they
# could be interposed at load time); the library does not support interposing them.
check_c_compiler_flag(-fno-semantic-interposition WR_HAVE_NO_SEMANTIC_INTERPOSITION)
if(WR_HAVE_NO_SEMANTIC_INTERPOSITION)
  target_compile_options(wheelrail_objects PRIVATE -fno-semantic-interposition)
endif()
string(TOUPPER "${CMAKE_BUILD_TYPE}" WR_BUILD_TYPE_UC)
string(STRIP "${CMAKE_C_FLAGS} ${CMAKE_C_FLAGS_${WR_BUILD_TYPE_UC}} -fno-math-errno" WR_FLAGS_STR)
target_compile_definitions(wheelrail_objects PRIVATE _POSIX_C_SOURCE=200809L)
# The compiler and the library's flags, for the machine description the CLI and the
# benchmarks give with their timings (cli/machine.c; the library never reads the machine).
set(WR_MACHINE_DEFINITIONS WR_COMPILER_ID="${CMAKE_C_COMPILER_ID} ${CMAKE_C_COMPILER_VERSION}"
  "WR_COMPILE_FLAGS=\"${WR_FLAGS_STR}, ${CMAKE_BUILD_TYPE} build\"")
target_link_libraries(wheelrail_objects PUBLIC PkgConfig::WR_DEPS m)
# -fno-math-errno (above): the library never reads errno after a libm call, and
# without it the square roots in the hot loops (geometry scan, Kik-Piotrowski's
# elastic integral) vectorise (docs/normal.md).
add_library(wheelrail STATIC)
target_link_libraries(wheelrail PUBLIC wheelrail_objects)
# The shared library's ABI version: the major version, or 0.MINOR while the major is 0
# (every 0.x release may change the ABI).
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(WR_SOVERSION 0.${PROJECT_VERSION_MINOR})
else()
  set(WR_SOVERSION ${PROJECT_VERSION_MAJOR})
endif()
add_library(wheelrail_shared SHARED)
target_link_libraries(wheelrail_shared PUBLIC wheelrail_objects)
set_target_properties(wheelrail_shared PROPERTIES OUTPUT_NAME wheelrail
                      VERSION ${PROJECT_VERSION} SOVERSION ${WR_SOVERSION})

# The command-line tool: uses the public API only.
file(GLOB WR_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/cli/*.c)
add_executable(wheelrail_cli ${WR_CLI_SOURCES})
set_target_properties(wheelrail_cli PROPERTIES OUTPUT_NAME wheelrail)
target_compile_options(wheelrail_cli PRIVATE ${WR_WARNINGS})
# The plotting scripts: an installed command finds them at WR_TOOLS_RELDIR from its own
# directory (<prefix>/bin/../share/wheelrail/tools), the build-tree one in the source tree.
file(RELATIVE_PATH WR_TOOLS_RELDIR ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/wheelrail/tools)
target_compile_definitions(wheelrail_cli PRIVATE _POSIX_C_SOURCE=200809L
  WR_TOOLS_DIR="${CMAKE_SOURCE_DIR}/tools" WR_TOOLS_RELDIR="${WR_TOOLS_RELDIR}"
  ${WR_MACHINE_DEFINITIONS})
target_link_libraries(wheelrail_cli PRIVATE wheelrail)

# Installation (cmake --install BUILD [--prefix DIR]): both libraries, the public headers,
# the command with its plotting scripts, and the pkg-config file wheelrail.pc.
install(TARGETS wheelrail wheelrail_shared wheelrail_cli
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/include/wheelrail ${CMAKE_BINARY_DIR}/include/wheelrail
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
file(GLOB WR_TOOLS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tools/*.py)
install(FILES ${WR_TOOLS} DESTINATION ${CMAKE_INSTALL_DATADIR}/wheelrail/tools)
file(RELATIVE_PATH WR_PC_PREFIX_FROM_PCDIR ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig
     ${CMAKE_INSTALL_PREFIX})
string(REGEX REPLACE "/$" "" WR_PC_PREFIX_FROM_PCDIR "${WR_PC_PREFIX_FROM_PCDIR}")
string(REPLACE ";" " " WR_DEPENDENCIES_PC "${WR_DEPENDENCIES}")
configure_file(${CMAKE_SOURCE_DIR}/cmake/wheelrail.pc.in ${CMAKE_BINARY_DIR}/wheelrail.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/wheelrail.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# Benchmarks (not tests): one program per file in bench/.
file(GLOB WR_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.c)
foreach(src ${WR_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(bench_${name} ${src} ${CMAKE_SOURCE_DIR}/cli/machine.c)
  target_include_directories(bench_${name} PRIVATE ${CMAKE_SOURCE_DIR}/cli)
  set_target_properties(bench_${name} PROPERTIES OUTPUT_NAME ${name}
                        RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
  target_compile_options(bench_${name} PRIVATE ${WR_WARNINGS})
  target_compile_definitions(bench_${name} PRIVATE _POSIX_C_SOURCE=200809L
    WR_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared" ${WR_MACHINE_DEFINITIONS})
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

# The installed package, as a user gets it: cmake --install into a temporary prefix, a
# program built with pkg-config against the static and the shared library, the installed CLI
# (tests/install/run.sh). The build's link options (e.g. the sanitizers) go to that program.
get_directory_property(WR_LINK_OPTIONS LINK_OPTIONS)
string(REPLACE ";" " " WR_LINK_OPTIONS_STR "${WR_LINK_OPTIONS}")
add_test(NAME install/package
         COMMAND sh ${CMAKE_SOURCE_DIR}/tests/install/run.sh ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR}
                 ${CMAKE_SOURCE_DIR} $<TARGET_FILE:wheelrail_cli> ${CMAKE_C_COMPILER}
                 "${WR_LINK_OPTIONS_STR}")
set_tests_properties(install/package PROPERTIES LABELS install TIMEOUT 900
  ENVIRONMENT "WR_VERSION=${PROJECT_VERSION};WR_SOVERSION=${WR_SOVERSION};WR_BINDIR=${CMAKE_INSTALL_BINDIR};WR_LIBDIR=${CMAKE_INSTALL_LIBDIR};WR_INCLUDEDIR=${CMAKE_INSTALL_INCLUDEDIR};WR_DATADIR=${CMAKE_INSTALL_DATADIR}")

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
