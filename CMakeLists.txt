cmake_minimum_required(VERSION 3.12)
# C as well as CXX: Debian's VTK config needs MPI's C target (see the notes on 9.1).
project(vtkHatching VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 11)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # The rendering test driver traps floating-point exceptions in builds without
  # NDEBUG, and Mesa raises some while creating a context: default to Release.
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

include(GNUInstallDirs)
# Installed libraries and programs find a VTK outside the system's library folders (a
# VTK built for OSMesa beside Debian's): without it the loader takes the system's copies
# of VTK's dependencies, such as Debian's libGLEW built for GLX in place of the OSMesa
# glew that VTK linked, and rendering fails. System folders add nothing to the path.
if (NOT DEFINED CMAKE_INSTALL_RPATH_USE_LINK_PATH)
  set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)
endif ()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(BUILD_TESTING "Build the tests" ON)
option(VTKHATCHING_BUILD_EXAMPLES "Build the examples (the gallery)" ON)

# Everything the module, its tests and its examples use, listed explicitly: without
# components Debian's VTK config asks for every optional package.
set(vtkhatching_vtk_components
  CommonCore
  CommonDataModel
  CommonExecutionModel
  CommonSystem
  FiltersCore
  RenderingCore
  RenderingFreeType
  RenderingOpenGL2)
set(vtkhatching_vtk_optional_components
  CommonComputationalGeometry
  CommonTransforms
  FiltersGeneral
  FiltersSources
  FiltersTexture
  IOGeometry
  IOImage
  ImagingCore
  InteractionStyle
  TestingCore
  TestingRendering)
# the command-line renderer's readers and filters (Applications/vtkhatch)
list(APPEND vtkhatching_vtk_optional_components
  FiltersGeometry IOLegacy IOPLY IOXML RenderingAnnotation RenderingUI)
# Python wrapping (CMake/vtkHatchingPython.cmake): VTK's Python, found through VTK
include("${CMAKE_CURRENT_SOURCE_DIR}/CMake/vtkHatchingFindPython.cmake")
find_package(VTK 9.1 REQUIRED
  COMPONENTS ${vtkhatching_vtk_components}
  OPTIONAL_COMPONENTS ${vtkhatching_vtk_optional_components})
find_package(glm REQUIRED)
message(STATUS "vtkHatching: building against VTK ${VTK_VERSION} (${VTK_DIR})")
# read by quickstart.sh to choose how to render headless
file(WRITE "${CMAKE_BINARY_DIR}/vtk-version.txt" "${VTK_VERSION}\n")
include("${CMAKE_CURRENT_SOURCE_DIR}/CMake/vtkHatchingRenderWindow.cmake")

if (CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  # our code only: VTK's headers come in as system headers
  add_compile_options(-Wall -Wextra)
endif ()

if (BUILD_TESTING)
  include(CTest)
  # baselines are plain PNG files in the source tree; no data server
  set(ExternalData_OBJECT_STORES "${CMAKE_BINARY_DIR}/ExternalData/Objects")
  set(ExternalData_SOURCE_ROOT "${CMAKE_CURRENT_SOURCE_DIR}")
endif ()

set(vtkhatching_cmake_destination "${CMAKE_INSTALL_LIBDIR}/cmake/vtkHatching")

vtk_module_find_modules(vtkhatching_module_files "${CMAKE_CURRENT_SOURCE_DIR}/Module")
vtk_module_scan(
  MODULE_FILES      ${vtkhatching_module_files}
  REQUEST_MODULES   vtkHatching::Hatching
  PROVIDES_MODULES  vtkhatching_modules
  ENABLE_TESTS      "${BUILD_TESTING}")

vtk_module_build(
  MODULES             ${vtkhatching_modules}
  PACKAGE             vtkHatching
  VERSION             "${PROJECT_VERSION}"
  SOVERSION           "${PROJECT_VERSION_MAJOR}"
  INSTALL_EXPORT      vtkHatching
  INSTALL_HEADERS     ON
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/vtkHatching"
  CMAKE_DESTINATION   "${vtkhatching_cmake_destination}"
  # the tests live in the top-level Testing/ (baselines in Testing/Data/Baseline)
  TEST_DIRECTORY_NAME "../Testing"
  TEST_INPUT_DATA_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/Testing"
  TEST_OUTPUT_DATA_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/Testing/Data"
  TEST_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/Testing/Temporary")

# Package configuration, so that another project can find_package(vtkHatching).
include(CMakePackageConfigHelpers)
string(REPLACE ";" " " vtkhatching_vtk_components_string "${vtkhatching_vtk_components}")
configure_package_config_file(
  "${CMAKE_CURRENT_SOURCE_DIR}/CMake/vtkHatchingConfig.cmake.in"
  "${CMAKE_CURRENT_BINARY_DIR}/vtkHatchingConfig.cmake"
  INSTALL_DESTINATION "${vtkhatching_cmake_destination}")
write_basic_package_version_file(
  "${CMAKE_CURRENT_BINARY_DIR}/vtkHatchingConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(
  FILES
    "${CMAKE_CURRENT_BINARY_DIR}/vtkHatchingConfig.cmake"
    "${CMAKE_CURRENT_BINARY_DIR}/vtkHatchingConfigVersion.cmake"
  DESTINATION "${vtkhatching_cmake_destination}"
  COMPONENT   development)

# Python package `vtkhatching` (option VTKHATCHING_WRAP_PYTHON)
include("${CMAKE_CURRENT_SOURCE_DIR}/CMake/vtkHatchingPython.cmake")

# the command-line renderer, installed
option(VTKHATCHING_BUILD_VTKHATCH "Build the vtkhatch command-line renderer" ON)
if (VTKHATCHING_BUILD_VTKHATCH)
  add_subdirectory(Applications/vtkhatch)
endif ()

if (VTKHATCHING_BUILD_EXAMPLES)
  add_subdirectory(Examples)
endif ()

# the README's and Documentation/'s code blocks and links (label docs)
if (BUILD_TESTING)
  add_subdirectory(Testing/Docs)
endif ()

# `cpack -G DEB` in the build tree (CMake/vtkHatchingPackaging.cmake)
include("${CMAKE_CURRENT_SOURCE_DIR}/CMake/vtkHatchingPackaging.cmake")

if (BUILD_TESTING)
  ExternalData_add_target(vtkHatching-data)
endif ()
