# cmake -DOBJDUMP=... -DELF=... -DOUT=... -P disassemble.cmake: OUT = objdump -d ELF.
execute_process(COMMAND ${OBJDUMP} -d ${ELF} OUTPUT_FILE ${OUT} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${OBJDUMP} -d ${ELF} failed (${rc})")
endif()
