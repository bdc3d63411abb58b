# Desktop integration and data installed beside the binaries. (Data the program reads is
# compiled into skinscreen::core; see core/CMakeLists.txt.) The application id, which names the
# desktop entry, the metainfo, the MIME package and the icon (as Flatpak requires), is
# org.skinscreen.studio.
install(FILES org.skinscreen.studio.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES org.skinscreen.studio.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES org.skinscreen.studio.mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
        RENAME org.skinscreen.studio.xml)
install(FILES icons/org.skinscreen.studio.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(DIRECTORY devices substrates samples cie virtual-lab
        DESTINATION ${CMAKE_INSTALL_DATADIR}/skinscreen
        PATTERN "*.py" EXCLUDE)

# The icon at the hicolor theme's standard sizes, rendered from the SVG at build time.
if(SKINSCREEN_BUILD_UI)
    add_executable(skinscreen_render_icon ${PROJECT_SOURCE_DIR}/packaging/render-icon.cpp)
    target_link_libraries(skinscreen_render_icon PRIVATE Qt6::Gui Qt6::Svg)
    set(SKINSCREEN_ICON_SIZES 16 22 24 32 48 64 128 256 CACHE INTERNAL "hicolor sizes of the icon")
    set(_icon_args)
    set(_icon_pngs)
    foreach(size ${SKINSCREEN_ICON_SIZES})
        set(png ${PROJECT_BINARY_DIR}/icons/hicolor/${size}x${size}/apps/org.skinscreen.studio.png)
        list(APPEND _icon_args ${size} ${png})
        list(APPEND _icon_pngs ${png})
        install(FILES ${png} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
    endforeach()
    set(_svg ${PROJECT_SOURCE_DIR}/resources/icons/org.skinscreen.studio.svg)
    set(_mk)
    foreach(size ${SKINSCREEN_ICON_SIZES})
        list(APPEND _mk ${PROJECT_BINARY_DIR}/icons/hicolor/${size}x${size}/apps)
    endforeach()
    add_custom_command(OUTPUT ${_icon_pngs}
        COMMAND ${CMAKE_COMMAND} -E make_directory ${_mk}
        COMMAND skinscreen_render_icon ${_svg} ${_icon_args}
        DEPENDS skinscreen_render_icon ${_svg}
        COMMENT "Rendering the icon at the hicolor sizes")
    add_custom_target(skinscreen_icons ALL DEPENDS ${_icon_pngs})
endif()
