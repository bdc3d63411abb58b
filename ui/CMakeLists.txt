# skinscreen::ui — Qt Widgets windows, item models, background tasks, and Qt glue.

add_library(skinscreen_ui STATIC
    designloader.cpp designloader.h
    compareview.cpp compareview.h
    gamutpanel.cpp gamutpanel.h
    gamutplot.cpp gamutplot.h
    calibrationplots.cpp calibrationplots.h
    calibrationwizard.cpp calibrationwizard.h
    fabricationtask.cpp fabricationtask.h
    fabricationdialog.cpp fabricationdialog.h
    grblworker.cpp grblworker.h
    machinepanel.cpp machinepanel.h
    mainwindow.cpp mainwindow.h
    previewtask.cpp previewtask.h
    substratelistmodel.cpp substratelistmodel.h
    studiodocument.cpp studiodocument.h
    previewcontroller.cpp previewcontroller.h
    autosave.cpp autosave.h
    skinpanel.cpp skinpanel.h
    preferences.cpp preferences.h
    studiopool.h
    skinfromphotodialog.cpp skinfromphotodialog.h
    commands/documentvaluecommand.h
    commands/addsubstratecommand.cpp commands/addsubstratecommand.h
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
target_link_libraries(skinscreen_ui PUBLIC skinscreen::core Qt6::Widgets Qt6::Concurrent Qt6::Svg Qt6::SerialPort)
