# One place for the properties every nodlab target shares.
function(nodlab_target_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
endfunction()
