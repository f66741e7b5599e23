# Installs the build into a fresh prefix, then configures, builds and tests
# examples/embedding against it, as a project outside the tree would.
# -D BUILD_DIR=... -D SOURCE_DIR=... -D WORK_DIR=...
file(REMOVE_RECURSE ${WORK_DIR})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "failed: ${ARGN}\n${out}")
  endif()
endfunction()
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix)
# The public headers include no CGAL or GMP header.
file(GLOB_RECURSE headers ${WORK_DIR}/prefix/include/*.h)
foreach(header ${headers})
  file(STRINGS ${header} includes REGEX "#include [<\"](CGAL/|gmp|mpfr|boost/|nlohmann/)")
  if(includes)
    message(FATAL_ERROR "${header} includes ${includes}")
  endif()
endforeach()
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/embedding -B ${WORK_DIR}/build -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build -j2)
run(${CMAKE_CTEST_COMMAND} --test-dir ${WORK_DIR}/build --output-on-failure)
# docs/library.md shows check.cpp (without its first line, a comment) and
# its output as fenced blocks, verbatim.
file(READ ${SOURCE_DIR}/docs/library.md guide)
file(READ ${SOURCE_DIR}/examples/embedding/check.cpp code)
string(REGEX REPLACE "^//[^\n]*\n" "" code "${code}")
string(FIND "${guide}" "```cpp\n${code}```" at)
if(at EQUAL -1)
  message(FATAL_ERROR "docs/library.md: the worked example is not examples/embedding/check.cpp")
endif()
execute_process(COMMAND ${WORK_DIR}/build/check WORKING_DIRECTORY ${SOURCE_DIR}/examples/embedding
                OUTPUT_VARIABLE printed RESULT_VARIABLE status)
string(FIND "${guide}" "```\n${printed}```" at)
if(NOT status EQUAL 0 OR at EQUAL -1)
  message(FATAL_ERROR "docs/library.md: the worked example's output is not what check prints (exit ${status}):\n${printed}")
endif()
file(REMOVE_RECURSE ${WORK_DIR})
