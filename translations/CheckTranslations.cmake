# cmake -DLUPDATE=... -DSOURCE_DIR=... -DWORK_DIR=... -P CheckTranslations.cmake
# Runs lupdate over core/, io/, ui/ and app/ into a copy of translations/kinema_zh_CN.ts (the repository's file is left
# as it is) and fails when the copy has an entry without a translation (type="unfinished": a new or changed
# string) or an entry whose string left the sources (type="vanished"). The same lupdate command as in
# docs/translation.md.
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
set(failures "")
foreach(language zh_CN)
  set(copy ${WORK_DIR}/kinema_${language}.ts)
  file(COPY_FILE ${SOURCE_DIR}/translations/kinema_${language}.ts ${copy})
  execute_process(COMMAND ${LUPDATE} -locations none -I ${SOURCE_DIR} ${SOURCE_DIR}/core ${SOURCE_DIR}/io ${SOURCE_DIR}/ui ${SOURCE_DIR}/app -ts ${copy}
                  RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "lupdate failed (${result}):\n${output}")
  endif()
  file(READ ${copy} ts)
  string(REPLACE ";" "," ts "${ts}")  # "&amp;" would split CMake's lists
  string(REGEX MATCHALL "<source>[^<]*</source>[^<]*(<comment>[^<]*</comment>[^<]*)?(<extracomment>[^<]*</extracomment>[^<]*)?<translation type=\"(unfinished|vanished|obsolete)\"" missing "${ts}")
  list(LENGTH missing count)
  if(count GREATER 0)
    string(REPLACE ";" "\n" lines "${missing}")
    string(APPEND failures "kinema_${language}.ts: ${count} strings without a current translation:\n${lines}\n")
  endif()
endforeach()
if(failures)
  message(FATAL_ERROR "${failures}Update the translation: lupdate -locations none -I . core io ui app -ts translations/kinema_zh_CN.ts, then translate the new entries (docs/translation.md).")
endif()
message(STATUS "Every string of core/, io/, ui/ and app/ has its translation.")
