# SPDX-License-Identifier: Apache-2.0
# What `cmake --install` installs, and the Debian package (cpack -G DEB) made from it.
# Paths follow GNUInstallDirs and Debian's layout:
#   bin/calligraphy-studio                                   the studio and --batch (Runtime)
#   bin/calligraphy-mpi                                      the main job on Open MPI (Runtime)
#   bin/calligraphy-benchmarks                               with CALLIGRAPHY_INSTALL_BENCHMARKS
#   share/applications/<id>.desktop, share/metainfo/<id>.metainfo.xml,
#   share/icons/hicolor/scalable/apps/<id>.svg               the menu entry (freedesktop)
#   share/man/man1/calligraphy-studio.1.gz                   generated from the --help texts
#   share/calligraphy-studio/{config,trajectories}           example inputs (--config, write)
#   share/calligraphy-studio/translations/*.qm               translations/CMakeLists.txt
#   share/doc/calligraphy-studio/                            README, CHANGELOG, CONTRIBUTING,
#                                                            the manual (docs/), copyright,
#                                                            the dataset's licences
#   include/calligraphy/<module>/*.h, lib/libcalligraphy_*.a,
#   lib/cmake/CalligraphyEngine/                             the engine package (Development)
# The binary needs none of share/calligraphy-studio at run time: the dataset, the presets and
# the translations are compiled in (engine/strokes/embedded_dataset.cpp, pipeline presets,
# translations/CMakeLists.txt), so it runs the same from the build tree, any prefix or the .deb.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(CALLIGRAPHY_APP_ID "io.github.calligraphystudio.CalligraphyStudio")
set(CALLIGRAPHY_DATA_DIR "${CMAKE_INSTALL_DATADIR}/calligraphy-studio")
set(CALLIGRAPHY_DOC_DIR "${CMAKE_INSTALL_DATADIR}/doc/calligraphy-studio")

install(TARGETS calligraphy-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT Runtime)
if(TARGET calligraphy-mpi)
  install(TARGETS calligraphy-mpi RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT Runtime)
endif()
option(CALLIGRAPHY_INSTALL_BENCHMARKS "Install calligraphy-benchmarks beside the studio" OFF)
if(CALLIGRAPHY_INSTALL_BENCHMARKS)
  if(NOT TARGET calligraphy-benchmarks)
    message(FATAL_ERROR "CALLIGRAPHY_INSTALL_BENCHMARKS needs CALLIGRAPHY_BUILD_TESTS=ON")
  endif()
  install(TARGETS calligraphy-benchmarks RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
          COMPONENT Runtime)
endif()

set(_desktop "${PROJECT_SOURCE_DIR}/resources/desktop")
install(FILES "${_desktop}/${CALLIGRAPHY_APP_ID}.desktop"
        DESTINATION ${CMAKE_INSTALL_DATADIR}/applications COMPONENT Runtime)
install(FILES "${_desktop}/${CALLIGRAPHY_APP_ID}.metainfo.xml"
        DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo COMPONENT Runtime)
install(FILES "${PROJECT_SOURCE_DIR}/resources/icons/calligraphy-studio.svg"
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps
        RENAME "${CALLIGRAPHY_APP_ID}.svg" COMPONENT Runtime)
install(DIRECTORY "${PROJECT_SOURCE_DIR}/resources/config"
                  "${PROJECT_SOURCE_DIR}/resources/trajectories"
        DESTINATION ${CALLIGRAPHY_DATA_DIR} COMPONENT Runtime)
install(FILES "${PROJECT_SOURCE_DIR}/resources/dataset/ARPHICPL.TXT"
              "${PROJECT_SOURCE_DIR}/resources/dataset/CNCHAR-LICENSE.txt"
        DESTINATION ${CALLIGRAPHY_DOC_DIR} COMPONENT Runtime)
# The manual laid out as in the repository (README.md, CHANGELOG.md, CONTRIBUTING.md beside
# docs/), so that its relative links hold in the installed copy too, and the copyright file
# Debian looks for: the code under Apache-2.0, the data under their own licences.
install(DIRECTORY "${PROJECT_SOURCE_DIR}/docs" DESTINATION ${CALLIGRAPHY_DOC_DIR}
        COMPONENT Runtime FILES_MATCHING PATTERN "*.md" PATTERN "*.png")
install(FILES "${PROJECT_SOURCE_DIR}/README.md" "${PROJECT_SOURCE_DIR}/CHANGELOG.md"
              "${PROJECT_SOURCE_DIR}/CONTRIBUTING.md"
              "${PROJECT_SOURCE_DIR}/resources/packaging/copyright"
        DESTINATION ${CALLIGRAPHY_DOC_DIR} COMPONENT Runtime)

