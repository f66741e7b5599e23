cmake_minimum_required(VERSION 3.20)
project(interlock VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(INTERLOCK_BUILD_TESTS "Build the GoogleTest suites" ON)
option(INTERLOCK_BUILD_BENCH "Build the benchmark programs" ON)
option(INTERLOCK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(INTERLOCK_SANITIZE)
  # vptr is off: CGAL's Arrangement_2 iterators downcast face handles by
  # design (Arr_face to its derived Face type), which the vptr check reports.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra)

find_package(CGAL REQUIRED)
find_package(Boost REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
find_library(GMPXX_LIBRARY gmpxx REQUIRED)
find_library(MPFR_LIBRARY mpfr REQUIRED)

add_subdirectory(kernel)
add_subdirectory(lp)
add_subdirectory(arrangement)
add_subdirectory(blocking)
add_subdirectory(contact)
add_subdirectory(apps)
add_subdirectory(check)
add_subdirectory(examples)

if(INTERLOCK_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(INTERLOCK_BUILD_BENCH)
  add_subdirectory(bench)
endif()
