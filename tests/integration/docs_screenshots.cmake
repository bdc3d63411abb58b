# docs/make-screenshots.sh takes the documentation's pictures in English and German under
# xvfb-run; this runs it into a scratch folder and checks that every picture is there and that
# the languages differ (the German one is translated, not a copy).
set(out ${WORK_DIR}/docs-screenshots)
file(REMOVE_RECURSE ${out})
execute_process(COMMAND ${CMAKE_COMMAND} -E env LANGUAGES=en\ de
                        sh ${SOURCE_DIR}/docs/make-screenshots.sh ${BINARY_DIR} ${out}
                RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "make-screenshots.sh failed (${rc}):\n${o}\n${e}")
endif()
foreach(name studio recolour machine tryon ageing)
    foreach(lang en de)
        set(png ${out}/${name}-${lang}.png)
        if(NOT EXISTS ${png})
            message(FATAL_ERROR "${png} was not written:\n${o}\n${e}")
        endif()
        file(SIZE ${png} size)
        file(READ ${png} magic LIMIT 8 HEX)
        if(size LESS 20000 OR NOT magic STREQUAL "89504e470d0a1a0a")
            message(FATAL_ERROR "${png} is not a screenshot (${size} bytes, starts ${magic})")
        endif()
    endforeach()
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${out}/${name}-en.png ${out}/${name}-de.png RESULT_VARIABLE same)
    if(same EQUAL 0)
        message(FATAL_ERROR "${name}: the German screenshot is the English one")
    endif()
endforeach()
message(STATUS "docs_screenshots: 10 pictures in ${out}")
