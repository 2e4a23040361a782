cmake_minimum_required(VERSION 3.22)
project(dynlift VERSION 0.1.0 LANGUAGES C CXX)

# dynlift: analytical-dynamics verification of Arisumi et al., "Dynamic Lifting Motion of
# Humanoid Robots", ICRA 2007. Every dependency is a Debian package found by find_package.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DYNLIFT_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
# A separate clang tree (scripts/fuzz.sh) with only the libFuzzer targets of tests/fuzz and the
# sources they reach: no tests, benchmarks, figures or command line.
option(DYNLIFT_FUZZ "Build only the libFuzzer targets of tests/fuzz (needs clang)" OFF)
if(DYNLIFT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DYNLIFT_FUZZ needs clang (libFuzzer): -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Every project source gets coverage feedback and the sanitizers; the fuzz targets add
  # libFuzzer's main (tests/fuzz/CMakeLists.txt). libstdc++'s assertions (ABI-neutral) turn an
  # empty std::optional dereferenced or an index out of range into an abort the fuzzer sees.
  # Line tables keep the stack traces readable.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -gline-tables-only -D_GLIBCXX_ASSERTIONS)
  add_link_options(-fsanitize=address,undefined)
endif()
if(DYNLIFT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # GCC 12's flow warnings misfire on sanitizer-instrumented code (Simbody's Rotation rows,
  # libstdc++'s <regex>); the Release build keeps them on and is warning-free.
  add_compile_options(-Wno-array-bounds -Wno-maybe-uninitialized)
endif()

find_package(Simbody REQUIRED CONFIG)
find_package(SUNDIALS REQUIRED CONFIG)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
if(NOT DYNLIFT_FUZZ)
  find_package(GTest REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  find_package(CLI11 REQUIRED)
  find_package(TBB REQUIRED)
  # Open MPI (Debian libopenmpi-dev): distributed sweeps and studies under mpirun / srun.
  find_package(MPI REQUIRED COMPONENTS C)
  # NLopt ships two configs (nlopt, nlopt_cxx) naming different targets; both set NLOPT_LIBRARIES.
  find_package(NLopt REQUIRED CONFIG)
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
# Position-independent code (needed by the shared dynlift_cvode) otherwise lets GCC assume any
# default-visibility function may be interposed at load time, and it then refuses to inline
# even a one-line function into its own translation unit. dynlift interposes nothing.
add_compile_options(-fno-semantic-interposition)

# Simbody's libSimTKmath exports an old copy of SUNDIALS' N_V*/dense symbols. Everything that
# touches SUNDIALS lives in solver/ inside its own shared library (dynlift_cvode), linked
# against the static SUNDIALS archives with --exclude-libs,ALL and -Bsymbolic.
add_subdirectory(model)
add_subdirectory(solver)
add_subdirectory(verify)

if(DYNLIFT_FUZZ)
  add_subdirectory(tests/fuzz)
else()
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(docs)
endif()
