add_executable(bench_mcc_vs_subsets mcc_vs_subsets.cpp)
target_include_directories(bench_mcc_vs_subsets PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(bench_mcc_vs_subsets PRIVATE interlock::blocking)

add_executable(bench_lp_filter lp_filter.cpp)
target_include_directories(bench_lp_filter PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/blocking/src)
target_compile_definitions(bench_lp_filter PRIVATE INTERLOCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_lp_filter PRIVATE interlock::app)

add_executable(bench_scaling scaling.cpp)
target_include_directories(bench_scaling PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(bench_scaling PRIVATE interlock::blocking)

add_executable(bench_meeting_sets meeting_sets.cpp)
target_include_directories(bench_meeting_sets PRIVATE ${PROJECT_SOURCE_DIR}/blocking/src)
target_link_libraries(bench_meeting_sets PRIVATE interlock::app)

add_executable(bench_voxel_puzzle voxel_puzzle.cpp)
target_include_directories(bench_voxel_puzzle PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(bench_voxel_puzzle PRIVATE interlock::contact)

# The multi-handed LP against CLP (Debian coinor-libclp-dev): built only where CLP is found.
find_path(CLP_INCLUDE_DIR ClpSimplex.hpp PATH_SUFFIXES coin coin-or)
find_library(CLP_LIBRARY Clp)
find_library(COIN_UTILS_LIBRARY CoinUtils)
if(CLP_INCLUDE_DIR AND CLP_LIBRARY AND COIN_UTILS_LIBRARY)
  add_executable(bench_multi_hand_lp multi_hand_lp.cpp)
  target_include_directories(bench_multi_hand_lp PRIVATE ${PROJECT_SOURCE_DIR}/blocking/src SYSTEM ${CLP_INCLUDE_DIR})
  target_compile_definitions(bench_multi_hand_lp PRIVATE INTERLOCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(bench_multi_hand_lp PRIVATE interlock::app ${CLP_LIBRARY} ${COIN_UTILS_LIBRARY})
else()
  message(STATUS "CLP not found: bench_multi_hand_lp is not built")
endif()
