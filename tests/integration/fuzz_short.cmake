# The fuzz preset inside the default test run (CI): configures and builds the libFuzzer targets
# and the sanitised machine and file-reader tests with clang, ASan, UBSan and LeakSanitizer
# (build/fuzz), runs those tests and fuzzes each target for RUNS inputs from seed 1, which
# repeats exactly what passed here; crashes fail the test and are written to
# build/fuzz/tests/fuzz-crashes/. By hand, longer: ctest --preset fuzz with
# SKINSCREEN_FUZZ_SECONDS. -DSOURCE_DIR -DRUNS
find_program(CLANGXX clang++)
if(NOT CLANGXX)
    message(FATAL_ERROR "clang++ not found: run packaging/install-deps.sh (clang, libclang-rt-14-dev)")
endif()
foreach(step "--preset;fuzz;-DSKINSCREEN_FUZZ_RUNS=${RUNS}" "--build;--preset;fuzz")
    execute_process(COMMAND ${CMAKE_COMMAND} ${step} WORKING_DIRECTORY ${SOURCE_DIR}
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "cmake ${step} failed (${rc}):\n${out}")
    endif()
endforeach()
# The inputs an earlier run added would change what this one fuzzes: start from the seeds alone.
file(GLOB earlier ${SOURCE_DIR}/build/fuzz/tests/fuzz-corpus/*/*)
if(earlier)
    file(REMOVE ${earlier})
endif()
get_filename_component(bin ${CMAKE_COMMAND} DIRECTORY)
execute_process(COMMAND ${bin}/ctest --preset fuzz WORKING_DIRECTORY ${SOURCE_DIR}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
string(REGEX MATCHALL "(stat::number_of_executed_units|cov:|Done)[^\n]*" stats "${out}")
message(STATUS "${stats}")
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "a fuzz target failed:\n${out}")
endif()
string(REGEX MATCHALL "tests passed[^\n]*" passed "${out}")
message(STATUS "fuzz_short: ${passed}")
