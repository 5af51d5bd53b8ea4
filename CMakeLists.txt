cmake_minimum_required(VERSION 3.16)
project(bogie VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(BOGIE_WERROR "Treat compiler warnings as errors (CI)" OFF)
option(BOGIE_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(BOGIE_BUILD_TESTS "Build the unit tests" ON)
option(BOGIE_BUILD_LONG_TESTS "Build the tests labelled 'long' (the bifurcation diagrams)" ON)
option(BOGIE_BUILD_BENCHMARKS "Build the benchmarks (Google Benchmark)" ON)
option(BOGIE_BUILD_EXAMPLES "Build the example programs (and their ctest runs)" ON)
option(BOGIE_EIGEN_NAN_INIT "Initialise Eigen matrices with NaN (debugging aid)" OFF)
option(BOGIE_FUZZ "Build the libFuzzer targets (clang; instruments everything with ASan+UBSan)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Debian's Simbody 3.7 was built WITHOUT NDEBUG, and its StateImpl.h changes layout with NDEBUG:
# compiling any translation unit with -DNDEBUG crashes in realizeTopology() (simbody issue #701).
# We therefore strip NDEBUG from every configuration, for all targets, so that no two translation
# units see different Simbody class layouts. Optimisation (-O2/-O3) is kept.
foreach(cfg RELEASE RELWITHDEBINFO MINSIZEREL)
  string(REPLACE "-DNDEBUG" "" CMAKE_CXX_FLAGS_${cfg} "${CMAKE_CXX_FLAGS_${cfg}}")
endforeach()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(SUNDIALS REQUIRED)
# Debian's SUNDIALS export makes the static dense linear solver depend on the *shared* dense matrix
# library, which exports its own N_V* copies; loaded (as in the sanitizer build), it captures the
# calls of Simbody's bundled CPodes again. Link the static one (see src/CMakeLists.txt).
set_property(TARGET SUNDIALS::sunlinsoldense_static
             PROPERTY INTERFACE_LINK_LIBRARIES "m;SUNDIALS::sunmatrixdense_static")
find_package(Simbody REQUIRED CONFIG)
find_package(urdfdom REQUIRED CONFIG)   # no version: urdfdom 3.0.1 ships no version file
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)

# Warnings for our own targets (PRIVATE; never leaked to consumers).
add_library(bogie_warnings INTERFACE)
target_compile_options(bogie_warnings INTERFACE -Wall -Wextra -Wshadow -Wnon-virtual-dtor
  -Woverloaded-virtual -Wpedantic)
if(BOGIE_WERROR)
  target_compile_options(bogie_warnings INTERFACE -Werror)
endif()
if(BOGIE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # GCC 12 reports false -Wmaybe-uninitialized inside libstdc++ (std::regex, std::function) when
  # the sanitizers' instrumentation is optimised (GCC bug 105562 and relatives); GCC's manual warns
  # that sanitizers can cause such false warnings. Only the sanitizer build drops that one warning.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(bogie_warnings INTERFACE -Wno-maybe-uninitialized)
  endif()
endif()
if(BOGIE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "BOGIE_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++ (see scripts/fuzz.sh)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g -O1)
  add_link_options(-fsanitize=address,undefined)
endif()
if(BOGIE_EIGEN_NAN_INIT)
  add_compile_definitions(EIGEN_INITIALIZE_MATRICES_BY_NAN)
endif()
# Eigen's own range and size asserts are what NDEBUG would have switched off; EIGEN_NO_DEBUG does
# that alone. Simbody's headers use no Eigen, and every translation unit gets the same definition,
# so no class layout differs between them. Release only: the sanitizer and RelWithDebInfo builds
# keep the asserts.
add_compile_definitions($<$<CONFIG:Release>:EIGEN_NO_DEBUG>)

# Simbody ABI guard (see above): consumers of Simbody get -UNDEBUG explicitly as well.
add_library(bogie_simbody INTERFACE)
target_link_libraries(bogie_simbody INTERFACE SimTKsimbody)
target_compile_options(bogie_simbody INTERFACE -UNDEBUG)

configure_file(include/bogie/version.h.in ${CMAKE_BINARY_DIR}/generated/bogie/version.h @ONLY)

# The Python module (python/, pybind11): on by default when Debian's pybind11-dev and Python's
# headers are found, off in the sanitizer and fuzzing builds (an instrumented module cannot be
# loaded by an uninstrumented interpreter). Debian's /usr/bin/python3 is preferred, because
# Debian's python3-numpy and python3-pytest are installed for it.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3 QUIET COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
set(BOGIE_PYTHON_DEFAULT OFF)
if(pybind11_FOUND AND Python_FOUND AND NOT BOGIE_SANITIZE AND NOT BOGIE_FUZZ)
  set(BOGIE_PYTHON_DEFAULT ON)
endif()
option(BOGIE_PYTHON "Build the Python module (build/python)" ${BOGIE_PYTHON_DEFAULT})
if(BOGIE_PYTHON)
  # the static libraries go into the module: position-independent code
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

add_subdirectory(src)

if(BOGIE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(BOGIE_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(BOGIE_PYTHON)
  add_subdirectory(python)  # after enable_testing(): its pytest suite is a ctest test
endif()
if(BOGIE_FUZZ)
  add_subdirectory(fuzz)
endif()
