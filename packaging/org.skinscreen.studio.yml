# Flatpak manifest for Skin-Screen Studio (flatpak-builder). Not built in CI: see
# docs/packaging.md. Build and install locally with
#   flatpak install flathub org.kde.Platform//6.7 org.kde.Sdk//6.7
#   flatpak-builder --user --install --force-clean build-flatpak packaging/org.skinscreen.studio.yml
#   flatpak run org.skinscreen.studio
# The KDE runtime brings Qt 6 (Widgets, Concurrent, SerialPort, Svg, the Linguist tools), LittleCMS,
# libpng/jpeg/tiff, expat and zlib; the modules below add what it lacks. Sources name release
# tags; pin each with its `commit:` before publishing (flatpak-builder warns until then).
id: org.skinscreen.studio
runtime: org.kde.Platform
runtime-version: '6.7'
sdk: org.kde.Sdk
command: skinscreen-studio
finish-args:
  - --share=ipc
  - --socket=wayland
  - --socket=fallback-x11
  - --device=dri
  # The tattoo machine: GRBL controllers are USB serial ports (/dev/ttyUSB*, /dev/ttyACM*), which
  # Flatpak only exposes with all devices.
  - --device=all
  # Projects may link their design by path (designs over 32 MB are linked, not embedded), and a
  # job names its design: the studio reads them where they are. File dialogs use the portal.
  - --filesystem=home
cleanup:
  - /include
  - /lib/cmake
  - /lib/pkgconfig
  - /share/doc
  - '*.a'
modules:
  - name: eigen
    buildsystem: cmake-ninja
    config-opts: [-DBUILD_TESTING=OFF, -DEIGEN_BUILD_DOC=OFF]
    sources:
      - type: git
        url: https://gitlab.com/libeigen/eigen.git
        tag: 3.4.0

  # Ceres with Eigen's sparse Cholesky (the calibration's SPARSE_NORMAL_CHOLESKY) and its own
  # minimal glog: no SuiteSparse, no gflags.
  - name: ceres-solver
    buildsystem: cmake-ninja
    config-opts:
      - -DCMAKE_BUILD_TYPE=Release
      - -DBUILD_SHARED_LIBS=ON
      - -DEIGENSPARSE=ON
      - -DSUITESPARSE=OFF
      - -DCXSPARSE=OFF
      - -DLAPACK=OFF
      - -DMINIGLOG=ON
      - -DGFLAGS=OFF
      - -DUSE_CUDA=OFF
      - -DBUILD_TESTING=OFF
      - -DBUILD_EXAMPLES=OFF
      - -DBUILD_BENCHMARKS=OFF
    sources:
      - type: git
        url: https://github.com/ceres-solver/ceres-solver.git
        tag: 2.2.0

  - name: nlohmann-json
    buildsystem: cmake-ninja
    config-opts: [-DJSON_BuildTests=OFF]
    sources:
      - type: git
        url: https://github.com/nlohmann/json.git
        tag: v3.11.3

  - name: imath
    buildsystem: cmake-ninja
    config-opts: [-DBUILD_TESTING=OFF, -DPYTHON=OFF]
    sources:
      - type: git
        url: https://github.com/AcademySoftwareFoundation/Imath.git
        tag: v3.1.11

  - name: openexr
    buildsystem: cmake-ninja
    config-opts: [-DBUILD_TESTING=OFF, -DOPENEXR_BUILD_TOOLS=OFF, -DOPENEXR_INSTALL_EXAMPLES=OFF]
    sources:
      - type: git
        url: https://github.com/AcademySoftwareFoundation/openexr.git
        tag: v3.2.4

  - name: fmt
    buildsystem: cmake-ninja
    config-opts: [-DFMT_TEST=OFF, -DFMT_DOC=OFF, -DBUILD_SHARED_LIBS=ON]
    sources:
      - type: git
        url: https://github.com/fmtlib/fmt.git
        tag: 10.2.1

  - name: robin-map
    buildsystem: cmake-ninja
    sources:
      - type: git
        url: https://github.com/Tessil/robin-map.git
        tag: v1.3.0

  # The design loader: PNG, JPEG, TIFF, PSD, EXR (SVG goes through Qt).
  - name: openimageio
    buildsystem: cmake-ninja
    config-opts:
      - -DCMAKE_BUILD_TYPE=Release
      - -DOIIO_BUILD_TESTS=OFF
      - -DOIIO_BUILD_TOOLS=OFF
      - -DUSE_PYTHON=OFF
      - -DUSE_QT=OFF
      - -DUSE_OPENCV=OFF
      - -DUSE_FFMPEG=OFF
      - -DUSE_OPENCOLORIO=OFF
      - -DUSE_OPENVDB=OFF
      - -DUSE_PTEX=OFF
      - -DUSE_LIBRAW=OFF
      - -DSTOP_ON_WARNING=OFF
    sources:
      - type: git
        url: https://github.com/AcademySoftwareFoundation/OpenImageIO.git
        tag: v2.4.17.0

  - name: yaml-cpp
    buildsystem: cmake-ninja
    config-opts: [-DYAML_CPP_BUILD_TESTS=OFF, -DYAML_CPP_BUILD_TOOLS=OFF, -DYAML_BUILD_SHARED_LIBS=ON]
    sources:
      - type: git
        url: https://github.com/jbeder/yaml-cpp.git
        tag: 0.8.0

  # Colour management: OCIO configs in and out. Its other dependencies (pystring, minizip-ng)
  # are fetched and built statically by its own build (OCIO_INSTALL_EXT_PACKAGES=MISSING), which
  # needs the network in the build: allowed for this module only.
  - name: opencolorio
    buildsystem: cmake-ninja
    build-options:
      build-args: [--share=network]
    config-opts:
      - -DCMAKE_BUILD_TYPE=Release
      - -DOCIO_BUILD_APPS=OFF
      - -DOCIO_BUILD_TESTS=OFF
      - -DOCIO_BUILD_GPU_TESTS=OFF
      - -DOCIO_BUILD_PYTHON=OFF
      - -DOCIO_BUILD_DOCS=OFF
      - -DOCIO_INSTALL_EXT_PACKAGES=MISSING
    sources:
      - type: git
        url: https://github.com/AcademySoftwareFoundation/OpenColorIO.git
        tag: v2.3.2

  - name: skinscreen-studio
    buildsystem: cmake-ninja
    builddir: true
    config-opts:
      - -DCMAKE_BUILD_TYPE=RelWithDebInfo
      - -DSKINSCREEN_BUILD_TESTS=OFF
      - -DSKINSCREEN_BUILD_BENCHMARKS=OFF
    sources:
      - type: dir
        path: ..
