# Validates every scene under scenes/ against schemas/tvplan-scene.xsd with xmllint.
file(GLOB_RECURSE scenes ${ROOT}/scenes/*.xml)
list(LENGTH scenes n)
if(n EQUAL 0)
  message(FATAL_ERROR "no scenes found under ${ROOT}/scenes")
endif()
execute_process(COMMAND ${XMLLINT} --noout --schema ${ROOT}/schemas/tvplan-scene.xsd ${scenes}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "schema validation failed:\n${out}${err}")
endif()
message(STATUS "${n} scenes valid")
