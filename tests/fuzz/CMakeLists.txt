# libFuzzer targets for nav/io (enabled by FOOTNAV_FUZZ=ON; needs clang and,
# on Debian, the package libclang-rt-14-dev). Each target links only
# footnav_nav_io, which this folder instruments for coverage and sanitizers.
# Each CTest entry fuzzes for a bounded time from the seed corpora.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "FOOTNAV_FUZZ needs clang (libFuzzer); the fuzz targets are not built")
  return()
endif()

set(FOOTNAV_FUZZ_SANITIZERS address,undefined)
target_compile_options(footnav_nav_io PRIVATE -fsanitize=fuzzer-no-link,${FOOTNAV_FUZZ_SANITIZERS}
                       -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
target_link_options(footnav_nav_io INTERFACE -fsanitize=${FOOTNAV_FUZZ_SANITIZERS})

set(FOOTNAV_FUZZ_TIME 20 CACHE STRING "Seconds each fuzz CTest entry runs")
set(data ${CMAKE_CURRENT_SOURCE_DIR}/../data)
set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/seeds)
set(corpus_stream_decoder ${data}/vectors)
set(corpus_openshoe ${seeds}/openshoe)
set(corpus_log_reader ${seeds}/log ${data}/vectors/text.csv ${data}/vectors/basic.csv)
set(corpus_truth_reader ${seeds}/truth)
set(corpus_ximu3 ${data}/vectors/ximu3)

foreach(name stream_decoder openshoe log_reader truth_reader ximu3)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE footnav_nav_io footnav_warnings)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,${FOOTNAV_FUZZ_SANITIZERS}
                         -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,${FOOTNAV_FUZZ_SANITIZERS})
  # libFuzzer adds what it finds to the first directory: a scratch copy in the build tree.
  set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus_${name})
  file(MAKE_DIRECTORY ${work})
  # Seed files given as files are read by -seed_inputs; directories as corpora.
  # Inputs are capped at 4 KB: long enough for every framing and row rule, short
  # enough for thousands of runs a second.
  set(dirs)
  set(files)
  foreach(s ${corpus_${name}})
    if(IS_DIRECTORY ${s})
      list(APPEND dirs ${s})
    else()
      list(APPEND files ${s})
    endif()
  endforeach()
  set(extra)
  if(files)
    string(REPLACE ";" "," seed_files "${files}")
    set(extra -seed_inputs=${seed_files})
  endif()
  add_test(NAME fuzz.${name}
           COMMAND fuzz_${name} -max_total_time=${FOOTNAV_FUZZ_TIME} -rss_limit_mb=512 -timeout=5
                   -max_len=4096 ${extra} ${work} ${dirs})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS "fuzz" TIMEOUT 300)
endforeach()
