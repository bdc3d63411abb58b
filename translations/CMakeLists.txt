# Translations: `cmake --build build/default --target update_translations` refreshes the .ts
# sources from the code (lupdate); the .qm files are compiled into the studio as
# :/i18n/skinscreen_<lang>.qm. The translation_tests (tests/ui/translations_test.cpp) fail if a string is missing, untranslated,
# obsolete, or loses a placeholder or shortcut marker.
# The core's error messages are read too: SKS_MSG / SKS_MSG_IN mark their English templates
# (core/include/skinscreen/common/message.h), which ui/errortext.cpp translates.
file(GLOB_RECURSE _tr_sources CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/ui/*.cpp ${PROJECT_SOURCE_DIR}/ui/*.h
    ${PROJECT_SOURCE_DIR}/app/*.cpp
    ${PROJECT_SOURCE_DIR}/core/src/*.cpp)
set(SKINSCREEN_LANGUAGES de es fr pt_BR CACHE INTERNAL "The studio's translations besides English")
# How lupdate reads the core's SKS_MSG / SKS_MSG_IN; translation_tests runs lupdate with the same.
set(SKINSCREEN_LUPDATE_ALIASES "QT_TR_NOOP+=SKS_MSG,QT_TRANSLATE_NOOP+=SKS_MSG_IN" CACHE INTERNAL "")
set(_ts_files)
foreach(_lang IN LISTS SKINSCREEN_LANGUAGES)
    list(APPEND _ts_files ${CMAKE_CURRENT_SOURCE_DIR}/skinscreen_${_lang}.ts)
endforeach()
qt_add_translations(skinscreen-studio
    TS_FILES ${_ts_files}
    SOURCES ${_tr_sources}
    RESOURCE_PREFIX /i18n
    LUPDATE_OPTIONS -no-obsolete -locations none -silent
                    -tr-function-alias ${SKINSCREEN_LUPDATE_ALIASES})
