# Fails if a linked firmware defines or references the heap or the C++
# exception runtime: malloc, free, calloc, realloc, operator new/delete,
# __cxa_throw, __cxa_allocate_exception, __gxx_personality_v0.
#   cmake -DNM=arm-none-eabi-nm -DELF=firmware.elf -P check_firmware_symbols.cmake
execute_process(COMMAND ${NM} -C ${ELF} OUTPUT_VARIABLE out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "nm failed on ${ELF}")
endif()
string(REPLACE "\n" ";" lines "${out}")
set(found "")
set(count 0)
foreach(line IN LISTS lines)
  # "address type name" or "         U name"
  string(REGEX REPLACE "^[0-9a-fA-F ]* [A-Za-z] " "" name "${line}")
  math(EXPR count "${count} + 1")
  foreach(pattern "^malloc$" "^free$" "^calloc$" "^realloc$" "^_malloc_r$" "^_free_r$"
                  "^operator new" "^operator delete" "^__cxa_throw$"
                  "^__cxa_allocate_exception$" "^__gxx_personality_v0$")
    if(name MATCHES "${pattern}")
      list(APPEND found "${name}")
    endif()
  endforeach()
endforeach()
if(count LESS 50)
  message(FATAL_ERROR "nm listed only ${count} symbols of ${ELF}: not a linked firmware?")
endif()
if(found)
  list(JOIN found ", " text)
  message(FATAL_ERROR "${ELF} contains: ${text}")
endif()
message(STATUS "${count} symbols in ${ELF}: no heap, no exception runtime")
