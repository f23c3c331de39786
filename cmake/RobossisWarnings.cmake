# robossis_target_warnings(<target>): the project's warning set, errors when ROBOSSIS_WARNINGS_AS_ERRORS.
function(robossis_target_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic
      $<$<BOOL:${ROBOSSIS_WARNINGS_AS_ERRORS}>:-Werror>)
  elseif(MSVC)
    target_compile_options(${target} PRIVATE /W4 $<$<BOOL:${ROBOSSIS_WARNINGS_AS_ERRORS}>:/WX>)
  endif()
endfunction()
