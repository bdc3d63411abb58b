set(SKINSCREEN_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)

# Fuzz targets (tests/fuzz): with SKINSCREEN_BUILD_FUZZERS (the fuzz preset, clang) libFuzzer runs
# each from its seed corpus and its kept crashes for SKINSCREEN_FUZZ_SECONDS (test fuzz_<name>,
# label fuzz; new inputs go to the build folder, not the source); in every other build the same
# targets replay the seeds and the crashes (test fuzz_replay_<name>).
set(SKINSCREEN_FUZZ_SECONDS 20 CACHE STRING "How long each fuzz_<name> test fuzzes (the fuzz preset)")
set(SKINSCREEN_FUZZ_RUNS 0 CACHE STRING "If > 0: fuzz this many inputs from seed 1 instead (repeatable)")
if(SKINSCREEN_FUZZ_RUNS GREATER 0)
    set(_fuzz_budget -seed=1 -runs=${SKINSCREEN_FUZZ_RUNS})
else()
    set(_fuzz_budget -max_total_time=${SKINSCREEN_FUZZ_SECONDS})
endif()
foreach(target measurements json grbl image)
    set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${target})
    set(kept ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions/${target})
    if(SKINSCREEN_BUILD_FUZZERS)
        add_executable(fuzz_${target} fuzz/fuzz_${target}.cpp)
        target_link_libraries(fuzz_${target} PRIVATE skinscreen::core)
        target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
        set(work ${CMAKE_CURRENT_BINARY_DIR}/fuzz-corpus/${target})
        file(MAKE_DIRECTORY ${work} ${CMAKE_CURRENT_BINARY_DIR}/fuzz-crashes)
        add_test(NAME fuzz_${target}
                 COMMAND fuzz_${target} ${_fuzz_budget} -timeout=10 -rss_limit_mb=2048
                         -max_len=65536 -print_final_stats=1
                         -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/fuzz-crashes/${target}-
                         ${work} ${seeds} ${kept})
        set_tests_properties(fuzz_${target} PROPERTIES LABELS fuzz
                             TIMEOUT 0 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizers/lsan.supp;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
    elseif(SKINSCREEN_BUILD_TESTS)
        add_executable(fuzz_replay_${target} fuzz/fuzz_${target}.cpp fuzz/replay_main.cpp)
        target_link_libraries(fuzz_replay_${target} PRIVATE skinscreen::core)
        add_test(NAME fuzz_replay_${target} COMMAND fuzz_replay_${target} ${seeds} ${kept})
    endif()
endforeach()
if(SKINSCREEN_BUILD_FUZZERS)
    # The machine tests and the core's file readers under ASan, UBSan and LeakSanitizer, in the
    # same clang build (the fuzz preset), so that CI runs them sanitised within its budget; the
    # whole suite runs sanitised by hand (the asan preset).
    find_package(GTest REQUIRED)
    add_library(grbl_emulator_sanitized STATIC machine/grblemulator.cpp machine/ptygrbl.cpp)
    target_include_directories(grbl_emulator_sanitized PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/machine)
    target_link_libraries(grbl_emulator_sanitized PUBLIC skinscreen::core util)
    add_executable(sanitized_tests machine/grbl_protocol_test.cpp machine/jobrunner_test.cpp machine/session_test.cpp
                                   core/io/cgats_test.cpp core/io/materialio_test.cpp core/project/project_test.cpp)
    target_link_libraries(sanitized_tests PRIVATE skinscreen::core grbl_emulator_sanitized GTest::gtest_main
                          nlohmann_json::nlohmann_json)
    target_include_directories(sanitized_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
    target_compile_definitions(sanitized_tests PRIVATE SKINSCREEN_TEST_DATA="${SKINSCREEN_TEST_DATA}"
                               SKINSCREEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    add_test(NAME sanitized_core_machine_tests COMMAND sanitized_tests)
    set_tests_properties(sanitized_core_machine_tests PROPERTIES LABELS sanitized TIMEOUT 1200
        ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizers/lsan.supp;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endif()

if(SKINSCREEN_BUILD_TESTS AND NOT SKINSCREEN_BUILD_FUZZERS)
    # A short, repeatable fuzz of every target in the default run (tests/integration/fuzz_short.cmake).
    set(SKINSCREEN_FUZZ_SHORT_RUNS 4000 CACHE STRING "Inputs per target for the fuzz_short test (0: no such test)")
    if(SKINSCREEN_FUZZ_SHORT_RUNS GREATER 0)
        add_test(NAME fuzz_short COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DRUNS=${SKINSCREEN_FUZZ_SHORT_RUNS}
                                         -P ${CMAKE_CURRENT_SOURCE_DIR}/integration/fuzz_short.cmake)
        # Started first (a high COST), as it builds the fuzz preset: the other tests run beside it.
        set_tests_properties(fuzz_short PROPERTIES LABELS fuzz TIMEOUT 2400 COST 100000)
    endif()
endif()

if(SKINSCREEN_BUILD_TESTS)
    # The GRBL 1.1 emulator the machine tests stream into.
    add_library(grbl_emulator STATIC machine/grblemulator.cpp machine/grblemulator.h
                                     machine/ptygrbl.cpp machine/ptygrbl.h)
    target_include_directories(grbl_emulator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/machine)
    target_link_libraries(grbl_emulator PUBLIC skinscreen::core util)

    add_executable(core_tests
        core/common/locale_test.cpp
        core/common/executor_test.cpp
        core/common/cancellation_test.cpp
        core/preview/previewengine_test.cpp
        core/preview/tiledpreview_test.cpp
        core/colorimetry/ciede2000_test.cpp
        core/colorimetry/colorimeter_test.cpp
        core/spectral/spectrum_test.cpp
        core/colorimetry/upsampling_test.cpp
        core/colormanagement/colormanagement_test.cpp
        core/km/mixer_test.cpp
        core/km/device_test.cpp
        core/io/materialio_test.cpp
        core/io/cgats_test.cpp
        core/io/image_test.cpp
        core/library/library_test.cpp
        core/separation/separator_test.cpp
        core/gamut/gamutdescriptor_test.cpp
        core/gamut/gamutmapper_test.cpp
        core/lut/separationlut_test.cpp
        core/lut/iccprofile_test.cpp
        core/calibration/calibration_test.cpp
        core/calibration/inklab_test.cpp
        core/fabrication/fabrication_test.cpp
        core/fabrication/machineruns_test.cpp
        core/fabrication/trace_test.cpp
        core/fabrication/jobbuilder_test.cpp
        core/fabrication/timedpath_test.cpp
        core/project/project_test.cpp
        core/skin/photoskin_test.cpp
        core/skin/replicate_test.cpp
        core/recolour/recolour_test.cpp
        core/coverup/coverup_test.cpp
        core/tryon/tryon_test.cpp
        core/ageing/ageing_test.cpp
        machine/grbl_protocol_test.cpp
        machine/jobrunner_test.cpp
        machine/session_test.cpp
    )
    target_link_libraries(core_tests PRIVATE skinscreen::core grbl_emulator GTest::gtest_main
                          OpenImageIO::OpenImageIO PkgConfig::LCMS2 PkgConfig::OpenColorIO
                          nlohmann_json::nlohmann_json)
    target_include_directories(core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
    target_compile_definitions(core_tests PRIVATE SKINSCREEN_TEST_DATA="${SKINSCREEN_TEST_DATA}")
    gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)

    # The core's modules form a pipeline without cycles.
    add_test(NAME core_layers COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                                      -P ${CMAKE_CURRENT_SOURCE_DIR}/integration/core_layers.cmake)

    if(SKINSCREEN_BUILD_UI)
        add_executable(ui_tests ui/ui_main.cpp ui/mainwindow_test.cpp ui/designloader_test.cpp
                               ui/calibrationwizard_test.cpp ui/fabricationdialog_test.cpp
                               ui/machine_test.cpp ui/document_test.cpp
                               ui/skin_test.cpp ui/compareview_test.cpp
                               ui/backgroundtask_test.cpp ui/recolour_test.cpp
                               ui/coverup_test.cpp ui/colourmanagement_test.cpp ui/tilepictures_test.cpp
                               ui/tryon_test.cpp ui/ageing_test.cpp ui/largedesign_test.cpp)
        set_target_properties(ui_tests PROPERTIES AUTOMOC ON)
        target_link_libraries(ui_tests PRIVATE skinscreen::ui grbl_emulator GTest::gtest Qt6::Test
                              OpenImageIO::OpenImageIO PkgConfig::LCMS2)
        target_include_directories(ui_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
        target_compile_definitions(ui_tests PRIVATE SKINSCREEN_TEST_DATA="${SKINSCREEN_TEST_DATA}"
                                   SKINSCREEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
        gtest_discover_tests(ui_tests DISCOVERY_TIMEOUT 60
            PROPERTIES LABELS ui ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
        # The monitor's profile as X11 reports it, on a real X server.
        pkg_check_modules(XCB_TEST IMPORTED_TARGET xcb)
        find_program(XVFB_RUN xvfb-run)
        if(XCB_TEST_FOUND)
            target_link_libraries(ui_tests PRIVATE PkgConfig::XCB_TEST)
            target_compile_definitions(ui_tests PRIVATE SKINSCREEN_TEST_XCB=1)
            if(XVFB_RUN)
                add_test(NAME x11_monitor_profile
                         COMMAND ${XVFB_RUN} -a $<TARGET_FILE:ui_tests> --gtest_filter=DisplayColour.TheSystemProfile*)
                set_tests_properties(x11_monitor_profile PROPERTIES LABELS ui TIMEOUT 120 ENVIRONMENT "QT_QPA_PLATFORM=xcb"
                                     FAIL_REGULAR_EXPRESSION "SKIPPED|No tests ran")
            endif()
        endif()

        # The languages: complete .ts files, placeholders and shortcuts kept, core errors translated.
        string(REPLACE ";" "," _languages_commas "${SKINSCREEN_LANGUAGES}")
        add_executable(translation_tests ui/translations_test.cpp)
        target_link_libraries(translation_tests PRIVATE skinscreen::ui GTest::gtest)
        target_compile_definitions(translation_tests PRIVATE
            SKINSCREEN_TS_DIR="${PROJECT_SOURCE_DIR}/translations"
            SKINSCREEN_QM_DIR="${PROJECT_BINARY_DIR}/translations"
            SKINSCREEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
            SKINSCREEN_LUPDATE="$<TARGET_FILE:Qt6::lupdate>"
            SKINSCREEN_LUPDATE_ALIASES="${SKINSCREEN_LUPDATE_ALIASES}"
            SKINSCREEN_LANGUAGES="${_languages_commas}")
        add_dependencies(translation_tests skinscreen-studio_lrelease)
        gtest_discover_tests(translation_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ui)

        add_executable(cli_tests integration/cli_test.cpp)
        target_link_libraries(cli_tests PRIVATE skinscreen::core grbl_emulator GTest::gtest_main Qt6::Gui Qt6::Svg
                              PkgConfig::LCMS2 PkgConfig::OpenColorIO OpenImageIO::OpenImageIO)
        target_include_directories(cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
        target_compile_definitions(cli_tests PRIVATE
            SKINSCREEN_TEST_DATA="${SKINSCREEN_TEST_DATA}"
            SKINSCREEN_CLI="$<TARGET_FILE:skinscreen>"
            SKINSCREEN_STUDIO="$<TARGET_FILE:skinscreen-studio>"
            SKINSCREEN_MANPAGE="${PROJECT_BINARY_DIR}/app/skinscreen.1"
            SKINSCREEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
        add_dependencies(cli_tests skinscreen skinscreen-studio skinscreen_manpage)
        gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60
            PROPERTIES LABELS integration ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

        # The German .ts must hold every tr() string of the code (run update_translations).
        # The desktop entry, AppStream metainfo, MIME types and icons (desktop_integration.cmake).
        add_executable(skinscreen_mime_probe integration/mimeprobe.cpp)
        target_link_libraries(skinscreen_mime_probe PRIVATE Qt6::Gui)
        add_dependencies(skinscreen_mime_probe skinscreen_icons)
        add_test(NAME desktop_integration
                 COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
                         -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR} -DVERSION=${PROJECT_VERSION}
                         -DPROBE=$<TARGET_FILE:skinscreen_mime_probe> "-DSIZES=${SKINSCREEN_ICON_SIZES}"
                         -P ${CMAKE_CURRENT_SOURCE_DIR}/integration/desktop_integration.cmake)
        # The .deb unpacked into a scratch root, its dependencies checked, its binaries run.
        add_test(NAME deb_package
                 COMMAND ${CMAKE_COMMAND} -DBINARY_DIR=${PROJECT_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}
                         -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/integration/deb_package.cmake)
        set_tests_properties(deb_package PROPERTIES LABELS packaging TIMEOUT 600 COST 1000)
        # The documentation's screenshots in two languages, by their script under xvfb-run.
        add_test(NAME docs_screenshots
                 COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
                         -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/integration/docs_screenshots.cmake)
        set_tests_properties(docs_screenshots PROPERTIES LABELS integration TIMEOUT 600)
    endif()
endif()

if(SKINSCREEN_BUILD_BENCHMARKS)
    add_executable(skinscreen_benchmarks benchmarks/separation_benchmark.cpp
                                         benchmarks/lut_benchmark.cpp
                                         benchmarks/calibration_benchmark.cpp
                                         benchmarks/fabrication_benchmark.cpp
                                         benchmarks/recolour_benchmark.cpp
                                         benchmarks/coverup_benchmark.cpp
                                         benchmarks/lab_benchmark.cpp
                                         benchmarks/preview_benchmark.cpp
                                         benchmarks/cli_benchmark.cpp)
    target_link_libraries(skinscreen_benchmarks PRIVATE skinscreen::core benchmark::benchmark_main
                          PkgConfig::LCMS2)
    if(TARGET skinscreen)
        target_compile_definitions(skinscreen_benchmarks PRIVATE SKINSCREEN_CLI="$<TARGET_FILE:skinscreen>")
        add_dependencies(skinscreen_benchmarks skinscreen)
    else()
        target_compile_definitions(skinscreen_benchmarks PRIVATE SKINSCREEN_CLI="skinscreen")
    endif()
    target_include_directories(skinscreen_benchmarks PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
    if(SKINSCREEN_BUILD_UI)
        # The studio's GUI-thread stalls under load (an event-loop latency probe).
        add_executable(studio_benchmarks benchmarks/studio_benchmark.cpp benchmarks/machinetime_benchmark.cpp)
        target_link_libraries(studio_benchmarks PRIVATE skinscreen::ui benchmark::benchmark Qt6::Test)
        target_include_directories(studio_benchmarks PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
    endif()
endif()
