# Translations: `cmake --build build/default --target update_translations` refreshes the .ts
# sources from the code (lupdate); the .qm files are compiled into the studio as
# :/i18n/skinscreen_<lang>.qm. The translation_sync test fails if a tr() string is missing.
file(GLOB_RECURSE _tr_sources CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/ui/*.cpp ${PROJECT_SOURCE_DIR}/ui/*.h
    ${PROJECT_SOURCE_DIR}/app/*.cpp)
qt_add_translations(skinscreen-studio
    TS_FILES ${CMAKE_CURRENT_SOURCE_DIR}/skinscreen_de.ts
    SOURCES ${_tr_sources}
    RESOURCE_PREFIX /i18n
    LUPDATE_OPTIONS -no-obsolete -locations none)
