add_library(interlock_kernel
  src/rational.cpp
  src/parse_number.cpp
  src/linear_algebra.cpp
  src/motion.cpp)
add_library(interlock::kernel ALIAS interlock_kernel)
target_include_directories(interlock_kernel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(interlock_kernel PRIVATE ${GMPXX_LIBRARY} ${GMP_LIBRARY})
