# interlock_module(NAME SOURCES file.cpp... [PUBLIC target...] [PRIVATE target...])
# The library interlock_NAME (alias interlock::NAME, exported as
# interlock::NAME) with the public headers of NAME/include, installed with
# them into the export set interlockTargets.
function(interlock_module name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;PUBLIC;PRIVATE")
  add_library(interlock_${name} ${arg_SOURCES})
  add_library(interlock::${name} ALIAS interlock_${name})
  set_target_properties(interlock_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(interlock_${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(interlock_${name} PUBLIC ${arg_PUBLIC} PRIVATE ${arg_PRIVATE})
  if(INTERLOCK_SANITIZE)
    # Sanitized static libraries need the sanitizers' runtime where they are linked.
    target_link_options(interlock_${name} INTERFACE -fsanitize=address,undefined)
  endif()
  install(TARGETS interlock_${name} EXPORT interlockTargets)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()
