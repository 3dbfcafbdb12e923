# One place for the warning policy, applied to every swoop target.
function(swoop_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                         -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual)
  if(SWOOP_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# Adds library swoop_<name> from the given sources, with its public include root at src/.
function(swoop_library name)
  add_library(swoop_${name} ${ARGN})
  add_library(swoop::${name} ALIAS swoop_${name})
  target_include_directories(swoop_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  swoop_warnings(swoop_${name})
  set_property(GLOBAL APPEND PROPERTY SWOOP_LIBRARIES ${name})  # checked by swoop_check_layers
endfunction()
