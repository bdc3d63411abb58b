# CPack: a Debian package with the binaries, data and desktop entry.
set(CPACK_PACKAGE_NAME "skinscreen-studio")
set(CPACK_PACKAGE_VENDOR "Skin-Screen Studio developers")
set(CPACK_PACKAGE_CONTACT "Skin-Screen Studio developers <skinscreen@example.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_GENERATOR "DEB")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION "graphics")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "")
set(CPACK_STRIP_FILES ON)
include(CPack)

