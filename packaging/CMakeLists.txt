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
# The studio's menus in the desktop's language and Wayland sessions; shared-mime-info,
# desktop-file-utils and the icon cache update themselves through dpkg triggers.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-wayland, qt6-translations-l10n, shared-mime-info")
set(CPACK_PACKAGE_DESCRIPTION "A design studio for tattoo artists: it predicts physically (Kubelka-Munk, the skin as one more ink) how a colour tattoo will look healed on a given skin, flags colours that will not show and proposes ones that do, plans cover-ups, exports soft-proof LUTs and ICC profiles, and drives a GRBL CNC tattoo machine. skinscreen is its command line.")
set(CPACK_STRIP_FILES ON)
include(CPack)

