# SPDX-License-Identifier: Apache-2.0
# Qt Linguist translations of the studio. Each .ts is compiled to .qm at build time and
# embedded (a generated .qrc) in the static library calligraphy_translations, which
# calligraphy_ui links: the studio finds :/translations/calligraphy_studio_<locale>.qm
# wherever the binary goes (see ui/language.cpp).
#
# Refreshing a .ts after strings changed in ui/ (keeps translations, drops vanished strings):
#   cmake --build <build-dir> --target calligraphy_update_translations
# which runs, from the source root:
#   lupdate -recursive -locations relative -no-obsolete ui -ts translations/<file>.ts
# then translate the new "unfinished" entries with Qt Linguist (or by hand) and commit.
set(CALLIGRAPHY_TS_FILES
  ${CMAKE_CURRENT_SOURCE_DIR}/calligraphy_studio_zh_CN.ts
)

qt5_add_translation(CALLIGRAPHY_QM_FILES ${CALLIGRAPHY_TS_FILES})

set(qrc_entries "")
foreach(qm IN LISTS CALLIGRAPHY_QM_FILES)
  get_filename_component(qm_name "${qm}" NAME)
  string(APPEND qrc_entries "    <file alias=\"${qm_name}\">${qm}</file>\n")
endforeach()
set(CALLIGRAPHY_TRANSLATIONS_QRC "${CMAKE_CURRENT_BINARY_DIR}/calligraphy_translations.qrc")
# file(CONFIGURE) rewrites the file only when its content changes, so rcc does not rerun.
file(CONFIGURE OUTPUT "${CALLIGRAPHY_TRANSLATIONS_QRC}" CONTENT
  "<!DOCTYPE RCC><RCC version=\"1.0\">\n  <qresource prefix=\"/translations\">\n${qrc_entries}  </qresource>\n</RCC>\n")

qt5_add_resources(CALLIGRAPHY_TRANSLATION_SOURCES "${CALLIGRAPHY_TRANSLATIONS_QRC}")
add_library(calligraphy_translations STATIC ${CALLIGRAPHY_TRANSLATION_SOURCES})
target_link_libraries(calligraphy_translations PRIVATE Qt5::Core)

# Also installed (share/calligraphy-studio/translations) for translators and packagers; the
# studio itself loads its embedded copy.
install(FILES ${CALLIGRAPHY_QM_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/calligraphy-studio/translations
        COMPONENT Runtime)

add_custom_target(calligraphy_update_translations
  COMMAND Qt5::lupdate -recursive -locations relative -no-obsolete ui -ts ${CALLIGRAPHY_TS_FILES}
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
  COMMENT "Updating the .ts files from the strings in ui/"
  VERBATIM)
