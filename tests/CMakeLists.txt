include(GoogleTest)
# One GoogleTest binary per module; each folder's *_test.cpp files form it.
function(interlock_module_test module)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp)
  add_executable(${module}_tests ${sources})
  target_link_libraries(${module}_tests PRIVATE ${ARGN} GTest::gtest_main)
  target_include_directories(${module}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${module}_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${module} FIXTURES_SETUP certificates)
endfunction()

interlock_module_test(kernel interlock::kernel interlock::kernel_gmp)
# The lp tests also compare covered-cells searches with and without the float LP.
interlock_module_test(lp interlock::lp interlock::arrangement CGAL::CGAL)
interlock_module_test(arrangement interlock::arrangement interlock::kernel_gmp CGAL::CGAL)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
# The certificate tests (any module may make some) write every certificate
# (pipeline writes them, check checks them) into certificates/, mutated ones into
# certificates/mutated/; after all module tests (the fixture "certificates")
# the Python checker checks them.
interlock_module_test(blocking interlock::blocking interlock::pipeline interlock::check)
interlock_module_test(check interlock::check interlock::pipeline nlohmann_json::nlohmann_json)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/certificates/mutated)
add_test(NAME PythonChecker.AcceptsEveryCertificateTheTestsMake
         COMMAND sh -c "'${Python3_EXECUTABLE}' '${CMAKE_SOURCE_DIR}/python/check_certificate.py' '${CMAKE_CURRENT_BINARY_DIR}'/certificates/*.json")
set_tests_properties(PythonChecker.AcceptsEveryCertificateTheTestsMake PROPERTIES FIXTURES_REQUIRED certificates LABELS check)
set(certificate_definitions INTERLOCK_CERTIFICATE_DIR="${CMAKE_CURRENT_BINARY_DIR}/certificates"
    INTERLOCK_PYTHON="${Python3_EXECUTABLE}" INTERLOCK_PYTHON_CHECKER="${CMAKE_SOURCE_DIR}/python/check_certificate.py")
foreach(target blocking_tests check_tests)
  target_compile_definitions(${target} PRIVATE ${certificate_definitions})
endforeach()
# The certificate tests certify the benchmarks' random families too.
target_include_directories(blocking_tests PRIVATE ${PROJECT_SOURCE_DIR})
interlock_module_test(contact interlock::contact interlock::blocking)
# The float-export tests read the generated examples' exact meshes.
target_compile_definitions(contact_tests PRIVATE INTERLOCK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
interlock_module_test(io interlock::io interlock::contact nlohmann_json::nlohmann_json)
target_compile_definitions(io_tests PRIVATE INTERLOCK_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                            INTERLOCK_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
interlock_module_test(pipeline interlock::pipeline)
target_compile_definitions(pipeline_tests PRIVATE INTERLOCK_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                                  INTERLOCK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
interlock_module_test(apps interlock::app interlock::check nlohmann_json::nlohmann_json)

# The CLI tests run the real binary on files in the source tree (and write
# certificates with it).
add_dependencies(apps_tests interlock)
target_compile_definitions(apps_tests PRIVATE ${certificate_definitions} INTERLOCK_CLI="$<TARGET_FILE:interlock>"
                                              INTERLOCK_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                              INTERLOCK_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# The generated examples: the generator's output and the answers.
interlock_module_test(examples interlock::app nlohmann_json::nlohmann_json)
add_dependencies(examples_tests interlock make_examples)
target_compile_definitions(examples_tests PRIVATE INTERLOCK_CLI="$<TARGET_FILE:interlock>"
                                                  INTERLOCK_MAKE_EXAMPLES="$<TARGET_FILE:make_examples>"
                                                  INTERLOCK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The facade, used as a program outside the tree would.
interlock_module_test(interlock interlock::interlock)
target_compile_definitions(interlock_tests PRIVATE INTERLOCK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The installed package from outside the tree (examples/embedding).
add_test(NAME Package.ConsumerProject
         COMMAND ${CMAKE_COMMAND} -D BUILD_DIR=${CMAKE_BINARY_DIR} -D SOURCE_DIR=${CMAKE_SOURCE_DIR}
                 -D WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer -P ${CMAKE_CURRENT_SOURCE_DIR}/package/consumer_test.cmake)
set_tests_properties(Package.ConsumerProject PROPERTIES LABELS package TIMEOUT 600)

# The doc test: the command transcripts of README.md, docs/*.md and
# examples/**/README.md print what they show (tests/docs/check_transcripts.py);
# and, on a page made stale on purpose, it says where and what differs.
set(doc_test ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_transcripts.py --interlock $<TARGET_FILE:interlock>
             --root ${CMAKE_SOURCE_DIR})
add_test(NAME Docs.TranscriptsPrintWhatTheyShow COMMAND ${doc_test})
add_test(NAME Docs.StaleTranscriptIsReported COMMAND ${doc_test} ${CMAKE_CURRENT_SOURCE_DIR}/docs/data/stale.md)
# docs/cli.md's synopsis names each subcommand's options, no more, no less.
set(synopsis_test ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_synopsis.py --interlock $<TARGET_FILE:interlock>)
add_test(NAME Docs.SynopsisNamesEveryOption COMMAND ${synopsis_test} --page ${CMAKE_SOURCE_DIR}/docs/cli.md)
add_test(NAME Docs.StaleSynopsisIsReported COMMAND ${synopsis_test} --page ${CMAKE_CURRENT_SOURCE_DIR}/docs/data/stale_synopsis.md)
set_tests_properties(Docs.StaleSynopsisIsReported PROPERTIES PASS_REGULAR_EXPRESSION
  "synopsis of `verify` lacks --twist \\(in --help\\)\n[^\n]*synopsis of `verify` shows --colour, not in --help\nsynopsis: 2 differences")
set_tests_properties(Docs.TranscriptsPrintWhatTheyShow Docs.StaleTranscriptIsReported Docs.SynopsisNamesEveryOption
                     Docs.StaleSynopsisIsReported PROPERTIES LABELS docs TIMEOUT 600)
set_tests_properties(Docs.StaleTranscriptIsReported PROPERTIES PASS_REGULAR_EXPRESSION
  "stale.md:27: expected 'SEPARABLE: {A} moves with twist \\(1, 0\\) while the rest stays', printed 'INTERLOCKED[^\n]*\n.*stale.md:34: the output goes on after the last line shown, with 'b'.*stale.md:39: skipped because it shows what a skip looks like\ndoc test: 5 commands run, 2 printed other than shown, 1 blocks skipped")
