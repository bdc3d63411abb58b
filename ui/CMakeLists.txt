# skinscreen::qt — the Qt glue the CLI shares with the studio, without Widgets: design loading
# (SVG through QtSvg), the preview's pool tasks, job previews and plots drawn into QImages, and
# the GRBL worker on a serial port.
add_library(skinscreen_qt STATIC
    designloader.cpp designloader.h
    gamutplot.cpp gamutplot.h
    calibrationplots.cpp calibrationplots.h
    fabricationtask.cpp fabricationtask.h
    grblworker.cpp grblworker.h
    previewtask.cpp previewtask.h
    errortext.cpp errortext.h
    studiotranslations.cpp studiotranslations.h
    displaycolour.cpp displaycolour.h
    studiopool.h
)
add_library(skinscreen::qt ALIAS skinscreen_qt)
set_target_properties(skinscreen_qt PROPERTIES AUTOMOC ON)
target_include_directories(skinscreen_qt PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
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
    compareview.cpp compareview.h
    gamutpanel.cpp gamutpanel.h
    calibrationwizard.cpp calibrationwizard.h
    fabricationdialog.cpp fabricationdialog.h
    machinepanel.cpp machinepanel.h
    preflightdialog.cpp preflightdialog.h
    toolpathview.cpp toolpathview.h
    machineconsole.cpp machineconsole.h
    inklabdialog.cpp inklabdialog.h
    replicatedialog.cpp replicatedialog.h
    mainwindow.cpp mainwindow.h
    substratelistmodel.cpp substratelistmodel.h
    studiodocument.cpp studiodocument.h
    previewcontroller.cpp previewcontroller.h
    autosave.cpp autosave.h
    documentmanager.cpp documentmanager.h
    skinpanel.cpp skinpanel.h
    recolourcontroller.cpp recolourcontroller.h
    recolourpanel.cpp recolourpanel.h
    coverupcontroller.cpp coverupcontroller.h
    coveruppanel.cpp coveruppanel.h
    preferences.cpp preferences.h
    designcolourbutton.cpp designcolourbutton.h
    skinfromphotodialog.cpp skinfromphotodialog.h
    commands/documentvaluecommand.h
    commands/addsubstratecommand.cpp commands/addsubstratecommand.h
    commands/recolourcommand.cpp commands/recolourcommand.h
    commands/coverupcommand.cpp commands/coverupcommand.h
    commands/setdesigncommand.cpp commands/setdesigncommand.h
    commands/setdevicecommand.cpp commands/setdevicecommand.h
    commands/setlutsizecommand.cpp commands/setlutsizecommand.h
    commands/setmachineprofilecommand.cpp commands/setmachineprofilecommand.h
    commands/setplacementcommand.cpp commands/setplacementcommand.h
    commands/setstrategycommand.cpp commands/setstrategycommand.h
    commands/setsubstratecommand.cpp commands/setsubstratecommand.h
)
add_library(skinscreen::ui ALIAS skinscreen_ui)
set_target_properties(skinscreen_ui PROPERTIES AUTOMOC ON)
target_include_directories(skinscreen_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(skinscreen_ui PRIVATE -Wall -Wextra -Wno-sign-compare)
target_link_libraries(skinscreen_ui PUBLIC skinscreen::qt Qt6::Widgets)
# Help ▸ User Guide shows the guide compiled in: the studio needs no documentation folder.
qt_add_resources(skinscreen_ui "user_guide" PREFIX "/docs" BASE ${PROJECT_SOURCE_DIR}/docs
                 FILES ${PROJECT_SOURCE_DIR}/docs/user-guide.md)
