# cmake "-DA=cmd;args" "-DB=cmd;args" -P SameOutput.cmake: both commands succeed and print the same.
execute_process(COMMAND ${A} RESULT_VARIABLE ra OUTPUT_VARIABLE oa)
execute_process(COMMAND ${B} RESULT_VARIABLE rb OUTPUT_VARIABLE ob)
if(NOT ra EQUAL 0 OR NOT rb EQUAL 0 OR NOT oa STREQUAL ob OR oa STREQUAL "")
  message(FATAL_ERROR "'${A}' printed '${oa}' (${ra}), '${B}' printed '${ob}' (${rb})")
endif()
message(STATUS "both print ${oa}")
