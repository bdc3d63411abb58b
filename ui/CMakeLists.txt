# Sources live in folders by the artist's workflow (each folder's README.md says what is in it);
# every folder is on the include path, so a file includes another by its name alone.
set(SKINSCREEN_UI_FOLDERS common document skin preview recolour coverup consult lab machine window)
list(TRANSFORM SKINSCREEN_UI_FOLDERS PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/ OUTPUT_VARIABLE SKINSCREEN_UI_INCLUDE_DIRS)

# skinscreen::qt — the Qt glue the CLI shares with the studio, without Widgets: design loading
# (SVG through QtSvg), the preview's pool tasks, job previews and plots drawn into QImages, and
# the GRBL worker on a serial port.
add_library(skinscreen_qt STATIC
    document/designloader.cpp document/designloader.h
    preview/gamutplot.cpp preview/gamutplot.h
    lab/calibrationplots.cpp lab/calibrationplots.h
    machine/fabricationtask.cpp machine/fabricationtask.h
    machine/grblworker.cpp machine/grblworker.h
    preview/previewtask.cpp preview/previewtask.h
    common/errortext.cpp common/errortext.h
    common/studiotranslations.cpp common/studiotranslations.h
    preview/displaycolour.cpp preview/displaycolour.h
    common/studiopool.cpp common/studiopool.h
    consult/clientproof.cpp consult/clientproof.h
)
add_library(skinscreen::qt ALIAS skinscreen_qt)
set_target_properties(skinscreen_qt PROPERTIES AUTOMOC ON)
target_include_directories(skinscreen_qt PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${SKINSCREEN_UI_INCLUDE_DIRS})
target_compile_options(skinscreen_qt PRIVATE -Wall -Wextra -Wno-sign-compare)
target_link_libraries(skinscreen_qt PUBLIC skinscreen::core Qt6::Gui Qt6::Concurrent Qt6::Svg Qt6::SerialPort)
# The monitor's profile on X11 (displaycolour.cpp): the root window's _ICC_PROFILE, through xcb.
find_package(PkgConfig REQUIRED)
pkg_check_modules(XCB IMPORTED_TARGET xcb)
if(XCB_FOUND)
    target_link_libraries(skinscreen_qt PRIVATE PkgConfig::XCB)
    target_compile_definitions(skinscreen_qt PRIVATE SKINSCREEN_HAVE_XCB=1)
endif()

# skinscreen::ui — the studio's windows, widgets, item models, document and commands.
add_library(skinscreen_ui STATIC
    common/progressrow.cpp common/progressrow.h common/taskwatcher.h
    preview/compareview.cpp preview/compareview.h
    preview/tilepictures.cpp preview/tilepictures.h
    preview/gamutpanel.cpp preview/gamutpanel.h
    lab/calibrationwizard.cpp lab/calibrationwizard.h
    machine/fabricationdialog.cpp machine/fabricationdialog.h
    machine/machinepanel.cpp machine/machinepanel.h
    machine/preflightdialog.cpp machine/preflightdialog.h
    machine/toolpathview.cpp machine/toolpathview.h
    machine/machineconsole.cpp machine/machineconsole.h
    lab/inklabdialog.cpp lab/inklabdialog.h
    lab/replicatedialog.cpp lab/replicatedialog.h
    window/mainwindow.cpp window/mainwindow.h
    skin/substratelistmodel.cpp skin/substratelistmodel.h
    document/studiodocument.cpp document/studiodocument.h
    preview/previewcontroller.cpp preview/previewcontroller.h
    document/autosave.cpp document/autosave.h
    document/documentmanager.cpp document/documentmanager.h
    skin/skinpanel.cpp skin/skinpanel.h
    recolour/recolourcontroller.cpp recolour/recolourcontroller.h
    recolour/recolourpanel.cpp recolour/recolourpanel.h
    coverup/coverupcontroller.cpp coverup/coverupcontroller.h
    coverup/coveruppanel.cpp coverup/coveruppanel.h
    window/preferences.cpp window/preferences.h
    recolour/designcolourbutton.cpp recolour/designcolourbutton.h
    skin/skinfromphotodialog.cpp skin/skinfromphotodialog.h
    document/commands/documentvaluecommand.h
    document/commands/addsubstratecommand.cpp document/commands/addsubstratecommand.h
    document/commands/recolourcommand.cpp document/commands/recolourcommand.h
    document/commands/coverupcommand.cpp document/commands/coverupcommand.h document/commands/tryoncommand.h document/commands/ageingcommand.h
    consult/ageingview.cpp consult/ageingview.h consult/ageingpanel.cpp consult/ageingpanel.h
    consult/tryonpanel.cpp consult/tryonpanel.h consult/tryonview.cpp consult/tryonview.h
    document/commands/setdesigncommand.cpp document/commands/setdesigncommand.h
    document/commands/setdevicecommand.cpp document/commands/setdevicecommand.h
    document/commands/setlutsizecommand.cpp document/commands/setlutsizecommand.h
    document/commands/setmachineprofilecommand.cpp document/commands/setmachineprofilecommand.h
    document/commands/setplacementcommand.cpp document/commands/setplacementcommand.h
    document/commands/setstrategycommand.cpp document/commands/setstrategycommand.h
    document/commands/setsubstratecommand.cpp document/commands/setsubstratecommand.h
)
add_library(skinscreen::ui ALIAS skinscreen_ui)
set_target_properties(skinscreen_ui PROPERTIES AUTOMOC ON)
target_include_directories(skinscreen_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${SKINSCREEN_UI_INCLUDE_DIRS})
target_compile_options(skinscreen_ui PRIVATE -Wall -Wextra -Wno-sign-compare)
target_link_libraries(skinscreen_ui PUBLIC skinscreen::qt Qt6::Widgets)
# Help ▸ User Guide shows the guide compiled in: the studio needs no documentation folder.
qt_add_resources(skinscreen_ui "user_guide" PREFIX "/docs" BASE ${PROJECT_SOURCE_DIR}/docs
                 FILES ${PROJECT_SOURCE_DIR}/docs/user-guide.md)
