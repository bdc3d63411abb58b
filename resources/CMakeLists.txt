# Desktop integration and data installed beside the binaries. (Data the program reads is
# compiled into skinscreen::core; see core/CMakeLists.txt.)
install(FILES skinscreen-studio.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES icons/skinscreen-studio.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES org.skinscreen.Studio.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(DIRECTORY devices substrates samples cie virtual-lab
        DESTINATION ${CMAKE_INSTALL_DATADIR}/skinscreen)
