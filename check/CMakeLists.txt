# The certificate checker: the kernel's Rational and the exact JSON reader
# only, none of the engine (certificate_check.h).
interlock_module(check SOURCES src/certificate_check.cpp PUBLIC interlock::kernel
                 PRIVATE interlock::io nlohmann_json::nlohmann_json)
target_include_directories(interlock_check PRIVATE ${CMAKE_SOURCE_DIR}/io/src)