# The man page, generated from the built binary's --help texts (cmake/GenerateManPage.cmake),
# so it cannot drift from them. Not in a sanitizer build (nothing installs from one, and its
# binary would run under ASan at build time).
if(NOT CALLIGRAPHY_SANITIZE)
  set(CALLIGRAPHY_MAN_PAGE "${PROJECT_BINARY_DIR}/man/calligraphy-studio.1")
  add_custom_command(
    OUTPUT "${CALLIGRAPHY_MAN_PAGE}.gz"
    COMMAND ${CMAKE_COMMAND} -DSTUDIO=$<TARGET_FILE:calligraphy-studio>
            -DOUTPUT=${CALLIGRAPHY_MAN_PAGE} -DVERSION=${PROJECT_VERSION}
            -P "${PROJECT_SOURCE_DIR}/cmake/GenerateManPage.cmake"
    DEPENDS calligraphy-studio "${PROJECT_SOURCE_DIR}/cmake/GenerateManPage.cmake"
            "${PROJECT_SOURCE_DIR}/cmake/CalligraphyHelpTexts.cmake"
    COMMENT "Generating the man page from calligraphy-studio's --help texts"
    VERBATIM)
  add_custom_target(calligraphy_man_page ALL DEPENDS "${CALLIGRAPHY_MAN_PAGE}.gz")
  install(FILES "${CALLIGRAPHY_MAN_PAGE}.gz" DESTINATION ${CMAKE_INSTALL_MANDIR}/man1
          COMPONENT Runtime)
endif()

# The engine as a CMake package: find_package(CalligraphyEngine) → calligraphy::engine.
set(_engine_targets calligraphy_engine)
foreach(module IN LISTS CALLIGRAPHY_ENGINE_MODULES)
  list(APPEND _engine_targets calligraphy_${module})
endforeach()
install(TARGETS ${_engine_targets} EXPORT CalligraphyEngineTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT Development)
set(_package_dir "${CMAKE_INSTALL_LIBDIR}/cmake/CalligraphyEngine")
install(EXPORT CalligraphyEngineTargets NAMESPACE calligraphy:: DESTINATION ${_package_dir}
        COMPONENT Development)
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/CalligraphyEngineConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/CalligraphyEngineConfig.cmake" INSTALL_DESTINATION ${_package_dir})
write_basic_package_version_file("${PROJECT_BINARY_DIR}/CalligraphyEngineConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/CalligraphyEngineConfig.cmake"
              "${PROJECT_BINARY_DIR}/CalligraphyEngineConfigVersion.cmake"
        DESTINATION ${_package_dir} COMPONENT Development)

# The Debian package: the Runtime component only (the engine's headers and libraries are for
# `cmake --install`; a -dev package would carry them). tools/test-deb.sh builds and tests it.
set(CPACK_PACKAGE_NAME "calligraphy-studio")
set(CPACK_PACKAGE_VENDOR "Calligraphy Studio")
set(CPACK_PACKAGE_CONTACT "Calligraphy Studio developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "simulated robot arm that learns Chinese brush strokes")
# Debian wants the long description in lines under 80 characters.
set(CPACK_PACKAGE_DESCRIPTION
    "A desktop studio in which a simulated calligraphy robot learns the nine\n"
    "basic strokes of Chinese characters (Gao et al. 2019): convolutional\n"
    "auto-encoders score the strokes the arm writes, and differential evolution\n"
    "searches for trajectories that score well. Everything also runs headless:\n"
    "calligraphy-studio --batch.")
string(REPLACE ";" "" CPACK_PACKAGE_DESCRIPTION "${CPACK_PACKAGE_DESCRIPTION}")
set(CPACK_GENERATOR "DEB")
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL Runtime)
set(CPACK_COMPONENTS_GROUPING ALL_COMPONENTS_IN_ONE)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
# Runtime dependencies from the binary's shared libraries (dpkg-shlibdeps, from dpkg-dev).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# OpenBLAS comes through the libblas.so.3/libopenblas alternatives; name the pthread build
# the backend is tuned for (engine/nn/CMakeLists.txt).
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libopenblas0-pthread")
# calligraphy-mpi links Open MPI's library (found by dpkg-shlibdeps); mpirun is its launcher.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "openmpi-bin")
set(CPACK_STRIP_FILES ON)
include(CPack)
