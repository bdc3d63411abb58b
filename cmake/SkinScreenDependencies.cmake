# Third-party dependencies, all from Debian 12 packages (packaging/install-deps.sh installs them).
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres 2.0 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(PkgConfig REQUIRED)

# OpenImageIO's Debian CMake config lists /usr/include/opencv4 among its include directories even
# though the headers we use do not need OpenCV; drop that entry so the package is not required.
find_package(OpenImageIO 2.4 REQUIRED CONFIG)
foreach(prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
    get_target_property(dirs OpenImageIO::OpenImageIO ${prop})
    if(dirs)
        list(FILTER dirs EXCLUDE REGEX "opencv4")
        set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${prop} "${dirs}")
    endif()
endforeach()

# OpenColorIO's Debian CMake config points at /include; its pkg-config file is correct.
pkg_check_modules(OpenColorIO REQUIRED IMPORTED_TARGET OpenColorIO>=2.1)
pkg_check_modules(LCMS2 REQUIRED IMPORTED_TARGET lcms2>=2.9)

if(SKINSCREEN_BUILD_UI)
    find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Concurrent Svg SerialPort LinguistTools Test)
endif()
if(SKINSCREEN_BUILD_TESTS)
    find_package(GTest REQUIRED)
    include(GoogleTest)
endif()
if(SKINSCREEN_BUILD_BENCHMARKS)
    find_package(benchmark REQUIRED)
endif()
