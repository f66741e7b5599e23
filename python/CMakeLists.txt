# The Python module: the extension interlock._interlock (pybind11, over the
# facade interlock/interlock.h) and the pure-Python package around it, laid
# out in ${CMAKE_BINARY_DIR}/python/interlock so that PYTHONPATH=build/python
# imports it; `cmake --install BUILD --component python` copies it into the
# site-packages of the interpreter found (scripts/install-python).
set(PYBIND11_FINDPYTHON ON)
find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 CONFIG REQUIRED)

set(package_dir ${CMAKE_BINARY_DIR}/python/interlock)
pybind11_add_module(_interlock src/module.cpp src/convert.cpp)
target_link_libraries(_interlock PRIVATE interlock::interlock interlock::io interlock::check interlock::text)
target_compile_definitions(_interlock PRIVATE INTERLOCK_VERSION="${PROJECT_VERSION}")
set_target_properties(_interlock PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})

file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/interlock/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/interlock/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/interlock/py.typed)
set(copied_files)
foreach(file ${package_files})
  get_filename_component(name ${file} NAME)
  add_custom_command(OUTPUT ${package_dir}/${name} COMMAND ${CMAKE_COMMAND} -E copy ${file} ${package_dir}/${name}
                     DEPENDS ${file})
  list(APPEND copied_files ${package_dir}/${name})
endforeach()
add_custom_target(interlock_python_package ALL DEPENDS ${copied_files})
add_dependencies(_interlock interlock_python_package)

if(NOT INTERLOCK_PYTHON_INSTALL_DIR)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_paths()['platlib'])"
                  OUTPUT_VARIABLE platlib OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
  set(INTERLOCK_PYTHON_INSTALL_DIR ${platlib} CACHE PATH "Where `cmake --install --component python` puts the package")
endif()
install(TARGETS _interlock LIBRARY DESTINATION ${INTERLOCK_PYTHON_INSTALL_DIR}/interlock COMPONENT python)
install(FILES ${package_files} DESTINATION ${INTERLOCK_PYTHON_INSTALL_DIR}/interlock COMPONENT python)

# tests/python (pytest) against this build's package. pytest may come from
# another interpreter of the same version (Debian's python3-pytest when
# Python_EXECUTABLE is, say, pyenv's): the extension loads in either.
if(INTERLOCK_BUILD_TESTS)
  set(version_check "import sys, pytest; sys.exit(sys.version_info[:2] != (${Python_VERSION_MAJOR}, ${Python_VERSION_MINOR}))")
  if(NOT INTERLOCK_PYTEST_PYTHON)
    foreach(candidate ${Python_EXECUTABLE} /usr/bin/python3)
      execute_process(COMMAND ${candidate} -c "${version_check}" RESULT_VARIABLE failed OUTPUT_QUIET ERROR_QUIET)
      if(NOT failed)
        set(INTERLOCK_PYTEST_PYTHON ${candidate} CACHE FILEPATH "Python ${Python_VERSION_MAJOR}.${Python_VERSION_MINOR} with pytest, for tests/python")
        break()
      endif()
    endforeach()
  endif()
  if(NOT INTERLOCK_PYTEST_PYTHON)
    message(FATAL_ERROR "No Python ${Python_VERSION_MAJOR}.${Python_VERSION_MINOR} with pytest for tests/python "
                        "(scripts/install-deps installs Debian's python3-pytest; or set INTERLOCK_PYTEST_PYTHON)")
  endif()
  add_test(NAME PythonModule.pytest
           COMMAND ${INTERLOCK_PYTEST_PYTHON} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(PythonModule.pytest PROPERTIES
                       ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;INTERLOCK_CLI=$<TARGET_FILE:interlock>;PYTHONDONTWRITEBYTECODE=1")
endif()
