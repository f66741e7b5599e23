interlock_module(kernel
  SOURCES src/rational.cpp src/parse_number.cpp src/linear_algebra.cpp src/motion.cpp
  PRIVATE ${GMPXX_LIBRARY} ${GMP_LIBRARY})
target_include_directories(interlock_kernel PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/gmp)

# GMP interop (rational_gmp.h) for the .cpp files of other modules that hand
# numbers to GMP or CGAL; linked PRIVATE, so public headers stay GMP-free and
# rational_gmp.h is not installed.
add_library(interlock_kernel_gmp INTERFACE)
add_library(interlock::kernel_gmp ALIAS interlock_kernel_gmp)
set_target_properties(interlock_kernel_gmp PROPERTIES EXPORT_NAME kernel_gmp)
target_include_directories(interlock_kernel_gmp INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/gmp>)
target_link_libraries(interlock_kernel_gmp INTERFACE interlock_kernel ${GMPXX_LIBRARY} ${GMP_LIBRARY})
install(TARGETS interlock_kernel_gmp EXPORT interlockTargets)
