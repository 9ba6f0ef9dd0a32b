# The command-stream fuzzer (README.md): built only with -DSWGL_FUZZ=ON, whose top-level flags put
# libFuzzer's coverage, ASan and UBSan on every library. The fuzzer links the libraries' static pieces
# as libswgl.so.0 does (entry points and platform as whole archives, so the hand-written definitions
# override the generated stubs).
add_executable(swgl_command_fuzz command_fuzz.cpp fuzz_session.cpp gl_sizes.cpp
  decoders_state.cpp decoders_arrays.cpp decoders_images.cpp decoders_queries.cpp)
target_compile_options(swgl_command_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(swgl_command_fuzz PRIVATE -fsanitize=fuzzer)
target_link_libraries(swgl_command_fuzz PRIVATE
  "$<LINK_LIBRARY:WHOLE_ARCHIVE,swgl_api,swgl_platform>"
  swgl_context swgl_geometry swgl_lighting swgl_raster swgl_math)

# The smoke run: every corpus file once, then a minute of fuzzing from the corpus (new inputs go to a
# scratch folder in the build tree, never into the committed corpus).
set(SWGL_FUZZ_SECONDS 60 CACHE STRING "How long the CTest smoke run fuzzes")
# Files, not the folder, so that libFuzzer only runs them and writes nothing into the tree.
file(GLOB swgl_fuzz_corpus CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/*)
add_test(NAME fuzz.corpus COMMAND swgl_command_fuzz ${swgl_fuzz_corpus})
# The seeds in corpus/ are what encode_seed.py makes of seeds/*.calls, with the decoder table the
# fuzzer was built with.
add_test(NAME fuzz.seeds_up_to_date
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/encode_seed.py --check
          --fuzzer $<TARGET_FILE:swgl_command_fuzz>)
add_test(NAME fuzz.smoke
  COMMAND ${CMAKE_COMMAND} -E env --
          $<TARGET_FILE:swgl_command_fuzz> -max_total_time=${SWGL_FUZZ_SECONDS} -timeout=10
          -rss_limit_mb=2048 -malloc_limit_mb=512 -print_final_stats=1 -print_funcs=0
          ${CMAKE_CURRENT_BINARY_DIR}/scratch_corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set_tests_properties(fuzz.corpus fuzz.seeds_up_to_date fuzz.smoke PROPERTIES LABELS fuzz)
set_tests_properties(fuzz.smoke PROPERTIES TIMEOUT 300)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/scratch_corpus)
