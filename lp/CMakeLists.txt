interlock_module(lp
  SOURCES
    src/halfspace.cpp
    src/lexmin.cpp
    src/lexmin_start.cpp
    src/certificate.cpp
    src/row_filter.cpp
    src/float_lexmin.cpp
    src/machine_integers.cpp
    src/basis_solution.cpp
    src/certify_claim.cpp
    src/filtered_lexmin.cpp
    src/cgal_lp.cpp
    src/nonnegative_combination.cpp
  PUBLIC interlock::kernel
  PRIVATE interlock::kernel_gmp CGAL::CGAL ${GMPXX_LIBRARY} ${GMP_LIBRARY})
