# Fuzz harnesses, one per parser family (see docs/fuzzing.md):
#   PKM_FUZZ=ON (clang):  fuzz_<harness>, libFuzzer programs (scripts/fuzz.sh runs them)
#   PKM_BUILD_TESTS=ON:   fuzz_<harness>_corpus, the same entry point over fuzz/corpus/<harness>/
#                         through fuzz/corpus_driver.cpp, as CTest fuzz.corpus.<harness>
set(PKM_FUZZ_HARNESSES format1 expression dedicated states_csv table_csv cli_args)
set(PKM_APPS ${CMAKE_SOURCE_DIR}/apps/pkm)
set(fuzz_extra_states_csv ${PKM_APPS}/states_csv.cpp)
set(fuzz_extra_table_csv ${PKM_APPS}/table_csv.cpp)
set(fuzz_extra_cli_args ${PKM_APPS}/common.cpp ${PKM_APPS}/machine_args.cpp)

function(pkm_fuzz_target target harness)
  add_executable(${target} ${CMAKE_CURRENT_SOURCE_DIR}/${harness}.cpp ${fuzz_extra_${harness}} ${ARGN})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PKM_APPS})
  target_link_libraries(${target} PRIVATE pkm::pkm CLI11::CLI11 pkm_warnings)
endfunction()

foreach(harness ${PKM_FUZZ_HARNESSES})
  if(PKM_FUZZ)
    pkm_fuzz_target(fuzz_${harness} ${harness})
    target_link_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer)
  endif()
  if(PKM_BUILD_TESTS)
    pkm_fuzz_target(fuzz_${harness}_corpus ${harness} ${CMAKE_CURRENT_SOURCE_DIR}/corpus_driver.cpp)
    add_test(NAME fuzz.corpus.${harness}
             COMMAND fuzz_${harness}_corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${harness})
    # a hang is a failure: the whole corpus runs in well under a second per input
    set_tests_properties(fuzz.corpus.${harness} PROPERTIES LABELS fuzz TIMEOUT 300)
  endif()
endforeach()
