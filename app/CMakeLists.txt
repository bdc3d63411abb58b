# The two executables: the studio GUI and the headless CLI (both thin: parsing and start-up).
add_library(skinscreen_cli STATIC cli.cpp cli.h clisupport.h cli_calibration.cpp cli_fabrication.cpp cli_machine.cpp cli_project.cpp cli_recolour.cpp cli_coverup.cpp cli_lab.cpp cli_tryon.cpp cli_age.cpp)
target_include_directories(skinscreen_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(skinscreen_cli PUBLIC skinscreen::qt Qt6::SerialPort) # no Widgets: the CLI needs no display

qt_add_executable(skinscreen main_cli.cpp)
target_link_libraries(skinscreen PRIVATE skinscreen_cli)

qt_add_executable(skinscreen-studio WIN32 main_gui.cpp)
target_link_libraries(skinscreen-studio PRIVATE skinscreen::ui)
qt_add_resources(skinscreen-studio "studio_icon" PREFIX "/icons"
                 BASE ${PROJECT_SOURCE_DIR}/resources/icons
                 FILES ${PROJECT_SOURCE_DIR}/resources/icons/org.skinscreen.studio.svg)

foreach(t skinscreen skinscreen-studio)
    target_compile_definitions(${t} PRIVATE SKINSCREEN_VERSION="${PROJECT_VERSION}")
endforeach()
install(TARGETS skinscreen skinscreen-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# skinscreen(1), from the commands' own --help texts (packaging/make-manpage.cmake).
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/skinscreen.1
    COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen
            ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:skinscreen> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/skinscreen.1
            -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/packaging/make-manpage.cmake
    DEPENDS skinscreen ${PROJECT_SOURCE_DIR}/packaging/make-manpage.cmake
    COMMENT "Writing the skinscreen(1) manual page from its --help texts")
add_custom_target(skinscreen_manpage ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/skinscreen.1)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/skinscreen.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
