# The program's translations (docs/translation.md): Qt .ts files, compiled to .qm by Qt 5's lrelease into
# this folder of the build tree (build/<name>/translations), where the program finds them beside app/
# (ui/document/Language.h, translationsFolder). kinema_en.ts holds only English's plural forms.
find_package(Qt5LinguistTools 5.15 REQUIRED)

set(KINEMA_TS_FILES
  ${CMAKE_CURRENT_SOURCE_DIR}/kinema_en.ts
  ${CMAKE_CURRENT_SOURCE_DIR}/kinema_zh_CN.ts)
qt5_add_translation(KINEMA_QM_FILES ${KINEMA_TS_FILES})
add_custom_target(kinema_translations ALL DEPENDS ${KINEMA_QM_FILES})
set(KINEMA_QM_FILES ${KINEMA_QM_FILES} PARENT_SCOPE)
if(TARGET kinema)
  add_dependencies(kinema kinema_translations)
endif()

# Fails when a translation lacks a string of the sources: lupdate into a copy of each .ts, then no entry may be
# unfinished (new, or changed in the source) or vanished (gone from the source: run lupdate, see the docs).
if(KINEMA_BUILD_TESTS)
  get_target_property(KINEMA_LUPDATE Qt5::lupdate IMPORTED_LOCATION)
  add_test(NAME TranslationsComplete
    COMMAND ${CMAKE_COMMAND} -DLUPDATE=${KINEMA_LUPDATE} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/check -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckTranslations.cmake)
  set_tests_properties(TranslationsComplete PROPERTIES LABELS "translations")
endif()
