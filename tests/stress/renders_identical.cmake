# Renders benchmark scenes at 1024x1024 (large enough for the band-parallel rasterizer and the parallel
# vertex stage to engage) twice, with environment variable VARIABLE set to each of VALUES (e.g.
# SWGL_THREADS 1 and 3, SWGL_SIMD sse2, avx2 and auto), and fails unless every image is identical: more
# threads or wider SIMD must never change a pixel.
# Inputs: BENCH (swgl_bench), LIB_DIR (our libraries), OUT (a scratch folder), VARIABLE, VALUES (two or more).
# A third word in a case is swgl_bench's --hints value (fastest: the accuracy modes' code paths).
set(cases "lit_spheres 50000" "fill 1024" "phong 50000" "fog 50000" "textured 50000" "gears 0" "tiny 50000"
          "elements 100000" "outlined 50000" "lit_spheres 50000 fastest" "fog 50000 fastest")
file(MAKE_DIRECTORY ${OUT})
set(failures "")
foreach(case IN LISTS cases)
  separate_arguments(words UNIX_COMMAND "${case}")
  list(GET words 0 scene)
  list(GET words 1 param)
  set(hints "")
  set(name ${scene})
  list(LENGTH words wordCount)
  if(wordCount GREATER 2)
    list(GET words 2 hintValue)
    set(hints --hints ${hintValue})
    set(name ${scene}_${hintValue})
  endif()
  set(images "")
  foreach(value IN LISTS VALUES)
    set(image ${OUT}/${name}_${value}.pam)
    execute_process(
      COMMAND ${CMAKE_COMMAND} -E env LD_LIBRARY_PATH=${LIB_DIR} ${VARIABLE}=${value}
              ${BENCH} --scene ${scene} --param ${param} --frames 1 --out ${image} ${hints}
      RESULT_VARIABLE status OUTPUT_VARIABLE output)
    if(NOT status EQUAL 0 OR NOT output MATCHES "swgl")
      list(APPEND failures "${scene}: the ${VARIABLE}=${value} render failed or did not run on swgl")
    endif()
    list(APPEND images ${image})
  endforeach()
  # Every image against the first value's.
  list(GET images 0 first)
  list(SUBLIST images 1 -1 others)
  foreach(other IN LISTS others)
    execute_process(COMMAND ${BENCH} --compare ${first} ${other} OUTPUT_VARIABLE comparison)
    if(NOT comparison MATCHES "\"max_diff\": 0,")
      list(APPEND failures "${scene}: ${VARIABLE}=${VALUES} differ (${first} vs ${other}): ${comparison}")
    endif()
    message(STATUS "${name} ${param} (${other}): ${comparison}")
  endforeach()
endforeach()
if(failures)
  message(FATAL_ERROR "${failures}")
endif()
