# A program outside interlock's tree that uses only the installed package:
#   cmake -S examples/embedding -B build-embedding -DCMAKE_PREFIX_PATH=PREFIX
#   cmake --build build-embedding && ctest --test-dir build-embedding
cmake_minimum_required(VERSION 3.20)
project(interlock_embedding LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(interlock 0.2 CONFIG REQUIRED)
find_package(GTest REQUIRED)
enable_testing()

# Solves every mesh directory (or any assembly) given on the command line.
add_executable(solve_directory solve_directory.cpp)
target_link_libraries(solve_directory PRIVATE interlock::interlock)

# Unit tests in exact mode: answers and twists compared exactly.
add_executable(exact_tests exact_tests.cpp)
target_link_libraries(exact_tests PRIVATE interlock::interlock GTest::gtest_main)
target_compile_definitions(exact_tests PRIVATE DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# The worked example of docs/library.md.
add_executable(check check.cpp)
target_link_libraries(check PRIVATE interlock::interlock)

add_test(NAME exact_tests COMMAND exact_tests)
add_test(NAME check COMMAND check WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME solve_directory COMMAND solve_directory ${CMAKE_CURRENT_SOURCE_DIR}/data/stack)
set_tests_properties(solve_directory PROPERTIES PASS_REGULAR_EXPRESSION "translation: separable: middle moves with twist")
