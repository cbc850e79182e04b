cmake_minimum_required(VERSION 3.25)
project(hbm VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(HBM_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(HBM_NATIVE "Tune for the build machine (-march=native)" ON)
option(HBM_BUILD_TESTS "Build the test suite" ON)

add_compile_options(-Wall -Wextra)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # Without -march=native (Debug, sanitizer, HBM_NATIVE OFF) GCC notes that the
  # 32-byte Lanes vectors (elements/lanes.hpp) passed by value would use another
  # ABI with AVX; every translation unit is built with the same flags, so no
  # call crosses that boundary.
  add_compile_options(-Wno-psabi)
endif()
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_compile_options(-O3)
  if(HBM_NATIVE)
    add_compile_options(-march=native)
    # GCC 12 miscompiles std::variant assignment of our parameter structs with
    # AVX-512 SLP vectorisation (a field read back wrong; see docs/performance.md).
    # AVX2 code is unaffected, so AVX-512 is left out with that compiler.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
      add_compile_options(-mno-avx512f)
    endif()
  endif()
endif()
if(HBM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
# librsvg renders hbm post's own SVG plots into PNG (post/png_plot.cpp; Debian librsvg2-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(RSVG REQUIRED IMPORTED_TARGET librsvg-2.0 cairo)

configure_file(solver/version.hpp.in ${CMAKE_BINARY_DIR}/generated/hbm/version.hpp)

# Layered libraries, one per top-level folder, so that each area builds and
# tests on its own: model <- decks; materials; post; solver(+elements, contact) <- cli.
function(hbm_library name)
  file(GLOB srcs CONFIGURE_DEPENDS ${ARGN})
  add_library(${name} STATIC ${srcs})
  target_include_directories(${name} PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
endfunction()

hbm_library(hbm_model solver/model.cpp)
target_link_libraries(hbm_model PUBLIC fmt::fmt)

# A law folder materials/<law>/ holds its kernel (built into hbm_materials) and
# its card reader card.cpp (built into hbm_decks with materials/law_cards.cpp).
# The LS-DYNA function language (*DEFINE_CURVE_FUNCTION, *DEFINE_FUNCTION):
# compiler and evaluator (functions/README.md).
hbm_library(hbm_functions functions/*.cpp)
target_link_libraries(hbm_functions PUBLIC hbm_model fmt::fmt)

hbm_library(hbm_decks decks/*.cpp materials/*/card.cpp materials/law_cards.cpp)
target_link_libraries(hbm_decks PUBLIC hbm_model hbm_functions)

hbm_library(hbm_materials materials/*.cpp materials/*/*.cpp)
get_target_property(hbm_material_sources hbm_materials SOURCES)
list(FILTER hbm_material_sources EXCLUDE REGEX "(/card\\.cpp|/law_cards\\.cpp)$")
set_target_properties(hbm_materials PROPERTIES SOURCES "${hbm_material_sources}")
target_link_libraries(hbm_materials PUBLIC hbm_model)
# glibc's vector math library (exp/log of four doubles at once, solver/simd_math.hpp).
find_library(HBM_LIBMVEC mvec)
if(HBM_LIBMVEC)
  target_link_libraries(hbm_materials PUBLIC ${HBM_LIBMVEC})
  target_compile_definitions(hbm_materials PUBLIC HBM_HAVE_LIBMVEC)
endif()

hbm_library(hbm_post post/*.cpp)
target_include_directories(hbm_post SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(hbm_post PUBLIC ${HDF5_C_LIBRARIES} nlohmann_json::nlohmann_json fmt::fmt)
target_link_libraries(hbm_post PRIVATE PkgConfig::RSVG)

file(GLOB HBM_SOLVER_SOURCES CONFIGURE_DEPENDS solver/*.cpp elements/*.cpp contact/*.cpp)
list(FILTER HBM_SOLVER_SOURCES EXCLUDE REGEX "solver/model\\.cpp$")
add_library(hbm_solver STATIC ${HBM_SOLVER_SOURCES})
target_link_libraries(hbm_solver PUBLIC hbm_model hbm_materials hbm_post hbm_decks Eigen3::Eigen OpenMP::OpenMP_CXX)

file(GLOB HBM_CLI_SOURCES CONFIGURE_DEPENDS cli/*.cpp)
add_executable(hbm ${HBM_CLI_SOURCES})
target_link_libraries(hbm PRIVATE hbm_solver CLI11::CLI11 nlohmann_json::nlohmann_json)

add_subdirectory(bench)

if(HBM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
