# SPDX-License-Identifier: Apache-2.0
# The learning engine, no Qt: one static library per folder (calligraphy::core, ::nn, …), each
# naming the modules it may use, and calligraphy::engine (calligraphy_engine) linking them all for
# app/, ui/ and tests/.
#
# The layering is enforced by the build, not by review:
#   - A module sees only its own headers and those of the modules it links (each module's
#     include root is a folder of its own under build/…/engine/include-roots/ holding just that
#     module), so `#include "learning/…"` from strokes/ fails to compile: "No such file".
#   - A module may name only modules declared before it (calligraphy_engine_module checks), so
#     the order of add_subdirectory below is the layering, bottom first, and a cycle cannot be
#     written.
#   - An include that climbs out of a folder ("../…") would dodge the roots: the configure step
#     refuses it.
# Third-party libraries only a module's .cpp files use are PRIVATE to it, so their types never
# reach a public header (CONTRIBUTING.md, "Dependency rules"); the few headers that do speak
# them (core/opencv_image.h, plot/plot_text.h) are named PRIVATE_HEADERS and are not installed.
include(GNUInstallDirs)
set(CALLIGRAPHY_INCLUDE_ROOTS "${CMAKE_CURRENT_BINARY_DIR}/include-roots")
set(CALLIGRAPHY_INSTALL_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}/calligraphy")

# calligraphy_engine_module(SOURCES <file>… [PUBLIC <module>…] [PRIVATE <module>…]
#                           [PRIVATE_HEADERS <file.h>…])
# Called from engine/<module>/CMakeLists.txt: the static library calligraphy_<module>
# (calligraphy::<module>). PUBLIC: modules the folder's headers include; PRIVATE: modules only
# its .cpp files include. PRIVATE_HEADERS: headers for the module's (and the engine's) .cpp files
# only, not installed.
function(calligraphy_engine_module)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE;PRIVATE_HEADERS" ${ARGN})
  get_filename_component(name "${CMAKE_CURRENT_SOURCE_DIR}" NAME)
  set(target calligraphy_${name})
  foreach(dependency IN LISTS ARG_PUBLIC ARG_PRIVATE)
    if(NOT TARGET calligraphy_${dependency})
      message(FATAL_ERROR "engine/${name} may use only modules below it in engine/CMakeLists.txt; "
                          "'${dependency}' is not one (an upward dependency or a cycle)")
    endif()
  endforeach()
  foreach(source IN LISTS ARG_SOURCES)
    if(source MATCHES "\\.(cpp|h)$" AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${source}")
      file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/${source}" climbing REGEX "^#include \"\\.\\./")
      if(climbing)
        message(FATAL_ERROR "engine/${name}/${source}: ${climbing} — include engine headers as "
                            "\"<module>/<file>.h\" so the layering check sees them")
      endif()
    endif()
  endforeach()

  add_library(${target} STATIC ${ARG_SOURCES})
  add_library(calligraphy::${name} ALIAS ${target})
  calligraphy_target(${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})

  set(root "${CALLIGRAPHY_INCLUDE_ROOTS}/${name}")
  file(MAKE_DIRECTORY "${root}")
  file(CREATE_LINK "${CMAKE_CURRENT_SOURCE_DIR}" "${root}/${name}" SYMBOLIC)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${root}> $<INSTALL_INTERFACE:${CALLIGRAPHY_INSTALL_INCLUDEDIR}>)

  list(TRANSFORM ARG_PUBLIC PREPEND calligraphy_)
  list(TRANSFORM ARG_PRIVATE PREPEND calligraphy_)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})

  set_property(GLOBAL APPEND PROPERTY CALLIGRAPHY_ENGINE_MODULES ${name})
  # The public headers, installed beside the library (find_package(CalligraphyEngine)).
  file(GLOB headers RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" CONFIGURE_DEPENDS
       "${CMAKE_CURRENT_SOURCE_DIR}/*.h")
  if(ARG_PRIVATE_HEADERS)
    list(REMOVE_ITEM headers ${ARG_PRIVATE_HEADERS})
  endif()
  list(TRANSFORM headers PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/")
  install(FILES ${headers} DESTINATION ${CALLIGRAPHY_INSTALL_INCLUDEDIR}/${name}
          COMPONENT Development)
endfunction()

# Bottom first: each module may use only those above it in this list.
add_subdirectory(core)
add_subdirectory(nn)
add_subdirectory(io)
add_subdirectory(trajectory)
add_subdirectory(plot)
add_subdirectory(strokes)
add_subdirectory(machine)
add_subdirectory(evaluation)
add_subdirectory(robot)
add_subdirectory(grading)
add_subdirectory(calibration)
add_subdirectory(learning)
add_subdirectory(render)
add_subdirectory(export)
add_subdirectory(characters)
add_subdirectory(pipeline)

# The umbrella: every module, for app/, ui/, tests/ and users of the installed package.
get_property(CALLIGRAPHY_ENGINE_MODULES GLOBAL PROPERTY CALLIGRAPHY_ENGINE_MODULES)
add_library(calligraphy_engine INTERFACE)
add_library(calligraphy::engine ALIAS calligraphy_engine)
set_target_properties(calligraphy_engine PROPERTIES EXPORT_NAME engine)
foreach(module IN LISTS CALLIGRAPHY_ENGINE_MODULES)
  target_link_libraries(calligraphy_engine INTERFACE calligraphy_${module})
endforeach()
set(CALLIGRAPHY_ENGINE_MODULES "${CALLIGRAPHY_ENGINE_MODULES}" PARENT_SCOPE)
