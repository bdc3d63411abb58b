# skinscreen::core — every model and algorithm, no Qt (style.md).
add_library(skinscreen_core
    src/common/embedded.cpp
    src/common/numbers.cpp
    src/common/message.cpp
    src/common/executor.cpp
    src/spectral/spectrum.cpp
    src/colorimetry/upsampling.cpp
    src/colorimetry/color.cpp
    src/colorimetry/cie.cpp
    src/colormanagement/ocio.cpp
    src/colormanagement/monitor.cpp
    src/km/material.cpp
    src/km/device.cpp
    src/km/mixer.cpp
    src/separation/separator.cpp
    src/common/csv.cpp
    src/common/encoding.cpp
    src/io/files.cpp
    src/io/cgats.cpp
    src/io/image.cpp
    src/io/materialio.cpp
    src/library/library.cpp
    src/library/referencelibrary.cpp
    src/gamut/gamutdescriptor.cpp
    src/gamut/gamutmapper.cpp
    src/lut/previewpipeline.cpp
    src/lut/separationlut.cpp
    src/lut/iccprofile.cpp
    src/lut/ocioexport.cpp
    src/preview/previewengine.cpp
    src/preview/rowproxy.cpp
    src/preview/tiledimage.cpp
    src/preview/tiledpreview.cpp
    src/calibration/target.cpp
    src/calibration/fit.cpp
    src/calibration/inklab.cpp
    src/calibration/virtuallab.cpp
    src/fabrication/fabrication.cpp
    src/fabrication/gcode.cpp
    src/fabrication/gcodeinterpreter.cpp
    src/fabrication/timeestimate.cpp
    src/fabrication/timedpath.cpp
    src/fabrication/machineruns.cpp
    src/fabrication/job.cpp
    src/fabrication/jobbuilder.cpp
    src/fabrication/liftoffmerge.cpp
    src/project/project.cpp
    src/skin/photoskin.cpp
    src/tryon/tryon.cpp
    src/ageing/ageing.cpp
    src/skin/replicate.cpp
    src/recolour/harmony.cpp
    src/recolour/palette.cpp
    src/recolour/recolour.cpp
    src/coverup/coverup.cpp
    src/machine/grbl.cpp
    src/machine/jobrunner.cpp
    src/machine/checkrunner.cpp
    src/machine/session.cpp
)
add_library(skinscreen::core ALIAS skinscreen_core)
target_include_directories(skinscreen_core PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_features(skinscreen_core PUBLIC cxx_std_20)
target_compile_options(skinscreen_core PRIVATE -Wall -Wextra -Wno-sign-compare)
target_link_libraries(skinscreen_core
    PUBLIC Eigen3::Eigen
    PRIVATE Ceres::ceres nlohmann_json::nlohmann_json OpenImageIO::OpenImageIO
            PkgConfig::LCMS2 PkgConfig::OpenColorIO Threads::Threads)
set_target_properties(skinscreen_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Data compiled into the library. The device and substrate files are produced by
# `skinscreen make-library resources` (a fresh checkout has them; a bootstrap build may not).
set(res ${PROJECT_SOURCE_DIR}/resources)
set(embedded
    cie/cie1931_2deg.csv cie/cie1964_10deg.csv cie/cie_tcs.csv
    cie/illuminant_d65.csv cie/illuminant_d50.csv cie/illuminant_a.csv
    cie/illuminant_f2.csv cie/illuminant_f11.csv
    samples/fish.svg)
foreach(f devices/reference-cmyk.json
        substrates/white-silicone.json substrates/cie-tcs13.json substrates/cie-tcs15.json
        substrates/monk-01.json substrates/monk-02.json substrates/monk-03.json
        substrates/monk-04.json substrates/monk-05.json substrates/monk-06.json
        substrates/monk-07.json substrates/monk-08.json substrates/monk-09.json
        substrates/monk-10.json)
    if(EXISTS ${res}/${f})
        list(APPEND embedded ${f})
    endif()
endforeach()
skinscreen_embed_resources(skinscreen_core BASE ${res} FILES ${embedded})
