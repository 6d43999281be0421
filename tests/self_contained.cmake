# cmake -DROOT=DIR -P self_contained.cmake: fails, naming file and line, when a build input
# (CMakeLists.txt, cmake/*.cmake), a test, CI script, setup.sh, README or document under DIR
# names a path outside the repository: the shared folder beside it, the machine's work tree, a
# home directory. A fresh clone has none of them. The patterns are written so that this file
# does not match itself.
if(NOT ROOT)
  message(FATAL_ERROR "self_contained.cmake: pass -DROOT=<repository root>")
endif()

set(outside "[.][.]/shared|shared/(data|reference|DESIGN|STYLE)|/wor[k]/|/hom[e]/[A-Za-z]|/roo[t]/|/User[s]/")

file(GLOB_RECURSE files LIST_DIRECTORIES false RELATIVE "${ROOT}"
  "${ROOT}/CMakeLists.txt" "${ROOT}/*/CMakeLists.txt" "${ROOT}/cmake/*.cmake" "${ROOT}/tests/*"
  "${ROOT}/.ci/*" "${ROOT}/setup.sh" "${ROOT}/*README.md" "${ROOT}/docs/*")
list(FILTER files EXCLUDE REGEX "^(build|\\.git)[^/]*/")

set(found "")
foreach(rel IN LISTS files)
  file(STRINGS "${ROOT}/${rel}" hits REGEX "${outside}")
  if(NOT hits)
    continue()
  endif()
  # Only for a file that matches: each match with its line number.
  file(READ "${ROOT}/${rel}" rest)
  set(line 1)
  while(rest MATCHES "${outside}")
    set(hit "${CMAKE_MATCH_0}")
    string(FIND "${rest}" "${hit}" at)
    string(SUBSTRING "${rest}" 0 ${at} before)
    string(REGEX MATCHALL "\n" newlines "${before}")
    list(LENGTH newlines skipped)
    math(EXPR line "${line} + ${skipped}")
    string(APPEND found "${rel}:${line}: names a path outside the repository ('${hit}')\n")
    string(LENGTH "${hit}" length)
    math(EXPR at "${at} + ${length}")
    string(SUBSTRING "${rest}" ${at} -1 rest)
  endwhile()
endforeach()

list(LENGTH files count)
if(found)
  message(FATAL_ERROR "${found}")
endif()
message(STATUS "${count} files checked: no path outside the repository")
