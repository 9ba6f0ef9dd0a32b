# Renders benchmark scenes at 1024x1024 (large enough for the band-parallel rasterizer and the parallel
# vertex stage to engage) with SWGL_THREADS=1 and SWGL_THREADS=3, and fails unless every image is
# identical: more threads must never change a pixel.
# Inputs: BENCH (swgl_bench), LIB_DIR (our libraries), OUT (a scratch folder).
set(cases "lit_spheres 50000" "fill 1024" "phong 50000" "fog 50000" "gears 0" "tiny 50000" "elements 100000")
file(MAKE_DIRECTORY ${OUT})
set(failures "")
foreach(case IN LISTS cases)
  separate_arguments(words UNIX_COMMAND "${case}")
  list(GET words 0 scene)
  list(GET words 1 param)
  foreach(threads 1 3)
    execute_process(
      COMMAND ${CMAKE_COMMAND} -E env LD_LIBRARY_PATH=${LIB_DIR} SWGL_THREADS=${threads}
              ${BENCH} --scene ${scene} --param ${param} --frames 1 --out ${OUT}/${scene}_${threads}.pam
      RESULT_VARIABLE status OUTPUT_VARIABLE output)
    if(NOT status EQUAL 0 OR NOT output MATCHES "swgl")
      list(APPEND failures "${scene}: the ${threads}-thread render failed or did not run on swgl")
    endif()
  endforeach()
  execute_process(COMMAND ${BENCH} --compare ${OUT}/${scene}_1.pam ${OUT}/${scene}_3.pam OUTPUT_VARIABLE comparison)
  if(NOT comparison MATCHES "\"max_diff\": 0,")
    list(APPEND failures "${scene}: 1 and 3 threads differ: ${comparison}")
  endif()
  message(STATUS "${scene} ${param}: ${comparison}")
endforeach()
if(failures)
  message(FATAL_ERROR "${failures}")
endif()
