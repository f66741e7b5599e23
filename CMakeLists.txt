cmake_minimum_required(VERSION 3.20)
project(interlock VERSION 0.2.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(INTERLOCK_BUILD_TESTS "Build the GoogleTest suites" ON)
option(INTERLOCK_BUILD_BENCH "Build the benchmark programs" ON)
option(INTERLOCK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(INTERLOCK_PYTHON "Build the Python module (python/, pybind11)" OFF)
if(INTERLOCK_PYTHON)
  # The static libraries are linked into the extension, a shared object.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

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

include(GNUInstallDirs)
include(cmake/interlock_module.cmake)

add_subdirectory(kernel)
add_subdirectory(model)
add_subdirectory(lp)
add_subdirectory(arrangement)
add_subdirectory(blocking)
add_subdirectory(contact)
add_subdirectory(io)
add_subdirectory(pipeline)
add_subdirectory(interlock)
add_subdirectory(apps)
add_subdirectory(check)
add_subdirectory(examples)

# The package: find_package(interlock 0.2 CONFIG) and interlock::interlock.
include(CMakePackageConfigHelpers)
set(INTERLOCK_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/interlock)
install(EXPORT interlockTargets NAMESPACE interlock:: DESTINATION ${INTERLOCK_CMAKE_DIR})
configure_package_config_file(cmake/interlockConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/interlockConfig.cmake
                              INSTALL_DESTINATION ${INTERLOCK_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/interlockConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/interlockConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/interlockConfigVersion.cmake
        DESTINATION ${INTERLOCK_CMAKE_DIR})

if(INTERLOCK_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(INTERLOCK_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(INTERLOCK_PYTHON)
  add_subdirectory(python)
endif()
