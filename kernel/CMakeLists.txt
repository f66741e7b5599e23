add_library(interlock_kernel
  src/rational.cpp
  src/parse_number.cpp
  src/linear_algebra.cpp
  src/motion.cpp)
add_library(interlock::kernel ALIAS interlock_kernel)
target_include_directories(interlock_kernel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/gmp)
target_link_libraries(interlock_kernel PRIVATE ${GMPXX_LIBRARY} ${GMP_LIBRARY})

# GMP interop (rational_gmp.h) for the .cpp files of other modules that hand
# numbers to GMP or CGAL; linked PRIVATE, so public headers stay GMP-free.
add_library(interlock_kernel_gmp INTERFACE)
add_library(interlock::kernel_gmp ALIAS interlock_kernel_gmp)
target_include_directories(interlock_kernel_gmp INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/gmp)
target_link_libraries(interlock_kernel_gmp INTERFACE interlock_kernel ${GMPXX_LIBRARY} ${GMP_LIBRARY})
