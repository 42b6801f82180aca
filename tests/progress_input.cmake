# Writes OUT: N x N overlapping squares (side 5, 3 apart), counterclockwise, so closed curves with
# many crossings: big enough for every stage of `arcsweep arrange --progress` to pass its 10 %
# steps, small enough to arrange in a blink.
#   cmake -DOUT=file.curves [-DN=30] -P progress_input.cmake
if(NOT DEFINED N)
  set(N 30)
endif()
set(text "# ${N} x ${N} overlapping squares (tests/progress_input.cmake)\n")
math(EXPR last "${N} - 1")
foreach(i RANGE ${last})
  math(EXPR x0 "3 * ${i}")
  math(EXPR x1 "${x0} + 5")
  foreach(j RANGE ${last})
    math(EXPR y0 "3 * ${j}")
    math(EXPR y1 "${y0} + 5")
    string(APPEND text "S ${x0} ${y0} ${x1} ${y0}\nS ${x1} ${y0} ${x1} ${y1}\nS ${x1} ${y1} ${x0} ${y1}\nS ${x0} ${y1} ${x0} ${y0}\n")
  endforeach()
endforeach()
file(WRITE "${OUT}" "${text}")
