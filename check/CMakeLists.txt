# The certificate checker: the kernel's Rational and the exact JSON reader
# only, none of the engine (certificate_check.h).
add_library(interlock_check src/certificate_check.cpp)
add_library(interlock::check ALIAS interlock_check)
target_include_directories(interlock_check PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                           PRIVATE ${CMAKE_SOURCE_DIR}/apps/src)
target_link_libraries(interlock_check PUBLIC interlock::kernel PRIVATE interlock::app nlohmann_json::nlohmann_json)
