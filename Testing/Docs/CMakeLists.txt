# The README and the other Markdown pages (Documentation/ and its subfolders, the
# READMEs of source folders) say what the code does (label docs): their code blocks are
# compiled and run (C++), run (Python) or checked (sh), copies of examples match the
# examples, links and images exist, and the README's Layout names the folders there
# are. Testing/Docs/check_docs.py says how.
if (NOT Python3_EXECUTABLE)
  find_package(Python3 COMPONENTS Interpreter QUIET)
endif ()
if (NOT Python3_EXECUTABLE)
  message(STATUS "vtkHatching: documentation tests skipped, no Python 3 interpreter")
  return ()
endif ()

set(vtkhatching_docs_check "${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py")
# build/... paths of the pages are checked in this build folder when it builds what the
# pages describe (the Python package's folder, for one)
set(vtkhatching_docs_build)
if (vtkhatching_python_wrapped)
  set(vtkhatching_docs_build --build "${CMAKE_BINARY_DIR}")
endif ()
foreach (check IN ITEMS Links Copies Shell Layout)
  string(TOLOWER "${check}" what)
  add_test(NAME vtkHatching-Docs${check}
    COMMAND "${Python3_EXECUTABLE}" "${vtkhatching_docs_check}" ${what}
      --source "${CMAKE_SOURCE_DIR}" ${vtkhatching_docs_build})
  set_tests_properties(vtkHatching-Docs${check} PROPERTIES LABELS docs TIMEOUT 60
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
endforeach ()

# Python blocks run against the build tree's package, as the python tests do
if (vtkhatching_python_wrapped)
  add_test(NAME vtkHatching-DocsPython
    COMMAND "${Python3_EXECUTABLE}" "${vtkhatching_docs_check}" python
      --source "${CMAKE_SOURCE_DIR}" --python "${Python3_EXECUTABLE}")
  # also labelled python: it needs the package (and runs where the python tests run)
  set_tests_properties(vtkHatching-DocsPython PROPERTIES LABELS "docs;python" TIMEOUT 300
    ENVIRONMENT "${vtkhatching_python_env}")
endif ()

# C++ blocks: one program, generated from the pages and built by the test itself (not
# by the default build, so that a drifted block fails a test, not the build)
set(vtkhatching_docs_components CommonComputationalGeometry FiltersCore FiltersSources
  IOImage RenderingFreeType)
foreach (component IN LISTS vtkhatching_docs_components)
  if (NOT TARGET VTK::${component})
    message(STATUS "vtkHatching: documentation C++ test skipped, VTK::${component} is missing")
    return ()
  endif ()
endforeach ()
file(GLOB_RECURSE vtkhatching_docs_pages CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/Documentation/*.md"
  "${CMAKE_SOURCE_DIR}/Applications/*.md" "${CMAKE_SOURCE_DIR}/Examples/*.md"
  "${CMAKE_SOURCE_DIR}/Plugins/*.md")
set(vtkhatching_docs_harness "${CMAKE_CURRENT_BINARY_DIR}/vtkHatchingDocsSnippets.cxx")
add_custom_command(OUTPUT "${vtkhatching_docs_harness}"
  COMMAND "${Python3_EXECUTABLE}" "${vtkhatching_docs_check}" cxx-harness
    --source "${CMAKE_SOURCE_DIR}" --output "${vtkhatching_docs_harness}"
  DEPENDS "${CMAKE_SOURCE_DIR}/README.md" ${vtkhatching_docs_pages} "${vtkhatching_docs_check}"
  COMMENT "Extracting the C++ blocks of the README and the other pages")
add_executable(vtkHatchingDocsSnippets EXCLUDE_FROM_ALL "${vtkhatching_docs_harness}")
target_link_libraries(vtkHatchingDocsSnippets PRIVATE vtkHatching::Hatching
  VTK::CommonComputationalGeometry VTK::CommonCore VTK::CommonDataModel
  VTK::CommonExecutionModel VTK::FiltersCore VTK::FiltersSources VTK::IOImage
  VTK::RenderingCore VTK::RenderingFreeType VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS vtkHatchingDocsSnippets MODULES vtkHatching::Hatching
  VTK::RenderingFreeType VTK::RenderingOpenGL2)

add_test(NAME vtkHatching-DocsCxx
  COMMAND "${CMAKE_COMMAND}"
    "-DBUILD_DIR=${CMAKE_BINARY_DIR}"
    "-DCONFIG=$<CONFIG>"
    "-DTARGET=vtkHatchingDocsSnippets"
    "-DPROGRAM=$<TARGET_FILE:vtkHatchingDocsSnippets>"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RunDocsCxx.cmake")
set_tests_properties(vtkHatching-DocsCxx PROPERTIES LABELS docs TIMEOUT 600)
if (TARGET vtkHatchingXOpenDisplayRetry)
  set_property(TEST vtkHatching-DocsCxx APPEND PROPERTY
    ENVIRONMENT "LD_PRELOAD=$<TARGET_FILE:vtkHatchingXOpenDisplayRetry>")
endif ()
