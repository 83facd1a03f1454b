# Fails if an object file references the heap or the C++ exception and RTTI
# runtime. Usage: cmake -DNM=nm -DOBJECTS="a.o;b.o" -P check_object_symbols.cmake
set(forbidden
  "^malloc$" "^calloc$" "^realloc$" "^free$" "^aligned_alloc$" "^posix_memalign$"
  "^operator new" "^operator delete" "^__cxa_throw$" "^__cxa_allocate_exception$"
  "^__cxa_begin_catch$" "^__gxx_personality_v0$" "^typeinfo for" "^__dynamic_cast$")
set(found "")
foreach(obj IN LISTS OBJECTS)
  execute_process(COMMAND ${NM} -C --undefined-only --format=posix ${obj}
    OUTPUT_VARIABLE out RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "nm failed on ${obj}")
  endif()
  string(REPLACE "\n" ";" lines "${out}")
  foreach(line IN LISTS lines)
    # posix format: "name type [value size]"; the name may contain spaces (demangled)
    string(REGEX REPLACE " [A-Za-z] *[0-9a-f]* *[0-9a-f]*$" "" name "${line}")
    foreach(pattern IN LISTS forbidden)
      if(name MATCHES "${pattern}")
        list(APPEND found "${obj}: ${name}")
      endif()
    endforeach()
  endforeach()
endforeach()
if(found)
  list(JOIN found "\n  " text)
  message(FATAL_ERROR "forbidden references in the restricted core:\n  ${text}")
endif()
list(LENGTH OBJECTS n)
message(STATUS "checked ${n} object(s): no heap, exception or RTTI references")
