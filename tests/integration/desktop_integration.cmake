# The studio as a desktop application: the desktop entry passes desktop-file-validate, the
# AppStream metainfo passes `appstreamcli validate --pedantic` with no remark at all and names
# this version as its newest release, the ids agree, the MIME package makes projects and jobs
# (by their content) the studio's types and leaves other JSON alone, and the icon exists at
# every hicolor size. -DSOURCE_DIR -DBINARY_DIR -DWORK_DIR -DVERSION -DPROBE -DSIZES
set(res ${SOURCE_DIR}/resources)
set(failures)

find_program(DFV desktop-file-validate)
find_program(ASCLI appstreamcli)
find_program(UMD update-mime-database)
foreach(tool DFV ASCLI UMD)
    if(NOT ${tool})
        message(FATAL_ERROR "${tool} not found: run packaging/install-deps.sh (desktop-file-utils, appstream, shared-mime-info)")
    endif()
endforeach()

execute_process(COMMAND ${DFV} ${res}/org.skinscreen.studio.desktop RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out STREQUAL "")
    list(APPEND failures "desktop-file-validate (${rc}): ${out}")
endif()

execute_process(COMMAND ${ASCLI} validate --pedantic --no-net --explain ${res}/org.skinscreen.studio.metainfo.xml
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0 OR out MATCHES "(^|\n)[EWIP]: ")
    list(APPEND failures "appstreamcli validate --pedantic (${rc}): ${out}")
endif()

file(READ ${res}/org.skinscreen.studio.metainfo.xml meta)
string(REGEX MATCH "<release version=\"([^\"]+)\"" _ "${meta}")
if(NOT CMAKE_MATCH_1 STREQUAL VERSION)
    list(APPEND failures "the metainfo's newest release is '${CMAKE_MATCH_1}', the project is ${VERSION}: add a <release>")
endif()
string(REGEX MATCH "<id>([^<]+)</id>" _ "${meta}")
set(appid ${CMAKE_MATCH_1})
file(READ ${res}/org.skinscreen.studio.desktop desktop)
if(NOT EXISTS ${res}/${appid}.desktop OR NOT desktop MATCHES "\nIcon=${appid}\n")
    list(APPEND failures "the desktop entry must be ${appid}.desktop with Icon=${appid}")
endif()
foreach(type application/x-skinscreen-project application/x-skinscreen-job)
    if(NOT desktop MATCHES "MimeType=[^\n]*${type};")
        list(APPEND failures "the desktop entry does not open ${type}")
    endif()
endforeach()

# The Flatpak manifest names the same application and runs the studio.
file(READ ${SOURCE_DIR}/packaging/${appid}.yml manifest)
if(NOT manifest MATCHES "\nid: ${appid}\n" OR NOT manifest MATCHES "\ncommand: skinscreen-studio\n")
    list(APPEND failures "packaging/${appid}.yml must have id: ${appid} and command: skinscreen-studio")
endif()

# MIME: the package in a scratch XDG data folder, asked through Qt's database as the desktop would.
set(xdg ${WORK_DIR}/desktop_integration)
file(REMOVE_RECURSE ${xdg})
file(MAKE_DIRECTORY ${xdg}/mime/packages ${xdg}/files)
file(COPY_FILE ${res}/org.skinscreen.studio.mime.xml ${xdg}/mime/packages/org.skinscreen.studio.xml)
execute_process(COMMAND ${UMD} ${xdg}/mime RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0 OR out MATCHES "[Ee]rror|[Ww]arning")
    list(APPEND failures "update-mime-database (${rc}): ${out}")
endif()
file(WRITE ${xdg}/files/arm.skinscreen "{\n \"format\": \"skinscreen.project\",\n \"version\": 1\n}\n")
# A job as the writer lays it out: the design block (with a long source path) before "format".
string(REPEAT "very-long-folder-name/" 40 longpath)
file(WRITE ${xdg}/files/fish.job.json "{\n \"design\": {\n  \"columns\": 144,\n  \"source\": \"/home/artist/${longpath}fish.svg\"\n },\n \"device\": \"Reference CMYK (virtual)\",\n \"estimated_seconds\": 660.5,\n \"format\": \"skinscreen.job\"\n}\n")
file(WRITE ${xdg}/files/other.json "{\n \"name\": \"not ours\"\n}\n")
execute_process(COMMAND ${CMAKE_COMMAND} -E env XDG_DATA_DIRS=${xdg}:/usr/share XDG_DATA_HOME=${xdg}/none
                        ${PROBE} ${xdg}/files/arm.skinscreen ${xdg}/files/fish.job.json ${xdg}/files/other.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
foreach(pair "arm.skinscreen application/x-skinscreen-project" "fish.job.json application/x-skinscreen-job"
             "other.json application/json")
    if(NOT out MATCHES "/${pair}\n")
        list(APPEND failures "MIME: expected '${pair}', the database said: ${out}${err}")
    endif()
endforeach()

# Icons at every hicolor size, the size they say.
set(pngs)
foreach(size ${SIZES})
    list(APPEND pngs ${BINARY_DIR}/icons/hicolor/${size}x${size}/apps/${appid}.png)
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen ${PROBE} --png ${pngs}
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
foreach(size ${SIZES})
    if(NOT out MATCHES "${size}x${size}/apps/${appid}.png ${size}x${size}\n")
        list(APPEND failures "icon ${size}x${size} missing or of another size: ${out}${err}")
    endif()
endforeach()

if(failures)
    list(JOIN failures "\n" text)
    message(FATAL_ERROR "${text}")
endif()
message(STATUS "desktop_integration: desktop entry, metainfo, MIME types and icons are valid")
