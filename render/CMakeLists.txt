# The software renderer behind `mrmesh render` and `mrmesh sheet`: camera, rasteriser with a
# z-buffer, shading, PNG output (stb_image_write) and text labels (stb_truetype). It depends on
# mesh/ only; the decoder core does not depend on it.
file(GLOB MRMESH_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mrmesh_render STATIC ${MRMESH_RENDER_SOURCES})
target_include_directories(mrmesh_render PUBLIC ${PROJECT_SOURCE_DIR})
# Debian's libstb-dev: header-only libraries, implemented in StbImplementation.cpp.
find_path(MRMESH_STB_INCLUDE_DIR stb_image_write.h PATHS /usr/include/stb REQUIRED)
target_include_directories(mrmesh_render SYSTEM PUBLIC ${MRMESH_STB_INCLUDE_DIR})
target_link_libraries(mrmesh_render PUBLIC mrmesh_mesh)
set(MRMESH_FONT "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf" CACHE FILEPATH
    "TrueType font of the picture labels (Debian fonts-dejavu-core); stb_easy_font when absent")
target_compile_definitions(mrmesh_render PRIVATE MRMESH_FONT_PATH="${MRMESH_FONT}")
# Third-party code: its warnings are not ours to fix.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/StbImplementation.cpp PROPERTIES COMPILE_OPTIONS "-w")
